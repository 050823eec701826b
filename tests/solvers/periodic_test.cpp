// Verification of the periodic machinery (src/solvers/periodic.cpp): periodic
// trim by harmonic balance with each rotor averaged over its own revolution or
// over the report's window (SPEC §6.1, report Fig. 6), the exact Jacobians of
// the reduced system, time marching from the periodic trim, and the
// time-invariant linear model by harmonic decomposition or multiblade
// coordinates (SPEC §6.3).
//
// The test system is a "toy rotor" with a closed-form periodic solution: an
// azimuth clock ψ̇ − Ω = 0 and, per blade k (azimuth ψ_k = ψ + 2πk/N_b), a
// forced, damped oscillator in dimensional time
//     β̈_k + 2ζνΩ β̇_k + ν²Ω² β_k = F cos ψ_k,
// and an algebraic load L − Σ_k β_k² = 0 (nonlinear: it carries 2/rev content
// for a two-bladed rotor). A summing block S − Σ_i L_i = 0 plays the airframe.
// With β_k = Re(Z e^{iψ_k}): Z = F / (Ω² (ν² − 1 + 2iζν)), so
//     β1c = Re Z, β1s = −Im Z, mean L = N_b |Z|²/2.
// Optionally (`filter` σ > 0) the toy also owns two *rotor states* (periodic
// in ψ, StateSpec::blade = −1), an "inflow" w lagging the blades' loads and a
// load P that multiplies it with the 2/rev of the azimuth:
//     ẇ + σ w − Σ_k β_k² = 0,    P − w cos 2ψ = 0,
// and, with a `partner`, Q − w_partner cos 2ψ = 0 (a cross-rotor read). For
// N_b = 2, Σ β_k² = |Z|² + Re(Z² e^{2iψ}) (ψ_1 = ψ + π), so with ẇ = Ω ∂w/∂ψ
//     w = |Z|²/σ + Re(C e^{2iψ}),  C = Z²/(σ + 2iΩ),   mean P = Re(C)/2:
// a mean made of the 2/rev of w and of the azimuth, which plain averaging of
// w (w = |Z|²/σ) drops.

#include "colibri/solvers/periodic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "colibri/core/block.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/core/rotation.hpp"
#include "colibri/solvers/linearize.hpp"
#include "colibri/solvers/simulate.hpp"
#include "colibri/solvers/trim.hpp"
#include "support/bladed_quadrotor.hpp"
#include "support/matchers.hpp"

namespace colibri {
namespace {

struct ToyConfig {
  std::string name;
  int blades = 2;
  double omega = 100.0;  // rad/s
  double nu = 1.15, zeta = 0.2;
  double force = 5e3;    // rad/s²
  double psi0 = 0.0;
  double filter = 0.0;   // σ [1/s]: > 0 adds the rotor states w, P
  bool filter_periodic = true;  // false: w, P declared without a clock (plain averages)
  std::string partner;   // a toy whose w this one reads (adds Q)
};

ToyConfig Toy(const std::string& name, int blades, double omega) {
  ToyConfig c;
  c.name = name;
  c.blades = blades;
  c.omega = omega;
  return c;
}

StateSpec Spec(const std::string& name, const std::string& unit,
               StateKind kind = StateKind::kDifferential) {
  StateSpec s;
  s.name = name;
  s.unit = unit;
  s.kind = kind;
  return s;
}

class ToyRotor final : public Block {
 public:
  explicit ToyRotor(ToyConfig c) : Block(c.name), c_(c) {
    StateSpec psi = Spec(name() + ".psi", "rad");
    psi.azimuth_clock = true;
    psi.absolute_tolerance_only = true;
    psi.initial = c.psi0;
    psi.residual_scale = c.omega;
    DeclareState(psi);
    for (int k = 0; k < c.blades; ++k) {
      StateSpec b = Spec(name() + ".beta_" + std::to_string(k + 1), "rad");
      b.clock = name() + ".psi";
      b.blade = k;
      b.num_blades = c.blades;
      b.scale = 0.1;
      DeclareState(b);
      StateSpec bd = Spec(name() + ".beta_dot_" + std::to_string(k + 1), "rad/s");
      bd.clock = b.clock;
      bd.blade = k;
      bd.num_blades = c.blades;
      bd.scale = 0.1 * c.omega;
      bd.residual_scale = c.omega * c.omega * 0.1;
      DeclareState(bd);
    }
    StateSpec l = Spec(name() + ".load", "rad^2", StateKind::kAlgebraic);
    l.scale = 0.01;
    l.residual_scale = 0.01;
    DeclareState(l);
    if (c.filter > 0.0) {
      StateSpec w = Spec(name() + ".w", "rad^2");
      StateSpec pp = Spec(name() + ".P", "rad^2", StateKind::kAlgebraic);
      StateSpec q = Spec(name() + ".Q", "rad^2", StateKind::kAlgebraic);
      for (StateSpec* r : {&w, &pp, &q}) {
        if (c.filter_periodic) r->clock = name() + ".psi";  // blade −1: a rotor state
        r->scale = 0.01;
        r->residual_scale = 0.01;
      }
      w.residual_scale = 1.0;  // the row's forcing Σ β_k² ~ |Z|² ~ 1
      DeclareState(w);
      DeclareState(pp);
      if (!c.partner.empty()) {
        DeclareState(q);
        DeclareRef(c.partner + ".w");
      }
    }
    ParamSpec om;
    om.name = name() + ".omega";
    om.unit = "rad/s";
    om.value = c.omega;
    DeclareParam(om);
  }
  std::string type_name() const override { return "ToyRotor"; }

  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    using std::cos;
    const T om = in.p(0);
    r[0] = in.xdot(0) - om;
    T sum = T(0);
    for (int k = 0; k < c_.blades; ++k) {
      const int i = 1 + 2 * k;
      const T psik = in.x(0) + 2.0 * M_PI * k / c_.blades;
      r[i] = in.xdot(i) - in.x(i + 1);
      r[i + 1] = in.xdot(i + 1) + 2.0 * c_.zeta * c_.nu * om * in.x(i + 1) +
                 c_.nu * c_.nu * om * om * in.x(i) - c_.force * cos(psik);
      sum += in.x(i) * in.x(i);
    }
    const int l = 1 + 2 * c_.blades;
    r[l] = in.x(l) - sum;
    if (c_.filter > 0.0) {
      const T c2 = cos(2.0 * in.x(0));
      r[l + 1] = in.xdot(l + 1) + c_.filter * in.x(l + 1) - sum;
      r[l + 2] = in.x(l + 2) - in.x(l + 1) * c2;
      if (!c_.partner.empty()) r[l + 3] = in.x(l + 3) - in.ref(0) * c2;
    }
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}

