#pragma once
/// @file
/// Time marching with SUNDIALS IDA (SPEC §6.2).
///
/// IDA integrates F(ẋ, x, u(t), p(t), t) = 0 from a consistent initial point
/// (normally a trim). Signals add to the initial inputs (pilot inputs) or to
/// parameters (overrides such as a rotor speed or a motor voltage). Every
/// discontinuity is a stop time: IDA integrates to it, re-initializes, and
/// recomputes consistent algebraic states with IDACalcIC. Output is sampled at
/// a fixed interval; effector limits saturate. With individual-blade rotors
/// the initial point is the aircraft point of a periodic trim (its `op` at the
/// initial azimuths), and the step is limited to an azimuth increment of the
/// fastest rotor.
///
/// The Newton iterations' linear systems go through one seam,
/// `LinearSolverKind`: SUNDIALS' own dense LU, or an Eigen partial-pivoting LU
/// (the default: several times faster than Debian's SUNDIALS dense solve).

#include <string>
#include <vector>

#include "colibri/core/aircraft.hpp"
#include "colibri/core/progress.hpp"
#include "colibri/solvers/input_signal.hpp"

namespace colibri {

enum class LinearSolverKind { kEigenDense, kSundialsDense };

struct TimeHistory;
struct SimulationStats;

/// Sees a simulation's samples one at a time, in order (SimulationOptions),
/// e.g. a writer that streams them to a file.
class SampleObserver {
 public:
  virtual ~SampleObserver() = default;
  /// Before the first sample: `header` has the names and units (of states,
  /// inputs and recorded outputs, as the returned TimeHistory) and no rows.
  virtual void Begin(const TimeHistory& header) = 0;
  /// One sample: time, states, their derivatives, inputs, recorded outputs —
  /// exactly the values of the returned TimeHistory's row for that sample
  /// (with keep_samples). The vectors are reused: copy what you keep.
  virtual void Sample(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot,
                      const Eigen::VectorXd& u, const Eigen::VectorXd& y) = 0;
  /// After the last sample, with the run's statistics. Not called when the
  /// run fails (Simulate throws); an exception from the observer ends the run.
  virtual void End(const SimulationStats& stats) { (void)stats; }
};

struct SimulationOptions {
  double duration = 10.0;         ///< s
  double output_interval = 0.01;  ///< s
  double relative_tolerance = 1e-6;
  /// Absolute tolerance of state i is `absolute_tolerance * scale_i`.
  double absolute_tolerance = 1e-6;
  double max_step = 0.0;  ///< s; 0 leaves IDA's default
  /// Individual-blade rotors: the largest step, as an azimuth increment of the
  /// fastest rotor (its clock rate ψ̇, updated at every output sample), rad.
  double max_azimuth_step = 10.0 * 3.14159265358979323846 / 180.0;
  long max_steps_per_output = 50000;
  LinearSolverKind linear_solver = LinearSolverKind::kEigenDense;
  std::vector<std::string> outputs;  ///< derived outputs to record (states always are)
  bool saturate_effectors = true;
  /// Task "simulate": called at about every 5 % of the run's output samples
  /// (fraction = simulated time / duration, detail "t of T s"), then once with
  /// `finished` at the end or when the run fails. May be null.
  ProgressCallback progress;
  /// Receives the samples as they are taken (a streamed writer); may be null.
  SampleObserver* observer = nullptr;
  /// Keep the samples in the returned TimeHistory (false: names, units and
  /// statistics only and no rows, for runs too long to hold in memory: no
  /// per-sample storage is allocated; needs an observer, else ConfigError).
  bool keep_samples = true;
};

struct SimulationStats {
  long steps = 0;
  long residual_evaluations = 0;
  long jacobian_evaluations = 0;
  long reinitializations = 0;
  double wall_seconds = 0.0;
};

/// Sampled response. Row k of x/u/y is the sample at time[k]. A sample that
/// falls exactly on an input discontinuity shows the state reached there and
/// the input just before the jump (the integrator re-initializes after it).
struct TimeHistory {
  std::vector<std::string> state_names, input_names, output_names;
  std::vector<std::string> state_units, input_units, output_units;
  std::vector<double> time;
  Eigen::MatrixXd x, xdot, u, y;
  SimulationStats stats;

  /// Samples of a state, input or recorded output by name.
  Eigen::VectorXd Series(const std::string& name) const;
  /// CSV: header line of names, second header line of units.
  void WriteCsv(const std::string& path) const;
};

TimeHistory Simulate(const Aircraft& aircraft, const OperatingPoint& initial,
                     const std::vector<InputSignal>& signals,
                     const SimulationOptions& options = {});

}  // namespace colibri
