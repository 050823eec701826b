#pragma once
/// @file
/// Trim with Ceres (SPEC §6.1).
///
/// A trim problem is a map from unknowns y (any named state, pilot input or
/// parameter) to residuals ε(y): the rows of F(ẋ_trim, x, u, p) = 0, scaled row
/// by row, plus named targets. ẋ_trim is zero except for the kinematic states
/// the flight condition moves — the NED position (the flight velocity) and the
/// heading (the turn rate); those rows fix ẋ, not x. See docs/trim.md for the
/// bookkeeping table of what is given, unknown and solved for each condition.
///
/// Converged means ‖ε‖∞ below `tolerance`, not merely that Ceres stopped.

#include <string>
#include <utility>
#include <vector>

#include "colibri/core/aircraft.hpp"
#include "colibri/core/flight_condition.hpp"
#include "colibri/core/progress.hpp"
#include "colibri/solvers/periodic.hpp"

namespace colibri {

struct TrimSpec {
  std::string body = "body";  ///< the rigid body whose states the condition sets
  FlightCondition condition;
  std::vector<std::string> free;   ///< extra unknowns (given states, inputs, parameters)
  std::vector<std::string> fixed;  ///< states or inputs held at their guess
  std::vector<std::pair<std::string, double>> targets;  ///< state or output = value
  /// Leave the climb rate free: the vertical-position row is dropped and the
  /// climb rate follows from the solution (for example, trim with a collective
  /// input fixed and find the steady climb it gives).
  bool free_climb_rate = false;
  /// States whose derivative the trim leaves free (a battery's state of
  /// charge, fuel, a slowly climbing altitude): the state is held at its
  /// guess (it leaves the unknowns, as with `fixed`) and its derivative ẋ_s
  /// becomes an unknown, named "d/dt(<state>)" in TrimResult::unknown_names,
  /// solved from the state's own row of F, so the problem stays square. It
  /// starts from the condition's ẋ_trim (−climb rate for `<body>.z`, else 0).
  /// Reported in TrimResult::free_derivatives and in the message. In a
  /// periodic trim ẋ_s of such a (non-periodic) state is one constant over the
  /// revolution. ConfigError, naming the state and the reason, for a name that
  /// is no state, an algebraic state, an azimuth clock, a periodic (blade or
  /// rotor) state, a state also in `free`, `fixed` or `targets`, `<body>.z`
  /// together with `free_climb_rate`, or a name listed twice.
  std::vector<std::string> free_derivatives;
  /// Called after each solver iteration (task "trim", or "periodic trim" for
  /// an aircraft with azimuth clocks; fraction −1, detail "iteration k,
  /// |eps|inf e (tolerance t)"), then once with `finished` (fraction 1,
  /// converged or not) before Trim returns or throws its SolverError. May be
  /// null. With a callback each iteration costs one extra residual evaluation.
  ProgressCallback progress;
  /// Aircraft with azimuth clocks (individual-blade rotors): harmonics,
  /// samples per revolution and averaging rule of the periodic trim
  /// (solvers/periodic.hpp). Ignored otherwise.
  PeriodicOptions periodic;
  double tolerance = 1e-8;  ///< on the scaled residual ‖ε‖∞
  int max_iterations = 100;
  bool throw_on_failure = true;
};

struct TrimResult {
  bool converged = false;
  double residual_norm = 0.0;  ///< ‖ε‖∞, scaled
  int iterations = 0;
  double seconds = 0.0;
  OperatingPoint op;                      ///< the trimmed point (ẋ = ẋ_trim)
  std::vector<std::string> unknown_names;
  Eigen::VectorXd unknowns;
  std::vector<std::string> equation_names;
  Eigen::VectorXd residuals;              ///< scaled, per equation
  std::vector<std::string> active_limits; ///< unknowns at one of their bounds
  /// The states of TrimSpec::free_derivatives, in that order, and the
  /// derivative each has at the trim (SI per second; also in op.xdot).
  std::vector<std::pair<std::string, double>> free_derivatives;
  std::string message;                    ///< human-readable summary or failure
};

/// Solves the trim. For an aircraft with azimuth clocks it is the periodic
/// trim of the report's Fig. 6 (solvers/periodic.hpp): unknowns and equations
/// are those of the reduced system (blade harmonics instead of blade states,
/// ψ rows dropped), and the result's `op` is the aircraft point at the initial
/// azimuths with `op.periodic` holding the harmonics. Throws SolverError (if `throw_on_failure`) when it does not
/// converge, naming the largest residuals and the unknowns at their bounds;
/// throws ConfigError when the problem is not square (explaining what would
/// make it square, as DescribeTrimProblem does) or names unknown things.
TrimResult Trim(const Aircraft& aircraft, const TrimSpec& spec,
                const OperatingPoint* guess = nullptr);

/// The equations and unknowns of a trim problem, without solving it
/// (the bookkeeping of SPEC §6.1): one line per unknown / equation. A problem
/// that is not square (or is square but structurally singular) is explained
/// rather than refused: which unknowns no equation is left to determine, or
/// which equations no unknown is left for, and the --fix / --free / --target
/// (TrimSpec::fixed, free, targets) changes that would make it square
/// (docs/trim.md). Throws ConfigError for unknown names, as Trim does.
std::string DescribeTrimProblem(const Aircraft& aircraft, const TrimSpec& spec);

/// Stores the trim values of every SAS's fed-back states as its references
/// (SPEC §4: y_ref is stored from the trim) — of every block's declared
/// BlockFacts::trim_references, (state, parameter) pairs.
void StoreSasReferences(const Aircraft& aircraft, OperatingPoint* op);

}  // namespace colibri
