#pragma once
/// @file
/// Periodic systems: individual-blade rotors with azimuth clocks (SPEC §3, §6;
/// report §3.2–3.3, eqs. (2)–(9), Figs. 6–7).
///
/// An aircraft with azimuth clocks ψ_c (StateSpec::azimuth_clock; row
/// ψ̇_c − Ω_c = 0) has states x_p that are periodic in their own rotor's
/// azimuth (StateSpec::clock): the rotor's *blade states* (StateSpec::blade
/// ≥ 0) and its *rotor states* (blade = −1: its inflow and its algebraic hub
/// loads, whose rows sum the blades' loads at ψ_c). Rotor speeds may differ,
/// so there is no common period. `HarmonicSystem` sees the aircraft through a
/// change of coordinates that removes the azimuth dependence:
///
///     x_p(t) = B_c(ψ_c(t)) X_c(t)        (periodic states of clock c)
///     ẋ_p    = B_c Ẋ_c + ψ̇_c B_c′ X_c
///
/// with X_c the rotor's coordinates: by default the Fourier harmonics of each
/// blade state in that blade's own azimuth ψ_k = ψ_c + 2πk/N_b and of each
/// rotor state in ψ_c,
///     x(ψ_k) = X₀ + Σₙ (X_nc cos nψ_k + X_ns sin nψ_k),  n = 1 … H,
/// or, for N_b ≥ 3, the multiblade coordinates of the blade states
/// (collective, cyclic pairs and, for even N_b, differential) with the rotor
/// states at their means X₀ (the constant-coefficient model). All other
/// states (body, motor speeds, mixer, the clocks themselves), shared by rotors
/// at different speeds, keep their own coordinates. The reduced residual is
///
///     R = Σ_j w_j P_j F(ẋ_j, x_j, u, p),
///
/// the aircraft's residual evaluated at samples j of the rotors' azimuths and
/// combined: rows of non-periodic states are averaged, rows of periodic states
/// are projected onto their coordinates (Galerkin: 2 cos nψ_k, 2 sin nψ_k
/// for harmonics; B_c⁻¹ for multiblade coordinates). The rows stay in the
/// same order as the reduced states.
///
/// **Cross-rotor reads.** A rotor's rows may read a periodic state of another
/// rotor (a coaxial partner's inflow v0). Projected on harmonic n of ψ_c, a
/// harmonic m ≥ 1 of ψ_c′ ≠ ψ_c has no mean for speeds with no common period
/// (e^{i(mΩ_c′ − nΩ_c)t} averages to zero), so those reads take the partner's
/// revolution means (Aircraft's CrossRotorReads), whatever the sample: the
/// same-fraction samples below would otherwise couple the two rotors' n-th
/// harmonics as if they turned in step, at a phase set by the initial azimuths.
///
#include <functional>
#include <string>
#include <vector>

#include "colibri/core/aircraft.hpp"

namespace colibri {

enum class AveragingRule {
  kOwnRevolution,  ///< each rotor over its own revolution (default)
  kReportWindow,   ///< the report's window: limits from the slowest rotor, step from the fastest
};

enum class BladeCoordinates {
  kHarmonics,   ///< Fourier harmonics of each periodic state (a blade state in its blade's azimuth)
  kMultiblade,  ///< multiblade coordinates, rotor states at their means (N_b ≥ 3; linearization only)
};

struct PeriodicOptions {
  int harmonics = 4;        ///< H: harmonics per periodic state (0 … H)
  int azimuth_points = 24;  ///< M: samples per revolution (of the fastest rotor for kReportWindow)
  AveragingRule averaging = AveragingRule::kOwnRevolution;
  BladeCoordinates coordinates = BladeCoordinates::kHarmonics;
};

/// Per-evaluation memory of a HarmonicSystem.
struct HarmonicWorkspace {
  Workspace ws;
  Eigen::VectorXd x, xdot, f, y;
  Eigen::VectorXd x_mean, xdot_mean;  // revolution means, for the cross-rotor reads
  SystemJacobians jac, out_jac;
  Eigen::MatrixXd g;  // ∂F_j/∂(reduced) scratch
  /// If set, called by Jacobians/OutputJacobians after each azimuth sample
  /// (done, total): the progress of a long linearization.
  std::function<void(int, int)> on_jacobian_sample;
};

class HarmonicSystem {
 public:
  /// Throws ConfigError for bad options (M ≤ 2H, multiblade coordinates on a
  /// rotor with fewer than three blades, ...).
  HarmonicSystem(const Aircraft& aircraft, const PeriodicOptions& options);

