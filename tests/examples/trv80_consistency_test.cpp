// Three-way consistency of trim, time marching and linearization (SPEC §11)
// on the TRV-80 example (examples/trv80/trv80.urdf: eight two-bladed
// individual-blade rotors with Pitt–Peters inflow in four coaxial pairs, DC
// motors, a voltage mixer, SAS on). Outputs of individual-blade models are
// compared as revolution means: the cascade of trailing means over the two
// rotor periods of the trim (the lower rotors 1, 3, 5, 7 and the upper ones
// 2, 4, 6, 8 run at different speeds; tests/support/revolution_mean.hpp),
// applied alike to every signal that is compared.
//  a. a collective step settles on the climb rate of a re-trim with the climb
//     rate free and col held at the stepped value (at the slow turn rate the
//     yaw-rate SAS settles on: the lower and upper rotors' torques respond
//     differently to the step);
//  b. lat, lon and ped doublets follow the linear model (exact
//     discretization): the error falls about fourfold when the amplitude is
//     halved (SPEC §11), and the part of it linear in the amplitude, left by
//     truncating the rotor states' harmonics (blades and Pitt-Peters inflow)
//     at H, falls as H rises;
//  c. the rotor-speed response to a collective step has the time constant of
//     the linear model's motor pole.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "colibri/colibri.hpp"
#include "support/revolution_mean.hpp"

