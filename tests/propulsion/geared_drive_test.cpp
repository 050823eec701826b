// A geared drive (issue 9, defect 3): a Malpica DC motor of inertia J geared
// r = 3 : 1 onto a rotor in speed mode `state`, the motor turning in the sense
// s = ±1 relative to the rotor (`motor_sense`). The motor spins at s r Ω, so
//
//   speed equation (reflected inertia, the motor's row):
//       (I_r + J r²) Ω̇ = r Q_m − Q_A
//   angular momentum of the spinning parts along the shaft (the rotor's):
//       h = (I_r + s J r) Ω
//   moment on the airframe (stator, gear-housing and bearing reactions summed):
//       M = −ω × h a − (Q_A + (I_r + s J r) Ω̇) a,  a the shaft's unit vector.
//
// Taking J r² for the momentum (the code before this test) is wrong by the
// factor s r in the drive's share. The checks: the gyroscopic moment at a
// steady body rate and the reaction during a spin-up against that closed form,
// and the conservation of the yaw angular momentum I_zz r_B + h·ẑ_B of the
// free aircraft in zero gravity with Q_A = 0 along a simulated spin-up.
//
// Geometry: one two-bladed rotor hub at the CG, level, sense ccw, FRD body
// axes. Its shaft (the spin axis, looking against the thrust: counter-
// clockwise seen from above) is a = −ẑ_B, so h_B = (I_r + s J r) Ω (0, 0, −1)
// and, for ω_B = (p, q, 0):
//     M_x = I_spin Ω q,   M_y = −I_spin Ω p,   M_z = Q_A + I_spin Ω̇.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "colibri/colibri.hpp"

namespace {

// The numbers (notional, chosen so that s J r, J r² and I_r are all distinct
// and the drive's share dominates): I_r 2e-4 kg m², J 1e-4 kg m², r = 3, so
// J r² = 9e-4, s J r = ±3e-4 kg m² and I_spin = I_r + s J r = 5e-4 (s = +1) or
// −1e-4 kg m² (s = −1: the motor's momentum outweighs the rotor's). The code
// before the fix used I_r + J r² = 1.1e-3 kg m² for both.
constexpr double kIr = 2e-4, kJ = 1e-4, kGear = 3.0;
constexpr double kKe = 0.005, kRa = 0.1;  // V s/rad (motor side), ohm; no friction
constexpr double kIzz = 0.04;             // kg m², airframe yaw inertia
constexpr double kOmega0 = 600.0;         // rad/s, nominal rotor speed

double SpinMomentum(double sense) { return kIr + sense * kJ * kGear; }  // I_r + s J r

// The aircraft: airframe (1 kg, diag(0.02, 0.02, 0.04) kg m²), the rotor at its
// CG, the motor's voltage an input. Zero gravity; sea-level density 1.225 kg/m³.
// `model`: "disk" or "blades"; zero collective and zero profile drag, so that
// in still air and without pitch or roll rates the rotor's aerodynamic loads
// vanish (Q_A = 0); `lift_slope` scales what remains at a body rate.
std::string Description(const std::string& model, double sense, double lift_slope) {
  std::ostringstream s;
  s.precision(17);
  s << R"(<?xml version="1.0"?>
<robot name="geared_drive" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz=")" << kIzz << R"("/>
    </inertial>
  </link>
  <link name="rotor_link"/>
  <joint name="rotor_mount" type="fixed">
    <parent link="base_link"/>
    <child link="rotor_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <colibri:aircraft frame="FRD" base_link="base_link">
    <colibri:environment>
      <colibri:param name="gravity" value="0"/>
      <colibri:param name="density" value="1.225" unit="kg/m^3"/>
    </colibri:environment>
  </colibri:aircraft>
  <colibri:rotor name="rotor1" link="rotor_link" sense="ccw" model=")" << model << R"(">
    <colibri:speed mode="state" propulsion="motor1">
      <colibri:param name="omega" value=")" << kOmega0 << R"(" unit="rad/s"/>
    </colibri:speed>
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.127" unit="m"/>
    <colibri:param name="chord" value="0.02" unit="m"/>
    <colibri:param name="root_cutout" value="0.15"/>
    <colibri:param name="theta0" value="0" unit="rad"/>
    <colibri:param name="lift_slope" value=")" << lift_slope << R"("/>
    <colibri:param name="drag0" value="0"/>
    <colibri:param name="rotor_inertia" value=")" << kIr << R"(" unit="kg*m^2"/>
  </colibri:rotor>
  <colibri:propulsion name="motor1" rotor="rotor1" model="malpica_dc_motor">
    <colibri:param name="Ke" value=")" << kKe << R"(" unit="V*s/rad"/>
    <colibri:param name="Ra" value=")" << kRa << R"(" unit="ohm"/>
    <colibri:param name="J" value=")" << kJ << R"(" unit="kg*m^2"/>
    <colibri:param name="gear_ratio" value=")" << kGear << R"("/>
)";
  // The default sense +1 is left implicit, as most descriptions will leave it.
  if (sense != 1.0) s << "    <colibri:param name=\"motor_sense\" value=\"" << sense << "\"/>\n";
  s << R"(  </colibri:propulsion>
</robot>
)";
  return s.str();
}

