// trv80_stand_figures — the data of two figures of the HeliUM report, redone
// with colibri for one TRV-80 rotor with a notional DC motor on a clamped hover
// stand (trv80_rotor_stand.urdf) and, for comparison, the same rotor at a
// prescribed constant speed (trv80_rotor_stand_prescribed.urdf).
//
// These are DEMONSTRATIONS, not validations: no TRV-80 measurements are public
// and the motor parameters are notional (README.md).
//
//   usage: trv80_stand_figures OUT_DIR [STAND_DIR]
//
// STAND_DIR (default: this source folder) holds the two description files.
// Writes to OUT_DIR:
//   trim_2500rpm.csv         trim at exactly 2500 RPM, the voltage solved for
//   ct_sigma_vs_collective.csv  Figure 8 analogue: C_T/sigma against collective
//   voltage_step.csv         Figure 9 analogue: RPM after a +5 % voltage step

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "colibri/colibri.hpp"

#ifndef TRV80_STAND_DIR
#define TRV80_STAND_DIR "."
#endif

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRpmTarget = 2500.0;

double Out(const colibri::Aircraft& ac, const colibri::OperatingPoint& op, const char* name) {
  return ac.Outputs(op)[ac.OutputIndex(name)];
}

// Trim of the motor stand at 2500 RPM: the voltage is the unknown that the
// target rotor1.rpm = 2500 balances (the report's procedure).
colibri::TrimResult TrimAtRpm(const colibri::Aircraft& ac, const colibri::OperatingPoint& guess) {
  colibri::TrimSpec spec;
  spec.targets = {{"rotor1.rpm", kRpmTarget}};
  return colibri::Trim(ac, spec, &guess);
}

// Trim of the motor stand at the voltage held in guess.u (speed follows).
colibri::TrimResult TrimAtVoltage(const colibri::Aircraft& ac,
                                  const colibri::OperatingPoint& guess) {
  colibri::TrimSpec spec;
  spec.fixed = {"motor1.voltage"};
  return colibri::Trim(ac, spec, &guess);
}