  // Closed-form periodic solution at speed om.
  std::complex<double> Z(double om) const {
    return c_.force / (om * om * std::complex<double>(c_.nu * c_.nu - 1.0, 2.0 * c_.zeta * c_.nu));
  }
  double MeanLoad(double om) const { return c_.blades * std::norm(Z(om)) / 2.0; }
  // w's 2/rev coefficient C and mean P = Re(C)/2 (N_b = 2, closed form above).
  std::complex<double> C(double om) const {
    return Z(om) * Z(om) / std::complex<double>(c_.filter, 2.0 * om);
  }
  const ToyConfig& config() const { return c_; }

  COLIBRI_AUTODIFF_BLOCK()
  ToyConfig c_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(ToyRotor)

class Sum final : public Block {
 public:
  explicit Sum(const std::vector<std::string>& loads) : Block("sum"), n_(static_cast<int>(loads.size())) {
    StateSpec s = Spec("sum.S", "rad^2", StateKind::kAlgebraic);
    s.scale = 0.01;
    s.residual_scale = 0.01;
    DeclareState(s);
    for (const auto& l : loads) DeclareRef(l);
  }
  std::string type_name() const override { return "Sum"; }
  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = in.x(0);
    for (int i = 0; i < n_; ++i) r[0] -= in.ref(i);
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}
  COLIBRI_AUTODIFF_BLOCK()
  int n_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(Sum)

struct Toys {
  std::unique_ptr<Aircraft> ac = std::make_unique<Aircraft>();
  std::vector<const ToyRotor*> rotors;
};

Toys MakeToys(const std::vector<ToyConfig>& cs) {
  Toys t;
  std::vector<std::string> loads;
  for (const auto& c : cs) {
    t.rotors.push_back(&t.ac->Add(std::make_unique<ToyRotor>(c)));
    loads.push_back(c.name + ".load");
  }
  t.ac->Add(std::make_unique<Sum>(loads));
  t.ac->Finalize();
  return t;
}

TrimSpec StandSpec() {
  TrimSpec s;
  s.body = "none";  // no rigid body: nothing for the flight condition to set
  s.tolerance = 1e-10;
  return s;
}

double State(const Aircraft& ac, const OperatingPoint& op, const std::string& n) {
  return op.x[ac.StateIndex(n)];
}

// Harmonic coefficient of a blade state in a periodic trim result.
double Harmonic(const Aircraft& ac, const TrimResult& r, const std::string& name) {
  for (size_t k = 0; k < r.unknown_names.size(); ++k)
    if (r.unknown_names[k] == name) return r.unknowns[static_cast<long>(k)];
  ADD_FAILURE() << "no unknown " << name << " in " << ac.num_states() << " states";
  return 0.0;
}

// Two rotors at incommensurate speeds (137.3/100 is not a ratio of small
// integers), a two-bladed and a three-bladed one.
std::vector<ToyConfig> Dissimilar() {
  ToyConfig a = Toy("toy1", 2, 100.0);
  ToyConfig b = Toy("toy2", 3, 137.3);
  b.nu = 1.3;
  b.psi0 = 0.4;
  return {a, b};
}

TEST(PeriodicTrim, HarmonicBalanceReproducesTheClosedFormOrbitAtDissimilarSpeeds) {
  Toys t = MakeToys(Dissimilar());
  const Aircraft& ac = *t.ac;
  const TrimResult r = Trim(ac, StandSpec());
  ASSERT_TRUE(r.converged) << r.message;
  for (int i = 0; i < 2; ++i) {
    const ToyRotor& toy = *t.rotors[i];
    const std::string n = toy.name();
    const std::complex<double> z = toy.Z(toy.config().omega);
    for (int k = 1; k <= toy.config().blades; ++k) {
      const std::string b = n + ".beta_" + std::to_string(k);
      // The harmonics are in each blade's own azimuth, so every blade has
      // β1c = Re Z, β1s = −Im Z (closed form above). The oscillator is linear,
      // so harmonic balance is exact: only round-off and the trim tolerance
      // (1e-10 on rows scaled by 0.1 Ω²) remain — 1e-9 of |Z| ≈ 0.3 rad.
      EXPECT_NEAR(Harmonic(ac, r, b + ".c1"), z.real(), 1e-9 * std::abs(z)) << b;
      EXPECT_NEAR(Harmonic(ac, r, b + ".s1"), -z.imag(), 1e-9 * std::abs(z)) << b;
      EXPECT_NEAR(Harmonic(ac, r, b + ".h0"), 0.0, 1e-9 * std::abs(z)) << b;
      EXPECT_NEAR(Harmonic(ac, r, b + ".c2"), 0.0, 1e-9 * std::abs(z)) << b;
    }
    // The load's mean over the rotor's own revolution, N_b |Z|²/2 (closed form).
    EXPECT_NEAR(State(ac, r.op, n + ".load"), toy.MeanLoad(toy.config().omega),
                1e-9 * toy.MeanLoad(toy.config().omega));
  }
  // The airframe row sums both rotors' own-revolution means exactly.
  const double exact = t.rotors[0]->MeanLoad(100.0) + t.rotors[1]->MeanLoad(137.3);
  EXPECT_NEAR(State(ac, r.op, "sum.S"), exact, 1e-9 * exact);
  // The result point is at the initial azimuths with ψ̇ = Ω (clock rows kept in
  // the point though dropped from the trim), and blade states on the orbit:
  // β_1(ψ0) = Re(Z e^{iψ0}).
  EXPECT_DOUBLE_EQ(State(ac, r.op, "toy2.psi"), 0.4);
  EXPECT_NEAR(r.op.xdot[ac.StateIndex("toy2.psi")], 137.3, 1e-12);
  const std::complex<double> z2 = t.rotors[1]->Z(137.3);
  EXPECT_NEAR(State(ac, r.op, "toy2.beta_1"), (z2 * std::polar(1.0, 0.4)).real(),
              1e-9 * std::abs(z2));
}

TEST(PeriodicTrim, SolvesForARotorSpeedThroughItsClock) {
  // Free toy2's speed parameter and ask for a total load: the trim must find
  // Ω2 from mean L2(Ω2) = S − mean L1, i.e. through dΩ/dy of the clock row
  // (report Fig. 6: rotor speeds "set by the trim").
  Toys t = MakeToys(Dissimilar());
  const Aircraft& ac = *t.ac;
  const double om2 = 150.0;
  const double target = t.rotors[0]->MeanLoad(100.0) + t.rotors[1]->MeanLoad(om2);
  TrimSpec s = StandSpec();
  s.free = {"toy2.omega"};
  s.targets = {{"sum.S", target}};
  const TrimResult r = Trim(ac, s);
  ASSERT_TRUE(r.converged) << r.message;
  // mean L ∝ Ω⁻⁴, so a target met to the trim tolerance (1e-10 on a row
  // scaled by max(1, S)·1e-3) fixes Ω to well below 1e-9 relative.
  EXPECT_NEAR(r.op.p[ac.ParamIndex("toy2.omega")], om2, 1e-9 * om2);
  EXPECT_NEAR(r.op.xdot[ac.StateIndex("toy2.psi")], om2, 1e-9 * om2);
  EXPECT_LE(r.iterations, 20);  // Newton-like convergence needs the exact chain rule
}

TEST(PeriodicTrim, ReportWindowIsExactForCommensurateAndBiasedForIncommensurateSpeeds) {
  // The report's window: T = 2π/Ω_min, Δt = 2π/(M Ω_max). With Ω2 = 2 Ω1
  // rotor 2 completes exactly two revolutions in the window and both rules
  // agree; with 137.3/100 it completes 1.373 and its 2/rev load ripple is not
  // averaged out.
  for (const double om2 : {200.0, 137.3}) {
    std::vector<ToyConfig> cs = Dissimilar();
    cs[1].omega = om2;
    cs[1].blades = 2;  // two blades: L2 = |Z|²(1 + cos(2ψ + 2 arg Z)), a 2/rev ripple of |Z|²
    Toys t = MakeToys(cs);
    TrimSpec own = StandSpec(), window = StandSpec();
    window.periodic.averaging = AveragingRule::kReportWindow;
    const TrimResult a = Trim(*t.ac, own);
    const TrimResult b = Trim(*t.ac, window);
    ASSERT_TRUE(a.converged) << a.message;
    ASSERT_TRUE(b.converged) << b.message;
    const double sa = State(*t.ac, a.op, "sum.S"), sb = State(*t.ac, b.op, "sum.S");
    const double exact = t.rotors[0]->MeanLoad(100.0) + t.rotors[1]->MeanLoad(om2);
    EXPECT_NEAR(sa, exact, 1e-9 * exact);  // own revolution: exact (closed form)
    const double ripple = std::norm(t.rotors[1]->Z(om2));
    if (om2 == 200.0) {
      // Whole revolutions for both: the window's rectangle rule with 2M
      // samples of rotor 2's revolution is exact for its 2/rev ripple.
      EXPECT_NEAR(sb, exact, 1e-9 * exact);
    } else {
      // The mean of cos(2ψ + φ) over 1.373 revolutions is at most
      // 1/(2π·1.373) in magnitude (an integral of cos over 2·2π·1.373 rad,
      // divided by that length, is ≤ 2/(4π·1.373)); it is also not zero here.
      // Measured: |S_window − S_exact| / ripple, printed for the record.
      const double err = std::abs(sb - exact) / ripple;
      std::printf("report window: |S_window - S_exact| = %.3e (%.3f of the 2/rev ripple)\n",
                  std::abs(sb - exact), err);
      EXPECT_GT(err, 1e-3);
      EXPECT_LT(err, 1.0 / (2.0 * M_PI * 1.373) + 1e-6);
    }
  }
}

// Central differences of the reduced residual (step h = 1e-6 relative):
// the truncation error O(h²) stays below 1e-6 of the column's scale, and the
// round-off of a difference of residuals of size |F| is ~ε|F|/h; the bound is
// their sum (with a factor 10 on the round-off for the sums over samples).
void ExpectJacobianMatchesDifferences(const HarmonicSystem& hs, OperatingPoint op) {
  HarmonicWorkspace ws = hs.MakeWorkspace();
  SystemJacobians j;
  const EvalContext ctx = hs.Context(0.0);
  hs.Jacobians(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), &j, ws);
  const int n = hs.num_states();
  auto residual = [&](const OperatingPoint& q) {
    Eigen::VectorXd r(n);
    hs.Residual(ctx, q.xdot.data(), q.x.data(), q.u.data(), q.p.data(), r.data(), ws);
    return r;
  };
  for (int pass = 0; pass < 3; ++pass) {
    const int cols = pass == 2 ? hs.num_params() : n;
    for (int c = 0; c < cols; ++c) {
      OperatingPoint a = op, b = op;
      Eigen::VectorXd* va = pass == 0 ? &a.x : pass == 1 ? &a.xdot : &a.p;
      Eigen::VectorXd* vb = pass == 0 ? &b.x : pass == 1 ? &b.xdot : &b.p;
      const double h = 1e-6 * std::max(1.0, std::abs((*va)[c]));
      (*va)[c] += h;
      (*vb)[c] -= h;
      const Eigen::VectorXd fd = (residual(a) - residual(b)) / (2.0 * h);
      const Eigen::MatrixXd& ex = pass == 0 ? j.dx : pass == 1 ? j.dxdot : j.dp;
      const double scale = std::max(1.0, fd.cwiseAbs().maxCoeff());
      const double fmax = std::max(residual(a).cwiseAbs().maxCoeff(), 1.0);
      EXPECT_LT((fd - ex.col(c)).cwiseAbs().maxCoeff(), 1e-6 * scale + 10.0 * 2.2e-16 * fmax / h)
          << (pass == 0 ? "d/dY " : pass == 1 ? "d/dYdot " : "d/dp ")
          << (pass == 2 ? hs.param(c).name : hs.state(c).name);
    }
  }
}

TEST(HarmonicSystem, JacobiansAreExactForBothAveragingRules) {
  Toys t = MakeToys(Dissimilar());
  for (const AveragingRule rule : {AveragingRule::kOwnRevolution, AveragingRule::kReportWindow}) {
    PeriodicOptions o;
    o.averaging = rule;
    o.harmonics = 2;
    o.azimuth_points = 12;
    const HarmonicSystem hs(*t.ac, o);
    OperatingPoint op = hs.Reduce(t.ac->DefaultOperatingPoint());
    // A point off the orbit, with every coordinate and rate non-zero.
    for (int i = 0; i < hs.num_states(); ++i) {
      op.x[i] += 0.01 * std::sin(1.0 + i);
      op.xdot[i] += 0.02 * std::cos(2.0 + i);
    }
    op.xdot[hs.StateIndex("toy1.psi")] = 100.0;
    op.xdot[hs.StateIndex("toy2.psi")] = 137.3;
    ExpectJacobianMatchesDifferences(hs, op);
  }
}

TEST(PeriodicLinearization, HarmonicDecompositionShiftsEachBladeModeByMultiplesOfOmega) {
  // One blade is an LTI oscillator, eigenvalues λ = Ω(−ζν ± iν√(1−ζ²)). In
  // harmonic coordinates x = X₀ + Σ (X_nc cos nψ + X_ns sin nψ) the same
  // motion appears shifted, λ + i n Ω for n = −H … H: the decomposition of an
  // LTI system is exact and block diagonal, so each eigenvalue is found to
  // round-off (1e-8 of |λ|).
  ToyConfig c = Toy("toy", 1, 100.0);
  Toys t = MakeToys({c});
  const TrimResult r = Trim(*t.ac, StandSpec());
  ASSERT_TRUE(r.converged) << r.message;
  LinearizeOptions lo;
  lo.periodic.harmonics = 2;
  lo.periodic.azimuth_points = 12;
  const LinearModel lm = Linearize(*t.ac, r.op, lo);
  // States: ψ (neutral, eigenvalue 0) and 2 × (2H + 1) = 10 blade harmonics.
  ASSERT_EQ(lm.A.rows(), 11);
  const double om = 100.0, nu = 1.15, zeta = 0.2;
  const std::complex<double> lam(-zeta * nu * om, nu * std::sqrt(1 - zeta * zeta) * om);
  for (int n = -2; n <= 2; ++n)
    for (const auto& l : {lam, std::conj(lam)}) {
      const std::complex<double> want = l + std::complex<double>(0.0, n * om);
      double best = 1e300;
      for (const auto& m : lm.modes) best = std::min(best, std::abs(m.eigenvalue - want));
      EXPECT_LT(best, 1e-8 * std::abs(lam)) << "n = " << n;
    }
  // The clock row in deviation form (report eq. (9)): δψ̇ = δΩ, and Ω is a
  // constant parameter here, so ψ is neutral: a zero row and column.
  const int ipsi = static_cast<int>(std::find(lm.states.begin(), lm.states.end(), "toy.psi") -
                                    lm.states.begin());
  ASSERT_LT(ipsi, 11);
  // (Zero to the round-off of the index-1 elimination, ε·Ω ≈ 2e-14 1/s.)
  EXPECT_LT(lm.A.row(ipsi).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(PeriodicLinearization, MultibladeCoordinatesAreTheSpecialCaseForThreeBlades) {
  // Three identical LTI blades at one speed: multiblade coordinates give the
  // collective mode at λ and the cyclic pair at λ ± iΩ (the fixed-frame view
  // of the same blade mode), a subset of the harmonic decomposition's
  // eigenvalues λ + inΩ; exact to round-off here (LTI blades, 1e-8 |λ|).
  ToyConfig c = Toy("toy", 3, 100.0);
  Toys t = MakeToys({c});
  const TrimResult r = Trim(*t.ac, StandSpec());
  ASSERT_TRUE(r.converged) << r.message;
  LinearizeOptions lo;
  lo.periodic.coordinates = BladeCoordinates::kMultiblade;
  const LinearModel mbc = Linearize(*t.ac, r.op, lo);
  ASSERT_EQ(mbc.A.rows(), 1 + 2 * 3);  // ψ + (β, β̇) × (0, 1c, 1s)
  const double om = 100.0, nu = 1.15, zeta = 0.2;
  const std::complex<double> lam(-zeta * nu * om, nu * std::sqrt(1 - zeta * zeta) * om);
  for (int n = -1; n <= 1; ++n)
    for (const auto& l : {lam, std::conj(lam)}) {
      const std::complex<double> want = l + std::complex<double>(0.0, n * om);
      double best = 1e300;
      for (const auto& m : mbc.modes) best = std::min(best, std::abs(m.eigenvalue - want));
      EXPECT_LT(best, 1e-8 * std::abs(lam)) << "n = " << n;
    }
  // Two blades have no cyclic multiblade coordinates: a clear error.
  Toys two = MakeToys({Toy("toy", 2, 100.0)});
  COLIBRI_EXPECT_THROW_WITH(Linearize(*two.ac, Trim(*two.ac, StandSpec()).op, lo), ConfigError,
                            "at least three blades");
}

TEST(PeriodicSimulation, MarchingFromThePeriodicTrimStaysOnTheOrbit) {
  Toys t = MakeToys(Dissimilar());
  const Aircraft& ac = *t.ac;
  const TrimResult r = Trim(ac, StandSpec());
  ASSERT_TRUE(r.converged) << r.message;
  SimulationOptions so;
  so.duration = 0.2;  // ≈ 3 and 4.4 revolutions
  so.output_interval = 0.01;
  so.relative_tolerance = 1e-8;
  so.absolute_tolerance = 1e-8;
  const TimeHistory th = Simulate(ac, r.op, {}, so);
  const std::complex<double> z = t.rotors[1]->Z(137.3);
  const Eigen::VectorXd psi = th.Series("toy2.psi"), beta = th.Series("toy2.beta_2");
  for (size_t k = 0; k < th.time.size(); ++k) {
    const double tt = th.time[k];
    // ψ = ψ0 + Ω t exactly (report eq. (2)); the clock is weighed by an
    // absolute tolerance only, 1e-8 rad per step, ~1e-6 rad over the run.
    EXPECT_NEAR(psi[static_cast<long>(k)], 0.4 + 137.3 * tt, 1e-6);
    // Blade 2 of 3 at ψ + 2π/3 follows Re(Z e^{iψ_2}): the trim's orbit is a
    // periodic solution, so time marching from it stays on it, to the
    // integration tolerance (1e-8 relative) accumulated over ~2000 steps.
    EXPECT_NEAR(beta[static_cast<long>(k)],
                (z * std::polar(1.0, psi[static_cast<long>(k)] + 2.0 * M_PI / 3.0)).real(),
                1e-5 * std::abs(z));
  }
  // The step never exceeded the azimuth increment of the fastest rotor
  // (10 deg at 137.3 rad/s = 1.27 ms): at least 0.2 s / 1.27 ms = 157 steps.
  EXPECT_GE(th.stats.steps, 157);
}

// ---------------------------------------------------------------------------
// Rotor states (StateSpec::blade = −1): inflow-like states and loads whose rows
// are periodic in their rotor's azimuth.
// ---------------------------------------------------------------------------

TEST(PeriodicRotorStates, HarmonicBalanceKeepsTheMeanOfTwoPerRevProducts) {
  ToyConfig c = Toy("toy", 2, 100.0);
  c.filter = 50.0;
  Toys t = MakeToys({c});
  const Aircraft& ac = *t.ac;
  const TrimResult r = Trim(ac, StandSpec());
  ASSERT_TRUE(r.converged) << r.message;
  const ToyRotor& toy = *t.rotors[0];
  const double z2 = std::norm(toy.Z(100.0));
  const std::complex<double> cc = toy.C(100.0);
  // w = |Z|²/σ + Re(C e^{2iψ}) (closed form in the file comment): harmonic
  // balance of a linear row forced by 0 and 2/rev content is exact, so only
  // the trim tolerance (1e-10 on rows scaled by 1, i.e. 1e-10 in w·σ) and
  // round-off remain; 1e-9 of |C| ≈ 4e-3 (observed below 1e-12).
  EXPECT_NEAR(Harmonic(ac, r, "toy.w.h0"), z2 / 50.0, 1e-9 * std::abs(cc));
  EXPECT_NEAR(Harmonic(ac, r, "toy.w.c2"), cc.real(), 1e-9 * std::abs(cc));
  EXPECT_NEAR(Harmonic(ac, r, "toy.w.s2"), -cc.imag(), 1e-9 * std::abs(cc));
  EXPECT_NEAR(Harmonic(ac, r, "toy.w.c1"), 0.0, 1e-9 * std::abs(cc));
  // mean P = Re(C)/2: the product of w's 2/rev with cos 2ψ, sampled at
  // M = 24 > 4 + 2 points, is averaged exactly; same tolerance.
  EXPECT_NEAR(Harmonic(ac, r, "toy.P.h0"), 0.5 * cc.real(), 1e-9 * std::abs(cc));
  // The result point holds the orbit at ψ0 = 0 (not the mean): w(0) = |Z|²/σ + Re C.
  EXPECT_NEAR(State(ac, r.op, "toy.w"), z2 / 50.0 + cc.real(), 1e-9 * std::abs(cc));
  // The plain name of a rotor state names its revolution mean (trim targets,
  // linear-model outputs); a blade state has no such alias.
  const HarmonicSystem hs(ac, PeriodicOptions{});
  EXPECT_EQ(hs.FindState("toy.w"), hs.FindState("toy.w.h0"));
  EXPECT_GE(hs.FindState("toy.w"), 0);
  COLIBRI_EXPECT_THROW_WITH(hs.StateIndex("toy.beta_1"), ConfigError, "toy.beta_1.h0");

  // Contrast: the same toy with w, P declared without a clock (plain averages,
  // the treatment the rotor's inflow and loads had before) has w = |Z|²/σ and
  // mean P = w̄ · mean(cos 2ψ) = 0: it drops exactly the coupling above.
  c.filter_periodic = false;
  Toys avg = MakeToys({c});
  const TrimResult ra = Trim(*avg.ac, StandSpec());
  ASSERT_TRUE(ra.converged) << ra.message;
  EXPECT_LT(std::abs(State(*avg.ac, ra.op, "toy.P")), 1e-6 * std::abs(cc));
}

TEST(PeriodicRotorStates, HarmonicDecompositionShiftsTheRotorStateModeByMultiplesOfOmega) {
  // ẇ + σ w = Σ β_k² is LTI in w with eigenvalue −σ; in harmonics of ψ its
  // coordinates W₀, W_nc, W_ns have −σ + i n Ω, n = −H … H (the blades drive
  // w but not the reverse: the spectrum is the blades' λ + inΩ and these).
  // Exact to round-off (1e-8 of σ). Averaged, w would have −σ only.
  ToyConfig c = Toy("toy", 1, 100.0);
  c.filter = 50.0;
  Toys t = MakeToys({c});
  const TrimResult r = Trim(*t.ac, StandSpec());
  ASSERT_TRUE(r.converged) << r.message;
  LinearizeOptions lo;
  lo.periodic.harmonics = 2;
  lo.periodic.azimuth_points = 12;
  const LinearModel lm = Linearize(*t.ac, r.op, lo);
  // ψ, 2 × 5 blade harmonics and the 5 differential harmonics of w (those of
  // the algebraic P are eliminated).
  ASSERT_EQ(lm.A.rows(), 16);
  for (int n = -2; n <= 2; ++n) {
    const std::complex<double> want(-50.0, n * 100.0);
    double best = 1e300;
    for (const auto& m : lm.modes) best = std::min(best, std::abs(m.eigenvalue - want));
    EXPECT_LT(best, 1e-8 * 50.0) << "n = " << n;
  }
  // Multiblade coordinates keep a rotor state's mean only (the
  // constant-coefficient model): three blades, ψ + 2 × 3 blade coordinates + W₀.
  ToyConfig c3 = Toy("toy", 3, 100.0);
  c3.filter = 50.0;
  Toys t3 = MakeToys({c3});
  lo.periodic.coordinates = BladeCoordinates::kMultiblade;
  const LinearModel mbc = Linearize(*t3.ac, Trim(*t3.ac, StandSpec()).op, lo);
  EXPECT_EQ(mbc.A.rows(), 1 + 2 * 3 + 1);
  EXPECT_EQ(std::count(mbc.states.begin(), mbc.states.end(), "toy.w.h0"), 1);
}

TEST(PeriodicRotorStates, CrossRotorReadsSeeThePartnersMeanAtIncommensurateSpeeds) {
  // toy2 (137.3 rad/s) reads toy1's w (100 rad/s): Q2 = w1 cos 2ψ2. Over time
  // the 2/rev of w1 and of ψ2 drift apart (2·137.3 ≠ 2·100), so the mean of
  // Q2 is w̄1 · mean(cos 2ψ2) = 0 whatever the phases. Sampling both rotors at
  // the same fraction of their revolutions would instead give
  // Re(C1 e^{2i(ψ1 − ψ2)})/2 ≈ 2e-3, which depends on the initial azimuths.
  for (const double psi2 : {0.0, 0.7}) {
    std::vector<ToyConfig> cs = Dissimilar();
    cs[1].blades = 2;
    cs[1].psi0 = psi2;
    for (ToyConfig& c : cs) c.filter = 50.0;
    cs[1].partner = "toy1";
    Toys t = MakeToys(cs);
    const TrimResult r = Trim(*t.ac, StandSpec());
    ASSERT_TRUE(r.converged) << r.message;
    const double c1 = std::abs(t.rotors[0]->C(100.0));
    // Zero to the trim tolerance (1e-10 on a row scaled by 0.01): 1e-9 of |C1|.
    EXPECT_NEAR(Harmonic(*t.ac, r, "toy2.Q.h0"), 0.0, 1e-9 * c1) << "psi2 = " << psi2;
    // Its 2/rev coefficients are w̄1 (cos 2ψ2 = cos 2ψ2): Q2.c2 = |Z1|²/σ.
    EXPECT_NEAR(Harmonic(*t.ac, r, "toy2.Q.c2"), std::norm(t.rotors[0]->Z(100.0)) / 50.0,
                1e-9 * c1);
  }
  // The cross-rotor Jacobian (through the partner's means) is exact as well.
  std::vector<ToyConfig> cs = Dissimilar();
  for (ToyConfig& c : cs) c.filter = 50.0;
  cs[1].partner = "toy1";
  Toys t = MakeToys(cs);
  for (const AveragingRule rule : {AveragingRule::kOwnRevolution, AveragingRule::kReportWindow}) {
    PeriodicOptions o;
    o.averaging = rule;
    o.harmonics = 2;
    o.azimuth_points = 12;
    const HarmonicSystem hs(*t.ac, o);
    OperatingPoint op = hs.Reduce(t.ac->DefaultOperatingPoint());
    for (int i = 0; i < hs.num_states(); ++i) {
      op.x[i] += 0.01 * std::sin(1.0 + i);
      op.xdot[i] += 0.02 * std::cos(2.0 + i);
    }
    op.xdot[hs.StateIndex("toy1.psi")] = 100.0;
    op.xdot[hs.StateIndex("toy2.psi")] = 137.3;
    ExpectJacobianMatchesDifferences(hs, op);
  }
}

TEST(PeriodicRotorStates, DeclarationsAreChecked) {
  // A block's periodic states share one clock.
  class TwoClocks final : public Block {
   public:
    TwoClocks() : Block("two") {
      for (const char* n : {"two.psi_a", "two.psi_b"}) {
        StateSpec p = Spec(n, "rad");
        p.azimuth_clock = true;
        DeclareState(p);
      }
      StateSpec a = Spec("two.a", "-"), b = Spec("two.b", "-");
      a.clock = "two.psi_a";
      b.clock = "two.psi_b";
      DeclareState(a);
      DeclareState(b);
    }
    std::string type_name() const override { return "TwoClocks"; }

   protected:
    void DoCalcResidual(const EvalContext&, const LocalView<double>& in, double* r) const override {
      for (int i = 0; i < 4; ++i) r[i] = in.xdot(i);
    }
  };
  Aircraft ac;
  ac.Add(std::make_unique<TwoClocks>());
  COLIBRI_EXPECT_THROW_WITH(ac.Finalize(), ConfigError, "share one clock");
}

// ---------------------------------------------------------------------------
// Free derivatives in the periodic trim (TrimSpec::free_derivatives).
// ---------------------------------------------------------------------------

// A non-periodic first-order state drained by the squares of blade angles:
//     ṡ + k Σ_r β_r² = 0
// (β_r the first blade of rotor r). Periodic in its inputs but not itself: its
// row is averaged, and a trim can only hold it with ṡ free, one constant over
// the revolutions, ṡ = −k Σ_r mean(β_r²) = −k Σ_r |Z_r|²/2 for β_r =
// Re(Z_r e^{iψ_r}) (the toy's closed-form orbit; the mean of cos² over a
// revolution is 1/2, and the M = 24 samples of the 2/rev part sum to zero).
class Drain final : public Block {
 public:
  Drain(const std::vector<std::string>& blades, double k)
      : Block("drain"), n_(static_cast<int>(blades.size())), k_(k) {
    StateSpec s = Spec("drain.s", "-");
    s.initial = 1.0;
    s.residual_scale = 1e-4;  // k |Z|² ≈ 1e-3 · 0.1 1/s
    DeclareState(s);
    for (const auto& b : blades) DeclareRef(b);
  }
  std::string type_name() const override { return "Drain"; }
  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = in.xdot(0);
    for (int i = 0; i < n_; ++i) r[0] += k_ * in.ref(i) * in.ref(i);
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}
  COLIBRI_AUTODIFF_BLOCK()
  int n_;
  double k_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(Drain)

constexpr double kDrain = 1e-3;  // 1/s per rad²

Toys MakeToysWithDrain(const std::vector<ToyConfig>& cs) {
  Toys t;
  std::vector<std::string> loads, blades;
  for (const auto& c : cs) {
    t.rotors.push_back(&t.ac->Add(std::make_unique<ToyRotor>(c)));
    loads.push_back(c.name + ".load");
    blades.push_back(c.name + ".beta_1");
  }
  t.ac->Add(std::make_unique<Sum>(loads));
  t.ac->Add(std::make_unique<Drain>(blades, kDrain));
  t.ac->Finalize();
  return t;
}

TEST(PeriodicFreeDerivatives, DrainRateIsTheRevolutionMeanAtDissimilarSpeeds) {
  Toys t = MakeToysWithDrain(Dissimilar());
  const Aircraft& ac = *t.ac;
  TrimSpec s = StandSpec();
  s.free_derivatives = {"drain.s"};
  const TrimResult r = Trim(ac, s);
  ASSERT_TRUE(r.converged) << r.message;
  double expected = 0.0;
  for (const ToyRotor* toy : t.rotors) expected -= kDrain * std::norm(toy->Z(toy->config().omega)) / 2.0;
  // Harmonics exact to 1e-9 |Z| (HarmonicBalance… above), so each mean β² to
  // 2e-9 |Z|²; the drain row itself to 1e-10 · 1e-4 1/s: 1e-8 relative.
  ASSERT_EQ(r.free_derivatives.size(), 1u);
  EXPECT_EQ(r.free_derivatives[0].first, "drain.s");
  EXPECT_NEAR(r.free_derivatives[0].second, expected, 1e-8 * std::abs(expected));
  // Held at its guess; its ẋ is that constant in the aircraft point too.
  EXPECT_EQ(State(ac, r.op, "drain.s"), 1.0);
  EXPECT_EQ(r.op.xdot[ac.StateIndex("drain.s")], r.free_derivatives[0].second);
  EXPECT_NE(std::find(r.unknown_names.begin(), r.unknown_names.end(), "d/dt(drain.s)"),
            r.unknown_names.end());
  EXPECT_NE(r.message.find("d/dt(drain.s)"), std::string::npos) << r.message;
  // The blades' orbit is the closed form, untouched by the drain (which only
  // reads them): toy2's first-harmonic cosine, as without a drain.
  const std::complex<double> z2 = t.rotors[1]->Z(137.3);
  EXPECT_NEAR(Harmonic(ac, r, "toy2.beta_1.c1"), z2.real(), 1e-9 * std::abs(z2));
  const std::string text = DescribeTrimProblem(ac, s);
  EXPECT_NE(text.find("free derivatives (1): drain.s"), std::string::npos) << text;
}

TEST(PeriodicFreeDerivatives, BladedQuadrotorClimbsAsFreeClimbRateSays) {
  // The four individual-blade rotors at four speeds (support/bladed_quadrotor.hpp)
  // with the collective fixed 0.1 above hover (+0.01 rad of θ0 on every
  // rotor) and body.z's derivative free: a steady climb. free_climb_rate
  // reaches it by dropping F(body.z) instead of adding ż as an unknown; both
  // trims hold their rows to 1e-8, so their climb rates agree far below the
  // 1e-6 m/s compared.
  auto ac = bladed_quadrotor::Build();
  const TrimResult hover = Trim(*ac, TrimSpec{});
  ASSERT_TRUE(hover.converged) << hover.message;
  OperatingPoint guess = hover.op;
  guess.u[ac->InputIndex("col")] += 0.1;
  TrimSpec s;
  s.fixed = {"col"};
  s.free_derivatives = {"body.z"};
  const TrimResult r = Trim(*ac, s, &guess);
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_EQ(r.free_derivatives.size(), 1u);
  const double zdot = r.free_derivatives[0].second;
  EXPECT_LT(zdot, -0.1);  // more collective climbs
  EXPECT_EQ(r.op.xdot[ac->StateIndex("body.z")], zdot);
  EXPECT_EQ(State(*ac, r.op, "body.z"), State(*ac, hover.op, "body.z"));  // held
  // ż is the kinematic row's (R_EB V)_z at the trimmed attitude and velocity
  // (row scale 1 m/s, held to 1e-8; compared at 1e-7).
  const Eigen::Matrix3d rot = RotationEarthFromBody(
      State(*ac, r.op, "body.phi"), State(*ac, r.op, "body.theta"), State(*ac, r.op, "body.psi"));
  const Eigen::Vector3d v(State(*ac, r.op, "body.u"), State(*ac, r.op, "body.v"),
                          State(*ac, r.op, "body.w"));
  EXPECT_NEAR((rot * v)[2], zdot, 1e-7);
  TrimSpec f;
  f.fixed = {"col"};
  f.free_climb_rate = true;
  const TrimResult o = Trim(*ac, f, &guess);
  ASSERT_TRUE(o.converged) << o.message;
  EXPECT_NEAR(o.op.xdot[ac->StateIndex("body.z")], zdot, 1e-6);
}

TEST(PeriodicFreeDerivatives, PeriodicStatesAndClocksAreRefused) {
  std::vector<ToyConfig> cs = Dissimilar();
  cs[0].filter = 50.0;  // toy1 gets the rotor states w (differential) and P
  Toys t = MakeToysWithDrain(cs);
  auto with = [](const std::string& name) {
    TrimSpec s = StandSpec();
    s.free_derivatives = {name};
    return s;
  };
  // A blade state, one of its harmonics, a rotor state: periodic in the azimuth.
  COLIBRI_EXPECT_THROW_WITH(Trim(*t.ac, with("toy1.beta_1")), ConfigError, "'toy1.beta_1'",
                            "periodic", "toy1.psi");
  COLIBRI_EXPECT_THROW_WITH(Trim(*t.ac, with("toy1.beta_1.c1")), ConfigError,
                            "'toy1.beta_1.c1'", "periodic");
  COLIBRI_EXPECT_THROW_WITH(Trim(*t.ac, with("toy1.w")), ConfigError, "'toy1.w'", "periodic");
  // The clock: its derivative is the rotor speed.
  COLIBRI_EXPECT_THROW_WITH(Trim(*t.ac, with("toy2.psi")), ConfigError, "'toy2.psi'",
                            "azimuth clock");
  // Algebraic, and unknown.
  COLIBRI_EXPECT_THROW_WITH(Trim(*t.ac, with("sum.S")), ConfigError, "'sum.S'", "algebraic");
  COLIBRI_EXPECT_THROW_WITH(Trim(*t.ac, with("drain.q")), ConfigError, "'drain.q'",
                            "no state has that name");
}

TEST(PeriodicProgress, TheTrimReportsItsIterationsAsAPeriodicTrim) {
  Toys t = MakeToys(Dissimilar());
  TrimSpec s = StandSpec();
  std::vector<ProgressReport> reports;
  s.progress = [&](const ProgressReport& r) { reports.push_back(r); };
  const TrimResult r = Trim(*t.ac, s);
  ASSERT_TRUE(r.converged) << r.message;
  // One report per Ceres iteration (0 … iterations), then `finished`.
  ASSERT_EQ(reports.size(), static_cast<size_t>(r.iterations) + 2);
  for (size_t k = 0; k < reports.size(); ++k) {
    EXPECT_EQ(reports[k].task, "periodic trim");
    EXPECT_EQ(reports[k].finished, k + 1 == reports.size());
    if (k + 1 < reports.size()) {
      EXPECT_EQ(reports[k].detail.rfind("iteration " + std::to_string(k) + ",", 0), 0u)
          << reports[k].detail;
    }
  }
}

TEST(PeriodicProgress, TheLinearizationReportsItsSamples) {
  Toys t = MakeToys(Dissimilar());
  const TrimResult r = Trim(*t.ac, StandSpec());
  ASSERT_TRUE(r.converged) << r.message;
  LinearizeOptions o;
  std::vector<ProgressReport> reports;
  o.progress = [&](const ProgressReport& p) { reports.push_back(p); };
  const LinearModel lm = Linearize(*t.ac, r.op, o);
  // M = 24 samples (PeriodicOptions default), each 1/20th of them reported
  // (every sample here: 24/20 → 1), then the eigenvalues, then `finished`.
  ASSERT_EQ(reports.size(), 24u + 2u);
  for (size_t k = 0; k < reports.size(); ++k) {
    EXPECT_EQ(reports[k].task, "linearize");
    if (k > 0) {
      EXPECT_GT(reports[k].fraction, reports[k - 1].fraction);
    }
    EXPECT_EQ(reports[k].finished, k + 1 == reports.size());
  }
  EXPECT_EQ(reports[23].detail, "Jacobian: azimuth sample 24 of 24");
  EXPECT_EQ(reports.back().fraction, 1.0);
  // Watching changes nothing: the same A without a callback, bit for bit.
  const LinearModel quiet = Linearize(*t.ac, r.op, {});
  EXPECT_EQ(quiet.A, lm.A);
}

TEST(PeriodicOptionsCheck, RejectsTooFewSamplesForTheHarmonics) {
  Toys t = MakeToys(Dissimilar());
  PeriodicOptions o;
  o.harmonics = 4;
  o.azimuth_points = 8;
  COLIBRI_EXPECT_THROW_WITH(HarmonicSystem(*t.ac, o), ConfigError, "must exceed 2 x harmonics");
  TrimSpec s = StandSpec();
  s.periodic.coordinates = BladeCoordinates::kMultiblade;
  COLIBRI_EXPECT_THROW_WITH(Trim(*t.ac, s), ConfigError, "harmonic balance");
}

}  // namespace
}  // namespace colibri
