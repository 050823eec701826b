#pragma once
/// @file
/// `BladeElementRotor`: individual-blade rotor, each blade with its own flap
/// degree of freedom, in dimensional time (SPEC §5.3).
///
/// **Kinematics.** Hub frame H and senses as rotor_common.hpp (the cw rotor is
/// the mirror image). The rotor's azimuth clock ψ obeys ψ̇ = Ω; blade k
/// (0 … Nb−1) sits at ψ_k = ψ + 2πk/Nb. Its hinge is at h = eR ê_r(ψ_k),
/// ê_r = (cos ψ_k, sin ψ_k, 0), and a blade point at radius r (fraction of R,
/// r ≥ e) at distance s = (r − e)R from the hinge is
///
///     ρ = h + s ê_b,   ê_b = (cos β cos ψ_k, cos β sin ψ_k, sin β),
///     t̂ = (−sin ψ_k, cos ψ_k, 0),   n̂ = (−sin β cos ψ_k, −sin β sin ψ_k, cos β)
///
/// (t̂ the direction of rotation, n̂ the blade normal, â = ê_b × n̂ = −t̂ the flap
/// axis: positive β raises the blade). Its velocity relative to the air is
///
///     W = v_H + ω_H × ρ + Ω (eR + s cos β) t̂ + β̇ s n̂ + v(r, ψ_k) ẑ_H,
///     U_T = W·t̂,  U_P = W·n̂,  φ = atan2(U_P, U_T),  α = θ − φ,
///
/// v_H, ω_H the hub velocity (body velocity minus wind, plus ω × hub position)
/// and body rate in H. The induced velocity (downward, positive) is
/// v(r, ψ) = v0 + r (v1c cos ψ + v1s sin ψ) + v_int (`InducedVelocity`; the
/// inflow models below and in inflow.hpp).
///
/// **Pitch.** θ = θ0 + θ1c cos ψ_k + θ1s sin ψ_k + θ_tw(r) (swashplate, no δ3).
///
/// **Section loads** per unit span: L = ½ρU²c c_l F, D = ½ρU²c c_d,
/// dF_n = (L U_T − D U_P)/U, dF_t = (L U_P + D U_T)/U, df = dF_n n̂ − dF_t t̂
/// (Johnson, *Helicopter Theory*, 1980, §5.1). Airfoil `kLinear`:
/// c_l = a s(α), c_d = δ0 + δ1 s(α) + δ2 q(α), where s = α, q = α² for
/// |α| ≤ 45° (attached flow, the classical linear airfoil) and in general α is
/// first reduced modulo π to the angle from whichever edge leads, with C¹ arcs
/// taking s to 0 and q to π²/8 at 90° (aero/section.hpp `LinearAirfoilAngles`):
/// bounded (|c_l| ≤ 0.855 a) and continuous in reverse flow, where
/// atan2(U_P, U_T) wraps by 2π as U_P changes sign at U_T < 0. Not a stall
/// model. `small_angle` then uses the linear forms, valid for either sign of
/// U_T (reverse flow; aero/section.hpp), dF_n = ½ρca(θU_T|U_T| − U_P|U_T|) F,
/// dF_t = ½ρca(θU_P|U_T| − U_P² sgn U_T) F + ½ρcδ0 U_T|U_T|, with |·| and sgn
/// smoothed (C¹) within |U_T| < 10⁻³ Ω_nom R; term by term those of DiskRotor,
/// and the classical forms where U_T > 0. Airfoil `kTable`: c_l(α), c_d(α)
/// from an `AirfoilTable` (C¹ in α and periodic over ±180°, so continuous in
/// reverse flow too; linear in thickness along the span). Tip loss: `kPrandtl`
/// F = (2/π) acos(exp(−Nb(1−r)/(2 r φ̃))), φ̃ = √(φ² + 10⁻⁸) (finite and smooth
/// at φ → 0, where F → 1) (Leishman, *Principles of Helicopter Aerodynamics*,
/// 2nd ed., eq. 3.123); `kFactor` no lift outboard of B·R (Gauss stations on
/// [x₀, B] and [B, 1]; Harrington's NACA TN-2318 theory used B = 0.97);
/// `kNone` F = 1. Integration: Gauss–Legendre in r.
///
/// **Inflow** (`inflow`, an InflowConfig with the same meaning, states and
/// conventions as DiskRotor's; equations and sources in inflow.hpp). The
/// forcing is that of the Nb individual blades at this instant: C_T and the
/// aerodynamic hub moment coefficients C_L = M_x,H/(ρπR²(ΩR)²R), C_M (M_y,H)
/// of the blade loads about the hub centre, so they carry the Nb/rev (and,
/// for Nb ≤ 2, the 2/rev moment) ripple of a rotor with few blades. κ is the
/// induced-power factor (Leishman, *Principles of Helicopter Aerodynamics*,
/// 2nd ed., §3.3; 1: ideal): the induced velocity is κ times the momentum
/// value, so the rows below hold for the momentum part v/κ (λ_i/κ, and
/// λ_int/κ), and in hover λ_i = κ √(C_T/2), P_i = κ T v_ideal.
///   - `kUniform` (default): algebraic λ_i with the Glauert momentum row
///     2 (λ_i/κ) √(μ² + λ_m²) − C_T = 0, λ_m = λ_c + (λ_i + λ_int)/κ, v0 = λ_i ΩR,
///     v1c = v1s = 0. Being algebraic, λ_i follows the instantaneous thrust,
///     ripple included (an idealization: the wake cannot respond within a
///     blade passage).
///   - `kPittPeters`: differential v0, v1c, v1s [m/s] in hub axes, dimensional
///     time: M (R/(ΩR)²) v̇/κ + L⁻¹ v/(κΩR) = (C_T, −C_M, C_L). The apparent mass
///     filters the ripple: in hover the λ0 row is a first-order lag of time
///     constant τ = (8/(3π))/(4λ0Ω) (inflow alone), or (8/(3π))/((4λ0 + σa/4)Ω)
///     with the blade-element thrust fed back (∂C_T/∂λ0 = −σa/4); τΩ ~ 2–5
///     rad, against a ripple period 2π/Nb, so the states carry only a small
///     residual ripple and their revolution average is what a disk model
///     sees. Steady Pitt–Peters in hover is the uniform inflow (C_T = 2λ0²).
///   - Coaxial pair (`inflow.coaxial`): the rotor reads `<partner>.v0` and
///     adds v_int = δ f v0_partner to the inflow over the whole disk and to
///     the mass flow (δ: inflow::CoaxialCoefficient, f: inflow::WakeOverlap);
///     with uniform inflow it also owns the algebraic v0 = λ_i ΩR that its
///     partner reads. The partner may be a DiskRotor: the states are the same.
/// Neither model is valid in the vortex-ring state.
///
/// **Flap equation** (per blade, about its hinge; m(s) the blade mass per unit
/// length outboard of the hinge, S_β = ∫ m s ds, I_β = ∫ m s² ds). The
/// absolute acceleration of a blade point, the hub's translation left out, is
///     a = ρ̈_rel + 2 ω_H × ρ̇_rel + ω̇_H × ρ + ω_H × (ω_H × ρ),
///     ρ̇_rel = Ω (eR + s cos β) t̂ + β̇ s n̂,
///     ρ̈_rel·n̂ = β̈ s + Ω² sin β (eR + s cos β)
/// (the Ω̇ term is along t̂ and drops out). The moment about â of the inertial
/// loads −∫ m a ds is −∫ m s (a·n̂) ds, so with P₀ = ∫ m s ρ ds = S_β h + I_β ê_b
/// and P₁ = ∫ m s ρ̇_rel ds = Ω(eR S_β + I_β cos β) t̂ + β̇ I_β n̂:
///
///     I_β β̈ + Ω² sin β (eR S_β + I_β cos β)
///       + [2 ω_H × P₁ + ω̇_H × P₀ + ω_H × (ω_H × P₀)]·n̂
///       + K_β (β − β_p) + C_β β̇ − M_a = 0,      M_a = ∫ s dF_n ds.
///
/// For small β, ω = 0, in vacuum: β̈ + ν_β² Ω² β = K_β β_p / I_β with
/// ν_β² = 1 + eR S_β/I_β + K_β/(I_β Ω²) = 1 + 3e/(2(1−e)) + K_β/(I_β Ω²) for a
/// uniform blade (Padfield, *Helicopter Flight Dynamics*, 2nd ed., eq. 3.9;
/// Johnson §9.2). With e = 0 this is DiskRotor's A-vector equation. The hub's
/// translational acceleration and gravity add S_β a_H · n̂ to the bracket (the
/// blade's weight lowers the coning by S_β g / (I_β ν_β² Ω²)). Neglected:
/// blade lag and torsion, pitch–flap coupling. Rows:
/// β̇ − β_dot = 0 and the equation above divided by I_β (units rad/s²).
/// `flap = kRigid`: no blade states, β ≡ β_p, β̇ = 0.
///
/// **Hub loads and ownership** (SPEC §5.1). The rotor owns its blades' mass
/// and inertia: they must not be in the URDF links (which would count them
/// twice; the disk model, by contrast, leaves its blades to the links). Each
/// blade's whole inertial load and weight, with a_H the hub's absolute
/// acceleration less gravity (v̇ + ω × v + ω̇ × r_hub + ω × (ω × r_hub) − g,
/// v the body's inertial velocity),
///     a = a_H + ρ̈_rel + 2 ω_H × ρ̇_rel + ω̇_H × ρ + ω_H × (ω_H × ρ),
///     ρ̈_rel = Ω̇ (eR + s cos β) t̂ − Ω²(eR + s cos β) ê_r − 2Ωβ̇ s sin β t̂
///             − β̇² s ê_b + β̈ s n̂,
///     F_f = −∫ m a ds,   M_f = −∫ m ρ × a ds
/// (a is linear in s, so with M, S_β, I_β the integrals are exact), is summed
/// blade by blade: centrifugal forces (the hinge-offset hub moment of a
/// flapped rotor, a 1/rev force for Nb = 1), the gyroscopic moment with its
/// 2/rev part for Nb = 2 (J p Ω (−sin 2ψ, 1 + cos 2ψ) in a steady roll, as
/// large as the mean), the blades' rigid-body inertia with its 2/rev part, the
/// flap Coriolis torque and the blades' spin-up torque. The rest of the
/// spinning parts — hub and geared drive, I_spin = (rotor_inertia − N_b J_b(β_p))
/// + s J r, J_b(β) = M (eR)² + 2 eR S_β cos β + I_β cos² β — act as a whole:
/// −I_spin Ω̇ ẑ_H and −ω_H × I_spin Ω ẑ_H. `rotor_inertia` stays everything
/// spinning (blades included, at the precone angle: 0 means the blades' own;
/// less is refused), since the speed equation of a propulsion model uses it.
/// Hub loads: F_H = Σ_k (F_aero,k + F_f,k), M_H = Σ_k (M_aero,k + M_f,k)
/// − I_spin Ω̇ ẑ_H − ω_H × I_spin Ω ẑ_H about the hub (the z_H part reaches
/// the airframe through the drive's stator and mounts). The blade spring and
/// damper are internal to the rotor (they act between blade and hub: their
/// effect on the hub is in F_f, M_f and M_aero through the flap equation).
/// Thrust = Σ_k F_aero,k·ẑ_H, Q_A = −Σ_k M_aero,k·ẑ_H (aerodynamic only: power,
/// C_P, figure of merit). **Load torque** (the algebraic state `load_torque`,
/// what a propulsion model's speed equation reads): the torque the shaft
/// delivers to the blades, Q_A − Σ_k M_f,k·ẑ_H, less N_b J_b(β_p) Ω̇, which the
/// speed equation's inertia already carries: Q_A plus the flap Coriolis torque
/// (Σ −2 I_β Ω β̇ sin β cos β for e = 0) and the body-rate couplings; so
/// M_H,z = −(load_torque + rotor_inertia Ω̇) for the blades and hub, as for any
/// rotor. Body axes: F_B = G F_H, M_B = det G · G M_H + r_hub × F_B.
///
/// | owns (differential) | psi [rad] (azimuth clock), beta_k [rad], beta_dot_k [rad/s] (k = 1…Nb)|
/// | owns (inflow)       | lambda_i [-] (+ v0 [m/s] if coaxial) or v0 v1c v1s [m/s] (differential)|
/// | owns (algebraic)    | thrust [N], torque [N m], Fx Fy Fz [N], Mx My Mz [N m], load_torque [N m]|
/// | owns (control mode) | speed [rad/s] (the speed loop, rotor_common.hpp)                        |
/// | params              | omega (constant speed), theta0 theta1c theta1s (when not mixed)        |
/// | reads               | body u v w p q r phi theta psi z, (d/dt p q r, and u v w with blade    |
/// |                     | mass), Ω source, mixed pitch,                                          |
/// |                     | (<partner>.v0 in a coaxial pair)                                       |
/// | outputs             | omega, rpm, power, ct, cp, ct_over_sigma, lambda_i, beta0 beta1c beta1s|
///
/// beta0, beta1c, beta1s are the multiblade coordinates (1/Nb)Σβ_k,
/// (2/Nb)Σβ_k cos ψ_k, (2/Nb)Σβ_k sin ψ_k (Johnson §8.4; a true coordinate
/// transform only for Nb ≥ 3). Per-blade flapping is the states beta_k.

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "colibri/aero/airfoil.hpp"
#include "colibri/components/disk_rotor.hpp"
#include "colibri/components/inflow.hpp"
#include "colibri/components/rotor.hpp"
#include "colibri/components/rotor_common.hpp"
#include "colibri/core/block.hpp"