std::unique_ptr<colibri::Aircraft> Load(const std::string& model, double sense,
                                        double lift_slope) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "colibri_geared_drive";
  std::filesystem::create_directories(dir);
  const std::string file =
      (dir / (model + (sense > 0 ? "_plus" : "_minus") + ".urdf")).string();
  std::ofstream(file) << Description(model, sense, lift_slope);
  return colibri::LoadAircraft(file);
}

// The rotor's moment about the CG in body axes at `op`: its moment rows are
// M_state − M(ẋ, x, u), so with the moment states at 0 the residual is −M.
Eigen::Vector3d RotorMoment(const colibri::Aircraft& ac, colibri::OperatingPoint op) {
  const char* rows[3] = {"rotor1.Mx", "rotor1.My", "rotor1.Mz"};
  for (const char* n : rows) op.x[ac.StateIndex(n)] = 0.0;
  const Eigen::VectorXd res = ac.Residual(op);
  Eigen::Vector3d m;
  for (int i = 0; i < 3; ++i) m[i] = -res[ac.StateIndex(rows[i])];
  return m;
}

// Body rates p, q [rad/s] (steady: ω̇ = 0), rotor speed Ω₀, Ω̇ [rad/s²].
constexpr double kP = 0.7, kQ = 1.3, kOmegaDot = 250.0;

colibri::OperatingPoint SpinningOnARotatingBody(const colibri::Aircraft& ac) {
  colibri::OperatingPoint op = ac.DefaultOperatingPoint();
  op.x[ac.StateIndex("body.p")] = kP;
  op.x[ac.StateIndex("body.q")] = kQ;
  op.x[ac.StateIndex("motor1.omega")] = kOmega0;
  op.xdot[ac.StateIndex("motor1.omega")] = kOmegaDot;
  op.x[ac.StateIndex("rotor1.lambda_i")] = 0.0;  // no induced flow: no thrust to induce it
  return op;
}

TEST(GearedDrive, MotorDeclaresReflectedInertiaAndAngularMomentum) {
  for (double sense : {1.0, -1.0}) {
    const auto ac = Load("disk", sense, 5.73);
    const colibri::OperatingPoint op = ac->DefaultOperatingPoint();
    // J r² = 1e-4·9 = 9e-4 and s J r = ±1e-4·3 = ±3e-4 kg m² (hand); one or
    // two multiplications of decimals: rounding only, 1e-18 kg m².
    EXPECT_NEAR(op.p[ac->ParamIndex("motor1.drive_inertia")], 9e-4, 1e-18) << "s = " << sense;
    EXPECT_NEAR(op.p[ac->ParamIndex("motor1.drive_momentum")], sense * 3e-4, 1e-18)
        << "s = " << sense;
    // The speed equation keeps the reflected inertia: the motor row is
    // (I_r + J r²) Ω̇ − (...), so ∂F/∂Ω̇ = I_r + J r² = 2e-4 + 9e-4 = 1.1e-3 kg m²
    // for either sense (the row is linear in Ω̇: rounding only).
    const colibri::SystemJacobians j = ac->Jacobians(op);
    const int w = ac->StateIndex("motor1.omega");
    EXPECT_NEAR(j.dxdot(w, w), 1.1e-3, 1e-15) << "s = " << sense;
  }
}

