// Three-way consistency of trim, time marching and linearization (SPEC §11)
// on the example quadrotor (examples/host_app/quadrotor.hpp):
//  a. a collective step settles on the steady climb that a re-trim with the
//     collective held predicts, and the trims agree with the linear model to
//     first order;
//  b. small lateral, longitudinal and pedal doublets follow the linear model,
//     with an error that is second order in the amplitude.
// (That Linearize() agrees with a finite-difference linearization of the same
// residual is verified in linearize_test.cpp.)

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "colibri/colibri.hpp"
#include "quadrotor.hpp"

namespace {

using colibri::Aircraft;
using colibri::OperatingPoint;

// The trim tolerance (scaled residual) is tightened from 1e-8 to 1e-12 so that
// the operating points are equilibria to far better than the integration
// tolerances below; Ceres reaches ~1e-16.
constexpr double kTrimTolerance = 1e-12;

colibri::TrimResult HoverTrim(const Aircraft& ac) {
  colibri::TrimSpec spec;
  spec.tolerance = kTrimTolerance;
  return colibri::Trim(ac, spec);
}

// The climb that a given collective produces: col held at its guess value,
// the vertical-position row dropped so that the climb rate is an outcome.
colibri::TrimResult ClimbTrim(const Aircraft& ac, const OperatingPoint& hover, double dcol) {
  colibri::TrimSpec spec;
  spec.fixed = {"col"};
  spec.free_climb_rate = true;
  spec.tolerance = kTrimTolerance;
  OperatingPoint guess = hover;
  guess.u[ac.InputIndex("col")] += dcol;
  return colibri::Trim(ac, spec, &guess);
}

// ---------------------------------------------------------------------------
// a. Collective step
// ---------------------------------------------------------------------------

// The quadrotor with the SAS on (it holds the attitude against rounding-level
// disturbances over a long run; the SAS terms are zero along a vertical climb,
// so they do not change the steady state) and a fixed density: with ISA the
// climb slowly changes ρ and the altitude–density mode (≈ −1.6e-3 1/s) never
// lets the climb rate settle.
std::unique_ptr<Aircraft> FixedDensityQuadrotor() {
  auto ac = quadrotor::Build();
  // Blocks read the environment at every evaluation (EvalContext::env).
  ac->environment().fixed_density = 1.225;
  return ac;
}

TEST(ConsistencyCollective, StepSettlesOnTheClimbTrim) {
  auto ac = FixedDensityQuadrotor();
  const colibri::TrimResult hover = HoverTrim(*ac);
  const double dcol = 0.02;  // +2 rad/s on every rotor (100 rad/s per unit)
  const colibri::TrimResult climb = ClimbTrim(*ac, hover.op, dcol);
  const int iz = ac->StateIndex("body.z");
  const double climb_rate = -climb.op.xdot[iz];
  // A collective increase climbs (about 0.1 m/s for this step).
  EXPECT_GT(climb_rate, 0.05);

  colibri::InputSignal step;
  step.channel = "col";
  step.kind = colibri::InputSignal::Kind::kStep;
  step.amplitude = dcol;
  step.start = 0.0;
  colibri::SimulationOptions so;
  // Heave pole ≈ −0.59 1/s in hover and −0.60 1/s in the climb (A(w, w) of
  // Linearize at the two trims): 40 s is 24 time constants, leaving
  // e^−24 ≈ 4e-11 of the 0.1 m/s change, i.e. ~4e-12 m/s.
  so.duration = 40.0;
  so.output_interval = 0.5;
  so.relative_tolerance = 1e-10;
  so.absolute_tolerance = 1e-10;
  so.outputs = {"body.climb_rate"};
  const colibri::TimeHistory th = colibri::Simulate(*ac, hover.op, {step}, so);
  const long last = static_cast<long>(th.time.size()) - 1;
  ASSERT_NEAR(th.time[static_cast<size_t>(last)], so.duration, 1e-9);
  const double sim_rate = th.Series("body.climb_rate")[last];
  const double sim_rate_xdot = -th.xdot(last, iz);
  // Tolerance: IDA's local error test at rtol = atol = 1e-10 (w ~ 0.1 m/s,
  // scale 1 m/s) allows ~1e-10 m/s per step, and the global error of a
  // contracting response stays of that order; the unsettled remainder is
  // ~4e-12 m/s; the trims are exact to ~1e-16 (scaled residual). 1e-9 m/s,
  // ten local tolerances (observed 1e-11 m/s).
  EXPECT_NEAR(sim_rate, climb_rate, 1e-9);
  EXPECT_NEAR(sim_rate_xdot, climb_rate, 1e-9);
  for (int k = 1; k <= 4; ++k) {
    const std::string r = "rotor" + std::to_string(k);
    const double om_sim = th.Series(r + ".omega")[last];
    const double om_trim = climb.op.x[ac->StateIndex(r + ".omega")];
    // The speeds are algebraic mixer outputs of col (and of the SAS terms,
    // zero in a vertical climb): equal to rounding (~1e-13 of 627 rad/s;
    // observed identical), and 100 rad/s per unit col above the hover.
    EXPECT_NEAR(om_sim, om_trim, 1e-9 * om_trim);
    EXPECT_NEAR(om_trim,
                hover.op.x[ac->StateIndex(r + ".omega")] + quadrotor::kCollectivePerUnit * dcol,
                1e-9 * om_trim);
    // The inflow settles too: |dλ_i/dw| < 1/(ΩR) (|dλ_i/dλ_c| < 1 from the
    // momentum row), so the 1e-9 m/s allowed on w gives 1e-9/(ΩR) on λ_i.
    const double li_sim = th.Series(r + ".lambda_i")[last];
    const double li_trim = climb.op.x[ac->StateIndex(r + ".lambda_i")];
    const double radius =
        dynamic_cast<const colibri::DiskRotor&>(*ac->FindBlock(r)).config().radius;
    EXPECT_NEAR(li_sim, li_trim, 1e-9 / (om_trim * radius));
    // And each rotor carries a quarter of the weight plus the fuselage drag
    // ½ρ f_z s |w| (s = √(w² + 1e-12), rigid_body_impl.hpp), which acts
    // downward in a climb: 1.35e-4 N in all at 0.105 m/s. Steady and vertical,
    // so exact up to m ẇ/4 ~ 1e-12 N of unsettled remainder: 1e-9 N.
    const quadrotor::Options o;  // the defaults Build() used
    const colibri::Environment& env = ac->environment();
    const double wc = climb.op.x[ac->StateIndex("body.w")];
    const double drag =
        0.5 * env.fixed_density * o.drag_area[2] * std::sqrt(wc * wc + 1e-12) * std::abs(wc);
    EXPECT_NEAR(th.Series(r + ".thrust")[last], 0.25 * (o.mass * env.gravity + drag), 1e-9);
  }
}

// The trims against the linear model: with ρ fixed the heave row decouples in
// hover from everything but the rotors' speed loops (ẇ = Z_w w + Σ Z_Ωk ΔΩ_k,
// τ Ω̇_k = −ΔΩ_k + K_col δcol; w enters nothing but ż), so the linear steady
// climb solves that subsystem with ẋ = 0: x_s = −A_s⁻¹ B_s δcol. The re-trim
// is the exact steady state; their difference is second order in δcol, so
// halving δcol must cut it about fourfold.
TEST(ConsistencyCollective, ClimbTrimsAgreeWithTheLinearModelToFirstOrder) {
  auto ac = FixedDensityQuadrotor();
  const colibri::TrimResult hover = HoverTrim(*ac);
  const colibri::LinearModel lm = colibri::Linearize(*ac, hover.op);
  const auto w = std::find(lm.states.begin(), lm.states.end(), "body.w") - lm.states.begin();
  const auto c = std::find(lm.inputs.begin(), lm.inputs.end(), "col") - lm.inputs.begin();
  std::vector<long> sub = {w};
  for (int k = 1; k <= 4; ++k)
    sub.push_back(std::find(lm.states.begin(), lm.states.end(),
                            "rotor" + std::to_string(k) + ".speed") - lm.states.begin());
  Eigen::MatrixXd a_s(5, 5);
  Eigen::VectorXd b_s(5);
  for (int i = 0; i < 5; ++i) {
    ASSERT_LT(sub[i], static_cast<long>(lm.states.size()));
    b_s[i] = lm.B(sub[i], c);
    for (int j = 0; j < 5; ++j) a_s(i, j) = lm.A(sub[i], sub[j]);
  }
  const double gain = (a_s.lu().solve(b_s))[0];  // −Δw per unit col: climb rate
  const int iz = ac->StateIndex("body.z");
  double err[2];
  const double dcol[2] = {0.04, 0.02};
  for (int k = 0; k < 2; ++k) {
    const double trim_rate = -ClimbTrim(*ac, hover.op, dcol[k]).op.xdot[iz];
    const double lin_rate = gain * dcol[k];
    err[k] = trim_rate - lin_rate;
    // First order: the relative error is about the relative change of the
    // inflow, Δw/(2 v_i) ≈ 0.2/(2 × 5.4) ≈ 2 % at δcol = 0.04 (observed
    // 1.45 %). Allowed 5 %.
    EXPECT_LT(std::abs(err[k]), 0.05 * std::abs(lin_rate));
  }
  // e(δ) = c₂δ² + c₃δ³: e(2δ)/e(δ) = 4 (1 + 2c₃δ/c₂)/(1 + c₃δ/c₂). With the
  // third-order term ~ the relative error above (~1 %) the ratio is 4 ± 0.1;
  // [3.3, 4.7] rejects first-order (2) and third-order (8) behaviour.
  const double ratio = err[0] / err[1];
  EXPECT_GT(ratio, 3.3);
  EXPECT_LT(ratio, 4.7);
}

// ---------------------------------------------------------------------------
// b. Doublets against the linear model
// ---------------------------------------------------------------------------

// Response of ẋ = A x + B u(t) from x = 0 to a doublet on input `input`
// (+amp on [t0, t0 + tau), −amp on [t0 + tau, t0 + 2 tau)), sampled at the
// simulation's sample times. Classical RK4 with a step that divides every
// breakpoint, so u is constant within each step: the local error is
// (|λ|h)⁵/120 relative with |λ|max ≈ 5.4 1/s and h = 1e-3 s, i.e. ~4e-14 per
// step and < 1e-10 over the run — far below the nonlinearity being measured.
Eigen::MatrixXd LinearDoublet(const colibri::LinearModel& lm, int input, double amp, double t0,
                              double tau, const std::vector<double>& times) {
  const double h = 1e-3;
  const long nd = lm.A.rows();
  Eigen::MatrixXd out(static_cast<long>(times.size()), nd);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(nd);
  auto u_at = [&](double t) {
    // Value on the step that starts at t (the step never straddles a jump).
    const double eps = 1e-9;
    if (t + eps >= t0 && t + eps < t0 + tau) return amp;
    if (t + eps >= t0 + tau && t + eps < t0 + 2 * tau) return -amp;
    return 0.0;
  };
  double t = 0.0;
  size_t k = 0;
  while (k < times.size()) {
    while (k < times.size() && std::abs(times[k] - t) < 1e-9) out.row(static_cast<long>(k++)) = x;
    if (k >= times.size()) break;
    const Eigen::VectorXd bu = lm.B.col(input) * u_at(t);
    const Eigen::VectorXd k1 = lm.A * x + bu;
    const Eigen::VectorXd k2 = lm.A * (x + 0.5 * h * k1) + bu;
    const Eigen::VectorXd k3 = lm.A * (x + 0.5 * h * k2) + bu;
    const Eigen::VectorXd k4 = lm.A * (x + h * k3) + bu;
    x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    t = std::round((t + h) / h) * h;
  }
  return out;
}

struct DoubletError {
  double error;       // max over samples and states of |δx_nl − δx_lin| / scale
  double response;    // max over samples and states of |δx_lin| / scale
  double first_rate;  // δ(rate) of time marching at the end of the first half
};

DoubletError CompareDoublet(const Aircraft& ac, const OperatingPoint& trim,
                            const colibri::LinearModel& lm, const std::string& channel,
                            double amp, const std::string& rate) {
  const double t0 = 0.2, tau = 0.3;
  colibri::InputSignal s;
  s.channel = channel;
  s.kind = colibri::InputSignal::Kind::kDoublet;
  s.amplitude = amp;
  s.start = t0;
  s.duration = tau;
  colibri::SimulationOptions so;
  so.duration = 1.5;  // the doublet and 0.7 s after it
  so.output_interval = 0.01;
  // Integration error far below the nonlinearity: at the smaller amplitude
  // the second-order error is ≥ 1.2e-5 (scaled; pedal, SAS on) while IDA at
  // these tolerances errs by ~3e-9 (scaled, measured against a run at
  // rtol = atol = 1e-12).
  so.relative_tolerance = 1e-10;
  so.absolute_tolerance = 1e-10;
  const colibri::TimeHistory th = colibri::Simulate(ac, trim, {s}, so);
  const int input = static_cast<int>(std::find(lm.inputs.begin(), lm.inputs.end(), channel) -
                                     lm.inputs.begin());
  const Eigen::MatrixXd lin = LinearDoublet(lm, input, amp, t0, tau, th.time);
  DoubletError e{0.0, 0.0, 0.0};
  const int ir = ac.StateIndex(rate);
  const long k_half = std::lround((t0 + tau) / so.output_interval);
  e.first_rate = th.x(k_half, ir) - trim.x[ir];
  for (size_t j = 0; j < lm.states.size(); ++j) {
    const int i = ac.StateIndex(lm.states[j]);
    const double scale = ac.state(i).scale;
    for (long k = 0; k < lin.rows(); ++k) {
      const double dnl = th.x(k, i) - trim.x[i];
      const double dl = lin(k, static_cast<long>(j));
      e.error = std::max(e.error, std::abs(dnl - dl) / scale);
      e.response = std::max(e.response, std::abs(dl) / scale);
    }
  }
  return e;
}

struct DoubletCase {
  const char* channel;
  bool sas;
  const char* rate;  // the body rate the channel commands (positive for a positive input)
};

class ConsistencyDoublet : public ::testing::TestWithParam<DoubletCase> {};

TEST_P(ConsistencyDoublet, LinearModelErrorIsSecondOrder) {
  const DoubletCase dc = GetParam();
  auto ac = quadrotor::Build();  // ISA density: the linear model includes Z_z
  OperatingPoint hover = HoverTrim(*ac).op;
  colibri::LinearizeOptions lo;
  lo.bare_airframe = !dc.sas;
  const colibri::LinearModel lm = colibri::Linearize(*ac, hover, lo);
  // Time marching of the bare airframe: the same disengaged SAS.
  if (!dc.sas) hover.p[ac->ParamIndex("sas.engage")] = 0.0;
  const double amp = 0.04;  // 2 rad/s of differential rotor speed
  const DoubletError big = CompareDoublet(*ac, hover, lm, dc.channel, amp, dc.rate);
  const DoubletError small = CompareDoublet(*ac, hover, lm, dc.channel, 0.5 * amp, dc.rate);
  const double ratio = big.error / small.error;
  // e(A) = c₂A² + c₃A³ + e_int: ratio 4 (1 + c₃A/(2c₂)) + O(e_int/e). The
  // integration errors (~3e-9 scaled, IDA; < 1e-10, RK4) are ≤ 3e-4 of
  // e(A/2), and c₃A/c₂ is of the order of the relative error below: 4 ± 0.05
  // expected (observed 3.9994 to 4.0000); [3.3, 4.7] rejects first-order (2)
  // and third-order (8) behaviour.
  EXPECT_GT(ratio, 3.3);
  EXPECT_LT(ratio, 4.7);
  // The error relative to the response is about the relative nonlinearity of
  // the rotor loads, δΩ/Ω = 2/625 ≈ 3e-3 (observed 4e-4 to 1.6e-3). Allowed
  // 1e-2.
  EXPECT_LT(big.error, 1e-2 * big.response);
  // Sign conventions (quadrotor.hpp): + lat rolls right, + lon pitches nose
  // up, + ped yaws nose right — positive p, q, r at the end of the first
  // half of the doublet, in time marching.
  EXPECT_GT(big.first_rate, 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Channels, ConsistencyDoublet,
    ::testing::Values(DoubletCase{"lat", true, "body.p"}, DoubletCase{"lon", true, "body.q"},
                      DoubletCase{"ped", true, "body.r"}, DoubletCase{"lat", false, "body.p"},
                      DoubletCase{"lon", false, "body.q"}, DoubletCase{"ped", false, "body.r"}),
    [](const ::testing::TestParamInfo<DoubletCase>& info) {
      return std::string(info.param.channel) + (info.param.sas ? "Sas" : "Bare");
    });

}  // namespace