namespace colibri {

enum class AirfoilModel { kLinear, kTable };
enum class TipLossModel { kNone, kPrandtl, kFactor };

/// One spanwise station of a piecewise-linear blade (r/R, chord [m], twist
/// [rad], thickness t/c).
struct BladeSection {
  double r = 0.0, chord = 0.0, twist = 0.0, thickness = 0.12;
};

/// An individual-blade rotor: the shared RotorConfig (whose rotor_inertia 0
/// means the blades' own polar inertia) and its blades.
struct BladeElementRotorConfig : RotorConfig {
  double initial_azimuth = 0.0;  ///< ψ0 [rad]: the clock's initial value

  /// Linear blade (used when `sections` is empty): chord at the root cutout
  /// and at the tip (tip_chord <= 0: constant), twist θ_tw r (as DiskRotor),
  /// thickness at root and tip (tip_thickness <= 0: constant). root_cutout
  /// (RotorConfig) must be >= hinge_offset.
  double chord = 0.0, tip_chord = 0.0;
  double twist = 0.0;
  double thickness = 0.12, tip_thickness = 0.0;
  /// Piecewise-linear blade: at least two sections, r increasing, covering
  /// [root_cutout, 1]; overrides the linear parameters.
  std::vector<BladeSection> sections;

  AirfoilModel airfoil = AirfoilModel::kLinear;
  double lift_slope = 5.73;                       ///< 1/rad (linear)
  double drag0 = 0.01, drag1 = 0.0, drag2 = 0.0;  ///< c_d = δ0 + δ1 α + δ2 α² (linear, |α| ≤ 45°)
  bool small_angle = false;                       ///< classical forms (linear only)
  std::shared_ptr<const AirfoilTable> table;      ///< airfoil kTable

