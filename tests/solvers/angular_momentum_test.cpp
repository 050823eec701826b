// Angular momentum of airframe plus spinning rotors (issue 9, defect 1;
// docs/theory.md "The drive's inertial reaction"). With no aerodynamic torque
// and no gravity, nothing external acts about the yaw axis, so
//
//     H_z = I_zz r + Σ_k h_k,z,     h_k,z = −I_r Ω_k (level ccw rotor), +I_r Ω_k (cw)
//
// is constant (body FRD, z down; rotor_common.hpp: h = I_r Ω ẑ_H, ẑ_H = −z_B
// for a level rotor, pseudovector rule M_B = det G · G M_H). A change of rotor
// speed must then move the airframe's yaw rate by exactly −Σ_k h_k,z change /
// I_zz, in every speed mode: `control` (the speed loop τ_Ω Ω̇ + Ω − Ω_c = 0)
// and `state` (a propulsion state). Before issue 9 the control mode dropped
// I_r Ω̇, and a speed step left r = 0: H_z then changed by the whole I_r ΔΩ.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "colibri/colibri.hpp"
#include "support/speed_lag.hpp"

namespace {

using colibri::Aircraft;
using colibri::InputSignal;
using colibri::RotationSense;
using colibri::SpeedSource;

constexpr double kIzz = 0.055;        // kg m², airframe yaw inertia
constexpr double kIr = 2.5e-5;        // kg m², each rotor's spinning inertia
constexpr double kOmega = 620.0;      // rad/s, nominal speed
constexpr double kPerUnit = 50.0;     // rad/s of speed per unit of pedal
constexpr double kTauMotor = 0.03;    // s, the test propulsion block's lag

using colibri::testing::SpeedLag;  // support/speed_lag.hpp

// Four level rotors (two ccw, two cw) on a free body, with zero pitch and zero
// profile drag: at zero pitch and no inflow U_P = 0, so lift and hence the
// uniform inflow vanish, and with d₀ = d₂ = 0 so does the drag: Q_A ≡ 0 at any
// yaw rate (the hubs' tangential motion is in the disk plane: it changes U_T
// only). `state_mode`: Ω of each rotor is a SpeedLag state commanded by the
// mixer; otherwise the mixer commands Ω (speed mode `control`).
std::unique_ptr<Aircraft> Build(bool state_mode) {
  auto ac = std::make_unique<Aircraft>();
  struct R {
    const char* name;
    double x, y;
    RotationSense sense;
  };
  const R rotors[4] = {{"rotor1", 0.18, 0.18, RotationSense::kCcw},
                       {"rotor2", -0.18, -0.18, RotationSense::kCcw},
                       {"rotor3", 0.18, -0.18, RotationSense::kCw},
                       {"rotor4", -0.18, 0.18, RotationSense::kCw}};
  colibri::RigidBodyConfig body;
  body.mass = 1.5;
  body.inertia = Eigen::Vector3d(0.029, 0.029, kIzz).asDiagonal();
  for (const R& r : rotors) body.load_sources.push_back(r.name);
  ac->Add(std::make_unique<colibri::RigidBody>(body));
  colibri::MixerConfig mix;
  mix.signals = {"ped"};
  mix.k.resize(4, 1);
  mix.bias = Eigen::VectorXd::Constant(4, kOmega);
  for (int i = 0; i < 4; ++i) {
    const R& r = rotors[i];
    colibri::DiskRotorConfig c;
    c.name = r.name;
    c.position = Eigen::Vector3d(r.x, r.y, -0.03);
    c.sense = r.sense;
    const std::string motor = std::string("motor") + std::to_string(i + 1);
    c.speed = state_mode ? SpeedSource::State(motor + ".omega", kOmega)
                         : SpeedSource::Control(c.name + ".omega", kOmega);
    c.radius = 0.127;
    c.chord = 0.02;
    c.theta0 = 0.0;
    c.twist = 0.0;
    c.drag0 = 0.0;
    c.drag2 = 0.0;
    c.rotor_inertia = kIr;
    ac->Add(std::make_unique<colibri::DiskRotor>(c));
    const std::string eff = state_mode ? motor + ".command" : c.name + ".omega";
    mix.effectors.push_back({eff, "rad/s", 150.0, 1200.0});
    mix.k(i, 0) = r.sense == RotationSense::kCcw ? kPerUnit : -kPerUnit;
    if (state_mode) ac->Add(std::make_unique<SpeedLag>(motor, eff, kTauMotor, kOmega));
  }
  ac->AddInput({"ped", "-", 0.0, "pedal"});
  ac->Add(std::make_unique<colibri::Mixer>(mix));
  ac->environment().gravity = 0.0;
  ac->Finalize();
  return ac;
}

// The speed of rotor k (1-based) in the history: the rotor's own speed-loop
// state (control) or the propulsion state (state).
Eigen::VectorXd Speed(const colibri::TimeHistory& th, int k, bool state_mode) {
  return th.Series(state_mode ? "motor" + std::to_string(k) + ".omega"
                              : "rotor" + std::to_string(k) + ".speed");
}

class AngularMomentum : public ::testing::TestWithParam<bool> {};

TEST_P(AngularMomentum, SpeedChangeLeavesTotalYawMomentumUnchanged) {
  const bool state_mode = GetParam();
  auto ac = Build(state_mode);
  const colibri::OperatingPoint rest = ac->DefaultOperatingPoint();
  // A pedal step and, from 0.1 s, a ramp (continuous Ω̇ between the jumps):
  // ±50 rad/s per unit on the ccw/cw pairs.
  const std::vector<InputSignal> in = {InputSignal::Parse("ped:step:0.4:0.02"),
                                       InputSignal::Parse("ped:ramp:-2:0.1:0.2")};
  colibri::SimulationOptions o;
  o.duration = 0.4;
  o.output_interval = 0.005;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-10;
  const colibri::TimeHistory th = Simulate(*ac, rest, in, o);
  const Eigen::VectorXd r = th.Series("body.r");
  const double sense[4] = {-1.0, -1.0, +1.0, +1.0};  // h_z per unit I_r Ω: ccw −, cw +
  auto h_total = [&](long i) {
    double h = kIzz * r[i];
    for (int k = 1; k <= 4; ++k) h += sense[k - 1] * kIr * Speed(th, k, state_mode)[i];
    return h;
  };
  const double h0 = h_total(0);
  // The speeds do change: ±50 · 0.4 = 20 rad/s after the step, a ramp on top.
  double max_change = 0.0;
  for (long i = 0; i < static_cast<long>(th.time.size()); ++i)
    max_change = std::max(max_change, std::abs(Speed(th, 1, state_mode)[i] - kOmega));
  ASSERT_GT(max_change, 15.0);
  // What the balance allows: IDA's Newton stops when its correction is below
  // the weighted tolerance rtol |x| + atol · scale: 1e-10 · 620 + 1e-10 · 620
  // ≈ 1.2e-7 rad/s on each Ω, i.e. 3e-12 kg m²/s of H_z per rotor (I_r ·
  // 1.2e-7), and 1e-10 rad/s on r (scale 1), 5.5e-12 kg m²/s. The local errors
  // of the BDF steps add up over the run; 1e-10 kg m²/s bounds them with
  // margin. The exchanged momentum is I_r ΔΩ = 2.5e-5 · 20 = 5e-4 kg m²/s per
  // rotor, so the old code (r stays 0) missed H_z by 2e-3: 2e7 times the bound.
  for (long i = 0; i < static_cast<long>(th.time.size()); ++i)
    EXPECT_NEAR(h_total(i), h0, 1e-10) << "t = " << th.time[i];
  // And the airframe did turn: after the step, Izz Δr = 4 I_r · 20 rad/s
  // (two ccw faster, two cw slower, each adding I_r ΔΩ nose right).
  const long i_step_done = static_cast<long>(th.time.size()) / 4;  // t = 0.1 s, ≥ 2.6 τ after the step
  EXPECT_GT(r[i_step_done], 0.0);
}

INSTANTIATE_TEST_SUITE_P(SpeedModes, AngularMomentum, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) {
                           return p.param ? "StateMode" : "ControlMode";
                         });

