// RigidBody alone: residual rows against hand-derived values, Jacobian against
// finite differences, outputs, the test-stand clamp, and configuration errors.

#include <gtest/gtest.h>

#include "colibri/components/rigid_body.hpp"
#include "colibri/testing/block_harness.hpp"
#include "support/matchers.hpp"

namespace {

using colibri::RigidBody;
using colibri::RigidBodyConfig;

RigidBodyConfig Config() {
  RigidBodyConfig c;
  c.mass = 2.0;
  // Tensor with the product I_xz = 0.1 kg m² (tensor element −0.1).
  c.inertia << 2.0, 0.0, -0.1, 0.0, 2.5, 0.0, -0.1, 0.0, 3.0;
  c.load_sources = {"a", "b"};
  return c;
}

void SetStates(colibri::testing::BlockHarness& h, const double (&x)[12]) {
  for (int i = 0; i < 12; ++i) h.SetState(std::string("body.") + RigidBody::StateNames()[i], x[i]);
}

TEST(RigidBody, ResidualAgainstHandValues) {
  const RigidBody body(Config());
  colibri::testing::BlockHarness h(body);
  const double g = h.environment().gravity;
  // Level, heading east (ψ = π/2), u = 2 m/s, yaw rate r = 0.5 rad/s.
  const double x[12] = {2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, M_PI / 2, 0.0, 0.0, 0.0};
  SetStates(h, x);
  // Load sources a and b: F = (1, 0, −m g) split over both, M = (0.1, 0, 0).
  h.SetRef("a.Fx", 0.4);
  h.SetRef("b.Fx", 0.6);
  h.SetRef("a.Fz", -g);
  h.SetRef("b.Fz", -g);
  h.SetRef("b.Mx", 0.1);
  const Eigen::VectorXd r = h.Residual();
  // Translation: V̇ + ω × V − F/m − g_B with ω × V = (0, r u, 0) = (0, 1, 0).
  EXPECT_NEAR(r[RigidBody::kU], -0.5, 1e-15);  // −F_x/m
  EXPECT_NEAR(r[RigidBody::kV], 1.0, 1e-15);   // r u
  EXPECT_NEAR(r[RigidBody::kW], 0.0, 1e-14);   // −F_z/m − g = 0
  // Rotation: I ω̇ + ω × Iω − M with Iω = (−0.05, 0, 1.5), ω × Iω = (0, −0.025, 0).
  EXPECT_NEAR(r[RigidBody::kP], -0.1, 1e-15);
  EXPECT_NEAR(r[RigidBody::kQ], -0.025, 1e-15);
  EXPECT_NEAR(r[RigidBody::kR], 0.0, 1e-15);
  // Euler kinematics at zero attitude: ψ̇ = r.
  EXPECT_NEAR(r[RigidBody::kPsi], -0.5, 1e-15);
  // Position: body x points east, so ṗ_E = (0, 2, 0).
  EXPECT_NEAR(r[RigidBody::kX], 0.0, 1e-15);
  EXPECT_NEAR(r[RigidBody::kY], -2.0, 1e-15);
  EXPECT_NEAR(r[RigidBody::kZ], 0.0, 1e-15);
}

TEST(RigidBody, GravityInBodyAxesAndEulerRates) {
  const RigidBody body(Config());
  colibri::testing::BlockHarness h(body);
  const double g = h.environment().gravity;
  const double phi = 0.3, theta = 0.2;
  const double x[12] = {0, 0, 0, 0.1, 0.2, 0.3, phi, theta, 0, 0, 0, 0};
  SetStates(h, x);
  const Eigen::VectorXd r = h.Residual();
  // g_B = g (−sin θ, sin φ cos θ, cos φ cos θ); rows are V̇ + ω × V − g_B with V = 0.
  EXPECT_NEAR(r[RigidBody::kU], g * std::sin(theta), 1e-14);
  EXPECT_NEAR(r[RigidBody::kV], -g * std::sin(phi) * std::cos(theta), 1e-14);
  EXPECT_NEAR(r[RigidBody::kW], -g * std::cos(phi) * std::cos(theta), 1e-14);
  // φ̇ = p + (q sφ + r cφ) tθ; θ̇ = q cφ − r sφ; ψ̇ = (q sφ + r cφ)/cθ.
  const double qs = 0.2 * std::sin(phi) + 0.3 * std::cos(phi);
  EXPECT_NEAR(r[RigidBody::kPhi], -(0.1 + qs * std::tan(theta)), 1e-15);
  EXPECT_NEAR(r[RigidBody::kTheta], -(0.2 * std::cos(phi) - 0.3 * std::sin(phi)), 1e-15);
  EXPECT_NEAR(r[RigidBody::kPsi], -qs / std::cos(theta), 1e-15);
}

TEST(RigidBody, JacobianMatchesFiniteDifferences) {
  RigidBodyConfig c = Config();
  c.drag_area = Eigen::Vector3d(0.05, 0.08, 0.1);
  const RigidBody body(c);
  colibri::testing::BlockHarness h(body);
  h.environment().wind_ned = Eigen::Vector3d(1.0, -2.0, 0.3);
  const double x[12] = {5.0, 0.7, -0.4, 0.2, -0.1, 0.3, 0.2, -0.15, 1.0, 3.0, 2.0, -120.0};
  SetStates(h, x);
  for (int i = 0; i < 12; ++i) h.SetStateDot(std::string("body.") + RigidBody::StateNames()[i], 0.1 * i);
  h.SetRef("a.Fx", 1.0);
  h.SetRef("b.My", -0.3);
  const Eigen::MatrixXd je = h.Jacobian(), jf = h.FiniteDifferenceJacobian();
  // Central differences with relative step 1e-6 on O(10) quantities: error
  // ~1e-9; 1e-7 leaves margin.
  EXPECT_LT((je - jf).cwiseAbs().maxCoeff(), 1e-7);
  // Outputs too (airspeed, angles, specific force).
  const Eigen::MatrixXd oe = h.Jacobian(true), of = h.FiniteDifferenceJacobian(1e-6, true);
  EXPECT_LT((oe - of).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(RigidBody, OutputsWithWind) {
  const RigidBody body(Config());
  colibri::testing::BlockHarness h(body);
  h.environment().wind_ned = Eigen::Vector3d(-3.0, 0.0, 0.0);  // 3 m/s headwind (from north)
  // Heading north at ground speed 4 m/s, sinking at 1 m/s (ż = +1): airspeed along
  // x_B is 7 m/s; the air-relative velocity is (7, 0, 1) in level attitude.
  const double x[12] = {4.0, 0.0, 1.0, 0, 0, 0, 0, 0, 0, 0, 0, -50.0};
  SetStates(h, x);
  h.SetStateDot("body.z", 1.0);
  EXPECT_NEAR(h.Output("body.airspeed"), std::sqrt(50.0), 1e-14);
  EXPECT_NEAR(h.Output("body.alpha"), std::atan2(1.0, 7.0), 1e-15);
  EXPECT_NEAR(h.Output("body.sideslip"), 0.0, 1e-15);
  EXPECT_NEAR(h.Output("body.climb_rate"), -1.0, 1e-15);
  EXPECT_NEAR(h.Output("body.altitude"), 50.0, 1e-15);
  // At rest and level the accelerometer reads −g along z_B.
  EXPECT_NEAR(h.Output("body.az"), -h.environment().gravity, 1e-14);
}

TEST(RigidBody, ClampedBodyHoldsItsStates) {
  RigidBodyConfig c = Config();
  c.clamped = true;
  c.initial[RigidBody::kU] = 7.0;
  const RigidBody body(c);
  for (const auto& s : body.states()) EXPECT_EQ(s.kind, colibri::StateKind::kAlgebraic);
  colibri::testing::BlockHarness h(body);
  h.SetState("body.u", 7.5);
  h.SetRef("a.Fx", 100.0);  // loads do not move a clamped body
  const Eigen::VectorXd r = h.Residual();
  EXPECT_DOUBLE_EQ(r[RigidBody::kU], 0.5);
  EXPECT_DOUBLE_EQ(r.tail(11).cwiseAbs().maxCoeff(), 0.0);
}

TEST(RigidBody, RejectsNonPhysicalParameters) {
  RigidBodyConfig c = Config();
  c.mass = -1.0;
  COLIBRI_EXPECT_THROW_WITH(RigidBody{c}, colibri::ConfigError, "body", "mass must be positive");
  c = Config();
  c.inertia(0, 0) = -1.0;
  COLIBRI_EXPECT_THROW_WITH(RigidBody{c}, colibri::ConfigError, "not positive definite");
  c = Config();
  c.inertia(0, 2) = 0.3;  // not symmetric
  COLIBRI_EXPECT_THROW_WITH(RigidBody{c}, colibri::ConfigError, "symmetric");
  c = Config();
  c.inertia = Eigen::Vector3d(1.0, 1.0, 3.0).asDiagonal();  // 1 + 1 < 3: no real body
  COLIBRI_EXPECT_THROW_WITH(RigidBody{c}, colibri::ConfigError, "triangle inequality");
}

}  // namespace