  TipLossModel tip_loss = TipLossModel::kNone;
  double tip_loss_factor = 0.97;  ///< B (kFactor)
  double induced_power_factor = 1.0;  ///< κ

  FlapModel flap = FlapModel::kHinged;
  double hinge_offset = 0.0;     ///< e, fraction of R, in [0, 0.5)
  double flap_stiffness = 0.0;   ///< K_β, N m/rad
  double flap_damping = 0.0;     ///< C_β, N m s/rad
  double precone = 0.0;          ///< β_p, rad
  /// Blade mass outboard of the hinge [kg]; uniform along the blade unless
  /// flap_inertia / flap_moment are given (> 0), which then replace the
  /// uniform-blade values I_β = M L²/3, S_β = M L/2 (L = (1 − e) R).
  double blade_mass = 0.0;
  double flap_inertia = 0.0;  ///< I_β about the hinge, kg m²
  double flap_moment = 0.0;   ///< S_β about the hinge, kg m

  int radial_points = 12;  ///< Gauss stations per blade, 1 … 64
};

class BladeElementRotor final : public Rotor {
 public:
  explicit BladeElementRotor(BladeElementRotorConfig config);
  std::string type_name() const override { return "BladeElementRotor"; }
  const BladeElementRotorConfig& config() const { return config_; }
  const RotorConfig& rotor_config() const override { return config_; }
  /// Thrust-weighted solidity σ = Nb c_e/(πR), c_e = 3∫₀¹ c r² dr (chord law
  /// extended linearly inboard of the cutout, or of the first section),
  /// Johnson, Helicopter Theory, §2.6.
  double solidity() const { return sigma_; }
  double flap_inertia() const { return i_beta_; }
  double flap_moment() const { return s_beta_; }

