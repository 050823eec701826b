// Mixer and SAS alone: residuals against hand values, Jacobians, saturation
// (time marching only), and size errors.

#include <gtest/gtest.h>

#include "colibri/components/mixer.hpp"
#include "colibri/components/sas.hpp"
#include "colibri/testing/block_harness.hpp"
#include "support/matchers.hpp"

namespace {

colibri::MixerConfig MixConfig() {
  colibri::MixerConfig c;
  c.signals = {"lat", "col"};
  c.effectors = {{"rotor1.omega", "rad/s", 100.0, 900.0}, {"rotor2.theta0", "rad", -0.1, 0.3}};
  c.k.resize(2, 2);
  c.k << 50.0, 100.0, 0.0, 0.2;
  c.bias = Eigen::Vector2d(600.0, 0.1);
  return c;
}

TEST(Mixer, ResidualIsEffectorMinusKDeltaPlusB) {
  const colibri::Mixer mixer(MixConfig());
  colibri::testing::BlockHarness h(mixer);
  h.SetRef("lat", 0.1);
  h.SetRef("col", 0.5);
  h.SetState("rotor1.omega", 660.0);
  h.SetState("rotor2.theta0", 0.2);
  const Eigen::VectorXd r = h.Residual();
  // e1 = 50·0.1 + 100·0.5 + 600 = 655; e2 = 0.2·0.5 + 0.1 = 0.2.
  EXPECT_DOUBLE_EQ(r[0], 5.0);
  EXPECT_NEAR(r[1], 0.0, 1e-16);
  // ∂r/∂x = I, ∂r/∂δ = −K (local columns: ẋ 2, x 2, refs 2).
  const Eigen::MatrixXd j = h.Jacobian();
  EXPECT_EQ(j.block(0, 2, 2, 2), Eigen::Matrix2d::Identity());
  EXPECT_EQ(j.block(0, 4, 2, 2), Eigen::Matrix2d(-MixConfig().k));
}

TEST(Mixer, SaturatesOnlyInTimeMarching) {
  const colibri::Mixer mixer(MixConfig());
  colibri::testing::BlockHarness h(mixer);
  h.SetRef("col", 5.0);  // commands 1100 rad/s, above the 900 rad/s limit
  h.SetState("rotor1.omega", 900.0);
  EXPECT_DOUBLE_EQ(h.Residual()[0], -200.0);  // trim: the command is not clipped
  h.set_saturate(true);
  EXPECT_DOUBLE_EQ(h.Residual()[0], 0.0);     // time marching: clipped at the limit
  // The limits are declared on the effector states (trim bounds them).
  EXPECT_EQ(mixer.states()[0].upper, 900.0);
  EXPECT_EQ(mixer.states()[1].lower, -0.1);
}

TEST(Mixer, RejectsMismatchedSizes) {
  colibri::MixerConfig c = MixConfig();
  c.k.resize(2, 3);
  c.k.setZero();
  COLIBRI_EXPECT_THROW_WITH(colibri::Mixer{c}, colibri::ConfigError, "mixer", "2 x 3",
                            "2 effectors and 2 inputs");
  c = MixConfig();
  c.bias = Eigen::Vector3d::Zero();
  COLIBRI_EXPECT_THROW_WITH(colibri::Mixer{c}, colibri::ConfigError, "bias has 3 entries");
  c = MixConfig();
  c.effectors[0].lower = 1000.0;
  COLIBRI_EXPECT_THROW_WITH(colibri::Mixer{c}, colibri::ConfigError, "rotor1.omega", "lower limit");
}

TEST(Sas, FeedsBackDeviationsFromReference) {
  colibri::SasConfig c;
  c.inputs = {"lat", "ped"};
  c.feedback = {"body.p", "body.phi"};
  c.gains.resize(2, 2);
  c.gains << 0.5, 2.0, 0.0, 0.0;
  const colibri::Sas sas(c);
  colibri::testing::BlockHarness h(sas);
  h.SetRef("lat", 0.1);
  h.SetRef("ped", -0.2);
  h.SetRef("body.p", 0.3);
  h.SetRef("body.phi", 0.05);
  h.SetParam("sas.ref.body.phi", 0.01);
  // δ_lat = 0.1 − (0.5·0.3 + 2·(0.05 − 0.01)) = −0.13; δ_ped = −0.2.
  Eigen::VectorXd r = h.Residual();
  EXPECT_NEAR(r[0], 0.0 - (-0.13), 1e-15);
  EXPECT_NEAR(r[1], 0.2, 1e-15);
  h.SetParam("sas.engage", 0.0);  // disengaged: δ = δ_pilot
  r = h.Residual();
  EXPECT_NEAR(r[0], -0.1, 1e-15);
  const Eigen::MatrixXd je = h.Jacobian(), jf = h.FiniteDifferenceJacobian();
  EXPECT_LT((je - jf).cwiseAbs().maxCoeff(), 1e-9);  // bilinear in engage·y: FD exact to rounding
  c.gains.resize(3, 2);
  COLIBRI_EXPECT_THROW_WITH(colibri::Sas{c}, colibri::ConfigError, "3 x 2", "2 x 2");
}

}  // namespace