  const Aircraft& aircraft() const { return *ac_; }
  const PeriodicOptions& options() const { return opt_; }

  // ----- the reduced layout (same interface names as Aircraft) ---------------
  int num_states() const { return static_cast<int>(specs_.size()); }
  const StateSpec& state(int i) const { return specs_[i]; }
  bool is_differential(int i) const { return specs_[i].kind == StateKind::kDifferential; }
  /// By reduced name; the plain name of a rotor state (blade = −1), e.g.
  /// "rotor1.thrust", finds its constant coordinate "rotor1.thrust.h0", its
  /// revolution mean (trim targets and linear-model outputs name it so).
  int FindState(const std::string& name) const;
  int StateIndex(const std::string& name) const;
  /// Reduced index of a non-periodic aircraft state (-1 for a periodic state).
  int ReducedIndex(int full_state) const { return full_to_reduced_[full_state]; }
  /// True for the reduced states that are coordinates of blade states.
  bool is_blade_coordinate(int i) const { return coord_kind_[i] == 1; }
  /// True for the coordinates of any periodic state (blade or rotor state).
  bool is_periodic_coordinate(int i) const { return coord_kind_[i] != 0; }
  int num_clocks() const { return static_cast<int>(clocks_.size()); }
  /// Reduced index of clock c's azimuth state.
  int clock_state(int c) const { return clocks_[c].reduced; }

  int num_inputs() const { return ac_->num_inputs(); }
  const InputSpec& input(int i) const { return ac_->input(i); }
  int FindInput(const std::string& n) const { return ac_->FindInput(n); }
  int InputIndex(const std::string& n) const { return ac_->InputIndex(n); }
  int num_params() const { return ac_->num_params(); }
  const ParamSpec& param(int i) const { return ac_->param(i); }
  int FindParam(const std::string& n) const { return ac_->FindParam(n); }
  int ParamIndex(const std::string& n) const { return ac_->ParamIndex(n); }
  int num_outputs() const { return ac_->num_outputs(); }
  const OutputSpec& output(int i) const { return ac_->output(i); }
  int FindOutput(const std::string& n) const { return ac_->FindOutput(n); }
  int OutputIndex(const std::string& n) const { return ac_->OutputIndex(n); }
  const Environment& environment() const { return ac_->environment(); }
  EvalContext Context(double t, bool saturate = false) const { return ac_->Context(t, saturate); }
  HarmonicWorkspace MakeWorkspace() const;

  // ----- evaluation -------------------------------------------------------------
  /// Reduced residual R(Ẏ, Y, u, p) (size num_states()).
  void Residual(const EvalContext& ctx, const double* ydot, const double* y, const double* u,
                const double* p, double* r, HarmonicWorkspace& ws) const;
  /// Exact Jacobians of R with respect to Ẏ, Y, u and p.
  void Jacobians(const EvalContext& ctx, const double* ydot, const double* y, const double* u,
                 const double* p, SystemJacobians* jac, HarmonicWorkspace& ws) const;
  /// Outputs averaged over the samples (each rotor over its own revolution).
  void Outputs(const EvalContext& ctx, const double* ydot, const double* y, const double* u,
               const double* p, double* out, HarmonicWorkspace& ws) const;
  void OutputJacobians(const EvalContext& ctx, const double* ydot, const double* y,
                       const double* u, const double* p, SystemJacobians* jac,
                       HarmonicWorkspace& ws) const;

  /// The clock rates Ω_c = −(row of ψ_c at ψ̇_c = 0) and their derivatives with
  /// respect to the reduced states, inputs and parameters (rows = clocks).
  void ClockRates(const EvalContext& ctx, const double* y, const double* u, const double* p,
                  Eigen::VectorXd* omega, SystemJacobians* d_omega, HarmonicWorkspace& ws) const;

