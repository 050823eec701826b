// trv80_stand_figures — the data of two figures of the HeliUM report, redone
// with colibri for one TRV-80 rotor with a notional DC motor on a clamped hover
// stand: the individual-blade rotor (trv80_rotor_stand_blades.urdf), the same
// rotor at a prescribed constant speed (trv80_rotor_stand_blades_prescribed.urdf)
// and, for comparison, the disk-model rotor with the same motor
// (trv80_rotor_stand.urdf).
//
// These are DEMONSTRATIONS, not validations: no TRV-80 measurements are public
// and the motor parameters are notional (README.md).
//
//   usage: trv80_stand_figures OUT_DIR [STAND_DIR]
//
// STAND_DIR (default: this source folder) holds the three description files.
// The command line is CLI11's: --help lists the arguments, a bad command line
// exits 2 with CLI11's message.
// Writes to OUT_DIR:
//   trim_2500rpm.csv         trim at exactly 2500 RPM, the voltage solved for
//                            (one row per rotor model)
//   ct_sigma_vs_collective.csv  Figure 8 analogue: C_T/sigma against collective
//   voltage_step.csv         Figure 9 analogue: RPM after a +5 % voltage step
//   derived_check.csv        trv80.md's derived check: one eighth of the
//                            TRV-80's weight at 2500 RPM (collective and
//                            voltage solved for)
//
// In hover on the stand every blade sees the same steady flow, so the
// individual-blade rotor's periodic orbit is steady: its loads carry no 2/rev
// ripple and the outputs need no revolution means (they are taken anyway,
// colibri::RevolutionAveragedOutputs).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "colibri/colibri.hpp"

#ifndef TRV80_STAND_DIR
#define TRV80_STAND_DIR "."
#endif

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRpmTarget = 2500.0;
// trv80.md: one eighth of the TRV-80's 27.99 kg at standard gravity [N].
constexpr double kEighthWeight = 27.99 * 9.80665 / 8.0;

double Out(const colibri::Aircraft& ac, const colibri::OperatingPoint& op, const char* name) {
  return colibri::RevolutionAveragedOutputs(ac, op)[ac.OutputIndex(name)];
}

double State(const colibri::Aircraft& ac, const colibri::OperatingPoint& op, const char* name) {
  return op.x[ac.StateIndex(name)];
}