// The speed loop itself: after a step of the command from Ω₀ to Ω₁ the rotor
// speed is Ω₁ + (Ω₀ − Ω₁) exp(−t/τ_Ω) (its row τ_Ω Ω̇ + Ω − Ω_c = 0 with no
// other term), at the default τ_Ω = 0.02 s (rotor_common.hpp).
TEST(SpeedLoop, FollowsTheCommandWithTheStatedTimeConstant) {
  auto ac = Build(false);
  const int it = ac->ParamIndex("rotor1.speed_time_constant");
  ASSERT_GE(it, 0);
  const double tau = ac->DefaultOperatingPoint().p[it];
  EXPECT_DOUBLE_EQ(tau, 0.02);  // the documented default (SpeedSource::time_constant)
  colibri::SimulationOptions o;
  o.duration = 0.1;
  o.output_interval = 0.01;
  o.relative_tolerance = 1e-10;
  o.absolute_tolerance = 1e-10;
  const colibri::TimeHistory th =
      Simulate(*ac, ac->DefaultOperatingPoint(), {InputSignal::Parse("ped:step:0.2:0")}, o);
  const Eigen::VectorXd w = th.Series("rotor1.speed");
  for (size_t k = 1; k < th.time.size(); ++k) {
    const double expected = kOmega + kPerUnit * 0.2 * (1.0 - std::exp(-th.time[k] / tau));
    // BDF's global error at rtol = atol = 1e-10 over 5 time constants: a few
    // 1e-9 relative; 1e-6 rad/s on 630 rad/s is 1.6e-9 relative.
    EXPECT_NEAR(w[static_cast<long>(k)], expected, 1e-6) << th.time[k];
  }
}

}  // namespace
