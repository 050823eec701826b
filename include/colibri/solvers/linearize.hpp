#pragma once
/// @file
/// Linearization about an operating point (SPEC §6.3).
///
/// In deviation form F_ẋ δẋ + F_x δx + F_u δu = 0. With differential states x_d
/// and algebraic states z, the matrix M = [∂F/∂ẋ_d | ∂F/∂z] is solved for
///     [δẋ_d; δz] = −M⁻¹ (F_x_d δx_d + F_u δu),
/// giving A, B (rows of δẋ_d) and the algebraic map δz = Z_x δx_d + Z_u δu.
/// E = ∂F/∂ẋ is singular whenever algebraic states exist, so A = −E⁻¹F_x is not
/// the formula; M must be nonsingular (index 1), and a clear error says so when
/// it is not. Outputs y = h(ẋ, x, u) give
///     C = H_ẋd A + H_xd + H_z Z_x,   D = H_ẋd B + H_u + H_z Z_u.
///
/// Inputs are the pilot inputs (through the SAS and mixer) or the effectors
/// directly: the states a block declares with StateSpec::effector (a mixer's)
/// become the inputs and their rows are removed. `bare_airframe` switches off
/// every block's feedback (BlockFacts::engage_param, a SAS's `<sas>.engage`).

#include <complex>
#include <string>
#include <vector>

#include "colibri/core/aircraft.hpp"
#include "colibri/core/progress.hpp"
#include "colibri/solvers/periodic.hpp"

namespace colibri {

struct LinearizeOptions {
  enum class Inputs { kPilot, kEffectors };
  Inputs inputs = Inputs::kPilot;
  /// Output names: any state (differential or algebraic) or derived output.
  std::vector<std::string> outputs;
  /// Disengage every SAS, and every feedback a block declares with
  /// BlockFacts::engage_param (the returned model's `op` then has it 0).
  bool bare_airframe = false;
  /// Neutral states to leave out of the model: states no derivative and no
  /// output depends on (a zero column of A and C), such as position, heading
  /// or a rotor's azimuth clock. Asking to drop a state that something depends
  /// on is an error naming what does.
  std::vector<std::string> drop_states;
  /// Leave out every neutral state: pure integrators (zero column of A,
  /// diagonal included, and of C, to round-off) — position, heading, azimuth
  /// clocks — and integrators only they feed.
  bool drop_neutral = false;
  /// Residualize fast states (reduced-order model): these differential states
  /// (names, or prefixes ending in '.') are treated as quasi-static — their ẋ
  /// is set to zero and they are eliminated like algebraic states.
  std::vector<std::string> quasi_static;
  /// Periodic aircraft: residualize every blade coordinate (the quasi-static
  /// rotor, giving the classical 6-DoF-plus models).
  bool quasi_static_rotors = false;
  /// Periodic aircraft (azimuth clocks): harmonics, samples per revolution and
  /// blade coordinates (harmonics, or multiblade for N_b ≥ 3) of the
  /// time-invariant model (solvers/periodic.hpp). The operating point must
  /// carry the periodic orbit (`op.periodic`, filled by the periodic trim).
  PeriodicOptions periodic;
  /// Periodic aircraft (whose Jacobian sums the aircraft's over every azimuth
  /// sample, the long part): task "linearize", called after each sample of
  /// the Jacobian (fraction up to 0.8), before the eigenvalues (0.9) and once
  /// with `finished`. Not called for an aircraft without azimuth clocks (its
  /// linearization is one Jacobian). May be null.
  ProgressCallback progress;
};

/// Dominant states of a mode: at most this many ...
constexpr int kMaxDominantStates = 3;
/// ... each with a participation factor of at least this fraction of the
/// mode's largest one.
constexpr double kDominantFraction = 0.1;

struct Mode {
  std::complex<double> eigenvalue;
  double frequency = 0.0;  ///< rad/s, |λ|
  double damping = 1.0;    ///< −Re λ / |λ|
  /// The states that take part in the mode, by participation factor
  /// |p_ki| = |w_ik v_ki| (right eigenvector v_i, left eigenvector w_i with
  /// w_iᵀ v_i = 1; Pérez-Arriaga, Verghese & Schweppe, "Selective modal
  /// analysis with applications to electric power systems, Part I", IEEE
  /// Trans. PAS-101(9), 1982): p_ki = ∂λ_i/∂a_kk, Σ_k p_ki = 1, and no change
  /// of a state's unit (a diagonal rescaling of A) changes it. Largest first,
  /// at most kMaxDominantStates, each ≥ kDominantFraction of the largest.
  std::vector<std::string> dominant_states;
  /// |p_ki| of each dominant state, same order (dimensionless; the complex
  /// factors of a mode sum to 1, so these are mostly in [0, 1]). Empty when A
  /// is defective to working precision (no left eigenvectors): the states are
  /// then ranked by |v_ki| / scale_k instead.
  std::vector<double> dominant_participation;
};

struct LinearModel {
  std::vector<std::string> states, inputs, outputs;
  Eigen::MatrixXd A, B, C, D;
  std::vector<Mode> modes;
  OperatingPoint op;
};

LinearModel Linearize(const Aircraft& aircraft, const OperatingPoint& op,
                      const LinearizeOptions& options = {});

/// Eigenvalues of A with frequency, damping and the dominant states of each
/// mode by participation factor (Mode), sorted by frequency. `scales` (the
/// states' typical magnitudes) only serve the fallback ranking of a defective A.
std::vector<Mode> ComputeModes(const Eigen::MatrixXd& a, const std::vector<std::string>& names,
                               const Eigen::VectorXd& scales);

}  // namespace colibri