TEST(GearedDrive, GyroscopicMomentAndDriveReactionMatchTheClosedForm) {
  // A steady body rate ω_B = (p, q, 0) and a spin-up Ω̇ on the disk rotor, with
  // the lift slope cut to 1e-8 /rad so that what the body rate does to the
  // blades' aerodynamics is negligible: at zero pitch and no inflow a body rate
  // gives the sections an angle of attack |α| ≤ |ω|/Ω = 1.48/600 = 2.5e-3 rad,
  // so a section load ≤ ½ρ(ΩR)² c a |α| = ½·1.225·76.2²·0.02·1e-8·2.5e-3
  // ≈ 1.8e-9 N/m, and the blades' moment ≤ N_b R² · that ≈ 6e-11 N m, their
  // torque Q_A ≤ N_b R² · that · |α| ≈ 2e-13 N m. The moments compared are
  // 0.015 to 0.4 N m: an absolute tolerance of 1e-9 N m covers the
  // aerodynamics 15 times over and the rounding (≈ 1e-16 N m) by far, while the
  // old J r² would be off by (J r² − s J r) Ω q ≥ 0.47 N m.
  for (double sense : {1.0, -1.0}) {
    const auto ac = Load("disk", sense, 1e-8);
    const Eigen::Vector3d m = RotorMoment(*ac, SpinningOnARotatingBody(*ac));
    const double i_spin = SpinMomentum(sense);
    // Closed form (file header): −ω × h_B with h_B = I_spin Ω₀ (0, 0, −1), and
    // the reaction +(Q_A + I_spin Ω̇) about z_B (Q_A below 1e-12 N m, above).
    const Eigen::Vector3d expected(i_spin * kOmega0 * kQ, -i_spin * kOmega0 * kP,
                                   i_spin * kOmegaDot);
    std::printf("s = %+g: M = (%.12g, %.12g, %.12g) N m, closed form (%.12g, %.12g, %.12g)\n",
                sense, m[0], m[1], m[2], expected[0], expected[1], expected[2]);
    EXPECT_NEAR(m[0], expected[0], 1e-9) << "roll (gyroscopic), s = " << sense;
    EXPECT_NEAR(m[1], expected[1], 1e-9) << "pitch (gyroscopic), s = " << sense;
    EXPECT_NEAR(m[2], expected[2], 1e-9) << "yaw (drive reaction), s = " << sense;
  }
}

TEST(GearedDrive, SenseChangesOnlyTheDrivesShareInBothRotorModels) {
  // With ordinary aerodynamics (lift slope 5.73, collective 0) the aerodynamic
  // moments at a body rate are not small, but they do not depend on the motor:
  // the two senses differ by the drive's share alone,
  //     M(+1) − M(−1) = −ω × (2 J r Ω₀) a − 2 J r Ω̇ a,  2 J r = 6e-4 kg m²,
  // whatever else a rotor model puts into its moment (the individual-blade
  // rotor at its initial azimuth). The two evaluations differ only in that
  // parameter, so the difference is exact up to the rounding of the larger
  // aerodynamic terms (≲ 1 N m · 1e-15): 1e-12 N m.
  for (const char* model : {"disk", "blades"}) {
    const auto plus = Load(model, 1.0, 5.73);
    const auto minus = Load(model, -1.0, 5.73);
    const Eigen::Vector3d d =
        RotorMoment(*plus, SpinningOnARotatingBody(*plus)) -
        RotorMoment(*minus, SpinningOnARotatingBody(*minus));
    const double di = 2.0 * kJ * kGear;
    EXPECT_NEAR(d[0], di * kOmega0 * kQ, 1e-12) << model;
    EXPECT_NEAR(d[1], -di * kOmega0 * kP, 1e-12) << model;
    EXPECT_NEAR(d[2], di * kOmegaDot, 1e-12) << model;
  }
}