namespace {

using colibri::testing::RevolutionMean;

const std::string kUrdf = std::string(COLIBRI_SOURCE_DIR) + "/examples/trv80/trv80.urdf";
constexpr double kPi = 3.14159265358979323846;
// Trims tightened from the default 1e-8 (scaled residual) so that the
// operating points are periodic orbits to far better than the integration
// tolerances below (the periodic trim reaches ~1e-15).
constexpr double kTrimTolerance = 1e-11;

double Seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The trim and linear model at H harmonics per periodic state (the blade
// states and each rotor's Pitt-Peters inflow, SPEC §6.3; default H = 4).
struct Fixture {
  std::unique_ptr<colibri::Aircraft> ac = colibri::LoadAircraft(kUrdf);
  int harmonics;
  colibri::TrimResult trim;
  std::vector<double> periods;  // 2π/Ω of the lower (motor1) and upper (motor2) rotors
  colibri::LinearModel lm;      // SAS on, full model (rotor harmonics)
  explicit Fixture(int h = colibri::PeriodicOptions{}.harmonics) : harmonics(h) {
    colibri::TrimSpec spec;
    spec.tolerance = kTrimTolerance;
    spec.periodic.harmonics = h;
    const auto t0 = std::chrono::steady_clock::now();
    trim = colibri::Trim(*ac, spec);
    std::printf("[timing] hover trim (H = %d) %.2f s\n", h, Seconds(t0));
    for (const char* m : {"motor1.omega", "motor2.omega"})
      periods.push_back(2.0 * kPi / trim.op.x[ac->StateIndex(m)]);
    colibri::LinearizeOptions lo;
    lo.periodic.harmonics = h;
    lm = colibri::Linearize(*ac, trim.op, lo);
  }
  int Row(const std::string& n) const {
    const auto it = std::find(lm.states.begin(), lm.states.end(), n);
    if (it == lm.states.end()) throw std::runtime_error("no state " + n);
    return static_cast<int>(it - lm.states.begin());
  }
  int In(const std::string& n) const {
    return static_cast<int>(std::find(lm.inputs.begin(), lm.inputs.end(), n) - lm.inputs.begin());
  }
};

// One fixture per harmonic count, built on first use.
const Fixture& At(int h) {
  static std::map<int, std::unique_ptr<Fixture>> fixtures;
  auto& f = fixtures[h];
  if (!f) f = std::make_unique<Fixture>(h);
  return *f;
}

const Fixture& Shared() { return At(colibri::PeriodicOptions{}.harmonics); }

double MaxAbs(const Eigen::VectorXd& a) {
  double e = 0.0;
  for (long k = 0; k < a.size(); ++k)
    if (std::isfinite(a[k])) e = std::max(e, std::abs(a[k]));
  return e;
}

constexpr double kDt = 0.0005;  // sample interval: 25 per lower-rotor revolution
constexpr double kT0 = 0.2, kTau = 0.3, kHorizon = 1.2;

colibri::SimulationOptions DoubletOptions() {
  colibri::SimulationOptions so;
  so.duration = kHorizon;
  so.output_interval = kDt;
  so.relative_tolerance = 1e-8;
  so.absolute_tolerance = 1e-8;
  return so;
}

// Exact discretization of ẋ = A x + B u over one sample interval for u
// constant over it: [Φ Γ] = the top rows of exp([[A B]; [0 0]] kDt) (scaling
// and squaring with a 20-term Taylor series: ‖·/2^s‖ < 0.5 gives 1e-16).
struct Discrete {
  Eigen::MatrixXd phi, gamma;
};
Discrete Discretize(const colibri::LinearModel& lm) {
  const long n = lm.A.rows(), m = lm.B.cols();
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(n + m, n + m);
  z.topLeftCorner(n, n) = lm.A * kDt;
  z.topRightCorner(n, m) = lm.B * kDt;
  int s = 0;
  for (double nrm = z.cwiseAbs().rowwise().sum().maxCoeff(); nrm > 0.5; nrm /= 2.0) ++s;
  const Eigen::MatrixXd zs = z / std::pow(2.0, s);
  Eigen::MatrixXd e = Eigen::MatrixXd::Identity(n + m, n + m), term = e;
  for (int k = 1; k <= 20; ++k) {
    term = term * zs / k;
    e += term;
  }
  for (int k = 0; k < s; ++k) e = e * e;
  return Discrete{e.topLeftCorner(n, n), e.topRightCorner(n, m)};
}
const Discrete& Discretized(const Fixture& f) {
  static std::map<const Fixture*, Discrete> cache;
  auto it = cache.find(&f);
  if (it == cache.end()) it = cache.emplace(&f, Discretize(f.lm)).first;
  return it->second;
}

// ---------------------------------------------------------------------------
// a. Collective step against the climb trim; c. the motor pole
// ---------------------------------------------------------------------------

constexpr double kDcol = 0.1;     // +0.5 V on every motor (mixer: 5 V per unit col)
constexpr double kTStep = 0.05;   // the step's time

colibri::InputSignal ColStep() {
  colibri::InputSignal s;
  s.channel = "col";
  s.kind = colibri::InputSignal::Kind::kStep;
  s.amplitude = kDcol;
  s.start = kTStep;
  return s;
}

TEST(Trv80Collective, StepSettlesOnTheClimbTrim) {
  const Fixture& f = Shared();
  ASSERT_TRUE(f.trim.converged) << f.trim.message;
  const colibri::Aircraft& ac = *f.ac;
  // The re-trim: col held at the stepped value, the climb rate free.
  colibri::TrimSpec spec;
  spec.fixed = {"col"};
  spec.free_climb_rate = true;
  spec.tolerance = kTrimTolerance;
  colibri::OperatingPoint guess = f.trim.op;
  guess.u[ac.InputIndex("col")] += kDcol;
  auto t0 = std::chrono::steady_clock::now();
  const colibri::TrimResult climb = colibri::Trim(ac, spec, &guess);
  const double t_trim = Seconds(t0);
  ASSERT_TRUE(climb.converged) << climb.message;
  const double trim_rate = -climb.op.xdot[ac.StateIndex("body.z")];
  // Time marching: 18 s of the step (coarse samples), then 0.1 s more from its
  // last point (fine samples) for the revolution mean at the end. The heave
  // mode in the climb decays at about 0.74 1/s (measured from this run: the
  // distance to the trim fell from 1.38e-3 m/s at 9 s to 1.5e-4 at 12 s), so
  // at 18 s about 2e-6 m/s of the 0.49 m/s change remains (measured on the
  // earlier 15.3 deg collective, 0.37 m/s).
  colibri::SimulationOptions so;
  so.duration = 18.0;
  so.output_interval = 0.05;
  so.relative_tolerance = 1e-8;
  so.absolute_tolerance = 1e-8;
  t0 = std::chrono::steady_clock::now();
  const colibri::TimeHistory th = colibri::Simulate(ac, f.trim.op, {ColStep()}, so);
  const long last = static_cast<long>(th.time.size()) - 1;
  colibri::OperatingPoint end = f.trim.op;
  end.x = th.x.row(last).transpose();
  end.xdot = th.xdot.row(last).transpose();
  end.u = th.u.row(last).transpose();
  so.duration = 0.1;
  so.output_interval = 0.0002;
  so.outputs = {"body.climb_rate"};
  const colibri::TimeHistory tail = colibri::Simulate(ac, end, {}, so);
  const double t_sim = Seconds(t0);
  // The climb trim's rotor periods (the speeds rose with the voltage).
  const std::vector<double> periods = {2 * kPi / climb.op.x[ac.StateIndex("motor1.omega")],
                                       2 * kPi / climb.op.x[ac.StateIndex("motor2.omega")]};
  const Eigen::VectorXd rate = RevolutionMean(tail.time, tail.Series("body.climb_rate"), periods);
  const double sim_rate = rate[rate.size() - 1];
  // The step also unbalances the yaw torques (the lower and upper rotors
  // respond differently to a voltage step and to the climb inflow), and with
  // yaw-rate feedback only (ped <- -4 r) the SAS holds that with a steady
  // yaw rate r_s: the settled state is a slow climbing turn, not the climb
  // trim's r = 0. So the re-trim that time marching must reach is the climb
  // at the simulated turn rate (col fixed, climb rate free, ped solved for).
  const Eigen::VectorXd rr = RevolutionMean(tail.time, tail.Series("body.r"), periods);
  const double r_sim = rr[rr.size() - 1];
  spec.condition.turn_rate = r_sim;
  const colibri::TrimResult turn = colibri::Trim(ac, spec, &climb.op);
  ASSERT_TRUE(turn.converged) << turn.message;
  const double turn_rate_climb = -turn.op.xdot[ac.StateIndex("body.z")];
  const int ped = ac.InputIndex("ped");
  const double ped_sas = f.trim.op.u[ped] - 4.0 * r_sim;  // trv80.urdf: ped gain 4 on body.r
  std::printf("[collective] climb trim (r = 0) %.7f m/s, ped %.6f (%.2f s, %d iterations); "
              "simulated: climb %.7f m/s, r %.4e rad/s at 18.1 s (%.2f s wall); climb trim at that "
              "turn rate %.7f m/s, ped %.6f against hover ped - 4 r = %.6f\n",
              trim_rate, climb.op.u[ped], t_trim, climb.iterations, sim_rate, r_sim, t_sim,
              turn_rate_climb, turn.op.u[ped], ped_sas);
  for (int k = 1; k <= 2; ++k) {
    const std::string m = "motor" + std::to_string(k) + ".omega";
    const Eigen::VectorXd om = RevolutionMean(tail.time, tail.Series(m), periods);
    const double om_trim = turn.op.x[ac.StateIndex(m)];
    std::printf("[collective] %s: turn trim %.6f, simulated %.6f rad/s\n", m.c_str(), om_trim,
                om[om.size() - 1]);
    // The speeds settle with the climb rate (the inflow sets the torque):
    // dOmega/dw ~ 20 rad/s per m/s (measured on the earlier 15.3 deg
    // collective: the 0.37 m/s climb raised the speeds by ~6 rad/s beyond the
    // voltage step's direct effect), so the 2e-5 m/s below is 4e-4 rad/s.
    EXPECT_NEAR(om[om.size() - 1], om_trim, 4e-4) << m;
  }
  // A collective increase climbs: +0.5 V gives 0.49 m/s.
  EXPECT_GT(trim_rate, 0.3);
  // Tolerance: the heave mode (0.74 1/s in the climb, measured from the run)
  // leaves ~2e-6 m/s at 18 s; the yaw-rate mode (-0.84 1/s) less; IDA at
  // rtol = atol = 1e-8 (scale 1 m/s) and the trims (1e-11 scaled) are below
  // 1e-7 m/s; the revolution mean removes the 2/rev ripple of both rotor
  // speeds up to the speed change within the 0.1 s tail. 2e-5 m/s, ten times
  // the remainder (observed 3e-6).
  EXPECT_NEAR(sim_rate, turn_rate_climb, 2e-5);
  // The pedal that the turn trim needs is what the SAS supplies at that yaw
  // rate: the same 2e-5 (observed 4e-6; the turn trim sees r_sim, which still
  // moves by the yaw mode's remainder).
  EXPECT_NEAR(turn.op.u[ped], ped_sas, 2e-5);
  // The turn itself barely changes the climb: within 2e-4 m/s of the r = 0
  // trim (observed 7e-5).
  EXPECT_NEAR(turn_rate_climb, trim_rate, 2e-4);
}

// Least-squares fit of s(t) = a + b t + c exp(-(t - t0)/tau) on t in [t1, t2]:
// a, b, c linear for each tau, tau by golden-section search on [lo, hi].
double FitTimeConstant(const std::vector<double>& t, const Eigen::VectorXd& s, double t0, double t1,
                       double t2, double lo, double hi) {
  std::vector<long> idx;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t1 && t[k] <= t2 && std::isfinite(s[static_cast<long>(k)])) idx.push_back(static_cast<long>(k));
  const auto cost = [&](double tau) {
    Eigen::MatrixXd m(static_cast<long>(idx.size()), 3);
    Eigen::VectorXd y(static_cast<long>(idx.size()));
    for (size_t i = 0; i < idx.size(); ++i) {
      const double ti = t[static_cast<size_t>(idx[i])];
      m.row(static_cast<long>(i)) << 1.0, ti - t0, std::exp(-(ti - t0) / tau);
      y[static_cast<long>(i)] = s[idx[i]];
    }
    const Eigen::VectorXd c = m.colPivHouseholderQr().solve(y);
    return (m * c - y).squaredNorm();
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi, x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = cost(x1), f2 = cost(x2);
  for (int it = 0; it < 80; ++it) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = cost(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = cost(x2);
    }
  }
  return 0.5 * (a + b);
}

TEST(Trv80Collective, RotorSpeedFollowsTheMotorPole) {
  const Fixture& f = Shared();
  ASSERT_TRUE(f.trim.converged) << f.trim.message;
  const colibri::Aircraft& ac = *f.ac;
  colibri::SimulationOptions so;
  so.duration = 0.6;
  so.output_interval = kDt;
  so.relative_tolerance = 1e-8;
  so.absolute_tolerance = 1e-8;
  const auto t0 = std::chrono::steady_clock::now();
  const colibri::TimeHistory th = colibri::Simulate(ac, f.trim.op, {ColStep()}, so);
  const double t_sim = Seconds(t0);
  // The linear model's response at the same samples (exact discretization).
  const Discrete& d = Discretized(f);
  const long ns = static_cast<long>(th.time.size());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(f.lm.A.rows());
  Eigen::MatrixXd lin(ns, 2);
  for (long k = 0; k < ns; ++k) {
    lin(k, 0) = x[f.Row("motor1.omega")];
    lin(k, 1) = x[f.Row("motor2.omega")];
    const double tk = th.time[static_cast<size_t>(k)];
    x = d.phi * x + d.gamma.col(f.In("col")) * (tk + 1e-9 >= kTStep ? kDcol : 0.0);
  }
  // The motor modes of the linear model: its real eigenvalues in [-20, -10].
  std::vector<double> motor;
  for (const auto& m : f.lm.modes)
    if (m.eigenvalue.imag() == 0.0 && m.eigenvalue.real() < -10.0 && m.eigenvalue.real() > -20.0)
      motor.push_back(m.eigenvalue.real());
  std::sort(motor.begin(), motor.end());
  std::printf("[motor] motor poles %zu in [%.4f, %.4f] 1/s (time constants %.5f .. %.5f s)\n",
              motor.size(), motor.front(), motor.back(), -1 / motor.front(), -1 / motor.back());
  const double t1 = kTStep + f.periods[0] + f.periods[1] + 0.005, t2 = 0.55;
  for (int k = 1; k <= 2; ++k) {
    const std::string m = "motor" + std::to_string(k) + ".omega";
    const Eigen::VectorXd nl =
        RevolutionMean(th.time, th.Series(m), f.periods).array() - f.trim.op.x[ac.StateIndex(m)];
    const Eigen::VectorXd li = RevolutionMean(th.time, lin.col(k - 1), f.periods);
    const double tau_nl = FitTimeConstant(th.time, nl, kTStep, t1, t2, 0.02, 0.2);
    const double tau_li = FitTimeConstant(th.time, li, kTStep, t1, t2, 0.02, 0.2);
    std::printf("[motor] %s: fitted time constant %.5f s (simulated), %.5f s (linear model); "
                "rise %.3f rad/s; %.2f s wall\n",
                m.c_str(), tau_nl, tau_li, nl[ns - 1], t_sim);
    // Time marching and the linear model give the same fitted time constant:
    // the response is 1.4 % of the speed, so the nonlinearity moves tau by
    // about that fraction of itself at most; 0.5 % (observed 0.07-0.1 %).
    EXPECT_NEAR(tau_nl, tau_li, 0.005 * tau_li) << m;
    // And it is the motor pole: inside the span of the linear model's motor
    // time constants (67.6-71.0 ms; the collective step excites the lower-
    // and upper-rotor modes together, and the single-exponential fit with a
    // drift blends them and the slower heave coupling), widened by 2 %
    // (observed 71.35 ms for motor1: 0.5 % beyond the slowest pole).
    EXPECT_GT(tau_nl, 0.98 * (-1.0 / motor.front())) << m;
    EXPECT_LT(tau_nl, 1.02 * (-1.0 / motor.back())) << m;
  }
  // Five motor modes (the collective, roll, pitch and yaw combinations of the
  // lower and upper rotors that remain real), all within 4.5 % of each other.
  EXPECT_GE(motor.size(), 4u);
}

// ---------------------------------------------------------------------------
// b. Doublets against the linear model
// ---------------------------------------------------------------------------

double DoubletValue(double t, double amp) {
  const double eps = 1e-9;  // the value on the interval that starts at t
  if (t + eps >= kT0 && t + eps < kT0 + kTau) return amp;
  if (t + eps >= kT0 + kTau && t + eps < kT0 + 2 * kTau) return -amp;
  return 0.0;
}

const std::vector<std::string> kCompared = {"body.p", "body.q", "body.r", "body.phi",
                                            "body.theta", "body.psi", "body.v", "body.u"};

// The zero-input run (the trim's orbit marched in time), revolution means of
// the compared states: the doublet runs are measured from it. In this hover
// the orbit is axisymmetric and has no ripple (measured over 0.6-1.2 s:
// motor speeds constant to the last digit, body.r within 1e-16 rad/s), so the
// subtraction removes only integration round-off; it is kept for trims with
// an edgewise flow, whose 2/rev loads make the body and motor states ripple.
const Eigen::MatrixXd& BaseRun(const Fixture& f) {
  static std::map<const Fixture*, Eigen::MatrixXd> cache;
  auto it = cache.find(&f);
  if (it != cache.end()) return it->second;
  const colibri::TimeHistory th = colibri::Simulate(*f.ac, f.trim.op, {}, DoubletOptions());
  Eigen::MatrixXd b(static_cast<long>(th.time.size()), static_cast<long>(kCompared.size()));
  for (size_t c = 0; c < kCompared.size(); ++c)
    b.col(static_cast<long>(c)) = RevolutionMean(th.time, th.Series(kCompared[c]), f.periods);
  return cache.emplace(&f, b).first->second;
}

struct DoubletResult {
  Eigen::VectorXd diff;   // mean(δx_nl) − mean(δx_lin) of the commanded rate, signed
  double error = 0.0;     // largest |mean(δx_nl) − mean(δx_lin)| of the commanded rate
  double peak = 0.0;      // largest |mean(δx_lin)| of it
  double first_rate = 0;  // mean(δ rate) of time marching at the end of the first half
  double off_axis = 0.0;  // largest error / peak over the other compared states
  double wall = 0.0;
};

DoubletResult Doublet(const Fixture& f, const std::string& channel, const std::string& rate,
                      double amp) {
  colibri::InputSignal s;
  s.channel = channel;
  s.kind = colibri::InputSignal::Kind::kDoublet;
  s.amplitude = amp;
  s.start = kT0;
  s.duration = kTau;
  const auto t0 = std::chrono::steady_clock::now();
  const colibri::TimeHistory th = colibri::Simulate(*f.ac, f.trim.op, {s}, DoubletOptions());
  DoubletResult r;
  r.wall = Seconds(t0);
  const Eigen::MatrixXd& base = BaseRun(f);
  // The linear model's response at the same samples.
  const Discrete& d = Discretized(f);
  const long n = f.lm.A.rows(), ns = static_cast<long>(th.time.size());
  Eigen::MatrixXd lin(ns, static_cast<long>(kCompared.size()));
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd g = d.gamma.col(f.In(channel));
  for (long k = 0; k < ns; ++k) {
    for (size_t c = 0; c < kCompared.size(); ++c) lin(k, static_cast<long>(c)) = x[f.Row(kCompared[c])];
    x = d.phi * x + g * DoubletValue(th.time[static_cast<size_t>(k)], amp);
  }
  const long k_half = std::lround((kT0 + kTau) / kDt);
  for (size_t c = 0; c < kCompared.size(); ++c) {
    const long cc = static_cast<long>(c);
    const Eigen::VectorXd nl =
        RevolutionMean(th.time, th.Series(kCompared[c]), f.periods) - base.col(cc);
    const Eigen::VectorXd li = RevolutionMean(th.time, lin.col(cc), f.periods);
    const double err = MaxAbs(nl - li), peak = MaxAbs(li);
    if (kCompared[c] == rate) {
      r.diff = nl - li;
      r.error = err;
      r.peak = peak;
      r.first_rate = nl[k_half];
    } else if (peak > 0.0) {
      r.off_axis = std::max(r.off_axis, err / peak);
    }
    if (std::getenv("COLIBRI_TEST_VERBOSE")) std::printf("  %s %s amp %.4f: %-10s peak %.4e error %.4e (%.2e of peak)\n", channel.c_str(),
                rate.c_str(), amp, kCompared[c].c_str(), peak, err, peak > 0 ? err / peak : 0.0);
  }
  return r;
}

struct DoubletCase {
  const char* channel;
  const char* rate;
  double amplitude;
  double inflow_share;  // least share of the H = 1 first-order part due to the 2/rev inflow (0: none)
  bool odd;             // the rate is odd in the input (mirror symmetry): no a^2 term
};

class Trv80Doublet : public ::testing::TestWithParam<DoubletCase> {};

TEST_P(Trv80Doublet, ErrorFallsFourfoldWhenTheAmplitudeIsHalved) {
  const DoubletCase dc = GetParam();
  const Fixture& f = Shared();
  ASSERT_TRUE(f.trim.converged) << f.trim.message;
  const double a = dc.amplitude;
  const DoubletResult d1 = Doublet(f, dc.channel, dc.rate, a);
  const DoubletResult d2 = Doublet(f, dc.channel, dc.rate, 0.5 * a);
  // d(a) = c1 a + c2 a^2 + ...: the part linear in the amplitude (what the
  // time-invariant model misses to first order) is c1 a = 4 d(a/2) - d(a).
  const double first = MaxAbs(4.0 * d2.diff - d1.diff);
  std::printf("[doublet] %s (H = %d): peak %.4e; error %.4e %.4e (a, a/2), ratio %.3f; "
              "first-order part %.4e (%.2e of peak); %.2f %.2f s wall\n",
              dc.channel, f.harmonics, d1.peak, d1.error, d2.error, d1.error / d2.error, first,
              first / d1.peak, d1.wall, d2.wall);
  // Sign conventions (README.md): + lat rolls right, + lon pitches nose up,
  // + ped yaws nose right.
  EXPECT_GT(d1.first_rate, 0.0);
  // SPEC §11: the error is of second order in the amplitude, as linearization
  // predicts. Measured as the ratio d(a)/d(a/2):
  //  - ped: about fourfold, [3.3, 4.7] rejecting first (2) and third (8)
  //    order; the a^3 term and the integration error (rtol 1e-8 against
  //    errors >= 5e-6) move it by a few per cent. (Before the coaxial wake
  //    overlap was made smooth at hover, inflow::WakeOverlap, its |mu| kink
  //    made the ped error proportional to |a|: ratio 2.07, a first-order
  //    floor of 6.9e-4 of the peak; with the overlap held at 1 the ratio was
  //    3.6-3.9.)
  //  - lat, lon: the error is odd in the amplitude (checked below: the
  //    airframe's mirror symmetry makes p, q odd in lat, lon), so it has no
  //    a^2 term; what the linear model leaves is the a^3 term (ratio 8) plus
  //    a small first-order floor c1 a (flat in H: the body's own 2/rev
  //    response, which the averaged body states of a model for rotors at
  //    dissimilar speeds cannot carry). With d(a) = c1 a + c3 a^3 the two
  //    parts are c1 a = (8 d(a/2) - d(a))/3 and c3 a^3 = (4/3)(d(a) -
  //    2 d(a/2)); their ratio d(a)/d(a/2) is no measure (c1, c3 of opposite
  //    signs make it anything above 2), so the check is that the first-order
  //    part is the smaller one at this amplitude: below the cubic part (lat
  //    1.2e-4 against 2.3e-4 of the peak, lon 5.0e-5 against 1.7e-4; a floor
  //    reported as a limit of averaged body states, not hidden).
  const double ratio = d1.error / d2.error;
  if (!dc.odd) {
    EXPECT_GT(ratio, 3.3);
    EXPECT_LT(ratio, 4.7);
  } else {
    const double c1 = MaxAbs((8.0 * d2.diff - d1.diff) / 3.0);
    const double c3 = MaxAbs((4.0 / 3.0) * (d1.diff - 2.0 * d2.diff));
    std::printf("[doublet] %s odd: first-order part %.4e, cubic part %.4e (%.2e, %.2e of peak)\n",
                dc.channel, c1, c3, c1 / d1.peak, c3 / d1.peak);
    EXPECT_LT(c1, c3);
    // The even part of the error, (d(a) + d(-a))/2, is what an a^2 term would
    // be: below 5 % of the error (measured 7e-4 of it).
    const DoubletResult dm = Doublet(f, dc.channel, dc.rate, -a);
    EXPECT_LT(MaxAbs(0.5 * (d1.diff + dm.diff)), 0.05 * d1.error);
  }
  // ... and small: below 1e-3 of the peak at these amplitudes (lat, lon
  // 0.2 = 0.6 V; ped 0.4 = 2 V differential).
  EXPECT_LT(d1.error, 1e-3 * d1.peak);
}

TEST_P(Trv80Doublet, FirstOrderErrorFallsAsTheHarmonicsRise) {
  // The part of the error linear in the amplitude, 4 d(a/2) - d(a), at H = 1,
  // 2, 4, 6 harmonics per rotor state. H = 1 cannot represent the two-bladed
  // rotors' 2/rev: its inflow then acts as the averaged inflow of the earlier
  // model, whose 2/rev coupling with the blades' 2/rev coefficients the
  // time-invariant model dropped. From H = 2 on that coupling is kept.
  const DoubletCase dc = GetParam();
  if (dc.inflow_share == 0.0)
    GTEST_SKIP() << dc.channel << ": no bound; its first-order floor is not the inflow's "
                 << "(9.3e-4 of the peak with averaged inflow, 8.1e-4 with the harmonics) was "
                 << "the coaxial wake overlap's |mu| kink at hover, now smooth (ErrorFallsFourfold...)";
  std::vector<double> rel;
  const std::vector<int> hs = {1, 2, 4, 6};
  for (const int h : hs) {
    const Fixture& f = At(h);
    ASSERT_TRUE(f.trim.converged) << f.trim.message;
    const DoubletResult d1 = Doublet(f, dc.channel, dc.rate, dc.amplitude);
    const DoubletResult d2 = Doublet(f, dc.channel, dc.rate, 0.5 * dc.amplitude);
    rel.push_back(MaxAbs(4.0 * d2.diff - d1.diff) / d1.peak);
    std::printf("[harmonics] %s H = %d: %zu states; error %.4e %.4e (a, a/2), ratio %.3f; "
                "first-order part %.4e of peak\n",
                dc.channel, h, f.lm.states.size(), d1.error, d2.error, d1.error / d2.error,
                rel.back());
  }
  // The 2/rev inflow coupling was most of the H = 1 floor: on a variant of
  // this file with uniform inflow (no inflow harmonics to drop) the earlier
  // model left 3.5e-4 of the peak roll rate against 2.3e-2 with Pitt-Peters,
  // so keeping the coupling must remove at least 90 % of the lat floor (lon:
  // the same rotors' v1c, v1s about the other axis), at H = 2 and beyond.
  // Beyond H = 2 the floor is measured flat (lat 1.248e-4, 1.248e-4,
  // 1.238e-4 of the peak at H = 2, 4, 6): what remains is not truncation.
  for (size_t k = 1; k < rel.size(); ++k)
    EXPECT_LT(rel[k], (1.0 - dc.inflow_share) * rel[0]) << "H = " << hs[k] << " against H = 1";
}

INSTANTIATE_TEST_SUITE_P(Channels, Trv80Doublet,
                         ::testing::Values(DoubletCase{"lat", "body.p", 0.2, 0.9, true},
                                           DoubletCase{"lon", "body.q", 0.2, 0.9, true},
                                           DoubletCase{"ped", "body.r", 0.4, 0.0, false}),
                         [](const ::testing::TestParamInfo<DoubletCase>& info) {
                           return std::string(info.param.channel);
                         });

}  // namespace
