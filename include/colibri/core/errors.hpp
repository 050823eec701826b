#pragma once
/// @file
/// Exceptions thrown by colibri. Every message names what is wrong and where.
///
/// Each class has its destructor defined in libcolibri (src/core/errors.cpp):
/// that makes the library the one home of their vtables and type information,
/// so that an exception thrown by code in a plugin stays valid after that
/// plugin's library is closed while the exception unwinds.

#include <stdexcept>
#include <string>

namespace colibri {

/// Base class of all colibri errors.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~Error() override;
};

/// A block or aircraft was configured with a non-physical or inconsistent value.
class ConfigError : public Error {
 public:
  using Error::Error;
  ~ConfigError() override;
};

/// The model is undefined at the state it was asked to evaluate (for example a
/// rotor speed below its stated minimum, or a NaN in a residual). Integrators
/// treat this as a recoverable failure and retry with a smaller step.
class ModelError : public Error {
 public:
  using Error::Error;
  ~ModelError() override;
};

/// A solver failed (trim not converged, integration failure, singular system).
class SolverError : public Error {
 public:
  using Error::Error;
  ~SolverError() override;
};

}  // namespace colibri
