// Verification of Linearize() (SPEC §6.3): a closed-form stability derivative,
// agreement with an independent finite-difference linearization, the exact
// algebra that links the bare-airframe, SAS and effector models, the output
// rows, the modal summary and the index-1 check.
//
// The aircraft is the example quadrotor (examples/host_app/quadrotor.hpp):
// four rigid fixed-pitch propellers whose speeds are algebraic effector states
// of a mixer, so the differential states are the twelve rigid-body states and
// everything else (inflow, rotor loads, rotor speeds, SAS signals) is
// algebraic.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "colibri/colibri.hpp"
#include "quadrotor.hpp"
#include "support/matchers.hpp"

namespace {

using colibri::Aircraft;
using colibri::LinearizeOptions;
using colibri::LinearModel;
using colibri::OperatingPoint;

// ---------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------

// Trim of the quadrotor in level flight at `airspeed` (0: hover). The trim
// tolerance is tightened from the default 1e-8 to 1e-12 (scaled residual) so
// that the operating point is an equilibrium to far better than any tolerance
// used below; the Ceres solve reaches ~1e-16 in practice.
OperatingPoint TrimLevel(const Aircraft& ac, double airspeed,
                         const OperatingPoint* guess = nullptr) {
  colibri::TrimSpec spec;
  spec.condition.airspeed = airspeed;
  spec.tolerance = 1e-12;
  return colibri::Trim(ac, spec, guess).op;
}

int Index(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << "no entry named " << name;
  return static_cast<int>(it - names.begin());
}

// ∂F/∂ẋ, ∂F/∂x, ∂F/∂u by central differences of Aircraft::Residual — an
// implementation independent of the Jet Jacobians that Linearize() uses.
struct FdJacobians {
  Eigen::MatrixXd dxdot, dx, du;
};

// Relative step of the central differences. The truncation error is
// (h²/6) f''' and the rounding error ~ε|F|/h; h = 1e-5 of each variable's
// typical size (ε^(1/3) ≈ 6e-6 is the optimum) makes both ~1e-10 relative.
constexpr double kFdStep = 1e-5;

FdJacobians CentralDifferences(const Aircraft& ac, const OperatingPoint& op) {
  const int n = ac.num_states(), m = ac.num_inputs();
  FdJacobians j;
  j.dxdot = Eigen::MatrixXd::Zero(n, n);
  j.dx = Eigen::MatrixXd::Zero(n, n);
  j.du = Eigen::MatrixXd::Zero(n, m);
  auto column = [&](Eigen::VectorXd OperatingPoint::*field, int i, double size) {
    OperatingPoint plus = op, minus = op;
    const double h = kFdStep * std::max(std::abs((op.*field)[i]), size);
    (plus.*field)[i] += h;
    (minus.*field)[i] -= h;
    // Divide by the step actually taken (the representable difference).
    const double dh = (plus.*field)[i] - (minus.*field)[i];
    return Eigen::VectorXd((ac.Residual(plus) - ac.Residual(minus)) / dh);
  };
  for (int i = 0; i < n; ++i) {
    j.dx.col(i) = column(&OperatingPoint::x, i, ac.state(i).scale);
    // ∂F/∂ẋ of an algebraic state is zero by definition (it has no ẋ).
    if (ac.is_differential(i)) j.dxdot.col(i) = column(&OperatingPoint::xdot, i, ac.state(i).scale);
  }
  for (int c = 0; c < m; ++c) j.du.col(c) = column(&OperatingPoint::u, c, 1.0);
  return j;
}

// The index-1 elimination written out independently of linearize.cpp:
// M = [E_d | F_z] is solved for [δẋ_d; δz] = −M⁻¹(F_xd δx_d + F_u δu); A and B
// are the δẋ_d rows.
struct StateSpace {
  Eigen::MatrixXd a, b;
  std::vector<std::string> states;
};

StateSpace Eliminate(const Aircraft& ac, const FdJacobians& j) {
  const int n = ac.num_states();
  std::vector<int> d, z;
  for (int i = 0; i < n; ++i) (ac.is_differential(i) ? d : z).push_back(i);
  const int nd = static_cast<int>(d.size()), nz = static_cast<int>(z.size());
  Eigen::MatrixXd mm(n, n), fxd(n, nd);
  for (int c = 0; c < nd; ++c) {
    mm.col(c) = j.dxdot.col(d[c]);
    fxd.col(c) = j.dx.col(d[c]);
  }
  for (int c = 0; c < nz; ++c) mm.col(nd + c) = j.dx.col(z[c]);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(mm);
  EXPECT_TRUE(lu.isInvertible());
  StateSpace ss;
  ss.a = (-lu.solve(fxd)).topRows(nd);
  ss.b = (-lu.solve(j.du)).topRows(nd);
  for (int i : d) ss.states.push_back(ac.state(i).name);
  return ss;
}

// Eigenvalues whose modulus is below this are the neutral modes of states that
// nothing depends on (x, y, and ψ in still air): their A columns are exactly
// zero apart from the kinematic rows, so their eigenvalues are zero in exact
// arithmetic and O(ε‖A‖) — or O(√(ε‖A‖)) ≈ 1e-7 where ψ feeds ẏ in forward
// flight and the zero is defective — after the QR algorithm. Every other
// eigenvalue of the quadrotor is above 5e-4 1/s (the altitude–density mode).
constexpr double kNeutral = 1e-5;

// Greedy nearest-neighbour matching of two spectra; returns the largest
// mismatch |λ − μ| / max(1, |λ|) over the non-neutral eigenvalues, and checks
// that both have the same number of neutral ones.
double SpectrumMismatch(const Eigen::VectorXcd& ref, const Eigen::VectorXcd& other) {
  std::vector<std::complex<double>> a, b;
  int neutral_a = 0, neutral_b = 0;
  for (int k = 0; k < ref.size(); ++k) {
    if (std::abs(ref[k]) < kNeutral) ++neutral_a;
    else a.push_back(ref[k]);
  }
  for (int k = 0; k < other.size(); ++k) {
    if (std::abs(other[k]) < kNeutral) ++neutral_b;
    else b.push_back(other[k]);
  }
  EXPECT_EQ(neutral_a, neutral_b);
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  std::vector<char> used(b.size(), 0);
  for (const auto& l : a) {
    int best = -1;
    for (size_t k = 0; k < b.size(); ++k)
      if (!used[k] && (best < 0 || std::abs(b[k] - l) < std::abs(b[best] - l)))
        best = static_cast<int>(k);
    if (best < 0) return std::numeric_limits<double>::infinity();
    used[best] = 1;
    worst = std::max(worst, std::abs(b[best] - l) / std::max(1.0, std::abs(l)));
  }
  return worst;
}

// Largest entry of |X| after scaling to S⁻¹ X S (states in their typical units,
// so that entries in m, rad and m/s compare).
Eigen::MatrixXd Scaled(const Aircraft& ac, const std::vector<std::string>& states,
                       const Eigen::MatrixXd& a) {
  Eigen::MatrixXd s = a;
  for (int i = 0; i < s.rows(); ++i)
    for (int j = 0; j < s.cols(); ++j)
      s(i, j) *= ac.state(ac.StateIndex(states[j])).scale / ac.state(ac.StateIndex(states[i])).scale;
  return s;
}

// Given x_d and u, solves all of F(ẋ, x, u) = 0 for ẋ_d and the algebraic
// states z (the consistent completion that the index-1 elimination
// linearizes), by Newton's method on [ẋ_d; z].
OperatingPoint Complete(const Aircraft& ac, OperatingPoint op) {
  const int n = ac.num_states();
  for (int it = 0; it < 30; ++it) {
    const Eigen::VectorXd f = ac.Residual(op);
    const colibri::SystemJacobians j = ac.Jacobians(op);
    Eigen::MatrixXd mm(n, n);
    for (int i = 0; i < n; ++i) mm.col(i) = ac.is_differential(i) ? j.dxdot.col(i) : j.dx.col(i);
    const Eigen::VectorXd step = mm.fullPivLu().solve(f);
    double rel = 0.0;
    for (int i = 0; i < n; ++i) {
      (ac.is_differential(i) ? op.xdot[i] : op.x[i]) -= step[i];
      rel = std::max(rel, std::abs(step[i]) / ac.state(i).scale);
    }
    // Newton converges quadratically: after a step below 1e-12 (scaled) the
    // remaining error is at the rounding floor (~1e-14 scaled, where the
    // iteration stagnates).
    if (rel < 1e-12) return op;
  }
  ADD_FAILURE() << "consistent completion did not converge";
  return op;
}

// ---------------------------------------------------------------------------
// 1. Hover heave damping against momentum + blade-element theory
// ---------------------------------------------------------------------------

// Derivation (uniform inflow, Padfield §3.2 / Johnson ch. 2–5). For a rotor in
// axial flow with small-angle blade-element loads, dT = ½ρca(θU_T² − U_P U_T)dr,
// U_T = Ωr, U_P = λΩR, integrated over x = r/R ∈ [x₀, 1]:
//     C_T = (σa/2) ∫ (θ x² − λ x) dx  ⇒  ∂C_T/∂λ = −σa(1 − x₀²)/4 ≡ −k.
// (With x₀ = 0 this is C_T = σa/2 (θ' − λ/2), θ' the thrust-weighted pitch.)
// Momentum: g = 2 λ_i λ − C_T = 0, λ = λ_c + λ_i, λ_c = −w/(ΩR) (w is down).
// Implicit differentiation at λ_i = λ (hover):
//     dλ_i/dλ_c = −(2λ_i + k)/(2λ + 2λ_i + k)  ⇒  dλ/dλ_c = 2λ/(4λ + k),
//     dC_T/dλ_c = −k dλ/dλ_c = −2kλ/(4λ + k) = −2 a'σ λ/(16 λ + a'σ),
// a' = a(1 − x₀²). T = ρAΩ²R² C_T, dλ_c/dw = −1/(ΩR), and the body z force of
// a level rotor is −T, so with N rotors
//     Z_w = ∂ẇ/∂w = −N ρ A Ω R · 2 a'σλ / (16λ + a'σ) / m.
// The 8-point Gauss rule integrates the (linear-in-x) loads exactly.
TEST(LinearizeHeaveDamping, MatchesMomentumBladeElementClosedForm) {
  quadrotor::Options o;
  o.small_angle = true;  // the closed form is the small-angle blade-element theory
  auto ac = quadrotor::Build(o);
  const OperatingPoint op = TrimLevel(*ac, 0.0);
  LinearizeOptions bare;
  bare.bare_airframe = true;
  const LinearModel lm = colibri::Linearize(*ac, op, bare);

  const auto& rotor = dynamic_cast<const colibri::DiskRotor&>(*ac->FindBlock("rotor1"));
  const colibri::DiskRotorConfig& c = rotor.config();
  const double lambda = op.x[ac->StateIndex("rotor1.lambda_i")];
  const double omega = op.x[ac->StateIndex("rotor1.omega")];
  const double rho = ac->environment().Density(op.x[ac->StateIndex("body.z")]);
  const double mass = o.mass;
  const double area = M_PI * c.radius * c.radius;
  const double a_eff = c.lift_slope * (1.0 - c.root_cutout * c.root_cutout);
  const double sigma = rotor.solidity();
  const double z_w_rotors = -4.0 * rho * area * omega * c.radius * 2.0 * a_eff * sigma * lambda /
                            (16.0 * lambda + a_eff * sigma) / mass;

  // Fuselage drag F = −½ρ|V| f V is quadratic, so its derivative vanishes at
  // V = 0. The model smooths |V| as √(|V|² + 1e-12) (rigid_body_impl.hpp), which
  // leaves ∂F_z/∂w = −½ρ f_z (s + w²/s), s = √(|V|² + 1e-12) ≈ 1e-6 m/s:
  // −8.2e-9 1/s, i.e. 1.3e-8 relative — above the tolerance below, so it is
  // added here.
  const double u = op.x[ac->StateIndex("body.u")], v = op.x[ac->StateIndex("body.v")],
               w = op.x[ac->StateIndex("body.w")];
  const double s = std::sqrt(u * u + v * v + w * w + 1e-12);
  const double z_w_drag = -0.5 * rho * o.drag_area[2] * (s + w * w / s) / mass;

  // The hub is 3 cm above and 0.18 m beside the CG, but a w perturbation (with
  // p = q = r = 0) gives every hub the same vertical velocity; the thrust
  // changes produce pitch/roll/yaw moments that cancel between the four
  // rotors, and with SAS off the rotor speeds (algebraic mixer outputs of the
  // pilot inputs) do not change with w. So A(w, w) is the closed form above.
  const int iw = Index(lm.states, "body.w");
  const double expected = z_w_rotors + z_w_drag;
  // Tolerance: the model's momentum row uses √(μ² + λ² + 1e-12), which moves
  // the derivative by 1e-12/(2λ²) ≈ 1e-10 relative (λ ≈ 0.069); the rest is
  // rounding. 1e-9 relative.
  EXPECT_NEAR(lm.A(iw, iw), expected, 1e-9 * std::abs(expected))
      << "rotor part " << z_w_rotors << ", drag part " << z_w_drag;
  // Independent sanity of the magnitude: hover heave damping of a small
  // multirotor is O(0.5 1/s); a lost factor (N, 2, R) in both the model and
  // the closed form would leave this band.
  EXPECT_GT(lm.A(iw, iw), -0.7);
  EXPECT_LT(lm.A(iw, iw), -0.5);
}

// ---------------------------------------------------------------------------
// 2. Agreement with a finite-difference linearization
// ---------------------------------------------------------------------------

struct FdCase {
  double airspeed;
  bool sas;
};

class LinearizeVsFiniteDifference : public ::testing::TestWithParam<FdCase> {};

TEST_P(LinearizeVsFiniteDifference, EigenvaluesAndMatricesAgree) {
  const FdCase fc = GetParam();
  auto ac = quadrotor::Build();
  const OperatingPoint hover = TrimLevel(*ac, 0.0);
  OperatingPoint op = fc.airspeed > 0.0 ? TrimLevel(*ac, fc.airspeed, &hover) : hover;
  LinearizeOptions lo;
  lo.bare_airframe = !fc.sas;
  const LinearModel lm = colibri::Linearize(*ac, op, lo);
  // The FD model disengages the SAS the same way (its engagement parameter).
  if (!fc.sas) op.p[ac->ParamIndex("sas.engage")] = 0.0;
  const StateSpace fd = Eliminate(*ac, CentralDifferences(*ac, op));
  ASSERT_EQ(fd.states, lm.states);

  // Matrices, compared in scaled units S⁻¹AS (S = state scales). Two error
  // sources:
  //  * truncation and rounding of the central differences: (h/L)² with h =
  //    1e-5 max(|x|, scale) and L the length scale of the nonlinearity (~1 m/s
  //    for the rotor loads at 5 m/s), i.e. ~1e-9 of the largest entry (the
  //    observed worst is 4e-9); allowed 2e-8;
  //  * in hover only, the fuselage drag −½ρ f_i s V_i with the smoothed speed
  //    s = √(|V|² + 1e-12): the FD step (1e-5 m/s) exceeds the 1e-6 m/s
  //    smoothing, so the secant slope is −½ρ f_i √(h² + 1e-12)/m instead of
  //    −½ρ f_i 1e-6/m: an error ≤ ½ρ max(f) h/m = 8.2e-8 1/s on the diagonal
  //    velocity entries (observed 7.4e-8 on w/w). Added as an absolute term.
  const Eigen::MatrixXd as = Scaled(*ac, lm.states, lm.A);
  const Eigen::MatrixXd dif = Scaled(*ac, lm.states, fd.a - lm.A);
  const double a_max = as.cwiseAbs().maxCoeff();
  const quadrotor::Options defaults;
  const double rho = ac->environment().Density(op.x[ac->StateIndex("body.z")]);
  const double drag_secant = 0.5 * rho * defaults.drag_area.maxCoeff() * kFdStep / defaults.mass;
  EXPECT_LT(dif.cwiseAbs().maxCoeff(), 2e-8 * a_max + drag_secant)
      << "largest scaled A entry " << a_max;
  // B columns are per unit pilot input; the rows are scaled like A's. The
  // inputs move only rotor speeds (smooth, L ~ Ω): truncation ~1e-10; the
  // observed worst is 8e-11 of the largest entry. Allowed 1e-9.
  Eigen::MatrixXd bs = lm.B, bdif = fd.b - lm.B;
  for (int i = 0; i < bs.rows(); ++i) {
    const double si = ac->state(ac->StateIndex(lm.states[i])).scale;
    bs.row(i) /= si;
    bdif.row(i) /= si;
  }
  EXPECT_LT(bdif.cwiseAbs().maxCoeff(), 1e-9 * bs.cwiseAbs().maxCoeff());

  // Eigenvalues: a perturbation δA moves a simple (or semisimple) eigenvalue
  // by ≤ κ‖δA‖; with ‖δA‖ ≤ 1e-7 (above) and the modest eigenvector
  // conditioning of this model the shifts are ≤ 1e-7 (observed 7.5e-8 in
  // hover, from the drag secant; 5e-9 at 5 m/s). 1e-6 relative (absolute
  // below |λ| = 1 1/s).
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(lm.A, false).eigenvalues();
  const Eigen::VectorXcd ev_fd = Eigen::EigenSolver<Eigen::MatrixXd>(fd.a, false).eigenvalues();
  EXPECT_LT(SpectrumMismatch(ev, ev_fd), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(QuadrotorPoints, LinearizeVsFiniteDifference,
                         ::testing::Values(FdCase{0.0, false}, FdCase{0.0, true},
                                           FdCase{5.0, false}, FdCase{5.0, true}),
                         [](const ::testing::TestParamInfo<FdCase>& info) {
                           return std::string(info.param.airspeed > 0 ? "Forward5" : "Hover") +
                                  (info.param.sas ? "Sas" : "Bare");
                         });

// ---------------------------------------------------------------------------
// 3. Structure: SAS, effector inputs, output rows
// ---------------------------------------------------------------------------

// The SAS is linear and algebraic, δ = δ_pilot − K_sas (y − y_ref) with
// y = S x_d, and the mixer sees δ. So the engaged model is the bare one with
// the feedback closed: A_sas = A_bare − B_bare K_sas S, B_sas = B_bare.
TEST(LinearizeStructure, SasClosesTheLoopExactly) {
  auto ac = quadrotor::Build();
  const OperatingPoint hover = TrimLevel(*ac, 0.0);
  for (double airspeed : {0.0, 5.0}) {
    SCOPED_TRACE("airspeed " + std::to_string(airspeed));
    const OperatingPoint op = airspeed > 0.0 ? TrimLevel(*ac, airspeed, &hover) : hover;
    LinearizeOptions bare_opt;
    bare_opt.bare_airframe = true;
    const LinearModel bare = colibri::Linearize(*ac, op, bare_opt);
    const LinearModel sas = colibri::Linearize(*ac, op);
    ASSERT_EQ(bare.states, sas.states);
    ASSERT_EQ(bare.inputs, sas.inputs);

    const auto& blk = dynamic_cast<const colibri::Sas&>(*ac->FindBlock("sas"));
    const colibri::SasConfig& cfg = blk.config();
    Eigen::MatrixXd s = Eigen::MatrixXd::Zero(static_cast<long>(cfg.feedback.size()),
                                              static_cast<long>(bare.states.size()));
    for (size_t j = 0; j < cfg.feedback.size(); ++j)
      s(static_cast<long>(j), Index(bare.states, cfg.feedback[j])) = 1.0;
    Eigen::MatrixXd b_cols(bare.B.rows(), static_cast<long>(cfg.inputs.size()));
    for (size_t i = 0; i < cfg.inputs.size(); ++i)
      b_cols.col(static_cast<long>(i)) = bare.B.col(Index(bare.inputs, cfg.inputs[i]));
    const Eigen::MatrixXd expected = bare.A - b_cols * cfg.gains * s;
    // Both models come from exact (Jet) Jacobians through an LU solve of a
    // well-conditioned 56 × 56 system; they differ by rounding only (observed
    // ~1e-16 of the largest entry). 1e-12 of the largest entry.
    const double scale = std::max(1.0, sas.A.cwiseAbs().maxCoeff());
    EXPECT_LT((sas.A - expected).cwiseAbs().maxCoeff(), 1e-12 * scale);
    EXPECT_LT((sas.B - bare.B).cwiseAbs().maxCoeff(),
              1e-12 * std::max(1.0, bare.B.cwiseAbs().maxCoeff()));
    // And the feedback is not trivially zero: it changes A by O(1).
    EXPECT_GT((sas.A - bare.A).cwiseAbs().maxCoeff(), 1.0);
  }
}

// The mixer is linear, e = K δ + b, so with the effectors as inputs the bare
// model's B is B_eff K. The SAS acts only through the mixer, whose rows the
// effector model removes, so its A is the bare A whether the SAS is engaged
// or not.
TEST(LinearizeStructure, EffectorInputsComposeWithTheMixer) {
  auto ac = quadrotor::Build();
  const OperatingPoint hover = TrimLevel(*ac, 0.0);
  const OperatingPoint op = TrimLevel(*ac, 5.0, &hover);
  LinearizeOptions bare_opt;
  bare_opt.bare_airframe = true;
  const LinearModel pilot = colibri::Linearize(*ac, op, bare_opt);
  LinearizeOptions eff_opt = bare_opt;
  eff_opt.inputs = LinearizeOptions::Inputs::kEffectors;
  const LinearModel eff = colibri::Linearize(*ac, op, eff_opt);
  LinearizeOptions eff_sas;
  eff_sas.inputs = LinearizeOptions::Inputs::kEffectors;
  const LinearModel eff_engaged = colibri::Linearize(*ac, op, eff_sas);

  const auto& mix = dynamic_cast<const colibri::Mixer&>(*ac->FindBlock("mixer"));
  const auto& sas = dynamic_cast<const colibri::Sas&>(*ac->FindBlock("sas"));
  const colibri::MixerConfig& mc = mix.config();
  ASSERT_EQ(eff.inputs.size(), mc.effectors.size());
  // K from pilot inputs to effectors: the mixer reads the SAS signals, which
  // equal the pilot inputs when the SAS is disengaged.
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(static_cast<long>(mc.effectors.size()),
                                            static_cast<long>(pilot.inputs.size()));
  for (size_t e = 0; e < mc.effectors.size(); ++e) {
    const int row = Index(eff.inputs, mc.effectors[e].name);
    for (size_t j = 0; j < mc.signals.size(); ++j) {
      std::string in = mc.signals[j];
      for (const auto& pi : sas.config().inputs)
        if (sas.SignalName(pi) == in) in = pi;
      k(row, Index(pilot.inputs, in)) += mc.k(static_cast<long>(e), static_cast<long>(j));
    }
  }
  const double bscale = pilot.B.cwiseAbs().maxCoeff();
  // Exact Jacobians and LU solves on both sides: rounding only (observed
  // ≤ 3e-16 of the largest entry). 1e-12 of the largest entry.
  EXPECT_LT((pilot.B - eff.B * k).cwiseAbs().maxCoeff(), 1e-12 * bscale);
  const double ascale = std::max(1.0, pilot.A.cwiseAbs().maxCoeff());
  EXPECT_LT((eff.A - pilot.A).cwiseAbs().maxCoeff(), 1e-12 * ascale);
  EXPECT_LT((eff_engaged.A - pilot.A).cwiseAbs().maxCoeff(), 1e-12 * ascale);
  EXPECT_LT((eff_engaged.B - eff.B).cwiseAbs().maxCoeff(), 1e-12 * eff.B.cwiseAbs().maxCoeff());
}

TEST(LinearizeStructure, OutputRows) {
  auto ac = quadrotor::Build();
  const OperatingPoint hover = TrimLevel(*ac, 0.0);
  const OperatingPoint op = TrimLevel(*ac, 5.0, &hover);  // ż depends on u, w, θ here
  LinearizeOptions lo;
  lo.outputs = {"body.climb_rate", "rotor1.thrust", "body.theta", "rotor2.omega"};
  const LinearModel lm = colibri::Linearize(*ac, op, lo);
  ASSERT_EQ(lm.outputs, lo.outputs);
  ASSERT_EQ(lm.C.rows(), 4);
  const int iz = Index(lm.states, "body.z");

  // climb_rate = −ż_d depends on ẋ only: C = −A(z, :), D = −B(z, :), exactly
  // (one product by −1, the other terms are zero).
  EXPECT_EQ(lm.C.row(0), Eigen::RowVectorXd(-lm.A.row(iz)));
  EXPECT_EQ(lm.D.row(0), Eigen::RowVectorXd(-lm.B.row(iz)));
  EXPECT_GT(lm.C.row(0).cwiseAbs().maxCoeff(), 1.0);  // ż = −sinθ u + cosθ w: 5 m/s on θ

  // A differential state: a unit row of C, zero D.
  const int ith = Index(lm.states, "body.theta");
  for (int c = 0; c < lm.C.cols(); ++c) EXPECT_EQ(lm.C(2, c), c == ith ? 1.0 : 0.0);
  EXPECT_EQ(lm.D.row(2).cwiseAbs().maxCoeff(), 0.0);

  // An algebraic state: the elimination δz = Z_x δx + Z_u δu. Checked against
  // central differences of the consistent completion (all algebraic states
  // re-solved with the differential states and inputs held).
  const int ithrust = ac->StateIndex("rotor1.thrust");
  auto thrust_with = [&](int state, int input, double h) {
    OperatingPoint p = op;
    if (state >= 0) p.x[state] += h;
    if (input >= 0) p.u[input] += h;
    return Complete(*ac, p).x[ithrust];
  };
  // w [m/s]: h = 1e-3 m/s; T'''h²/6 relative ~ (h/v_i)² ≈ (1e-3/5)² = 4e-8;
  // the completion's rounding floor (~1e-14 × 3.8 N) over 2h adds ~2e-11.
  // Tolerance 2e-7 relative (observed 8e-10).
  const int sw = ac->StateIndex("body.w");
  const double hw = 1e-3;
  const double dt_dw = (thrust_with(sw, -1, hw) - thrust_with(sw, -1, -hw)) / (2 * hw);
  EXPECT_NEAR(lm.C(1, Index(lm.states, "body.w")), dt_dw, 2e-7 * std::abs(dt_dw));
  // q [rad/s] (the hub moves with q × r_hub and the SAS does not enter thrust):
  // h = 1e-4 rad/s moves the hub by 2e-5 m/s, far smaller truncation; the
  // rounding floor over 2h is ~2e-10. Same tolerance (observed 1e-11).
  const int sq = ac->StateIndex("body.q");
  const double hq = 1e-4;
  const double dt_dq = (thrust_with(sq, -1, hq) - thrust_with(sq, -1, -hq)) / (2 * hq);
  EXPECT_NEAR(lm.C(1, Index(lm.states, "body.q")), dt_dq, 2e-7 * std::abs(dt_dq));
  // The rotor's speed (its speed-loop state rotor1.speed, rotor_common.hpp):
  // h = 0.01 rad/s, (δΩ/Ω)² ~ 3e-10; same tolerance. The thrust follows Ω,
  // ∂T/∂Ω ≈ 2T/Ω = 2 · 3.8/620 ≈ 0.012 N s/rad.
  const int sw1 = ac->StateIndex("rotor1.speed");
  const double hs = 1e-2;
  const double dt_ds = (thrust_with(sw1, -1, hs) - thrust_with(sw1, -1, -hs)) / (2 * hs);
  EXPECT_NEAR(lm.C(1, Index(lm.states, "rotor1.speed")), dt_ds, 2e-7 * std::abs(dt_ds));
  EXPECT_GT(dt_ds, 0.008);  // > 2/3 of the 2T/Ω estimate (the inflow takes part)
  // col: the input reaches the thrust only through the speed loop, whose state
  // does not jump: ∂T/∂col at held states is zero (the completion holds
  // rotor1.speed), and so is D. Central difference of an exactly flat function.
  const int icol = ac->InputIndex("col");
  const double hc = 1e-4;
  const double dt_dcol = (thrust_with(-1, icol, hc) - thrust_with(-1, icol, -hc)) / (2 * hc);
  EXPECT_NEAR(dt_dcol, 0.0, 1e-9);
  EXPECT_NEAR(lm.D(1, Index(lm.inputs, "col")), 0.0, 1e-12);

  // The effector state rotor2.omega = 620 + 100 col − 50 lat − 50 lon + 50 ped
  // (rear-left ccw rotor) − SAS feedback: D is the mixer row (through the SAS,
  // whose signals move one for one with the pilot inputs), to the rounding of
  // the LU solve: 1e-12 relative.
  const double tol = 1e-12 * quadrotor::kCollectivePerUnit;
  EXPECT_NEAR(lm.D(3, Index(lm.inputs, "lat")), quadrotor::kSpeedPerUnit, tol);
  EXPECT_NEAR(lm.D(3, Index(lm.inputs, "lon")), -quadrotor::kSpeedPerUnit, tol);
  EXPECT_NEAR(lm.D(3, Index(lm.inputs, "col")), quadrotor::kCollectivePerUnit, tol);
  EXPECT_NEAR(lm.D(3, Index(lm.inputs, "ped")), quadrotor::kSpeedPerUnit, tol);
}

// ---------------------------------------------------------------------------
// 4. Modes
// ---------------------------------------------------------------------------

void ExpectModesConsistent(const LinearModel& lm) {
  ASSERT_EQ(lm.modes.size(), lm.states.size());
  Eigen::VectorXcd ev(static_cast<long>(lm.modes.size()));
  for (size_t k = 0; k < lm.modes.size(); ++k) {
    const colibri::Mode& m = lm.modes[k];
    ev[static_cast<long>(k)] = m.eigenvalue;
    EXPECT_DOUBLE_EQ(m.frequency, std::abs(m.eigenvalue));
    // damping = −Re λ/|λ| (1 by convention for an exactly zero eigenvalue).
    EXPECT_DOUBLE_EQ(m.damping,
                     m.frequency > 0.0 ? -m.eigenvalue.real() / m.frequency : 1.0);
    if (k > 0) {
      EXPECT_LE(lm.modes[k - 1].frequency, m.frequency);
    }
    EXPECT_FALSE(m.dominant_states.empty());
    EXPECT_LE(m.dominant_states.size(), 3u);
    for (const auto& s : m.dominant_states)
      EXPECT_NE(std::find(lm.states.begin(), lm.states.end(), s), lm.states.end()) << s;
  }
  // The modes are the eigenvalues of A (same algorithm: agreement to rounding).
  const Eigen::VectorXcd ref = Eigen::EigenSolver<Eigen::MatrixXd>(lm.A, false).eigenvalues();
  EXPECT_LT(SpectrumMismatch(ref, ev), 1e-12);
}

int CountNeutral(const LinearModel& lm) {
  return static_cast<int>(std::count_if(lm.modes.begin(), lm.modes.end(), [](const colibri::Mode& m) {
    return m.frequency < kNeutral;
  }));
}

TEST(LinearizeModes, HoverBareIsUnstableAndSasStabilises) {
  auto ac = quadrotor::Build();
  const OperatingPoint op = TrimLevel(*ac, 0.0);
  LinearizeOptions bare_opt;
  bare_opt.bare_airframe = true;
  const LinearModel bare = colibri::Linearize(*ac, op, bare_opt);
  const LinearModel sas = colibri::Linearize(*ac, op);
  ExpectModesConsistent(bare);
  ExpectModesConsistent(sas);

  // Bare airframe: the hovering oscillation (speed stability M_u > 0 coupled
  // with pitch/roll through gravity) is divergent. By the symmetry of the X
  // layout it appears twice, longitudinal (u, θ) and lateral (v, φ).
  int unstable_oscillatory = 0;
  for (const auto& m : bare.modes)
    if (m.eigenvalue.real() > 1e-3 && std::abs(m.eigenvalue.imag()) > 1e-2) {
      ++unstable_oscillatory;
      EXPECT_LT(m.damping, 0.0);
    }
  EXPECT_EQ(unstable_oscillatory, 4);  // two complex pairs

  // Neutral modes: x, y and ψ — nothing depends on them in still air over a
  // flat earth, so their A columns are zero apart from kinematics: three zero
  // eigenvalues in both models.
  EXPECT_EQ(CountNeutral(bare), 3);
  EXPECT_EQ(CountNeutral(sas), 3);

  // SAS on: every other mode is stable, including the very slow altitude–
  // density mode (descending → denser air → more thrust), whose eigenvalue is
  // O(1e-3) 1/s.
  for (const auto& m : sas.modes) {
    if (m.frequency >= kNeutral) {
      EXPECT_LT(m.eigenvalue.real(), 0.0) << m.eigenvalue;
    }
  }

  // That slow mode and the heave mode: in hover (w, z) decouple from the rest
  // (symmetry) with ż = w and ẇ = Z_w w + Z_z z, so
  //     λ = (Z_w ± √(Z_w² + 4 Z_z)) / 2.
  // Rounding-level couplings move them by second order: 1e-9 relative.
  const int iw = Index(sas.states, "body.w"), iz = Index(sas.states, "body.z");
  const double zw = sas.A(iw, iw), zz = sas.A(iw, iz);
  EXPECT_LT(zz, 0.0);  // denser air below
  const double root = std::sqrt(zw * zw + 4.0 * zz);
  const double slow = 0.5 * (zw + root), fast = 0.5 * (zw - root);
  auto has = [&](const LinearModel& lm, double value) {
    for (const auto& m : lm.modes)
      if (std::abs(m.eigenvalue - value) < 1e-9 * std::abs(value)) return true;
    return false;
  };
  EXPECT_TRUE(has(sas, slow)) << slow;
  EXPECT_TRUE(has(sas, fast)) << fast;
  EXPECT_TRUE(has(bare, slow)) << slow;  // the SAS does not feed back w or z
  EXPECT_GT(slow, -5e-3);
  EXPECT_LT(slow, -5e-4);
  // Its dominant state is the altitude.
  for (const auto& m : sas.modes) {
    if (std::abs(m.eigenvalue - slow) < 1e-9 * std::abs(slow)) {
      ASSERT_FALSE(m.dominant_states.empty());
      EXPECT_EQ(m.dominant_states.front(), "body.z");
    }
  }
}

TEST(LinearizeModes, FixedDensityMakesAltitudeNeutral) {
  auto ac = quadrotor::Build();
  // Blocks read the environment at every evaluation (EvalContext::env), so a
  // fixed density set after Build() takes effect.
  ac->environment().fixed_density = 1.225;
  const OperatingPoint op = TrimLevel(*ac, 0.0);
  const LinearModel sas = colibri::Linearize(*ac, op);
  ExpectModesConsistent(sas);
  // With ρ independent of z nothing depends on z either: four neutral modes.
  EXPECT_EQ(CountNeutral(sas), 4);
  EXPECT_EQ(sas.A.col(Index(sas.states, "body.z")).cwiseAbs().maxCoeff(), 0.0);
  for (const auto& m : sas.modes) {
    if (m.frequency >= kNeutral) {
      EXPECT_LT(m.eigenvalue.real(), 0.0) << m.eigenvalue;
    }
  }
}

// ---------------------------------------------------------------------------
// 4b. Dominant states by participation factors
// ---------------------------------------------------------------------------
//
// p_ki = w_ik v_ki (right eigenvector v_i, left eigenvector w_i, w_iᵀ v_i = 1;
// Pérez-Arriaga, Verghese & Schweppe 1982) equals ∂λ_i/∂a_kk. For a 2×2 A with
// distinct eigenvalues λ_1, λ_2 (λ_1 + λ_2 = a11 + a22), differentiating the
// characteristic equation λ² − (a11 + a22) λ + det A = 0 with respect to a11
// gives
//     p_1i = (λ_i − a22) / (λ_i − λ_j),   p_2i = 1 − p_1i.

const colibri::Mode& ModeAt(const std::vector<colibri::Mode>& modes, double lambda) {
  for (const auto& m : modes)
    if (std::abs(m.eigenvalue - lambda) < 1e-12 * std::max(1.0, std::abs(lambda))) return m;
  ADD_FAILURE() << "no mode at " << lambda;
  return modes.front();
}

TEST(DominantStates, ParticipationDoesNotChangeWithAStatesUnit) {
  const Eigen::VectorXd unit = Eigen::VectorXd::Ones(2);
  const std::vector<std::string> names = {"x1", "x2"};
  // A = [[−1, 2], [1, −2]]: λ² + 3λ = 0, λ = 0 and −3 (exact in floating point
  // for this matrix up to round-off). From the formula above
  //     λ = 0:  p_1 = (0 + 2)/(0 + 3) = 2/3,   p_2 = 1/3;
  //     λ = −3: p_1 = (−3 + 2)/(−3 − 0) = 1/3, p_2 = 2/3.
  // Eigenvectors: λ = 0: (2, 1); λ = −3: (1, −1).
  Eigen::MatrixXd a(2, 2);
  a << -1.0, 2.0, 1.0, -2.0;
  // x1 in a unit 1000 times smaller (metres → millimetres): x1' = 1000 x1,
  // A' = D A D⁻¹, D = diag(1000, 1). The eigenvector of λ = 0 becomes
  // (2000, 1): by eigenvector magnitude (the rule before participation
  // factors, |v_k| ≥ 0.1 of the largest) x2 would drop out of that mode's
  // label; its participation factor is the same 1/3.
  Eigen::MatrixXd d = Eigen::Vector2d(1000.0, 1.0).asDiagonal();
  const Eigen::MatrixXd a2 = d * a * d.inverse();
  for (const Eigen::MatrixXd& m : {a, a2}) {
    const auto modes = colibri::ComputeModes(m, names, unit);
    ASSERT_EQ(modes.size(), 2u);
    // Round-off of a 2×2 eigen-decomposition and its inverse, amplified by
    // the 1000:1 scaling of A': 1e-12.
    const colibri::Mode& zero = modes[0];  // sorted by frequency: λ = 0 first
    EXPECT_NEAR(std::abs(zero.eigenvalue), 0.0, 1e-12);
    EXPECT_EQ(zero.dominant_states, names);
    ASSERT_EQ(zero.dominant_participation.size(), 2u);
    EXPECT_NEAR(zero.dominant_participation[0], 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(zero.dominant_participation[1], 1.0 / 3.0, 1e-12);
    const colibri::Mode& fast = ModeAt(modes, -3.0);
    EXPECT_EQ(fast.dominant_states, (std::vector<std::string>{"x2", "x1"}));
    ASSERT_EQ(fast.dominant_participation.size(), 2u);
    EXPECT_NEAR(fast.dominant_participation[0], 2.0 / 3.0, 1e-12);
    EXPECT_NEAR(fast.dominant_participation[1], 1.0 / 3.0, 1e-12);
  }
  // The premise: the eigenvector of λ = 0 of A' is (2000, 1) up to its norm,
  // so the magnitude rule would have said "x1" alone.
  Eigen::EigenSolver<Eigen::MatrixXd> es(a2);
  for (int k = 0; k < 2; ++k) {
    if (std::abs(es.eigenvalues()[k]) < 1e-9) {
      EXPECT_NEAR(std::abs(es.eigenvectors()(1, k) / es.eigenvectors()(0, k)), 1.0 / 2000.0,
                  1e-12);
    }
  }
}

TEST(DominantStates, ADrivingStateOwnsItsModeThoughItMovesTheOthersMore) {
  // A "motor" x2 (λ = −3) driving a "body" x1 (λ = −1) that does not act back:
  // A = [[−1, 8], [0, −3]] (upper triangular). Eigenvector of λ = −3:
  // (A + 3I) v = 0 → 2 v1 + 8 v2 = 0 → v = (−4, 1): the body moves four times
  // more than the motor, so the magnitude rule labelled the motor's mode
  // "x1 x2". Participation (formula above): λ = −3: p_1 = (−3 + 3)/(−3 + 1) = 0,
  // p_2 = 1; λ = −1: p_1 = (−1 + 3)/(−1 + 3) = 1, p_2 = 0 — each mode is its
  // own state's, exactly.
  Eigen::MatrixXd a(2, 2);
  a << -1.0, 8.0, 0.0, -3.0;
  const auto modes = colibri::ComputeModes(a, {"body", "motor"}, Eigen::VectorXd::Ones(2));
  const colibri::Mode& motor = ModeAt(modes, -3.0);
  EXPECT_EQ(motor.dominant_states, std::vector<std::string>{"motor"});
  ASSERT_EQ(motor.dominant_participation.size(), 1u);
  EXPECT_NEAR(motor.dominant_participation[0], 1.0, 1e-14);  // round-off of a 2×2 inverse
  const colibri::Mode& body = ModeAt(modes, -1.0);
  EXPECT_EQ(body.dominant_states, std::vector<std::string>{"body"});
  EXPECT_NEAR(body.dominant_participation[0], 1.0, 1e-14);
}

TEST(DominantStates, ThreeStatesAtMostAndTheTenPercentRule) {
  // One mode shared by four states: the symmetric A = −2 I + c 11ᵀ has the
  // eigenvector (1, 1, 1, 1)/2 for λ = −2 + 4c (= 0 for c = 1/2; the other
  // three eigenvalues are −2), w = v (A symmetric, V orthonormal), so
  // p_k = 1/4 for every state. The label keeps three (the cap), each 1/4.
  const double c = 0.5;
  Eigen::MatrixXd a = -2.0 * Eigen::MatrixXd::Identity(4, 4) + c * Eigen::MatrixXd::Ones(4, 4);
  const auto modes = colibri::ComputeModes(a, {"a", "b", "c", "d"}, Eigen::VectorXd::Ones(4));
  const colibri::Mode& shared = ModeAt(modes, -2.0 + 4.0 * c);
  ASSERT_EQ(shared.dominant_states.size(), 3u);
  for (double p : shared.dominant_participation) EXPECT_NEAR(p, 0.25, 1e-12);
  // The 10 % rule on 2×2 matrices with λ = −1, −3 (trace −4, det 3) built
  // from the formula above: p_1 = (−1 − a22)/2 at λ = −1.
  //   a22 = −2.9, a11 = −1.1, a12 a21 = 3.19 − 3 = 0.19: p = (0.95, 0.05),
  //     and 0.05 < 0.1 · 0.95: x1 alone;
  //   a22 = −2.7, a11 = −1.3, a12 a21 = 3.51 − 3 = 0.51: p = (0.85, 0.15),
  //     and 0.15 ≥ 0.085: both.
  Eigen::MatrixXd t(2, 2);
  t << -1.1, 1.0, 0.19, -2.9;
  const auto tm = colibri::ComputeModes(t, {"x1", "x2"}, Eigen::VectorXd::Ones(2));
  EXPECT_EQ(ModeAt(tm, -1.0).dominant_states, std::vector<std::string>{"x1"});
  EXPECT_NEAR(ModeAt(tm, -1.0).dominant_participation[0], 0.95, 1e-12);
  EXPECT_EQ(ModeAt(tm, -3.0).dominant_states, std::vector<std::string>{"x2"});
  t << -1.3, 1.0, 0.51, -2.7;
  const auto both = colibri::ComputeModes(t, {"x1", "x2"}, Eigen::VectorXd::Ones(2));
  const colibri::Mode& m = ModeAt(both, -1.0);
  EXPECT_EQ(m.dominant_states, (std::vector<std::string>{"x1", "x2"}));
  ASSERT_EQ(m.dominant_participation.size(), 2u);
  EXPECT_NEAR(m.dominant_participation[0], 0.85, 1e-12);
  EXPECT_NEAR(m.dominant_participation[1], 0.15, 1e-12);
}

// A DC motor in its simplest physical form (SPEC, the Malpica model with no
// friction, no gear and its inertia counted in the rotor's): the rotor speed Ω
// is its differential state,
//     I_r Ω̇ = (K_e/R_a)(V − K_e Ω) − Q_A,
// V the mixer's voltage effector, Q_A the rotor's torque state.
class TestDcMotor final : public colibri::Block {
 public:
  TestDcMotor(const std::string& name, const std::string& rotor, double ke, double ra,
              double inertia, double omega0)
      : Block(name), ke_(ke), ra_(ra), inertia_(inertia) {
    colibri::StateSpec s;
    s.name = name + ".omega";
    s.unit = "rad/s";
    s.initial = omega0;
    s.scale = omega0;
    s.residual_scale = ke * ke / ra * omega0;
    DeclareState(s);
    DeclareRef(name + ".voltage");
    DeclareRef(rotor + ".torque");
  }
  std::string type_name() const override { return "TestDcMotor"; }
  template <typename T>
  void Residual(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* r) const {
    r[0] = inertia_ * in.xdot(0) - ((ke_ / ra_) * (in.ref(0) - ke_ * in.x(0)) - in.ref(1));
  }
  template <typename T>
  void Outputs(const colibri::EvalContext&, const colibri::LocalView<T>&, T*) const {}
  COLIBRI_AUTODIFF_BLOCK()
  double ke_, ra_, inertia_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(TestDcMotor)

// Notional motor: K_e 0.017 V s/rad (≈ 560 RPM/V), R_a 0.1 Ω; the rotor's
// I_r 2.5e-5 kg m² (quadrotor::Options).
constexpr double kKe = 0.017, kRa = 0.1, kIr = 2.5e-5;

// The example quadrotor with each rotor in speed mode `state`, driven by a
// TestDcMotor whose voltage is a mixer effector (about K_e times the rad/s
// gains of the speed mixer, since Ω ≈ V/K_e), and the same SAS.
std::unique_ptr<Aircraft> DcMotorQuadrotor() {
  using colibri::RotationSense;
  auto ac = std::make_unique<Aircraft>();
  struct R {
    const char* name;
    double x, y;
    RotationSense sense;
  };
  const double arm = quadrotor::kArm;
  const R rotors[4] = {{"rotor1", arm, arm, RotationSense::kCcw},
                       {"rotor2", -arm, -arm, RotationSense::kCcw},
                       {"rotor3", arm, -arm, RotationSense::kCw},
                       {"rotor4", -arm, arm, RotationSense::kCw}};
  colibri::RigidBodyConfig body;
  body.mass = 1.5;
  body.inertia = Eigen::Vector3d(0.029, 0.029, 0.055).asDiagonal();
  body.drag_area = Eigen::Vector3d(0.01, 0.01, 0.02);
  for (const R& r : rotors) body.load_sources.push_back(r.name);
  ac->Add(std::make_unique<colibri::RigidBody>(body));
  for (int i = 0; i < 4; ++i) {
    const R& r = rotors[i];
    const std::string motor = "motor" + std::to_string(i + 1);
    colibri::DiskRotorConfig c = quadrotor::RotorConfig(r.name, r.x, r.y, r.sense, {});
    c.speed = colibri::SpeedSource::State(motor + ".omega", 620.0);
    ac->Add(std::make_unique<colibri::DiskRotor>(c));
    ac->Add(std::make_unique<TestDcMotor>(motor, r.name, kKe, kRa, kIr, 620.0));
  }
  for (const char* in : {"lat", "lon", "col", "ped"}) ac->AddInput({in, "-", 0.0, "pilot input"});
  colibri::MixerConfig mix;
  for (const char* in : {"lat", "lon", "col", "ped"}) mix.signals.push_back(std::string("sas.") + in);
  mix.k.resize(4, 4);
  mix.bias = Eigen::VectorXd::Constant(4, 10.9);  // V: K_e 620 + R_a Q/K_e
  for (int i = 0; i < 4; ++i) {
    const R& r = rotors[i];
    mix.effectors.push_back({"motor" + std::to_string(i + 1) + ".voltage", "V", 0.0, 16.8});
    mix.k(i, 0) = kKe * (r.y < 0 ? 50.0 : -50.0);
    mix.k(i, 1) = kKe * (r.x > 0 ? 50.0 : -50.0);
    mix.k(i, 2) = kKe * 100.0;
    mix.k(i, 3) = kKe * (r.sense == RotationSense::kCcw ? 50.0 : -50.0);
  }
  ac->Add(std::make_unique<colibri::Mixer>(mix));
  colibri::SasConfig sas;
  sas.inputs = {"lat", "lon", "col", "ped"};
  sas.feedback = {"body.p", "body.q", "body.r", "body.phi", "body.theta"};
  sas.gains = Eigen::MatrixXd::Zero(4, 5);
  sas.gains(0, 0) = 0.5;
  sas.gains(0, 3) = 2.0;
  sas.gains(1, 1) = 0.5;
  sas.gains(1, 4) = 2.0;
  sas.gains(3, 2) = 3.0;
  ac->Add(std::make_unique<colibri::Sas>(sas));
  ac->Finalize();
  return ac;
}

bool IsMotorSpeed(const std::string& s) {
  return s.rfind("motor", 0) == 0 && s.size() > 6 && s.compare(s.size() - 6, 6, ".omega") == 0;
}

TEST(DominantStates, DcMotorModesAreLabelledWithTheMotorSpeeds) {
  auto ac = DcMotorQuadrotor();
  const OperatingPoint op = TrimLevel(*ac, 0.0);
  // The motor pole, from the motor row alone: a = (K_e²/R_a + dQ_A/dΩ)/I_r
  // with dQ_A/dΩ ≈ 2 Q/Ω for a fixed-pitch rotor in hover (Q ∝ Ω²):
  // (0.00289 + 2 · Q/620)/2.5e-5 ≈ 120 1/s. The body modes are below 10 1/s,
  // so the four motor modes are the real ones with |λ| in [a/2, 2a] (the
  // couplings through the airframe and the SAS move them by tens of per cent).
  const double q = op.x[ac->StateIndex("rotor1.torque")];
  const double w = op.x[ac->StateIndex("motor1.omega")];
  const double a = (kKe * kKe / kRa + 2.0 * q / w) / kIr;
  auto motor_modes = [&](const LinearModel& lm) {
    std::vector<colibri::Mode> out;
    for (const auto& m : lm.modes)
      if (m.eigenvalue.imag() == 0.0 && m.frequency > 0.5 * a && m.frequency < 2.0 * a)
        out.push_back(m);
    return out;
  };
  LinearizeOptions bare_options;
  bare_options.bare_airframe = true;
  const LinearModel bare = colibri::Linearize(*ac, op, bare_options);
  const LinearModel sas = colibri::Linearize(*ac, op);

  // The premise: by scaled eigenvector magnitude (the rule before, |v_k| /
  // scale_k, Ω's scale being 620 rad/s and a body rate's 1 rad/s) some motor
  // mode's largest entry is a body state.
  {
    Eigen::EigenSolver<Eigen::MatrixXd> es(bare.A);
    bool body_first = false;
    for (long k = 0; k < bare.A.rows(); ++k) {
      const std::complex<double> lambda = es.eigenvalues()[k];
      if (lambda.imag() != 0.0 || std::abs(lambda) < 0.5 * a || std::abs(lambda) > 2.0 * a) continue;
      long best = 0;
      double top = -1.0;
      for (long i = 0; i < bare.A.rows(); ++i) {
        const double v = std::abs(es.eigenvectors()(i, k)) /
                         ac->state(ac->StateIndex(bare.states[static_cast<size_t>(i)])).scale;
        if (v > top) top = v, best = i;
      }
      body_first |= !IsMotorSpeed(bare.states[static_cast<size_t>(best)]);
    }
    EXPECT_TRUE(body_first);
  }

  // Bare airframe: the motors only feel the airframe through Q_A, and each
  // motor mode is the motors' alone — every dominant state a motor speed.
  const auto bm = motor_modes(bare);
  ASSERT_EQ(bm.size(), 4u);
  for (const auto& m : bm) {
    ASSERT_FALSE(m.dominant_states.empty());
    for (const auto& name : m.dominant_states) EXPECT_TRUE(IsMotorSpeed(name)) << m.eigenvalue << ' ' << name;
    // Four motors sharing a mode of the symmetric layout: factors about 1/4
    // each (between 0.2 and 0.3 for the three listed).
    for (double p : m.dominant_participation) {
      EXPECT_GT(p, 0.2);
      EXPECT_LT(p, 0.3);
    }
  }
  // With the SAS the yaw-rate loop runs through the motor voltages (ped from
  // r, gain 3), so the yaw rate genuinely shares the yaw-differential motor
  // mode (factor ≈ 0.2, like each motor's); still every motor mode is named
  // by at least two motor speeds, and its largest factor is no body rate's
  // by more than a hair.
  const auto sm = motor_modes(sas);
  ASSERT_EQ(sm.size(), 4u);
  for (const auto& m : sm) {
    const long motors = std::count_if(m.dominant_states.begin(), m.dominant_states.end(), IsMotorSpeed);
    EXPECT_GE(motors, 2) << m.eigenvalue;
    ASSERT_EQ(m.dominant_participation.size(), m.dominant_states.size());
    double top_motor = 0.0;
    for (size_t k = 0; k < m.dominant_states.size(); ++k)
      if (IsMotorSpeed(m.dominant_states[k])) top_motor = std::max(top_motor, m.dominant_participation[k]);
    EXPECT_GT(top_motor, 0.9 * m.dominant_participation.front()) << m.eigenvalue;
  }
}

// ---------------------------------------------------------------------------
// 5. Index-1 check
// ---------------------------------------------------------------------------

// A first-order lag ẏ = −y + z whose algebraic state z is defined by either
//   regular:   z − k u = 0        (index 1: A = −1, B = k, δz = k δu)
//   singular:  y − u   = 0        (z absent from its own row: index 2)
class LagBlock final : public colibri::Block {
 public:
  LagBlock(bool regular, double gain) : Block("lag"), regular_(regular), gain_(gain) {
    colibri::StateSpec y;
    y.name = "lag.y";
    DeclareState(y);
    colibri::StateSpec z;
    z.name = "lag.z";
    z.kind = colibri::StateKind::kAlgebraic;
    DeclareState(z);
    DeclareRef("u");
  }
  std::string type_name() const override { return "Lag"; }

  template <typename T>
  void Residual(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* r) const {
    r[0] = in.xdot(0) + in.x(0) - in.x(1);
    r[1] = regular_ ? T(in.x(1) - gain_ * in.ref(0)) : T(in.x(0) - in.ref(0));
  }
  template <typename T>
  void Outputs(const colibri::EvalContext&, const colibri::LocalView<T>&, T*) const {}

  COLIBRI_AUTODIFF_BLOCK()

  bool regular_;
  double gain_;
};

COLIBRI_DEFINE_AUTODIFF_BLOCK(LagBlock)

std::unique_ptr<Aircraft> LagAircraft(bool regular) {
  auto ac = std::make_unique<Aircraft>();
  ac->AddInput({"u", "-", 0.0, "test input"});
  ac->Add(std::make_unique<LagBlock>(regular, 2.5));
  ac->Finalize();
  return ac;
}

TEST(LinearizeIndex, RegularAlgebraicRowIsEliminated) {
  auto ac = LagAircraft(true);
  LinearizeOptions lo;
  lo.outputs = {"lag.z"};
  const LinearModel lm = colibri::Linearize(*ac, ac->DefaultOperatingPoint(), lo);
  ASSERT_EQ(lm.states, std::vector<std::string>{"lag.y"});
  // Hand elimination: z = 2.5 u, ẏ = −y + 2.5 u. Exact in floating point.
  EXPECT_EQ(lm.A(0, 0), -1.0);
  EXPECT_EQ(lm.B(0, 0), 2.5);
  EXPECT_EQ(lm.C(0, 0), 0.0);
  EXPECT_EQ(lm.D(0, 0), 2.5);
}

TEST(LinearizeIndex, AlgebraicStateMissingFromItsRowIsRejected) {
  auto ac = LagAircraft(false);
  // M = [∂F/∂ẏ | ∂F/∂z] = [[1, −1], [0, 0]]: rank 1, null space (ẏ, z) = (1, 1).
  COLIBRI_EXPECT_THROW_WITH(colibri::Linearize(*ac, ac->DefaultOperatingPoint()),
                            colibri::SolverError, "not index 1", "lag.z", "rank 1 of 2");
}

}  // namespace

namespace {

// Neutral states (SPEC §6.3 "options drop the neutral ψ states"): in hover the
// horizontal position x, y and the heading ψ feed no other state's derivative
// (ψ feeds only ẋ and ẏ) and no output, so leaving the three out changes no
// other entry of A or B.
TEST(LinearizeNeutral, DroppingNeutralStatesKeepsTheRestExact) {
  auto ac = quadrotor::Build();
  const colibri::TrimResult t = colibri::Trim(*ac, colibri::TrimSpec{});
  const colibri::LinearModel full = colibri::Linearize(*ac, t.op);
  colibri::LinearizeOptions o;
  o.drop_states = {"body.x", "body.y", "body.psi"};
  const colibri::LinearModel part = colibri::Linearize(*ac, t.op, o);
  ASSERT_EQ(part.states.size(), full.states.size() - 3);
  for (size_t i = 0; i < part.states.size(); ++i) {
    const size_t fi = std::find(full.states.begin(), full.states.end(), part.states[i]) - full.states.begin();
    EXPECT_EQ(part.B.row(static_cast<long>(i)), full.B.row(static_cast<long>(fi)));
    for (size_t j = 0; j < part.states.size(); ++j) {
      const size_t fj = std::find(full.states.begin(), full.states.end(), part.states[j]) - full.states.begin();
      EXPECT_EQ(part.A(static_cast<long>(i), static_cast<long>(j)),
                full.A(static_cast<long>(fi), static_cast<long>(fj)));
    }
  }
  // --drop-neutral finds x, y and ψ (the body.z column is not zero: density
  // falls with altitude, so thrust and hence ẇ depend on z).
  o.drop_states.clear();
  o.drop_neutral = true;
  const colibri::LinearModel n = colibri::Linearize(*ac, t.op, o);
  EXPECT_EQ(n.states.size(), full.states.size() - 3);
  for (const char* s : {"body.x", "body.y", "body.psi"})
    EXPECT_EQ(std::find(n.states.begin(), n.states.end(), s), n.states.end()) << s;
  // A state something depends on cannot be dropped; the message says what.
  o.drop_neutral = false;
  o.drop_states = {"body.theta"};
  COLIBRI_EXPECT_THROW_WITH(colibri::Linearize(*ac, t.op, o), colibri::ConfigError,
                            "cannot drop 'body.theta'", "not neutral", "d/dt body.u");
  // In hover ẋ_E = R_EB V does not depend on the heading at V = 0
  // (∂ẋ/∂ψ = −u sin ψ − v cos ψ, zero to the trim's round-off): ψ alone may go.
  o.drop_states = {"body.psi"};
  EXPECT_EQ(colibri::Linearize(*ac, t.op, o).states.size(), full.states.size() - 1);
  // An output on a state makes it non-neutral.
  o.drop_states = {"body.x", "body.y", "body.psi"};
  o.outputs = {"body.x"};
  COLIBRI_EXPECT_THROW_WITH(colibri::Linearize(*ac, t.op, o), colibri::ConfigError,
                            "cannot drop 'body.x'", "output body.x");
  o.outputs.clear();
  o.drop_states = {"rotor1.thrust"};
  COLIBRI_EXPECT_THROW_WITH(colibri::Linearize(*ac, t.op, o), colibri::ConfigError,
                            "not a differential state");
}

}  // namespace