  // ----- conversions ------------------------------------------------------------
  /// A reduced point from an aircraft point: non-periodic states as they are;
  /// periodic coordinates from `full.periodic` when it holds harmonics of this
  /// layout (truncated or zero-padded if H differs), else the constant part =
  /// the state's value.
  OperatingPoint Reduce(const OperatingPoint& full) const;
  /// The aircraft point at the reduced point's own time (ψ_c = Y_ψc): periodic
  /// states synthesized from the coordinates, ẋ of periodic states from
  /// B Ẋ + ψ̇ B′ X; `periodic` carries the harmonics (kHarmonics only).
  OperatingPoint Expand(const OperatingPoint& reduced) const;

  /// Description of the samples of the current averaging rule at the given
  /// clock rates: their count and, for kReportWindow, the window and the step.
  struct SampleSet {
    int count = 0;
    double window = 0.0, step = 0.0;  ///< s (kReportWindow)
  };
  SampleSet Samples(const Eigen::VectorXd& clock_rates) const;

 private:
  struct Clock {
    int full = -1, reduced = -1;
    std::vector<int> periodic;  // full indices of its periodic states, declaration order
    std::vector<int> blade;     // per periodic state: its blade, or -1 (a rotor state)
    std::vector<int> offset;    // per periodic state: its first coordinate, from coef0
    int num_blades = 0;         // of the blade states
    int coef0 = 0, ncoef = 0;   // reduced indices [coef0, coef0 + ncoef)
    int nq = 0;                 // quantities per blade (multiblade)
    Eigen::MatrixXd mean;       // revolution mean of B_c (np × ncoef): x̄_p = mean X_c
  };
  // Basis of clock c at reference azimuth psi: B (np × ncoef), B′, B″ and the
  // row projection A (ncoef × np) with its derivative A′.
  void Basis(const Clock& c, double psi, Eigen::MatrixXd* b, Eigen::MatrixXd* db,
             Eigen::MatrixXd* ddb, Eigen::MatrixXd* a, Eigen::MatrixXd* da) const;
  // Sample phases: psi_cj = Y_psi + phase(c, j); weights; d phase / d Ẏψ_m.
  void SamplePhases(const double* ydot, std::vector<double>* weights,
                    Eigen::MatrixXd* phase, std::vector<Eigen::MatrixXd>* dphase) const;
  // Full ẋ, x at one sample.
  void FillSample(const double* ydot, const double* y, const Eigen::VectorXd& psi,
                  Eigen::VectorXd* xdot, Eigen::VectorXd* x) const;
  // Full ẋ, x with every periodic state at its revolution mean (cross-rotor reads).
  void FillMeans(const double* ydot, const double* y, Eigen::VectorXd* xdot,
                 Eigen::VectorXd* x) const;
  template <bool kOutputs>
  void Accumulate(const EvalContext& ctx, const double* ydot, const double* y, const double* u,
                  const double* p, double* r, SystemJacobians* jac,
                  HarmonicWorkspace& ws) const;

  const Aircraft* ac_;
  PeriodicOptions opt_;
  std::vector<StateSpec> specs_;
  std::vector<int> full_to_reduced_;  // -1 for periodic states
  std::vector<int> reduced_to_full_;  // -1 for periodic coordinates
  std::vector<char> coord_kind_;      // 0 own coordinates, 1 blade coordinate, 2 rotor-state coordinate
  std::vector<int> mean_coordinate_;  // per full state: its constant coordinate (rotor states), or -1
  std::vector<Clock> clocks_;
};

/// The outputs at `op`, averaged over each rotor's own revolution along the
/// periodic orbit `op` carries (its `periodic` harmonics) when the aircraft
/// has azimuth clocks; the plain outputs otherwise.
Eigen::VectorXd RevolutionAveragedOutputs(const Aircraft& aircraft, const OperatingPoint& op,
                                          const PeriodicOptions& options = {});

/// Names of the harmonic coefficients of `op.periodic` (HarmonicSystem layout
/// with H = op.periodic_harmonics), e.g. "rotor1.beta_1.c1", "rotor1.v0.s2".
std::vector<std::string> PeriodicCoefficientNames(const Aircraft& aircraft, int harmonics);

}  // namespace colibri
