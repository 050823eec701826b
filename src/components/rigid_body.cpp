#include "colibri/components/rigid_body.hpp"

#include <Eigen/Eigenvalues>

#include "colibri/core/errors.hpp"

namespace colibri {

const std::array<const char*, 12>& RigidBody::StateNames() {
  static const std::array<const char*, 12> names = {
      "u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "x", "y", "z"};
  return names;
}

RigidBody::RigidBody(RigidBodyConfig config) : Block(config.name), config_(std::move(config)) {
  const std::string& n = name();
  if (!(config_.mass > 0.0) || !std::isfinite(config_.mass))
    throw ConfigError(n + ": mass must be positive and finite, got " +
                      std::to_string(config_.mass) + " kg");
  const Eigen::Matrix3d& i = config_.inertia;
  if (!i.allFinite() || (i - i.transpose()).norm() > 1e-12 * (1.0 + i.norm()))
    throw ConfigError(n + ": the inertia tensor must be finite and symmetric");
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(i);
  if (eig.eigenvalues().minCoeff() <= 0.0)
    throw ConfigError(n + ": the inertia tensor is not positive definite (principal moments " +
                      std::to_string(eig.eigenvalues()[0]) + ", " +
                      std::to_string(eig.eigenvalues()[1]) + ", " +
                      std::to_string(eig.eigenvalues()[2]) + " kg m^2)");
  const Eigen::Vector3d pm = eig.eigenvalues();
  if (pm[0] + pm[1] < pm[2] * (1.0 - 1e-12))
    throw ConfigError(n + ": the principal moments of inertia violate the triangle inequality");
  if ((config_.drag_area.array() < 0.0).any())
    throw ConfigError(n + ": drag areas must be >= 0");

  const double g = 9.80665;
  const double iscale = i.diagonal().maxCoeff();
  static const char* units[12] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s",
                                  "rad", "rad", "rad", "m",     "m",     "m"};
  for (int k = 0; k < kNumStates; ++k) {
    StateSpec s;
    s.name = n + "." + StateNames()[k];
    s.unit = units[k];
    s.kind = config_.clamped ? StateKind::kAlgebraic : StateKind::kDifferential;
    s.initial = config_.initial[k];
    s.scale = k < 3 ? 1.0 : (k < 6 ? 0.1 : (k < 9 ? 0.1 : 1.0));
    // Rows: accelerations [m/s²], moments [N m] (scaled to rad/s²), rates.
    s.residual_scale = k < 3 ? g : (k < 6 ? iscale : 1.0);
    if (config_.clamped) s.residual_scale = s.scale;
    s.description = "rigid-body state";
    DeclareState(s);
  }
  first_load_ref_ = num_refs();
  for (const auto& src : config_.load_sources)
    for (const char* c : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) DeclareRef(src + "." + c);
  DeclareOutput({n + ".airspeed", "m/s", "air-relative speed of the CG"});
  DeclareOutput({n + ".alpha", "rad", "angle of attack atan2(w_a, u_a)"});
  DeclareOutput({n + ".sideslip", "rad", "sideslip asin(v_a / V_a)"});
  DeclareOutput({n + ".climb_rate", "m/s", "rate of climb −ż_d"});
  DeclareOutput({n + ".ax", "m/s^2", "specific force along x_B"});
  DeclareOutput({n + ".ay", "m/s^2", "specific force along y_B"});
  DeclareOutput({n + ".az", "m/s^2", "specific force along z_B"});
  DeclareOutput({n + ".altitude", "m", "altitude h = datum − z_d"});
  // What the trim, the result writers and `colibri info` ask of the airframe:
  // its 6-DoF states are the aircraft's, and its lumped mass is in the weight.
  BlockFacts& facts = mutable_facts();
  facts.airframe = true;
  facts.carried_mass = config_.mass;
}

COLIBRI_DEFINE_AUTODIFF_BLOCK(RigidBody)

}  // namespace colibri
