#pragma once
// colibri command line: values with units, names checked against the aircraft
// (with nearest-name suggestions) and the environment settings. Everything
// here that rejects the command line throws UsageError (exit status 2).

#include <stdexcept>
#include <string>
#include <vector>

#include "args.hpp"
#include "colibri/colibri.hpp"

namespace colibri_cli {

/// A command line that names something the aircraft does not have, or gives
/// a value of the wrong unit or range: exit status 2, like a parse error.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Splits "1750rpm", "-2.5", "14000 mV" into the number and the unit text
/// after it (spaces between them allowed). Throws UsageError naming `option`
/// if the text does not start with a number or the number is not finite.
void SplitQuantity(const std::string& text, const std::string& option, double* number,
                   std::string* unit);

/// A value of dimension `d` in SI: "20kt" → 10.2889 for kVelocity. No unit
/// means SI. Throws UsageError naming the option and the accepted units.
double Quantity(const std::string& text, colibri::Dimension d, const std::string& option);

/// Parses NAME=VALUE[UNIT] (the unit is applied later, by ValueIn).
NamedValue ParseNamedValue(const std::string& text, const std::string& option);

/// The value of `v` in `declared_unit`, the unit the code declares for the
/// quantity it names (a state's, input's, parameter's or output's `unit`):
/// `--set rotor1.omega=1750rpm` is 183.26 in "rad/s", `--target
/// rotor1.rpm=100rad/s` is 954.93 in "rpm". No unit means the declared unit.
/// A unit of another dimension is refused, naming the option, the name and
/// the units accepted.
double ValueIn(const NamedValue& v, const std::string& declared_unit);

/// What a name given on the command line must be.
enum NameKinds : unsigned {
  kState = 1u, kInput = 2u, kParam = 4u, kOutput = 8u,
};

/// Throws UsageError "option OPT: no state, input or parameter named 'X';
/// nearest: ..." unless `name` is one of `kinds` of the aircraft.
/// `extra` are further names the option accepts (env.* for --set).
void RequireName(const colibri::Aircraft& ac, const std::string& name, unsigned kinds,
                 const std::string& option, const std::vector<std::string>& extra = {});

/// The names --set accepts for the environment, and whether `name` is one.
const std::vector<std::string>& EnvironmentNames();
bool IsEnvironmentName(const std::string& name);

/// Applies the env.* settings of --set and --wind to `env` (the description's
/// environment), checking ranges: density > 0, gravity > 0, finite values,
/// a positive ISA temperature at the datum. Throws UsageError.
void ApplyEnvironment(const Args& a, colibri::Environment* env);

/// One paragraph describing the environment in effect (colibri info).
std::string DescribeEnvironment(const colibri::Environment& env);

}  // namespace colibri_cli
