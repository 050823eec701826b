// The destructors of colibri's exceptions, defined here so that libcolibri is
// the one home of their vtables and type information (errors.hpp).

#include "colibri/core/errors.hpp"

namespace colibri {

Error::~Error() = default;
ConfigError::~ConfigError() = default;
ModelError::~ModelError() = default;
SolverError::~SolverError() = default;

}  // namespace colibri