  // Local state indices.
  int psi_index() const { return psi_; }
  int beta_index(int blade) const { return beta_ + 2 * blade; }  ///< β_k; β̇_k follows
  /// First inflow state: lambda_i (uniform) or v0 (Pitt–Peters); the
  /// num_inflow_states() inflow states are contiguous from there.
  int lambda_index() const { return lambda_; }
  int num_inflow_states() const { return num_inflow_; }
  int thrust_index() const { return thrust_; }
  int torque_index() const { return torque_; }
  int force_index() const { return force_; }
  int moment_index() const { return moment_; }
  int load_torque_index() const { return load_torque_; }
  /// Polar inertia of the spinning parts other than the blades [kg m²]:
  /// rotor_inertia less the blades' polar inertia at the precone angle.
  double hub_inertia() const { return hub_inertia_; }
  /// One blade's polar inertia about the shaft at flap angle β [kg m²]:
  /// M (eR)² + 2 eR S_β cos β + I_β cos² β.
  double BladePolarInertia(double beta) const {
    const double er = config_.hinge_offset * config_.radius, cb = std::cos(beta);
    return m_blade_ * er * er + 2.0 * er * s_beta_ * cb + i_beta_ * cb * cb;
  }

  template <typename T>
  struct Loads {
    Vector3<T> force_b, moment_b;
    T thrust, torque, ct, omega, mu, lambda, rho;
    T load_torque;      ///< Q_A + the blades' inertial torque beyond I_blades Ω̇ [N m]
    T c_roll, c_pitch;  ///< aerodynamic hub moment coefficients C_L, C_M (hub frame)
    T v_int;            ///< coaxial interference velocity [m/s] (0 outside a pair)
    T inflow[3];        ///< rows of the inflow states (num_inflow_states())
  };
  /// Loads and implicit rows at a local vector. If `flap_rows` is given, the
  /// flap-equation residual of each blade (rad/s², β̈ = ẋ of β_dot) is written
  /// there (Nb values; hinged rotors only). Does not allocate.
  template <typename T>
  Loads<T> CalcLoads(const EvalContext& ctx, const LocalView<T>& in, T* flap_rows = nullptr) const;
  /// Induced velocity (down, m/s) at radius r on a blade at cos ψ, sin ψ.
  template <typename T>
  static T InducedVelocity(const T& v0, const T& v1c, const T& v1s, double r, const T& cpsi,
                           const T& spsi) {
    return v0 + r * (v1c * cpsi + v1s * spsi);
  }

