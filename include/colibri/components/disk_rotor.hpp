#pragma once
/// @file
/// `DiskRotor`: solid-disk rotor from blade-element theory integrated over the
/// disk, with uniform momentum inflow (SPEC §5.2).
///
/// At Nψ azimuths and N_r Gauss stations on [x₀, 1] (x₀ = root cutout) the
/// velocity of each blade element relative to the air, in the hub frame H
/// (rotor_common.hpp), is
///
///     W = v_H + ω_H × ρ + Ω ∂ρ/∂ψ + v_i ẑ_H,    ρ = r R e(ψ, β),
///     U_T = W · t̂,  U_P = W · n̂,   α = θ − atan2(U_P, U_T),
///
/// with e the flapped span direction, t̂ the direction of rotation and n̂ the
/// blade normal. Section loads per unit span L = ½ρU²c c_l, D = ½ρU²c c_d with
/// c_l = (a/2) sin 2α (= a α for small α, bounded and π-periodic like a flat
/// plate in reverse flow, so continuous where atan2 wraps at U_T < 0) and
/// c_d = d₀ + d₂ sin²α. The option `small_angle` uses the linear forms
/// instead, valid for either sign of U_T (Johnson, *Helicopter Theory*, ch. 5,
/// reverse-flow region; aero/section.hpp):
///     dF_n = ½ρca(θU_T|U_T| − U_P|U_T|),
///     dF_t = ½ρca(θU_P|U_T| − U_P² sgn U_T) + ½ρc d₀ U_T|U_T|,
/// with |·| and sgn smoothed (C¹) within |U_T| < 10⁻³ Ω_nom R. Where U_T > 0
/// on the whole blade (root cutout ≥ μ) they are the classical forms and
/// reproduce the textbook closed forms term by term.
/// Hub loads are Nb times the azimuthal mean of the blade loads.
///
/// **Inflow** (`inflow.model`, equations in inflow.hpp). `kUniform` (default):
/// one algebraic state λ_i (induced inflow ratio, v_i = λ_i Ω R), with the
/// Glauert momentum row 2 λ_i √(μ² + λ²) − C_T = 0, λ = λ_c + λ_i. The row stays
/// regular at zero thrust because C_T comes from blade elements in the same λ
/// (∂C_T/∂λ_i = −σa/4 in hover). `kPittPeters`: three differential states v0,
/// v1c, v1s [m/s] in hub axes, in dimensional time, and the blade elements see
/// v_i(r, ψ) = v0 + r (v1c cos ψ + v1s sin ψ); the forcing is C_T and the
/// aerodynamic hub moment coefficients C_L = M_x,H/(ρπR²(ΩR)²R), C_M (likewise
/// with M_y,H) of the same blade elements (the full aerodynamic moment about the
/// hub centre, flapped geometry included). In a coaxial pair
/// (`inflow.coaxial`) the rotor reads its partner's `<partner>.v0` and adds
/// δ f v0_partner to v_i over the whole disk and to the mass flow; with
/// uniform inflow it then also owns the algebraic `v0` = λ_i ΩR that the partner
/// reads. Neither model is valid in the vortex-ring state.
///
/// **Flapping** (`flap = kHinged`): the quasi-steady first-harmonic flap motion
/// β0, β1c, β1s of a centrally hinged blade with root spring K_β is found by
/// harmonic balance of the exact flap-moment equation about the hinge,
///     M_aero − I_β (e × A) · â − K_β (β − β_p) = 0,
///     A = Ω² e″ + Ω̇ e′ + 2Ω ω_H × e′ + ω̇_H × e + ω_H × (ω_H × e),
/// which carries the body angular-rate and acceleration coupling; for a uniform
/// blade in vacuum it gives ν_β² = 1 + K_β/(I_β Ω²). The hub receives the spring
/// moments (a centre-spring equivalent of hinge offset) and the shaft torque.
/// `flap = kRigid` (propellers) transmits the full aerodynamic hub moment —
/// the edgewise-flow rolling and pitching moments.
///
/// | owns (inflow)    | lambda_i [-] (+ v0 [m/s] if coaxial) or v0 v1c v1s [m/s] (differential) |
/// | owns (algebraic) | (beta0 beta1c beta1s [rad]), thrust [N], torque [N m],
/// |                  | Fx Fy Fz [N] (body), Mx My Mz [N m] (body, about the CG)       |
/// | params           | omega (constant speed), theta0 theta1c theta1s (when not mixed) |
/// | reads            | body u v w p q r phi theta psi z, (d/dt p q r), Ω source, mixed pitch, |
/// |                  | (<partner>.v0 in a coaxial pair)                                 |
/// | outputs          | omega, rpm, power, ct, cp, ct_over_sigma, lambda_i              |

