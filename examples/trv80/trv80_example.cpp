// trv80_example — the Malloy TRV-80 (trv80.urdf: eight individual-blade rotors
// in four coaxial pairs, DC motors, a voltage mixer and a SAS) from C++: it
// loads the description, trims it in hover (periodic trim by harmonic balance),
// simulates its response to each pilot input from that trim (SAS on),
// linearizes it about the trim (the full model with the blade harmonics, and
// the quasi-static-rotor model; bare airframe and with the SAS) and writes the
// results as data files. The same aircraft with disk rotors (trv80_disk.urdf)
// is trimmed, simulated and linearized alongside, for comparison.
//
//   usage: trv80_example OUT_DIR [--duration T[UNIT]] [--aircraft FILE] [--disk FILE]
//
// The command line is CLI11's (--help lists the options; a bad command line
// exits 2 with CLI11's message). The aircraft files default to trv80.urdf and
// trv80_disk.urdf of this source folder; T (default 10 s) is the length of
// each response, a time with an optional unit (10s, 3000ms; none: seconds).
// Writes to OUT_DIR
// (README.md describes the columns):
//   trim.json, trim_disk.json      the hover trims (colibri::WriteTrimJson)
//   response_lat.csv               lateral doublet      lat ±0.2 (1 s, 0.5 s each way)
//   response_lon.csv               longitudinal doublet lon ±0.2
//   response_ped.csv               pedal doublet        ped ±0.5
//   response_col.csv               collective step      col +0.2 at 1 s
//   response_<input>_disk.csv      the same, disk rotors
//   linear_model.mat               the full hover linear model, SAS on (MATLAB)
//   linear_model_bare.mat          the same, bare airframe
//   linear_model_qs.json           quasi-static rotors, SAS on
//   linear_model_qs_bare.json      quasi-static rotors, bare airframe
//   linear_model_disk.json         disk rotors, SAS on
//   linear_model_disk_bare.json    disk rotors, bare airframe
//   eigenvalues.csv                the eigenvalues of all six
//   timings.csv                    wall times of the steps
//
// The individual-blade responses oscillate at 2/rev; the response files hold
// their revolution means (a centred mean over one revolution at the trim
// speed, from samples at 12 per revolution), 50 per second.
//
// It returns 1 (after writing everything) if a SAS-on response of 10 s or
// more has not settled: the revolution-mean body accelerations (u̇ … ṙ) over
// the last revolution must be below 5 % of their largest value along the
// response (SettlingRatio).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "colibri/colibri.hpp"

#ifndef TRV80_DIR
#define TRV80_DIR "."
#endif