TEST(GearedDrive, YawAngularMomentumIsConservedInASpinUp) {
  // Free aircraft, zero gravity, hub at the CG, zero collective and drag: in
  // still air with p = q = 0 the blades see no angle of attack, so thrust,
  // Q_A and every aerodynamic moment vanish, and nothing external acts. A
  // voltage step spins the rotor up and the airframe yaws the other way; the
  // body's z axis stays the inertial one, and the yaw angular momentum
  //     L = I_zz r_B + h·ẑ_B = I_zz r_B − (I_r + s J r) Ω
  // is conserved. Start: Ω₀ = 600 rad/s held by the no-load voltage
  // V₀ = K_e r Ω₀ = 0.005·3·600 = 9 V (Q_A = 0, B = 0), body at rest.
  for (double sense : {1.0, -1.0}) {
    const auto ac = Load("disk", sense, 5.73);
    colibri::OperatingPoint op = ac->DefaultOperatingPoint();
    op.x.setZero();
    op.xdot.setZero();
    op.x[ac->StateIndex("motor1.omega")] = kOmega0;
    op.u[ac->InputIndex("motor1.voltage")] = kKe * kGear * kOmega0;
    // That point is an equilibrium: every row holds to rounding (the motor
    // row's terms are ≈ (K_e r)² Ω₀/R_a = 1.35 N m, so 1e-12 is rounding).
    ASSERT_LT(ac->Residual(op).cwiseAbs().maxCoeff(), 1e-12);

    // A 1.5 V step at t₀ = 0.01 s: the no-load speed rises by ΔV/(K_e r)
    // = 100 rad/s with the time constant (I_r + J r²) R_a/(K_e r)² =
    // 1.1e-3·0.1/2.25e-4 = 0.489 s (hand); 1 s of it.
    colibri::InputSignal step;
    step.channel = "motor1.voltage";
    step.kind = colibri::InputSignal::Kind::kStep;
    step.amplitude = 1.5;
    step.start = 0.01;
    colibri::SimulationOptions opt;
    opt.duration = 1.0;
    opt.output_interval = 0.01;
    const double rtol = 1e-9;
    opt.relative_tolerance = rtol;
    opt.absolute_tolerance = rtol;
    const colibri::TimeHistory th = colibri::Simulate(*ac, op, {step}, opt);
    const Eigen::VectorXd omega = th.Series("motor1.omega");
    const Eigen::VectorXd r = th.Series("body.r");
    const Eigen::VectorXd p = th.Series("body.p");
    const Eigen::VectorXd q = th.Series("body.q");
    const int n = static_cast<int>(th.time.size());
    const double i_spin = SpinMomentum(sense);
    const double l0 = kIzz * r[0] - i_spin * omega[0];
    const double d_omega = omega[n - 1] - omega[0];
    // The rotor did spin up: 100 (1 − e^{−0.99/0.489}) ≈ 86.8 rad/s; more than
    // 80 rad/s, and the body yawed by I_spin ΔΩ / I_zz (≈ 1.09 rad/s for s = +1).
    ASSERT_GT(d_omega, 80.0);
    // Conservation. The budget: the rows that make up dL/dt = 0 (the body's yaw
    // row I_zz ṙ = M_z, the rotor's M_z = Q_A + I_spin Ω̇ with Q_A = 0) are
    // linear, so IDA's linear multistep formula keeps L up to the part of its
    // Newton corrections left unconverged, each within its error weights:
    // |δL| per step ≲ I_zz w_r + |I_spin| w_Ω, w = rtol·|y| + atol·scale
    // (atol = rtol here; the states' own scales: 0.1 rad/s for r, Ω₀ for Ω),
    // summed over the steps taken. The old code's I_r + J r² makes L drift by
    // (J r² − s J r) ΔΩ ≥ 6e-4·80 = 0.048 N m s, against a budget ~1e-7 N m s.
    const double scale_r = ac->state(ac->StateIndex("body.r")).scale;
    const double scale_w = ac->state(ac->StateIndex("motor1.omega")).scale;
    const double per_step =
        rtol * (kIzz * (r.cwiseAbs().maxCoeff() + scale_r) +
                std::abs(i_spin) * (omega.cwiseAbs().maxCoeff() + scale_w));
    const double budget = per_step * static_cast<double>(th.stats.steps);
    double worst = 0.0;
    for (int k = 0; k < n; ++k) {
      const double l = kIzz * r[k] - i_spin * omega[k];
      worst = std::max(worst, std::abs(l - l0));
      EXPECT_NEAR(l, l0, budget) << "t = " << th.time[k] << ", s = " << sense;
    }
    const double drift_old = kIzz * r[n - 1] - (kIr + kJ * kGear * kGear) * omega[n - 1] -
                             (kIzz * r[0] - (kIr + kJ * kGear * kGear) * omega[0]);
    std::printf("s = %+g: dOmega %.6g rad/s, r_end %.9g rad/s, |L - L0| <= %.3g N m s "
                "(budget %.3g, %ld steps); I_r + J r^2 in L would drift by %.6g N m s\n",
                sense, d_omega, r[n - 1], worst, budget, th.stats.steps, drift_old);
    // The yaw rate the conservation implies, r = I_spin ΔΩ / I_zz, by sign:
    // the airframe turns against the net spinning momentum (opposite ways for
    // the two senses here, since I_spin changes sign).
    EXPECT_GT(r[n - 1] * i_spin, 0.0);
    // And nothing tilted the body: p and q stay 0 (no aerodynamic or
    // gyroscopic moment about x or y while ω ∥ h): rounding only.
    EXPECT_LT(p.cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT(q.cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(GearedDrive, SenseOtherThanPlusOrMinusOneIsAnError) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "colibri_geared_drive";
  std::filesystem::create_directories(dir);
  for (double bad : {0.0, 0.5, 2.0, -3.0}) {
    const std::string file = (dir / "bad_sense.urdf").string();
    std::ofstream(file) << Description("disk", bad, 5.73);
    try {
      colibri::LoadAircraft(file);
      ADD_FAILURE() << "motor_sense = " << bad << " was accepted";
    } catch (const colibri::ConfigError& e) {
      const std::string msg = e.what();
      for (const char* frag : {"malpica_dc_motor", "'motor1'", "motor_sense", "+1", "-1"})
        EXPECT_NE(msg.find(frag), std::string::npos) << "'" << frag << "' not in: " << msg;
    }
  }
}

}  // namespace
