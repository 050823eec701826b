// The blades' inertia, owned by the individual-blade rotor blade by blade
// (issue 9, defects 4 and 5; blade_element_rotor.hpp "Hub loads and
// ownership"): the 2/rev gyroscopic moment of a two-bladed rotor, the blades'
// weight, and the flap Coriolis torque, which loads the drive.
//
// Every case is in (near) vacuum — fixed density 1e-10 kg/m³, so that the
// aerodynamic loads are ~1e-10 of the inertial ones — with rigid-body motion
// set through the block's references (BlockHarness).

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "colibri/colibri.hpp"
#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/testing/block_harness.hpp"

namespace {

using colibri::BladeElementRotor;
using colibri::BladeElementRotorConfig;
using colibri::Environment;
using colibri::FlapModel;
using colibri::RefKind;
using colibri::SpeedSource;
using colibri::testing::BlockHarness;

constexpr double kOmega = 40.0;   // rad/s
constexpr double kRadius = 4.0;   // m
constexpr double kMass = 30.0;    // kg per blade, outboard of the hinge
constexpr double kE = 0.1;        // hinge offset, fraction of R

BladeElementRotorConfig TwoBlades(FlapModel flap) {
  BladeElementRotorConfig c;
  c.name = "rotor";
  c.speed = SpeedSource::Constant(kOmega);
  c.num_blades = 2;
  c.radius = kRadius;
  c.chord = 0.3;
  c.root_cutout = 0.15;
  c.hinge_offset = kE;
  c.blade_mass = kMass;
  c.flap = flap;
  c.flap_stiffness = 2e4;
  c.drag0 = 0.0;
  c.body_accelerations = true;
  return c;
}

Environment Vacuum(double gravity) {
  Environment e;
  e.fixed_density = 1e-10;  // aerodynamic loads ~1e-10 of the inertial ones
  e.gravity = gravity;
  return e;
}

// The body at rest, and the rotor's load states at zero (so that the load
// rows' residuals r = x − load are the loads' negatives).
void BodyAtRest(BlockHarness& h) {
  for (const char* s : {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "z"})
    h.SetRef(std::string("body.") + s, 0.0);
  for (const char* s : {"u", "v", "w", "p", "q", "r"})
    h.SetRef(std::string("body.") + s, 0.0, RefKind::kDerivative);
  for (const char* s : {"thrust", "torque", "load_torque", "Fx", "Fy", "Fz", "Mx", "My", "Mz"})
    h.SetState(std::string("rotor.") + s, 0.0);
}

// Loads from the residual of the load rows at zero load states: load = −r.
Eigen::Vector3d Moment(const BladeElementRotor& b, const Eigen::VectorXd& r) {
  return -r.segment<3>(b.moment_index());
}
Eigen::Vector3d Force(const BladeElementRotor& b, const Eigen::VectorXd& r) {
  return -r.segment<3>(b.force_index());
}

// A rigid two-bladed rotor (hub at the CG, level, ccw) in a steady roll rate
// p: the blade pair's inertia about the hub, J (I − ê_r ê_rᵀ) with
// J = 2 J_b, J_b = M (eR)² + 2 eR S_β + I_β, turns with ψ. The moment the hub
// must apply to the blades is dH/dt = İ(ω + Ω ẑ) + ω × H in the hub frame
// H; with ω_H = (p_H, 0, 0) it is J p_H Ω (sin 2ψ, −(1 + cos 2ψ), 0) −
// (J p_H²/2) sin 2ψ ẑ, and the hub receives the opposite:
//     M_H = J p_H Ω (−sin 2ψ, 1 + cos 2ψ, 0) + (J p_H²/2) sin 2ψ ẑ.
// The mean, J p_H Ω ŷ, is the gyroscopic −ω × h of h = J Ω ẑ; the 2/rev part
// has the same amplitude — a rotor with Nb ≥ 3 has none. A hub inertia I_hub
// (rotor_inertia beyond the blades') adds its own mean I_hub p_H Ω ŷ.
// Level ccw rotor: G = diag(−1, 1, −1), ω_H = Gᵀ ω_B (det G = 1), so
// p_H = −p_B, and M_B = G M_H.
TEST(BladeInertia, TwoBladedRotorInASteadyRollHasTheClosedForm2PerRevMoment) {
  BladeElementRotorConfig c = TwoBlades(FlapModel::kRigid);
  const double hub = 5.0;  // kg m²
  const double len = (1.0 - kE) * kRadius;
  const double s_beta = kMass * len / 2.0, i_beta = kMass * len * len / 3.0;
  const double er = kE * kRadius;
  const double jb = kMass * er * er + 2.0 * er * s_beta + i_beta;
  c.rotor_inertia = 2.0 * jb + hub;
  const BladeElementRotor rotor(c);
  EXPECT_NEAR(rotor.hub_inertia(), hub, 1e-12 * c.rotor_inertia);
  BlockHarness h(rotor, Vacuum(0.0));
  BodyAtRest(h);
  const double p_b = 0.3;  // rad/s
  h.SetRef("body.p", p_b);
  const double p_h = -p_b, j = 2.0 * jb;
  double max_ripple = 0.0;
  for (double psi : {0.0, 0.4, 1.1, 2.0, 2.9, 4.4}) {
    SCOPED_TRACE(psi);
    h.SetState("rotor.psi", psi);
    const Eigen::VectorXd r = h.Residual();
    const double s2 = std::sin(2 * psi), c2 = std::cos(2 * psi);
    const Eigen::Vector3d m_h(-j * p_h * kOmega * s2, j * p_h * kOmega * (1 + c2) + hub * p_h * kOmega,
                              0.5 * j * p_h * p_h * s2);
    const Eigen::Vector3d m_b(-m_h[0], m_h[1], -m_h[2]);
    // Exact kinematics on both sides; what differs is round-off (~1e-15 of
    // J p Ω = 2e3 N m) and the vacuum's aerodynamic moment (≲ 1e-10 of it).
    const double scale = j * std::abs(p_h) * kOmega;
    EXPECT_LT((Moment(rotor, r) - m_b).norm(), 1e-9 * scale);
    // The two blades' centrifugal and Coriolis forces cancel.
    EXPECT_LT(Force(rotor, r).norm(), 1e-9 * kMass * kOmega * kOmega * kRadius);
    max_ripple = std::max(max_ripple, std::abs(Moment(rotor, r)[1] + (j + hub) * p_h * kOmega));
  }
  // And the ripple is really there (it is as large as the mean).
  EXPECT_GT(max_ripple, 0.5 * j * std::abs(p_h) * kOmega);
}

// With three blades the 2/rev terms cancel (Σ over ψ_k = ψ + 2πk/3 of sin 2ψ_k
// and cos 2ψ_k vanish): the moment is the gyroscopic mean at every azimuth,
// J_3 p_H Ω ŷ with J_3 = 3 J_b — and J p²/2 sin 2ψ cancels too.
TEST(BladeInertia, ThreeBladedRotorHasOnlyTheMeanGyroscopicMoment) {
  BladeElementRotorConfig c = TwoBlades(FlapModel::kRigid);
  c.num_blades = 3;
  const BladeElementRotor rotor(c);  // rotor_inertia 0: the blades' own (hub 0)
  EXPECT_NEAR(rotor.hub_inertia(), 0.0, 1e-12);
  BlockHarness h(rotor, Vacuum(0.0));
  BodyAtRest(h);
  h.SetRef("body.p", 0.3);
  const double j3 = 3.0 * rotor.BladePolarInertia(0.0);
  for (double psi : {0.0, 0.7, 1.9}) {
    h.SetState("rotor.psi", psi);
    const Eigen::VectorXd r = h.Residual();
    const Eigen::Vector3d expected(0.0, j3 * (-0.3) * kOmega, 0.0);
    EXPECT_LT((Moment(rotor, r) - expected).norm(), 1e-9 * j3 * 0.3 * kOmega) << psi;
  }
}

// The blades' weight: their mass is the rotor's (not the rigid body's), so at
// rest with gravity g the hub carries N_b M g downward (+z body, FRD), and
// accelerating the body upward by a (ẇ = −a) adds N_b M a.
TEST(BladeInertia, TheRotorCarriesTheBladesWeightAndTranslationalInertia) {
  const BladeElementRotor rotor(TwoBlades(FlapModel::kRigid));
  const double g = 9.80665;
  BlockHarness h(rotor, Vacuum(g));
  BodyAtRest(h);
  h.SetState("rotor.psi", 0.5);
  const double scale = 2.0 * kMass * g;
  EXPECT_LT((Force(rotor, h.Residual()) - Eigen::Vector3d(0, 0, 2.0 * kMass * g)).norm(),
            1e-9 * scale);
  h.SetRef("body.w", -2.0, RefKind::kDerivative);
  EXPECT_LT((Force(rotor, h.Residual()) - Eigen::Vector3d(0, 0, 2.0 * kMass * (g + 2.0))).norm(),
            1e-9 * scale);
}

// Flap Coriolis torque (defect 5): a blade flapping at β̇ changes its polar
// inertia, and its Coriolis force −2Ωβ̇ s sin β t̂ has the moment
// 2 I_β Ω β̇ sin β cos β about the shaft on the hub (e = 0). It loads the
// drive: load_torque = Q_A − Σ_k 2 I_β Ω β̇_k sin β_k cos β_k, while the torque
// state stays aerodynamic; and the airframe receives the drive's reaction,
// M_z,B = load_torque (+ I_r Ω̇, here 0) for a level ccw rotor.
TEST(BladeInertia, FlapCoriolisTorqueLoadsTheDrive) {
  BladeElementRotorConfig c = TwoBlades(FlapModel::kHinged);
  c.hinge_offset = 0.0;
  c.root_cutout = 0.1;
  const BladeElementRotor rotor(c);
  BlockHarness h(rotor, Vacuum(0.0));
  BodyAtRest(h);
  h.SetState("rotor.psi", 0.3);
  const double beta[2] = {0.08, -0.02}, bdot[2] = {0.6, -1.1};
  double expected = 0.0;
  for (int k = 0; k < 2; ++k) {
    h.SetState("rotor.beta_" + std::to_string(k + 1), beta[k]);
    h.SetState("rotor.beta_dot_" + std::to_string(k + 1), bdot[k]);
    h.SetStateDot("rotor.beta_dot_" + std::to_string(k + 1), 3.0);
    expected -= 2.0 * rotor.flap_inertia() * kOmega * bdot[k] * std::sin(beta[k]) * std::cos(beta[k]);
  }
  const Eigen::VectorXd r = h.Residual();
  const double q_a = -r[rotor.torque_index()], load = -r[rotor.load_torque_index()];
  EXPECT_NEAR(q_a, 0.0, 1e-9 * std::abs(expected));  // vacuum: no aerodynamic torque
  EXPECT_NEAR(load - q_a, expected, 1e-9 * std::abs(expected));
  EXPECT_GT(std::abs(expected), 10.0);  // N m: the case is not degenerate
  EXPECT_NEAR(Moment(rotor, r)[2], load, 1e-9 * std::abs(expected));
}

// The drive identity at a general point (hinge offset, spin-up, flapping,
// body at rest): the airframe's yaw moment of a level ccw rotor at the CG is
// M_z,B = load_torque + I_r Ω̇ (rotor_common.hpp), I_r = rotor_inertia — the
// blades' nominal polar inertia being in I_r, their actual one in the loads.
TEST(BladeInertia, AirframeYawMomentIsTheLoadTorquePlusTheSpinUpReaction) {
  BladeElementRotorConfig c = TwoBlades(FlapModel::kHinged);
  c.speed = SpeedSource::Control("mixer.omega", kOmega);
  c.rotor_inertia = 1000.0;
  const BladeElementRotor rotor(c);
  BlockHarness h(rotor, Environment{});  // air and gravity: the identity holds with both
  BodyAtRest(h);
  h.SetRef("mixer.omega", kOmega);
  h.SetState("rotor.speed", kOmega);
  const double omega_dot = 7.0;
  h.SetStateDot("rotor.speed", omega_dot);
  h.SetState("rotor.psi", 1.2);
  h.SetState("rotor.beta_1", 0.05);
  h.SetState("rotor.beta_2", 0.01);
  h.SetState("rotor.beta_dot_1", 0.4);
  h.SetState("rotor.beta_dot_2", -0.7);
  h.SetState("rotor.lambda_i", 0.03);
  const Eigen::VectorXd r = h.Residual();
  const double load = -r[rotor.load_torque_index()];
  // Both sides are sums of the same terms: round-off, 1e-12 of I_r Ω̇.
  EXPECT_NEAR(Moment(rotor, r)[2], load + 1000.0 * omega_dot, 1e-12 * 1000.0 * omega_dot);
}

// rotor_inertia must include the blades' polar inertia (it is everything
// spinning); 0 means the blades' own.
TEST(BladeInertia, RotorInertiaBelowTheBladesIsRefused) {
  BladeElementRotorConfig c = TwoBlades(FlapModel::kRigid);
  const double blades = 2.0 * BladeElementRotor(c).BladePolarInertia(0.0);
  EXPECT_NEAR(BladeElementRotor(c).config().rotor_inertia, blades, 1e-12 * blades);
  c.rotor_inertia = 0.5 * blades;
  try {
    BladeElementRotor bad(c);
    ADD_FAILURE() << "accepted";
  } catch (const colibri::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("must include the blades' polar inertia"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
