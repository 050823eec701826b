#pragma once
/// @file
/// `RigidBody`: six-degree-of-freedom fuselage (SPEC §5.1).
///
/// Body axes FRD with origin at the centre of gravity; earth axes NED, flat
/// earth, constant gravity; attitude by 3-2-1 Euler angles. With V = (u, v, w)
/// the velocity of the CG relative to earth in body axes, ω = (p, q, r):
///
///     V̇ + ω × V = (Σ F_k + F_drag) / m + g_B,      g_B = R_EBᵀ (0, 0, g)
///     I ω̇ + ω × I ω = Σ M_k
///     φ̇ = p + (q sin φ + r cos φ) tan θ
///     θ̇ = q cos φ − r sin φ
///     ψ̇ = (q sin φ + r cos φ) / cos θ
///     ṗ_E = R_EB V
///
/// The loads F_k, M_k (body axes, moments about the CG) are the algebraic states
/// `<source>.Fx … <source>.Mz` of every load source (rotors, ...), which own
/// everything they contribute — including the gyroscopic moment and drive
/// reaction of their own spinning parts, so nothing is counted twice.
///
/// `I` is the inertia *tensor* about the CG in body axes: its off-diagonal
/// elements are the negatives of the products of inertia quoted in flight
/// dynamics (I_xz = ∫ x z dm ⇒ tensor element (0,2) = −I_xz).
///
/// Optional fuselage drag: equivalent flat-plate areas f = (f_x, f_y, f_z) [m²],
/// F_drag,i = −½ ρ |V_a| f_i V_a,i with V_a the air-relative velocity.
///
/// Test stand: `clamped = true` fixes every body state at its configured value
/// (the twelve rows become algebraic, x − x₀ = 0) so a rotor and its drive can be
/// trimmed and simulated on a hover stand.
///
/// It declares itself the airframe (BlockFacts::airframe: a trim file must
/// have its states) carrying its mass m (BlockFacts::carried_mass: in
/// trim.json's weight).
///
/// | owns (12)  | body.u v w [m/s], p q r [rad/s], phi theta psi [rad], x y z [m] |
/// | reads      | <source>.Fx Fy Fz Mx My Mz for each load source                  |
/// | outputs    | airspeed, alpha, sideslip, climb_rate, ax ay az (specific force) |

#include <array>
#include <string>
#include <vector>

#include "colibri/core/block.hpp"

namespace colibri {

struct RigidBodyConfig {
  std::string name = "body";
  double mass = 0.0;                                  ///< kg
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< kg m², tensor about CG, FRD
  std::vector<std::string> load_sources;              ///< block names providing loads
  Eigen::Vector3d drag_area = Eigen::Vector3d::Zero();  ///< m², flat-plate areas
  bool clamped = false;
  /// Initial (or clamped) values of u v w p q r phi theta psi x y z.
  std::array<double, 12> initial{};
};

class RigidBody final : public Block {
 public:
  /// Local indices of the twelve states.
  enum : int { kU, kV, kW, kP, kQ, kR, kPhi, kTheta, kPsi, kX, kY, kZ };
  static constexpr int kNumStates = 12;
  static const std::array<const char*, 12>& StateNames();

  explicit RigidBody(RigidBodyConfig config);
  std::string type_name() const override { return "RigidBody"; }
  const RigidBodyConfig& config() const { return config_; }

  template <typename T>
  void Residual(const EvalContext& ctx, const LocalView<T>& in, T* r) const;
  template <typename T>
  void Outputs(const EvalContext& ctx, const LocalView<T>& in, T* y) const;

  COLIBRI_AUTODIFF_BLOCK()

  RigidBodyConfig config_;
  int first_load_ref_ = 0;
};

}  // namespace colibri

#include "colibri/components/rigid_body_impl.hpp"

#include "colibri/registry/component.hpp"

namespace colibri {

/// The parsed `<colibri:aircraft>` element (the airframe kind,
/// src/components/rigid_body_element.cpp): the body's lumped mass and
/// inertia from the URDF links, its drag from `<colibri:fuselage>`, the test
/// stand clamp; it also sets the description's environment and default flight
/// condition. Its load sources are the blocks that declare loads on it
/// (BlockFacts::loads_body), so it is built after them.
///
///     <colibri:aircraft frame="FRD|FLU" [base_link="..."]>
///       <colibri:environment> params gravity altitude delta_isa density wind_north wind_east wind_down
///       <colibri:fuselage> params drag_area_x drag_area_y drag_area_z [m^2]
///       <colibri:test_stand/>  (the body's states are fixed: a rotor stand)
///       <colibri:flight_condition> params airspeed climb_rate sideslip turn_rate heading altitude
///     </colibri:aircraft>
struct RigidBodyElement final : Component {
  RigidBodyConfig config;
  int build_stage() const override { return build_order::kBody; }
  int block_rank() const override { return block_rank::kBody; }
  void Build(BuildContext& ctx) const override;
};

}  // namespace colibri