int Run(const std::string& out_dir, const std::string& stand_dir) {
  std::filesystem::create_directories(out_dir);
  const auto path = [&](const char* f) { return (std::filesystem::path(out_dir) / f).string(); };
  const auto motor = colibri::LoadAircraft(stand_dir + "/trv80_rotor_stand.urdf");
  const auto prescribed = colibri::LoadAircraft(stand_dir + "/trv80_rotor_stand_prescribed.urdf");
  const int iv = motor->InputIndex("motor1.voltage");
  const int ith_m = motor->ParamIndex("rotor1.theta0");
  const int ith_p = prescribed->ParamIndex("rotor1.theta0");

  // (a) Trim at exactly 2500 RPM, solving for the voltage. The guess of 14 V
  // is only a starting value (the description's comment: "about 14 V").
  colibri::OperatingPoint guess = motor->DefaultOperatingPoint();
  guess.u[iv] = 14.0;
  const colibri::TrimResult t0 = TrimAtRpm(*motor, guess);
  const double v_trim = t0.op.u[iv];
  const double theta0_file = t0.op.p[ith_m];
  {
    std::ofstream f(path("trim_2500rpm.csv"));
    f.precision(12);
    f << "theta0_deg,rpm,voltage,current,thrust,torque,ct_over_sigma,electrical_power,"
         "aerodynamic_power\n";
    f << theta0_file / kDeg << ',' << Out(*motor, t0.op, "rotor1.rpm") << ',' << v_trim << ','
      << Out(*motor, t0.op, "motor1.current") << ','
      << t0.op.x[motor->StateIndex("rotor1.thrust")] << ','
      << t0.op.x[motor->StateIndex("rotor1.torque")] << ','
      << Out(*motor, t0.op, "rotor1.ct_over_sigma") << ','
      << Out(*motor, t0.op, "motor1.electrical_power") << ','
      << Out(*motor, t0.op, "rotor1.power") << '\n';
  }
  std::printf("(a) trim at %.1f RPM (theta0 = %.2f deg): voltage %.9f V, current %.6f A, "
              "thrust %.6f N, torque %.6f N m, C_T/sigma %.6f  (%s)\n",
              Out(*motor, t0.op, "rotor1.rpm"), theta0_file / kDeg, v_trim,
              Out(*motor, t0.op, "motor1.current"), t0.op.x[motor->StateIndex("rotor1.thrust")],
              t0.op.x[motor->StateIndex("rotor1.torque")],
              Out(*motor, t0.op, "rotor1.ct_over_sigma"), t0.message.c_str());

  // (b) Figure 8 analogue. colibri's theta0 is the pitch at the rotation axis
  // (theta = theta0 + theta_tw r/R, theta_tw = -12.35 deg), so the 0.75 R
  // pitch is theta0 - 9.26 deg; the sweep keeps the thrust positive.
  {
    std::ofstream f(path("ct_sigma_vs_collective.csv"));
    f.precision(12);
    f << "theta0_deg,ct_over_sigma_prescribed,ct_over_sigma_motor_trimmed,voltage_trimmed,"
         "ct_over_sigma_fixed_voltage,rpm_fixed_voltage,theta75_deg,thrust_prescribed,"
         "thrust_fixed_voltage\n";
    const double twist = -12.35;  // deg, the description's linear twist
    colibri::OperatingPoint gp = prescribed->DefaultOperatingPoint();
    colibri::OperatingPoint gm = t0.op, gf = t0.op;
    double worst = 0.0;
    for (int k = 10; k <= 26; ++k) {
      const double th = k * kDeg;
      gp.p[ith_p] = th;
      gm.p[ith_m] = th;
      gf.p[ith_m] = th;
      gf.u[iv] = v_trim;  // the fixed voltage of (a)
      const colibri::TrimResult rp = colibri::Trim(*prescribed, colibri::TrimSpec{}, &gp);
      const colibri::TrimResult rm = TrimAtRpm(*motor, gm);
      const colibri::TrimResult rf = TrimAtVoltage(*motor, gf);
      gp = rp.op, gm = rm.op, gf = rf.op;  // warm starts for the next collective
      const double cp = Out(*prescribed, rp.op, "rotor1.ct_over_sigma");
      const double cm = Out(*motor, rm.op, "rotor1.ct_over_sigma");
      worst = std::max(worst, std::abs(cm - cp));
      f << k << ',' << cp << ',' << cm << ',' << rm.op.u[iv] << ','
        << Out(*motor, rf.op, "rotor1.ct_over_sigma") << ',' << Out(*motor, rf.op, "rotor1.rpm")
        << ',' << k + 0.75 * twist << ',' << rp.op.x[prescribed->StateIndex("rotor1.thrust")]
        << ',' << rf.op.x[motor->StateIndex("rotor1.thrust")] << '\n';
    }
    std::printf("(b) C_T/sigma vs collective, theta0 10..26 deg: largest |motor trimmed - "
                "prescribed| = %.3e\n", worst);
  }

  // (c) Figure 9 analogue: +5 % voltage step at t = 0.2 s, 2 s of response.
  {
    colibri::LinearModel lm = colibri::Linearize(*motor, t0.op);
    double pole = 0.0;
    for (size_t i = 0; i < lm.states.size(); ++i)
      if (lm.states[i] == "motor1.omega") pole = lm.A(static_cast<long>(i), static_cast<long>(i));
    colibri::InputSignal step;
    step.channel = "motor1.voltage";
    step.kind = colibri::InputSignal::Kind::kStep;
    step.amplitude = 0.05 * v_trim;
    step.start = 0.2;
    colibri::SimulationOptions so;
    so.duration = 2.0;
    so.output_interval = 0.002;
    so.relative_tolerance = 1e-8;
    so.absolute_tolerance = 1e-8;
    so.outputs = {"rotor1.rpm", "motor1.current"};
    const colibri::TimeHistory th = colibri::Simulate(*motor, t0.op, {step}, so);
    const Eigen::VectorXd rpm = th.Series("rotor1.rpm"), volt = th.Series("motor1.voltage"),
                          cur = th.Series("motor1.current");
    std::ofstream f(path("voltage_step.csv"));
    f.precision(12);
    f << "time,rpm,voltage,current\n";
    for (size_t k = 0; k < th.time.size(); ++k) {
      const long i = static_cast<long>(k);
      f << th.time[k] << ',' << rpm[i] << ',' << volt[i] << ',' << cur[i] << '\n';
    }
    colibri::OperatingPoint g1 = t0.op;
    g1.u[iv] = 1.05 * v_trim;
    const colibri::TrimResult t1 = TrimAtVoltage(*motor, g1);
    std::printf("(c) +5 %% voltage step: %.3f -> %.3f RPM at 2 s (re-trim at %.6f V: %.3f RPM); "
                "motor pole at 2500 RPM %.4f 1/s (tau %.5f s)\n",
                rpm[0], rpm[rpm.size() - 1], g1.u[iv], Out(*motor, t1.op, "rotor1.rpm"), pole,
                -1.0 / pole);
  }
  std::printf("wrote %s, %s, %s\n", path("trim_2500rpm.csv").c_str(),
              path("ct_sigma_vs_collective.csv").c_str(), path("voltage_step.csv").c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s OUT_DIR [STAND_DIR]\n", argv[0]);
    return 2;
  }
  try {
    return Run(argv[1], argc == 3 ? argv[2] : TRV80_STAND_DIR);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trv80_stand_figures: error: %s\n", e.what());
    return 1;
  }
}