namespace {

constexpr int kRotors = 8;
constexpr double kPi = 3.14159265358979323846;
const char* const kBody[] = {"body.u", "body.v", "body.w", "body.p", "body.q", "body.r",
                             "body.phi", "body.theta", "body.psi", "body.x", "body.y", "body.z"};

std::string Rotor(int k) { return "rotor" + std::to_string(k); }
std::string Motor(int k) { return "motor" + std::to_string(k); }

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void PrintTrim(const char* title, const colibri::Aircraft& ac, const colibri::TrimResult& t) {
  // Individual-blade rotors: outputs averaged over each rotor's revolution.
  const Eigen::VectorXd y = colibri::RevolutionAveragedOutputs(ac, t.op);
  std::printf("%s: %s (%d iterations, %.3f s)\n", title, t.message.c_str(), t.iterations,
              t.seconds);
  double p_elec = 0.0, p_aero = 0.0, thrust = 0.0;
  for (int k = 1; k <= kRotors; ++k) {
    const double om = t.op.x[ac.StateIndex(Motor(k) + ".omega")];
    std::printf("  %s  omega %8.3f rad/s (%7.1f rpm)  thrust %7.3f N  torque %6.4f N m  "
                "%6.3f V  %6.3f A",
                Rotor(k).c_str(), om, y[ac.OutputIndex(Rotor(k) + ".rpm")],
                t.op.x[ac.StateIndex(Rotor(k) + ".thrust")],
                t.op.x[ac.StateIndex(Rotor(k) + ".torque")],
                y[ac.OutputIndex(Motor(k) + ".voltage")],
                y[ac.OutputIndex(Motor(k) + ".current")]);
    // Coning: the blade model's multiblade output, the disk model's state.
    const int ib = ac.FindOutput(Rotor(k) + ".beta0");
    const int sb = ac.FindState(Rotor(k) + ".beta0");
    if (ib >= 0 || sb >= 0)
      std::printf("  coning %.3f deg", (ib >= 0 ? y[ib] : t.op.x[sb]) * 180.0 / kPi);
    std::printf("\n");
    p_elec += y[ac.OutputIndex(Motor(k) + ".electrical_power")];
    p_aero += y[ac.OutputIndex(Rotor(k) + ".power")];
    thrust += t.op.x[ac.StateIndex(Rotor(k) + ".thrust")];
  }
  std::printf("  total thrust %.3f N, rotor (aerodynamic) power %.1f W, electrical power %.1f W\n",
              thrust, p_aero, p_elec);
  std::printf("  phi %.6f rad  theta %.6f rad  inputs: lat %.5f lon %.5f col %.5f ped %.5f\n",
              t.op.x[ac.StateIndex("body.phi")], t.op.x[ac.StateIndex("body.theta")],
              t.op.u[ac.InputIndex("lat")], t.op.u[ac.InputIndex("lon")],
              t.op.u[ac.InputIndex("col")], t.op.u[ac.InputIndex("ped")]);
}

// Running integral of s over the samples (trapezoid rule) and its linear
// interpolation at any time inside the record.
struct Integral {
  const std::vector<double>& t;
  Eigen::VectorXd cum;
  Integral(const std::vector<double>& time, const Eigen::VectorXd& s)
      : t(time), cum(Eigen::VectorXd::Zero(s.size())) {
    for (long k = 1; k < s.size(); ++k)
      cum[k] = cum[k - 1] + 0.5 * (s[k] + s[k - 1]) * (t[size_t(k)] - t[size_t(k - 1)]);
  }
  double At(double ta) const {
    const auto it = std::upper_bound(t.begin(), t.end(), ta);
    if (it == t.begin()) return cum[0];
    if (it == t.end()) return cum[cum.size() - 1];
    const long j = static_cast<long>(it - t.begin()) - 1;
    const double f = (ta - t[size_t(j)]) / (t[size_t(j) + 1] - t[size_t(j)]);
    return cum[j] + f * (cum[j + 1] - cum[j]);
  }
};

// Revolution means of a sampled signal at the times `at`: the mean over
// [t − T/2, t + T/2], the window moved inside the record at its ends. A
// revolution mean removes every harmonic of 1/T; with the speeds a few
// percent off the trim speed a ripple of that order of the 2/rev amplitude
// remains.
Eigen::VectorXd RevolutionMean(const std::vector<double>& t, const Eigen::VectorXd& s,
                               double period, const std::vector<double>& at) {
  const Integral in(t, s);
  Eigen::VectorXd out(static_cast<long>(at.size()));
  const double t0 = t.front(), t1 = t.back();
  for (size_t k = 0; k < at.size(); ++k) {
    const double a = std::clamp(at[k] - 0.5 * period, t0, std::max(t0, t1 - period));
    out[static_cast<long>(k)] = (in.At(a + period) - in.At(a)) / period;
  }
  return out;
}

// A compact CSV of one response at `at`: time, the pilot input (deviation from
// trim), the body states, and per rotor its speed, motor voltage and current;
// the total electrical power last. One header line of names, one of units.
// period > 0: revolution means (individual-blade rotors); otherwise the
// samples themselves (the disk model, sampled at `at` already).
void WriteResponse(const colibri::TimeHistory& th, const std::string& channel, double trim_value,
                   double period, const std::vector<double>& at, const std::string& path) {
  std::vector<std::string> names = {channel};
  std::vector<std::string> units = {"-"};
  for (const char* b : kBody) names.emplace_back(b);
  for (const char* u : {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad", "rad", "rad", "m",
                        "m", "m"})
    units.emplace_back(u);
  for (int k = 1; k <= kRotors; ++k) {
    names.push_back(Motor(k) + ".omega"), units.emplace_back("rad/s");
    names.push_back(Motor(k) + ".voltage"), units.emplace_back("V");
    names.push_back(Motor(k) + ".current"), units.emplace_back("A");
  }
  const auto resample = [&](const Eigen::VectorXd& s) {
    return period > 0.0 ? RevolutionMean(th.time, s, period, at) : s;
  };
  std::vector<Eigen::VectorXd> cols;
  for (const auto& n : names) cols.push_back(resample(th.Series(n)));
  // The input is piecewise constant: sample it, do not average it.
  Eigen::VectorXd input(static_cast<long>(at.size()));
  const Eigen::VectorXd channel_series = th.Series(channel);
  for (size_t k = 0; k < at.size(); ++k) {
    const auto it = std::lower_bound(th.time.begin(), th.time.end(), at[k] - 1e-9);
    // The last output time may fall a rounding short of at.back(): clamp.
    const long i = std::min<long>(it - th.time.begin(), channel_series.size() - 1);
    input[static_cast<long>(k)] = channel_series[i] - trim_value;
  }
  cols[0] = input;
  Eigen::VectorXd power = Eigen::VectorXd::Zero(static_cast<long>(th.time.size()));
  for (int k = 1; k <= kRotors; ++k) power += th.Series(Motor(k) + ".electrical_power");
  power = resample(power);
  std::ofstream f(path);
  f.precision(8);
  f << "time";
  for (const auto& n : names) f << ',' << (n == channel ? "d_" + n : n);
  f << ",electrical_power_total\ns";
  for (const auto& u : units) f << ',' << u;
  f << ",W\n";
  for (size_t i = 0; i < at.size(); ++i) {
    const long r = static_cast<long>(i);
    f << at[i];
    for (const auto& c : cols) f << ',' << c[r];
    f << ',' << power[r] << '\n';
  }
}

// The settling check of the file comment: the largest ratio |a_end| / (peak
// |a| + floor) over the six body accelerations a (u̇ … ṙ), each a revolution
// mean (period > 0) or the samples. The floor, 1e-6 m/s² or rad/s², keeps
// channels that an input does not excite (round-off only) from counting.
double SettlingRatio(const colibri::Aircraft& ac, const colibri::TimeHistory& th, double period,
                     const std::vector<double>& at) {
  constexpr double kFloor = 1e-6;
  double worst = 0.0;
  for (int j = 0; j < 6; ++j) {
    const Eigen::VectorXd raw = th.xdot.col(ac.StateIndex(kBody[j]));
    const Eigen::VectorXd a = period > 0.0 ? RevolutionMean(th.time, raw, period, at) : raw;
    const double peak = a.cwiseAbs().maxCoeff();
    worst = std::max(worst, std::abs(a[a.size() - 1]) / (peak + kFloor));
  }
  return worst;
}

void WriteEigenvalues(const std::vector<std::pair<std::string, const colibri::LinearModel*>>& ms,
                      const std::string& path) {
  std::ofstream f(path);
  f.precision(12);
  f << "model,re,im,frequency,damping,dominant_states\n";
  for (const auto& [name, m] : ms) {
    for (const auto& mode : m->modes) {
      f << name << ',' << mode.eigenvalue.real() << ',' << mode.eigenvalue.imag() << ','
        << mode.frequency << ',' << mode.damping << ',';
      for (size_t i = 0; i < mode.dominant_states.size(); ++i)
        f << (i ? " " : "") << mode.dominant_states[i];
      f << '\n';
    }
  }
}

// The modes slower than `fmax` rad/s (body and motor modes; the rotor modes
// of the individual-blade model are at the rotor frequencies, hundreds of
// rad/s), one line per conjugate pair, neutral ones left out.
void PrintModes(const char* title, const colibri::LinearModel& lm, double fmax) {
  std::printf("%s (%zu states); modes below %.0f rad/s:\n", title, lm.states.size(), fmax);
  for (const auto& m : lm.modes) {
    if (m.frequency < 1e-9 || m.frequency > fmax || m.eigenvalue.imag() < 0.0) continue;
    std::printf("  %10.5f %+10.5fi  freq %8.4f rad/s  damping %8.4f ", m.eigenvalue.real(),
                m.eigenvalue.imag(), m.frequency, m.damping);
    for (const auto& s : m.dominant_states) std::printf(" %s", s.c_str());
    std::printf("\n");
  }
}

// The rotor (blade) modes of the full model: the eigenvalues whose dominant
// state is a blade harmonic, with the rotor frequencies' copies folded onto
// the band |Im| <= Omega/2 by the harmonic shift (SPEC 6.3: a time-invariant
// model in harmonics carries each mode at λ + i n Ω).
void PrintRotorModes(const colibri::LinearModel& lm, double omega) {
  std::printf("rotor modes (dominant state a blade harmonic), Im folded into [-Omega/2, "
              "Omega/2], Omega = %.3f rad/s: distinct values\n", omega);
  std::vector<std::pair<double, double>> seen;
  for (const auto& m : lm.modes) {
    if (m.dominant_states.empty() || m.dominant_states[0].find(".beta_") == std::string::npos)
      continue;
    double im = std::remainder(m.eigenvalue.imag(), omega);
    const double re = m.eigenvalue.real();
    im = std::abs(im);
    bool dup = false;
    for (const auto& s : seen)
      if (std::abs(s.first - re) < 1e-3 * omega && std::abs(s.second - im) < 1e-3 * omega)
        dup = true;
    if (dup) continue;
    seen.emplace_back(re, im);
  }
  std::sort(seen.begin(), seen.end());
  for (const auto& s : seen)
    std::printf("  %10.3f +- %9.3fi  (+ n Omega i)\n", s.first, s.second);
}

// A CLI11 transform for a time given with an optional unit ("10s", "3000 ms",
// "10": seconds): the text becomes its value in seconds (colibri::ConvertToSi
// with the units of colibri/core/units.hpp), which must be > 0. CLI11
// reports a refusal as "OPTION: message" (exit status 2, main).
CLI::Validator TimeInSeconds(const std::string& option) {
  return CLI::Validator(
      [option](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        const double number = std::strtod(begin, &end);
        std::string unit(end == begin ? "" : end);
        unit.erase(0, unit.find_first_not_of(' '));
        unit.erase(unit.find_last_not_of(' ') + 1);
        const std::string units = colibri::AcceptedUnits(colibri::Dimension::kTime);
        double seconds = 0.0;
        if (end == begin || !std::isfinite(number))
          return "'" + text + "' is not a time (a number with an optional unit: " + units + ")";
        if (!colibri::ConvertToSi(number, unit, colibri::Dimension::kTime, &seconds))
          return "'" + text + "' has unit '" + unit + "'; accepted: " + units +
                 " (or none, for s)";
        if (!(seconds > 0.0)) return "must be > 0 s, got '" + text + "'";
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", seconds);
        text = buf;
        return "";
      },
      "", option);
}

struct Options {
  std::string out_dir, aircraft, disk;
  double duration = 10.0;
};

int Run(const Options& opt) {
  namespace fs = std::filesystem;
  fs::create_directories(opt.out_dir);
  std::printf("trv80_example: %s and %s, responses of %g s, results to %s\n",
              opt.aircraft.c_str(), opt.disk.c_str(), opt.duration, opt.out_dir.c_str());
  const auto path = [&](const std::string& f) { return (fs::path(opt.out_dir) / f).string(); };
  std::ofstream timings(path("timings.csv"));
  timings << "step,wall_seconds,note\n";

  const auto ac = colibri::LoadAircraft(opt.aircraft);
  const auto disk = colibri::LoadAircraft(opt.disk);
  // Hover trims. The guess: the description's initial point (rotor speeds at
  // their nominal 418 rad/s, blades unflapped, inputs zero); the mixer biases
  // sit near hover. The blade model: the periodic trim with the library's
  // defaults (4 harmonics per blade state, 24 azimuth samples per revolution).
  const colibri::TrimResult trim = colibri::Trim(*ac, colibri::TrimSpec{});
  PrintTrim("hover trim, individual-blade rotors", *ac, trim);
  colibri::WriteTrimJson(*ac, trim, path("trim.json"));
  timings << "trim," << trim.seconds << ",periodic harmonic balance, " << trim.iterations
          << " iterations\n";
  const colibri::TrimResult trim_disk = colibri::Trim(*disk, colibri::TrimSpec{});
  PrintTrim("hover trim, disk rotors", *disk, trim_disk);
  colibri::WriteTrimJson(*disk, trim_disk, path("trim_disk.json"));
  timings << "trim_disk," << trim_disk.seconds << "," << trim_disk.iterations << " iterations\n";

  const double omega = trim.op.x[ac->StateIndex("motor1.omega")];
  const double period = 2.0 * kPi / omega;  // one revolution at the trim speed

  struct Case {
    const char* name;
    const char* signal;
  };
  const Case cases[] = {{"lat", "lat:doublet:0.2:1:0.5"},
                        {"lon", "lon:doublet:0.2:1:0.5"},
                        {"ped", "ped:doublet:0.5:1:0.5"},
                        {"col", "col:step:0.2:1"}};
  std::vector<double> at;  // the files' times: 50 per second
  for (int k = 0; k <= static_cast<int>(std::lround(opt.duration * 50.0)); ++k)
    at.push_back(0.02 * k);
  colibri::SimulationOptions so;
  so.duration = opt.duration;
  for (int k = 1; k <= kRotors; ++k) {
    so.outputs.push_back(Motor(k) + ".current");
    so.outputs.push_back(Motor(k) + ".electrical_power");
  }
  bool settled = true;
  for (const Case& c : cases) {
    const colibri::InputSignal sig = colibri::InputSignal::Parse(c.signal);
    // Individual blades: 12 samples per revolution for the revolution means
    // (the IDA step is limited to 10 deg of azimuth anyway).
    colibri::SimulationOptions sb = so;
    sb.output_interval = period / 12.0;
    const colibri::TimeHistory th = colibri::Simulate(*ac, trim.op, {sig}, sb);
    colibri::SimulationOptions sd = so;
    sd.output_interval = 0.02;
    const colibri::TimeHistory thd = colibri::Simulate(*disk, trim_disk.op, {sig}, sd);
    const std::string file = std::string("response_") + c.name;
    WriteResponse(th, c.name, trim.op.u[ac->InputIndex(c.name)], period, at,
                  path(file + ".csv"));
    WriteResponse(thd, c.name, trim_disk.op.u[disk->InputIndex(c.name)], 0.0, at,
                  path(file + "_disk.csv"));
    timings << "simulate_" << c.name << ',' << th.stats.wall_seconds << ',' << opt.duration
            << " s simulated, " << th.stats.steps << " steps\n";
    timings << "simulate_" << c.name << "_disk," << thd.stats.wall_seconds << ','
            << opt.duration << " s simulated, " << thd.stats.steps << " steps\n";
    // Peaks of the revolution means and of the 2/rev ripple about them.
    const auto peak = [&](const char* s) {
      return RevolutionMean(th.time, th.Series(s), period, at).cwiseAbs().maxCoeff();
    };
    // The ripple: the largest |sample - revolution mean|, away from the
    // input's jumps (within two revolutions of one the mean of a kinked signal
    // differs from the signal without any ripple).
    const Eigen::VectorXd input = th.Series(c.name);
    std::vector<double> jumps;
    for (long k = 1; k < input.size(); ++k)
      if (input[k] != input[k - 1]) jumps.push_back(th.time[size_t(k)]);
    const auto ripple = [&](const char* s) {
      const Eigen::VectorXd raw = th.Series(s);
      const Eigen::VectorXd mean = RevolutionMean(th.time, raw, period, th.time);
      double worst = 0.0;
      for (long k = 0; k < raw.size(); ++k) {
        bool near_jump = false;
        for (double tj : jumps) near_jump |= std::abs(th.time[size_t(k)] - tj) < 2.0 * period;
        if (!near_jump) worst = std::max(worst, std::abs(raw[k] - mean[k]));
      }
      return worst;
    };
    const auto peak_d = [&](const char* s) { return thd.Series(s).cwiseAbs().maxCoeff(); };
    const Eigen::VectorXd om1 = RevolutionMean(th.time, th.Series("motor1.omega"), period, at);
    const double ratio = SettlingRatio(*ac, th, period, at);
    std::printf("%-22s blades: |p| %.4f |q| %.4f |r| %.4f rad/s, |phi| %.4f |theta| %.4f "
                "|psi| %.4f rad, |v| %.4f |w| %.4f m/s; rotor1 %.1f..%.1f rad/s; "
                "end/peak accel. %.2g; 2/rev ripple p %.2e q %.2e r %.2e rad/s w %.2e m/s "
                "(%ld steps, %.2f s)\n",
                c.signal, peak("body.p"), peak("body.q"), peak("body.r"), peak("body.phi"),
                peak("body.theta"), peak("body.psi"), peak("body.v"), peak("body.w"),
                om1.minCoeff(), om1.maxCoeff(), ratio, ripple("body.p"), ripple("body.q"),
                ripple("body.r"), ripple("body.w"), th.stats.steps, th.stats.wall_seconds);
    std::printf("%-22s disk:   |p| %.4f |q| %.4f |r| %.4f rad/s, |phi| %.4f |theta| %.4f "
                "|psi| %.4f rad, |v| %.4f |w| %.4f m/s (%ld steps, %.2f s)\n",
                "", peak_d("body.p"), peak_d("body.q"), peak_d("body.r"), peak_d("body.phi"),
                peak_d("body.theta"), peak_d("body.psi"), peak_d("body.v"), peak_d("body.w"),
                thd.stats.steps, thd.stats.wall_seconds);
    if (opt.duration >= 10.0 && !(ratio < 0.05)) {
      std::fprintf(stderr, "trv80_example: the %s response has not settled after %.0f s\n",
                   c.name, opt.duration);
      settled = false;
    }
  }

  // Linear models. The full model: every blade state as its harmonics
  // (4 per state, the trim's), and the azimuths (rows δψ̇ = δΩ: they appear
  // among the dominant states of the motor modes). Then the quasi-static
  // rotors and the disk model.
  colibri::LinearizeOptions lo;
  lo.outputs = {"body.climb_rate", "rotor1.thrust", "motor1.current"};
  auto t0 = std::chrono::steady_clock::now();
  const colibri::LinearModel lm_sas = colibri::Linearize(*ac, trim.op, lo);
  timings << "linearize," << Seconds(t0) << ",full model, " << lm_sas.states.size()
          << " states\n";
  lo.bare_airframe = true;
  const colibri::LinearModel lm_bare = colibri::Linearize(*ac, trim.op, lo);
  lo.quasi_static_rotors = true;
  t0 = std::chrono::steady_clock::now();
  const colibri::LinearModel qs_bare = colibri::Linearize(*ac, trim.op, lo);
  timings << "linearize_quasi_static," << Seconds(t0) << ",quasi-static rotors, "
          << qs_bare.states.size() << " states\n";
  lo.bare_airframe = false;
  const colibri::LinearModel qs_sas = colibri::Linearize(*ac, trim.op, lo);
  lo.quasi_static_rotors = false;
  const colibri::LinearModel disk_sas = colibri::Linearize(*disk, trim_disk.op, lo);
  lo.bare_airframe = true;
  const colibri::LinearModel disk_bare = colibri::Linearize(*disk, trim_disk.op, lo);
  PrintModes("full linear model, bare airframe", lm_bare, 100.0);
  PrintRotorModes(lm_bare, omega);
  PrintModes("full linear model, SAS on", lm_sas, 100.0);
  PrintModes("quasi-static rotors, bare airframe", qs_bare, 100.0);
  PrintModes("disk rotors, bare airframe", disk_bare, 100.0);
  PrintModes("disk rotors, SAS on", disk_sas, 100.0);
  colibri::WriteLinearModelMat(lm_sas, path("linear_model.mat"));
  colibri::WriteLinearModelMat(lm_bare, path("linear_model_bare.mat"));
  colibri::WriteLinearModelJson(*ac, qs_sas, path("linear_model_qs.json"));
  colibri::WriteLinearModelJson(*ac, qs_bare, path("linear_model_qs_bare.json"));
  colibri::WriteLinearModelJson(*disk, disk_sas, path("linear_model_disk.json"));
  colibri::WriteLinearModelJson(*disk, disk_bare, path("linear_model_disk_bare.json"));
  WriteEigenvalues({{"blades_bare", &lm_bare},
                    {"blades_sas", &lm_sas},
                    {"blades_qs_bare", &qs_bare},
                    {"blades_qs_sas", &qs_sas},
                    {"disk_bare", &disk_bare},
                    {"disk_sas", &disk_sas}},
                   path("eigenvalues.csv"));
  std::printf("results written to %s\n", opt.out_dir.c_str());
  return settled ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  opt.aircraft = std::string(TRV80_DIR) + "/trv80.urdf";
  opt.disk = std::string(TRV80_DIR) + "/trv80_disk.urdf";
  CLI::App app{"The TRV-80 example: hover trims, the responses to each pilot input and the hover\n"
               "linear models of the aircraft with individual-blade rotors and with disk rotors,\n"
               "written to OUT_DIR (examples/trv80/README.md describes the files).",
               "trv80_example"};
  app.add_option("OUT_DIR", opt.out_dir, "folder for the result files (created if missing)")
      ->required();
  app.add_option("--duration", opt.duration,
                 "length of each response: a time with an optional unit (10s, 3000ms; no unit: "
                 "seconds); default 10 s")
      ->transform(TimeInSeconds("--duration"))
      ->option_text("T[UNIT]");
  app.add_option("--aircraft", opt.aircraft,
                 "the aircraft with individual-blade rotors (default: trv80.urdf of this "
                 "example's source folder)")
      ->check(CLI::ExistingFile)
      ->option_text("FILE");
  app.add_option("--disk", opt.disk,
                 "the same aircraft with disk rotors (default: trv80_disk.urdf of this "
                 "example's source folder)")
      ->check(CLI::ExistingFile)
      ->option_text("FILE");
  app.footer("Exit status: 0 done, 1 a run-time error or a 10 s response that has not settled, "
             "2 a bad command line.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help: printed to stdout, status 0
  } catch (const CLI::ParseError& e) {
    (void)app.exit(e);  // CLI11's message on stderr
    return 2;
  }
  try {
    return Run(opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "trv80_example: %s\n", e.what());
    return 1;
  }
}