#include <string>

#include "colibri/components/inflow.hpp"
#include "colibri/components/rotor.hpp"
#include "colibri/components/rotor_common.hpp"
#include "colibri/core/block.hpp"

namespace colibri {

/// A solid-disk rotor: the shared RotorConfig and its blade-element
/// aerodynamics and flapping.
struct DiskRotorConfig : RotorConfig {
  double chord = 0.0;        ///< m, constant
  double twist = 0.0;        ///< rad, linear root-to-tip: θ_tw r/R
  double lift_slope = 5.73;  ///< 1/rad
  double drag0 = 0.01;       ///< c_d at zero lift
  double drag2 = 0.0;        ///< c_d growth: c_d = d₀ + d₂ sin²α

  FlapModel flap = FlapModel::kRigid;
  double flap_inertia = 0.0;    ///< kg m², per blade about the hinge (hinged)
  double flap_stiffness = 0.0;  ///< N m/rad, root spring (hinged)
  double precone = 0.0;         ///< rad

  int radial_points = 8;
  int azimuth_points = 24;
  bool small_angle = false;
};

class DiskRotor final : public Rotor {
 public:
  explicit DiskRotor(DiskRotorConfig config);
  std::string type_name() const override { return "DiskRotor"; }
  const DiskRotorConfig& config() const { return config_; }
  const RotorConfig& rotor_config() const override { return config_; }
  double solidity() const { return sigma_; }

  /// Local state indices.
  int thrust_index() const { return thrust_; }
  int num_inflow_states() const { return num_inflow_; }

  template <typename T>
  void Residual(const EvalContext& ctx, const LocalView<T>& in, T* r) const;
  template <typename T>
  void Outputs(const EvalContext& ctx, const LocalView<T>& in, T* y) const;

  /// Rotor loads at a local vector, with the induced inflow and flapping taken
  /// from the states (the residual rows compare these to the load states).
  template <typename T>
  struct Loads {
    Vector3<T> force_b, moment_b;  // body axes, moment about CG
    T thrust, torque, ct, omega, mu, lambda, rho;
    T c_roll, c_pitch;  // aerodynamic hub moment coefficients C_L, C_M (hub frame)
    T inflow[4];        // residual rows of the inflow states (num_inflow_states())
    T flap[3];
  };
  template <typename T>
  Loads<T> CalcLoads(const EvalContext& ctx, const LocalView<T>& in) const;

  COLIBRI_AUTODIFF_BLOCK()

  DiskRotorConfig config_;
  double sigma_ = 0.0;
  double force_ref_ = 1.0;
  Eigen::VectorXd r_nodes_, r_weights_;
  Eigen::VectorXd cos_psi_, sin_psi_;
  // local indices
  int beta_ = -1, thrust_ = -1, torque_ = -1, force_ = -1, moment_ = -1;
  int num_inflow_ = 1;
};

}  // namespace colibri

#include "colibri/components/disk_rotor_impl.hpp"

namespace colibri {

/// A parsed `<colibri:rotor model="disk">` (the default model;
/// src/components/disk_rotor_element.cpp): the shared rotor element
/// (rotor.hpp) plus
///   attributes  flap="rigid|hinged" (default rigid), small_angle="true|false"
///   parameters  chord [m] (required), twist [rad], lift_slope [1/rad], drag0, drag2,
///               flap_inertia [kg m^2] (hinged: > 0), flap_stiffness [N m/rad],
///               precone [rad], azimuth_points (default 24), radial_points (default 8)
struct DiskRotorElement final : RotorElement {
  DiskRotorConfig config;
  RotorConfig& shared() override { return config; }
  void Build(BuildContext& ctx) const override;
};

}  // namespace colibri
