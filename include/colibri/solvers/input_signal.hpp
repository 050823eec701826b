#pragma once
/// @file
/// Pilot-input (and parameter-override) signals added on top of the trim
/// values during time marching (SPEC §6.2).
///
/// | kind    | shape (A = amplitude, t₀ = start, τ = duration)                     |
/// |---------|----------------------------------------------------------------------|
/// | step    | A for t ≥ t₀                                                         |
/// | pulse   | A for t₀ ≤ t < t₀ + τ                                                |
/// | doublet | +A on [t₀, t₀+τ), −A on [t₀+τ, t₀+2τ)                                |
/// | 3211    | +A, −A, +A, −A for 3τ, 2τ, τ, τ                                       |
/// | sweep   | A sin(2π ∫f dt), f rising linearly from f₀ to f₁ over τ                 |
/// | ramp    | A (t − t₀)/τ on [t₀, t₀+τ], then A                                   |
/// | table   | linear interpolation of (t, value) pairs; held outside the table     |
///
/// Every discontinuity (in value) is a breakpoint: the integrator stops there
/// and re-initializes, so that its error control never straddles a jump.

#include <string>
#include <vector>

namespace colibri {

struct InputSignal {
  enum class Kind { kStep, kPulse, kDoublet, k3211, kSweep, kRamp, kTable };
  std::string channel;  ///< an input or parameter name
  Kind kind = Kind::kStep;
  double amplitude = 0.0;
  double start = 0.0;
  double duration = 1.0;
  double f0 = 0.1, f1 = 2.0;               ///< Hz, sweep
  std::vector<double> times, values;       ///< table

  /// Value at time t (right-continuous at breakpoints).
  double Value(double t) const;
  /// Times at which the value jumps (or, for ramps, the slope does).
  std::vector<double> Breakpoints() const;

  /// Parses CHANNEL:KIND:AMPLITUDE[:START[:DURATION]]; KIND is step, pulse,
  /// doublet, 3211, sweep or ramp. Throws ConfigError with the accepted form.
  static InputSignal Parse(const std::string& text);
  /// Reads a CSV file whose first column is time and whose header names the
  /// channels of the other columns: one table signal per column.
  static std::vector<InputSignal> ReadCsv(const std::string& path);
};

}  // namespace colibri