  template <typename T>
  void Residual(const EvalContext& ctx, const LocalView<T>& in, T* r) const;
  template <typename T>
  void Outputs(const EvalContext& ctx, const LocalView<T>& in, T* y) const;

  COLIBRI_AUTODIFF_BLOCK()

  struct Station {
    double r, weight, chord, twist;  // weight in m (dr R); r fraction of R
    int polar;
    double blend;
    bool lift;  // false outboard of B R (tip-loss factor)
  };
  BladeElementRotorConfig config_;
  double sigma_ = 0.0;
  double i_beta_ = 0.0, s_beta_ = 0.0, m_blade_ = 0.0;
  double hub_inertia_ = 0.0;  // rotor_inertia less the blades' nominal polar inertia
  int load_torque_ = -1;
  int ref_vdot_ = -1;  // d/dt of body u v w (hub acceleration on the blades' mass)
  std::vector<Station> stations_;
  int psi_ = -1, beta_ = -1, lambda_ = -1, thrust_ = -1, torque_ = -1, force_ = -1, moment_ = -1;
  int num_inflow_ = 1;
};

}  // namespace colibri

#include "colibri/components/blade_element_rotor_impl.hpp"

namespace colibri {

/// A parsed `<colibri:rotor model="blades">`
/// (src/components/blade_element_rotor_element.cpp): the shared rotor element
/// (rotor.hpp) plus
///   attributes  flap="rigid|hinged" (default rigid), small_angle, airfoil="linear|generic|<CSV path>",
///               tip_loss="none|prandtl|factor"
///   parameters  chord [m] (or sections), tip_chord, twist, thickness, tip_thickness,
///               lift_slope, drag0 drag1 drag2, hinge_offset, flap_inertia, flap_moment,
///               flap_stiffness, flap_damping, precone, blade_mass, tip_loss_factor,
///               induced_power_factor, azimuth0, radial_points (default 12)
///   children    <colibri:section r chord [unit] [twist] [twist_unit] [thickness]/> (>= 2)
struct BladeElementRotorElement final : RotorElement {
  BladeElementRotorConfig config;
  RotorConfig& shared() override { return config; }
  void Build(BuildContext& ctx) const override;
};

}  // namespace colibri