// The motor pole: the slowest non-neutral eigenvalue of the linear model (the
// blade modes have |lambda| > 100 /s at 2500 RPM; the azimuth is neutral).
double MotorPole(const colibri::Aircraft& ac, const colibri::OperatingPoint& op) {
  const colibri::LinearModel lm = colibri::Linearize(ac, op);
  for (const auto& m : lm.modes)  // sorted by frequency
    if (m.frequency > 1e-6) return m.eigenvalue.real();
  return std::nan("");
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
  const auto motor = colibri::LoadAircraft(stand_dir + "/trv80_rotor_stand_blades.urdf");
  const auto prescribed =
      colibri::LoadAircraft(stand_dir + "/trv80_rotor_stand_blades_prescribed.urdf");
  const auto disk = colibri::LoadAircraft(stand_dir + "/trv80_rotor_stand.urdf");
  const int iv = motor->InputIndex("motor1.voltage");
  const int iv_d = disk->InputIndex("motor1.voltage");
  const int ith_m = motor->ParamIndex("rotor1.theta0");
  const int ith_p = prescribed->ParamIndex("rotor1.theta0");
  const int ith_d = disk->ParamIndex("rotor1.theta0");

  // (a) Trim at exactly 2500 RPM, solving for the voltage. The guess of 14 V
  // is only a starting value (the description's comment: "about 14 V").
  colibri::OperatingPoint guess = motor->DefaultOperatingPoint();
  guess.u[iv] = 14.0;
  const colibri::TrimResult t0 = TrimAtRpm(*motor, guess);
  colibri::OperatingPoint guess_d = disk->DefaultOperatingPoint();
  guess_d.u[iv_d] = 14.0;
  const colibri::TrimResult t0d = TrimAtRpm(*disk, guess_d);
  const double v_trim = t0.op.u[iv];
  const double theta0_file = t0.op.p[ith_m];
  {
    std::ofstream f(path("trim_2500rpm.csv"));
    f.precision(12);
    f << "model,theta0_deg,rpm,voltage,current,thrust,torque,ct,ct_over_sigma,electrical_power,"
         "aerodynamic_power,coning_deg,trim_seconds\n";
    for (const auto* m : {&t0, &t0d}) {
      const colibri::Aircraft& ac = m == &t0 ? *motor : *disk;
      const int beta = ac.FindOutput("rotor1.beta0");  // the blade model's multiblade coning
      f << (m == &t0 ? "blades" : "disk") << ',' << m->op.p[ac.ParamIndex("rotor1.theta0")] / kDeg
        << ',' << Out(ac, m->op, "rotor1.rpm") << ',' << m->op.u[ac.InputIndex("motor1.voltage")]
        << ',' << Out(ac, m->op, "motor1.current") << ',' << State(ac, m->op, "rotor1.thrust")
        << ',' << State(ac, m->op, "rotor1.torque") << ',' << Out(ac, m->op, "rotor1.ct") << ','
        << Out(ac, m->op, "rotor1.ct_over_sigma") << ','
        << Out(ac, m->op, "motor1.electrical_power") << ',' << Out(ac, m->op, "rotor1.power")
        << ',' << (beta >= 0 ? colibri::RevolutionAveragedOutputs(ac, m->op)[beta] / kDeg : 0.0)
        << ',' << m->seconds << '\n';
    }
  }
  std::printf("(a) trim at %.1f RPM (theta0 = %.2f deg), blades: voltage %.9f V, current %.6f A, "
              "thrust %.6f N, torque %.6f N m, C_T/sigma %.6f, coning %.4f deg (%s, %.3f s)\n",
              Out(*motor, t0.op, "rotor1.rpm"), theta0_file / kDeg, v_trim,
              Out(*motor, t0.op, "motor1.current"), State(*motor, t0.op, "rotor1.thrust"),
              State(*motor, t0.op, "rotor1.torque"), Out(*motor, t0.op, "rotor1.ct_over_sigma"),
              Out(*motor, t0.op, "rotor1.beta0") / kDeg, t0.message.c_str(), t0.seconds);
  std::printf("    disk:   voltage %.9f V, current %.6f A, thrust %.6f N, torque %.6f N m, "
              "C_T/sigma %.6f\n",
              t0d.op.u[iv_d], Out(*disk, t0d.op, "motor1.current"),
              State(*disk, t0d.op, "rotor1.thrust"), State(*disk, t0d.op, "rotor1.torque"),
              Out(*disk, t0d.op, "rotor1.ct_over_sigma"));

  // (b) Figure 8 analogue. colibri's theta0 is the pitch at the rotation axis
  // (theta = theta0 + theta_tw r/R, theta_tw = -12.35 deg), so the 0.75 R
  // pitch is theta0 - 9.26 deg; the sweep keeps the thrust positive.
  {
    std::ofstream f(path("ct_sigma_vs_collective.csv"));
    f.precision(12);
    f << "theta0_deg,ct_over_sigma_prescribed,ct_over_sigma_motor_trimmed,voltage_trimmed,"
         "ct_over_sigma_fixed_voltage,rpm_fixed_voltage,theta75_deg,thrust_prescribed,"
         "thrust_fixed_voltage,ct_over_sigma_disk,voltage_disk\n";
    const double twist = -12.35;  // deg, the description's linear twist
    colibri::OperatingPoint gp = prescribed->DefaultOperatingPoint();
    colibri::OperatingPoint gm = t0.op, gf = t0.op, gd = t0d.op;
    double worst = 0.0, worst_disk = 0.0;
    for (int k = 10; k <= 26; ++k) {
      const double th = k * kDeg;
      gp.p[ith_p] = th;
      gm.p[ith_m] = th;
      gf.p[ith_m] = th;
      gd.p[ith_d] = th;
      gf.u[iv] = v_trim;  // the fixed voltage of (a)
      const colibri::TrimResult rp = colibri::Trim(*prescribed, colibri::TrimSpec{}, &gp);
      const colibri::TrimResult rm = TrimAtRpm(*motor, gm);
      const colibri::TrimResult rf = TrimAtVoltage(*motor, gf);
      const colibri::TrimResult rd = TrimAtRpm(*disk, gd);
      gp = rp.op, gm = rm.op, gf = rf.op, gd = rd.op;  // warm starts for the next collective
      const double cp = Out(*prescribed, rp.op, "rotor1.ct_over_sigma");
      const double cm = Out(*motor, rm.op, "rotor1.ct_over_sigma");
      const double cd = Out(*disk, rd.op, "rotor1.ct_over_sigma");
      worst = std::max(worst, std::abs(cm - cp));
      worst_disk = std::max(worst_disk, std::abs(cd - cm) / cm);
      f << k << ',' << cp << ',' << cm << ',' << rm.op.u[iv] << ','
        << Out(*motor, rf.op, "rotor1.ct_over_sigma") << ',' << Out(*motor, rf.op, "rotor1.rpm")
        << ',' << k + 0.75 * twist << ',' << State(*prescribed, rp.op, "rotor1.thrust") << ','
        << State(*motor, rf.op, "rotor1.thrust") << ',' << cd << ',' << rd.op.u[iv_d] << '\n';
    }
    std::printf("(b) C_T/sigma vs collective, theta0 10..26 deg: largest |motor trimmed - "
                "prescribed| = %.3e; largest |disk - blades| / blades = %.3e\n",
                worst, worst_disk);
  }

  // (c) Figure 9 analogue: +5 % voltage step at t = 0.2 s, 2 s of response,
  // both rotor models.
  {
    const double pole = MotorPole(*motor, t0.op), pole_d = MotorPole(*disk, t0d.op);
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
    colibri::InputSignal step_d = step;
    step_d.amplitude = 0.05 * t0d.op.u[iv_d];
    const colibri::TimeHistory thd = colibri::Simulate(*disk, t0d.op, {step_d}, so);
    const Eigen::VectorXd rpm = th.Series("rotor1.rpm"), volt = th.Series("motor1.voltage"),
                          cur = th.Series("motor1.current");
    const Eigen::VectorXd rpm_d = thd.Series("rotor1.rpm"), cur_d = thd.Series("motor1.current");
    std::ofstream f(path("voltage_step.csv"));
    f.precision(12);
    f << "time,rpm,voltage,current,rpm_disk,current_disk\n";
    for (size_t k = 0; k < th.time.size(); ++k) {
      const long i = static_cast<long>(k);
      f << th.time[k] << ',' << rpm[i] << ',' << volt[i] << ',' << cur[i] << ',' << rpm_d[i]
        << ',' << cur_d[i] << '\n';
    }
    colibri::OperatingPoint g1 = t0.op;
    g1.u[iv] = 1.05 * v_trim;
    const colibri::TrimResult t1 = TrimAtVoltage(*motor, g1);
    std::printf("(c) +5 %% voltage step, blades: %.3f -> %.3f RPM at 2 s (re-trim at %.6f V: "
                "%.3f RPM); motor pole at 2500 RPM %.4f 1/s (tau %.5f s); %ld steps, %.2f s\n",
                rpm[0], rpm[rpm.size() - 1], g1.u[iv], Out(*motor, t1.op, "rotor1.rpm"), pole,
                -1.0 / pole, th.stats.steps, th.stats.wall_seconds);
    std::printf("    disk: %.3f -> %.3f RPM at 2 s; motor pole %.4f 1/s (tau %.5f s)\n", rpm_d[0],
                rpm_d[rpm_d.size() - 1], pole_d, -1.0 / pole_d);
  }

  // (d) trv80.md's derived check: one eighth of the TRV-80's weight on one
  // rotor at 2500 RPM, sea level, no interference: C_T = T / (rho A (Omega R)^2)
  // = 0.00999, C_T/sigma = 0.0955. The collective and the voltage are solved
  // for (targets thrust and rpm).
  {
    std::ofstream f(path("derived_check.csv"));
    f.precision(12);
    f << "model,theta0_deg,theta75_deg,rpm,thrust,ct,ct_over_sigma,voltage,current\n";
    for (const colibri::Aircraft* ac : {motor.get(), disk.get()}) {
      colibri::TrimSpec spec;
      spec.targets = {{"rotor1.rpm", kRpmTarget}, {"rotor1.thrust", kEighthWeight}};
      spec.free = {"rotor1.theta0"};
      const colibri::TrimResult t = colibri::Trim(*ac, spec, ac == motor.get() ? &t0.op : &t0d.op);
      const double th = t.op.p[ac->ParamIndex("rotor1.theta0")] / kDeg;
      const char* name = ac == motor.get() ? "blades" : "disk";
      f << name << ',' << th << ',' << th - 0.75 * 12.35 << ',' << Out(*ac, t.op, "rotor1.rpm")
        << ',' << State(*ac, t.op, "rotor1.thrust") << ',' << Out(*ac, t.op, "rotor1.ct") << ','
        << Out(*ac, t.op, "rotor1.ct_over_sigma") << ','
        << t.op.u[ac->InputIndex("motor1.voltage")] << ',' << Out(*ac, t.op, "motor1.current")
        << '\n';
      std::printf("(d) %s: one eighth of the weight (%.4f N) at 2500 RPM: theta0 %.4f deg "
                  "(%.4f deg at 0.75 R), C_T %.6f, C_T/sigma %.5f, %.4f V\n",
                  name, State(*ac, t.op, "rotor1.thrust"), th, th - 0.75 * 12.35,
                  Out(*ac, t.op, "rotor1.ct"), Out(*ac, t.op, "rotor1.ct_over_sigma"),
                  t.op.u[ac->InputIndex("motor1.voltage")]);
    }
  }
  std::printf("wrote %s, %s, %s, %s\n", path("trim_2500rpm.csv").c_str(),
              path("ct_sigma_vs_collective.csv").c_str(), path("voltage_step.csv").c_str(),
              path("derived_check.csv").c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir, stand_dir = TRV80_STAND_DIR;
  CLI::App app{"The data of the HeliUM report's Figures 8 and 9 and trv80.md's derived check,\n"
               "redone for one TRV-80 rotor with a DC motor on a hover stand: four CSV files\n"
               "in OUT_DIR (examples/trv80_rotor_stand/README.md describes them).",
               "trv80_stand_figures"};
  app.add_option("OUT_DIR", out_dir, "folder for the CSV files (created if missing)")->required();
  app.add_option("STAND_DIR", stand_dir,
                 "folder holding the stand's .urdf files (default: this example's source "
                 "folder)")
      ->check(CLI::ExistingDirectory);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help: printed to stdout, status 0
  } catch (const CLI::ParseError& e) {
    (void)app.exit(e);  // CLI11's message on stderr
    return 2;
  }
  try {
    return Run(out_dir, stand_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trv80_stand_figures: error: %s\n", e.what());
    return 1;
  }
}
