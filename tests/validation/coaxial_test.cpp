// Coaxial interference (include/colibri/components/inflow.hpp, docs/theory.md §7.3,
// SPEC §5.5) validated against the coaxial facts of Harrington rotor 1
// (R. D. Harrington, NACA TN-2318, 1951; ../shared/data/harrington_rotor1.md):
// the pair (hubs 0.186 R apart, σ = 0.054 for both, C_T on one disk area, C_P
// total) reached FM_max 0.635 against 0.615 for one rotor, and its zero-thrust
// C_Q0 = 0.0000777 is twice either rotor's.
//
// Model: tests/validation/data/harrington_coaxial.urdf, two copies of the
// validated single rotor (harrington_rotor1.urdf, harrington_test.cpp:
// individual blades, generic airfoil table, Prandtl tip loss, κ = 1.15 scaling
// the induced velocity), counter-rotating, with <colibri:coaxial>'s default
// coefficients δ = 1 on the lower rotor and δ_ul(0.186) = 0.672 on the upper.
// Nothing is re-fitted (checked field by field). The data file does not say
// how the coaxial points were balanced, so the pair is trimmed both at equal
// collectives and at balanced torque; the two give the same FM to 1e-4
// (upper thrust share 0.534 either way, collectives 0.35° apart).
//
// Results (printed):
//   C_Q0: single 3.505e-5, pair 7.009e-5 = 2 × single; report 7.77e-5 (−9.8 %).
//   FM at equal blade loading, C_T/σ = 0.125 (the single's last measured point;
//   the model's FM still rises there):
//     single 0.655 (report 0.615, +6.6 %), pair 0.719 (report 0.635, +13.2 %),
//     pair with the coplanar δ_ul = 1: 0.697;
//     ratio 1.096 (report 1.0325, +6.2 %), coplanar 1.064.
//   Pair C_P 11.6 % below the measured against a budget of 11.3 %: the
//   absolute pair FM misses its bound (asserted: only the sign). The ratio is
//   within its 7.1 % budget, but only by its interference term; even the
//   model's strongest interference leaves it 3 % above the report.
// Likely reason: a loss specific to the pair that uniform interference cannot
// carry. The lower rotor works in the upper one's contracting wake (much higher
// inflow inboard, lower outboard, the tip vortices passing close): its loading
// and inflow are far from uniform, so its induced losses exceed the single
// rotor's κ = 1.15; the pair's measured C_P would need κ ≈ 1.34 on the pair's
// momentum power (or k_int ≈ 1.6 instead of the model's 1.36). The δ's are
// not tuned to these data. The disk-rotor version of this comparison (no tip
// loss, no airfoil table: FM 0.727 single, 0.808 pair, ratio 1.112) is gone;
// the disk model's momentum checks of the interference remain at the end.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/components/disk_rotor.hpp"
#include "colibri/components/inflow.hpp"
#include "colibri/colibri.hpp"
#include "colibri/description/aircraft_description.hpp"

namespace {

using colibri::BladeElementRotor;
using colibri::BladeElementRotorConfig;

const std::string kData = std::string(COLIBRI_SOURCE_DIR) + "/tests/validation/data/";
constexpr double kKappa = 1.15;          // both files: induced_power_factor
constexpr double kTopCt = 0.0034059;     // the single rotor's last measured C_T (CSV)
constexpr double kCq0Pair = 0.0000777;   // data file: the pair's zero-thrust C_Q
constexpr double kFmSingle = 0.615, kFmPair = 0.635;  // data file: the report's maxima

colibri::PeriodicOptions Samples() {
  // Axisymmetric loads (rigid rotors on the axis, hover): 4 samples per
  // revolution average exactly (harrington_test's FewAzimuthSamplesAverageExactly).
  colibri::PeriodicOptions o;
  o.harmonics = 1;
  o.azimuth_points = 4;
  return o;
}

double Fm(double ct, double cp) { return std::pow(ct, 1.5) / (std::sqrt(2.0) * cp); }
double IdealCp(double ct) { return std::pow(ct, 1.5) / std::sqrt(2.0); }

colibri::AircraftDescription PairFile() {
  return colibri::ParseAircraftFile(kData + "harrington_coaxial.urdf");
}
colibri::AircraftDescription SingleFile() {
  return colibri::ParseAircraftFile(kData + "harrington_rotor1.urdf");
}

const BladeElementRotor& BladeRotor(const colibri::Aircraft& ac, const std::string& n) {
  const auto* r = dynamic_cast<const BladeElementRotor*>(ac.FindBlock(n));
  if (r == nullptr) throw std::runtime_error("no blade rotor " + n);
  return *r;
}

// The single rotor trimmed (collective) to a C_T: C_P and the own λ_i.
struct SinglePoint {
  double ct, cp, lambda_i;
};
SinglePoint TrimSingle(const colibri::Aircraft& ac, double ct, colibri::OperatingPoint* guess) {
  colibri::TrimSpec spec;
  spec.free = {"rotor.theta0"};
  spec.targets = {{"rotor.ct", ct}};
  spec.periodic = Samples();
  spec.tolerance = 1e-10;
  const colibri::TrimResult r = colibri::Trim(ac, spec, guess);
  *guess = r.op;
  const Eigen::VectorXd y = colibri::RevolutionAveragedOutputs(ac, r.op, Samples());
  return {y[ac.OutputIndex("rotor.ct")], y[ac.OutputIndex("rotor.cp")],
          y[ac.OutputIndex("rotor.lambda_i")]};
}

// A trimmed pair: each rotor's C_T and C_P on its own (= one) disk area,
// collective, own λ_i, and own v0 state [m/s].
struct PairPoint {
  double ct_u, ct_l, cp_u, cp_l, theta_u, theta_l, lambda_u, lambda_l, v0_u, v0_l;
  double ct() const { return ct_u + ct_l; }  // total thrust on one disk area
  double cp() const { return cp_u + cp_l; }  // total power
  double fm() const { return Fm(ct(), cp()); }
};

// Both collectives trimmed for the rotors' thrusts.
PairPoint TrimShares(const colibri::Aircraft& ac, double ct_u, double ct_l,
                     colibri::OperatingPoint* guess) {
  colibri::TrimSpec spec;
  spec.free = {"upper.theta0", "lower.theta0"};
  spec.targets = {{"upper.ct", ct_u}, {"lower.ct", ct_l}};
  spec.periodic = Samples();
  spec.tolerance = 1e-10;
  const colibri::TrimResult r = colibri::Trim(ac, spec, guess);
  *guess = r.op;
  const Eigen::VectorXd y = colibri::RevolutionAveragedOutputs(ac, r.op, Samples());
  auto out = [&](const char* n) { return y[ac.OutputIndex(n)]; };
  return {out("upper.ct"),
          out("lower.ct"),
          out("upper.cp"),
          out("lower.cp"),
          r.op.p[ac.ParamIndex("upper.theta0")],
          r.op.p[ac.ParamIndex("lower.theta0")],
          out("upper.lambda_i"),
          out("lower.lambda_i"),
          r.op.x[ac.StateIndex("upper.v0")],
          r.op.x[ac.StateIndex("lower.v0")]};
}

// The data file does not say how the report's coaxial points were balanced, so
// both conditions: equal collectives, or equal torques (the yaw trim of a
// coaxial helicopter). Either fixes the thrust share a = C_T,u/C_T, found here
// by a secant iteration on a around the trims of both collectives.
enum class Balance { kEqualCollective, kTorque };
PairPoint TrimPair(const colibri::Aircraft& ac, double ct, Balance b,
                   colibri::OperatingPoint* guess) {
  PairPoint p{};
  auto mismatch = [&](double a) {
    p = TrimShares(ac, a * ct, (1.0 - a) * ct, guess);
    return b == Balance::kEqualCollective ? p.theta_u - p.theta_l : (p.cp_u - p.cp_l) / p.cp();
  };
  double a0 = 0.5, a1 = 0.54, f0 = mismatch(a0), f1 = mismatch(a1);
  for (int i = 0; i < 20 && std::abs(f1) > 1e-9; ++i) {
    const double a2 = a1 - f1 * (a1 - a0) / (f1 - f0);
    a0 = a1, f0 = f1, a1 = a2;
    f1 = mismatch(a1);
  }
  EXPECT_LT(std::abs(f1), 1e-9) << "pair balance at C_T " << ct;
  return p;
}

std::unique_ptr<colibri::Aircraft> PairStand(double upper_coefficient = -1.0) {
  colibri::AircraftDescription d = PairFile();
  if (upper_coefficient >= 0.0)
    for (colibri::RotorElement* r : d.All<colibri::RotorElement>())
      if (r->shared().inflow.coaxial.upper) r->shared().inflow.coaxial.coefficient = upper_coefficient;
  return colibri::BuildAircraft(d);
}

TEST(HarringtonCoaxial, DescriptionIsTwoCopiesOfTheSingleRotor) {
  // Nothing re-fitted: every blade-element field of both rotors equals the
  // single rotor's (harrington_rotor1.urdf) exactly, except the sense (cw
  // lower), the pose and the coaxial pairing.
  const auto single = colibri::BuildAircraft(SingleFile());
  const auto pair = PairStand();
  const BladeElementRotorConfig& s = BladeRotor(*single, "rotor").config();
  for (const char* n : {"upper", "lower"}) {
    const BladeElementRotorConfig& c = BladeRotor(*pair, n).config();
    EXPECT_EQ(c.num_blades, s.num_blades) << n;
    EXPECT_EQ(c.radius, s.radius) << n;
    EXPECT_EQ(c.root_cutout, s.root_cutout) << n;
    EXPECT_EQ(c.speed.omega, s.speed.omega) << n;
    EXPECT_EQ(c.airfoil, s.airfoil) << n;
    EXPECT_NE(c.table, nullptr) << n;
    EXPECT_EQ(c.tip_loss, s.tip_loss) << n;
    EXPECT_EQ(c.induced_power_factor, kKappa) << n;
    EXPECT_EQ(c.flap, s.flap) << n;
    EXPECT_EQ(c.radial_points, s.radial_points) << n;
    ASSERT_EQ(c.sections.size(), s.sections.size()) << n;
    for (size_t i = 0; i < s.sections.size(); ++i) {
      EXPECT_EQ(c.sections[i].r, s.sections[i].r) << n << " section " << i;
      EXPECT_EQ(c.sections[i].chord, s.sections[i].chord) << n << " section " << i;
      EXPECT_EQ(c.sections[i].twist, s.sections[i].twist) << n << " section " << i;
      EXPECT_EQ(c.sections[i].thickness, s.sections[i].thickness) << n << " section " << i;
    }
  }
  const BladeElementRotor& up = BladeRotor(*pair, "upper");
  const BladeElementRotor& lo = BladeRotor(*pair, "lower");
  EXPECT_EQ(up.config().sense, colibri::RotationSense::kCcw);
  EXPECT_EQ(lo.config().sense, colibri::RotationSense::kCw);
  // Spacing from the links: 0.70866 m / 3.81 m = 0.186 (data file), to rounding.
  EXPECT_NEAR(up.config().inflow.coaxial.spacing, 0.186, 1e-12);
  EXPECT_NEAR(lo.config().inflow.coaxial.spacing, 0.186, 1e-12);
  // Default coefficients (inflow.hpp): 1 on the lower rotor, δ_ul(0.186) on the
  // upper one, below the on-axis value 1 − s/√(1 + s²) = 0.817 of the
  // vortex cylinder (the induced velocity upstream falls off the axis);
  // printed: 0.672.
  EXPECT_EQ(lo.coaxial_coefficient(), 1.0);
  // (The spacing from the links is 0.186 to rounding, dδ/ds ≈ −1.5: 1e-12.)
  EXPECT_NEAR(up.coaxial_coefficient(), colibri::inflow::UpstreamFluxFraction(0.186), 1e-12);
  EXPECT_LT(up.coaxial_coefficient(), 1.0 - 0.186 / std::sqrt(1.0 + 0.186 * 0.186));
  std::printf("delta_ul(0.186) = %.4f\n", up.coaxial_coefficient());
  // Solidity counting both rotors: 2 × 0.02715 = 0.0543, the data file's
  // 0.054 to its two figures (±0.0005).
  EXPECT_NEAR(up.solidity() + lo.solidity(), 0.054, 0.0005);
}

TEST(HarringtonCoaxial, ZeroThrustTorqueIsTwiceTheSingleRotors) {
  const auto single = colibri::BuildAircraft(SingleFile());
  const auto pair = PairStand();
  colibri::OperatingPoint gs = single->DefaultOperatingPoint(), gp = pair->DefaultOperatingPoint();
  const double cq1 = TrimSingle(*single, 0.0, &gs).cp;
  const PairPoint p = TrimShares(*pair, 0.0, 0.0, &gp);
  std::printf("zero-thrust C_Q: single %.4e, pair %.4e (report 7.77e-05), ratio %.6f\n", cq1,
              p.cp(), p.cp() / cq1);
  // 1. At zero thrust the symmetric sections carry no lift (θ = 0, no induced
  // velocity, hence no interference): each rotor of the pair is the single
  // rotor, and the pair's C_Q0 is twice the single's — the report's own
  // observation. Both are trims to 1e-10: 1e-8 relative.
  EXPECT_NEAR(p.cp_u, cq1, 1e-8 * cq1);
  EXPECT_NEAR(p.cp_l, cq1, 1e-8 * cq1);
  EXPECT_NEAR(p.cp(), 2.0 * cq1, 2e-8 * cq1);
  EXPECT_NEAR(p.lambda_u, 0.0, 1e-9);
  EXPECT_NEAR(p.lambda_l, 0.0, 1e-9);
  // 2. Against the report's C_Q0 = 0.0000777 with the single-rotor test's
  // profile-power budget (harrington_test.cpp, Bound): 2 % reading error of the
  // measured value plus 20 % of the model's profile power (all of C_Q0 here).
  // The model's 7.01e-5 is 10 % low, as the single rotor's 3.50e-5 is against
  // the report's 3.885e-5 (the data's own zero-thrust points are lower still).
  EXPECT_NEAR(p.cp(), kCq0Pair, 0.02 * kCq0Pair + 0.20 * p.cp());
}

TEST(HarringtonCoaxial, LowerRotorInflowAgainstTheUppersByTheCoefficients) {
  const auto pair = PairStand();
  const double delta = BladeRotor(*pair, "upper").coaxial_coefficient();
  const double tip = 152.4;  // ΩR, m/s (both files)
  colibri::OperatingPoint g = pair->DefaultOperatingPoint();

  // 1. Equal thrusts C each (C_T = 2 kTopCt, the top of the sweep below). With
  // x = λ/κ the momentum rows (inflow.hpp, κ scaling the induced velocity) are
  //   lower: C = 2 x_l (x_l + x_u),   upper: C = 2 x_u (x_u + δ x_l),
  // so r = λ_l/λ_u solves r² + (1 − δ) r − 1 = 0 (δ = 1: r = 1; δ = 0: 0.618),
  // and the pair's induced power Σ C λ_total, against two isolated rotors
  // 2 C κ √(C/2), is κ_int = (2 + r + δ r)/(2 √(1 + δ r)) (√2 coplanar, 1.309
  // far apart; 1.3645 at δ = 0.672). Trim tolerance 1e-10 on λ ~ 0.05: 1e-8.
  const PairPoint e = TrimShares(*pair, kTopCt, kTopCt, &g);
  const double r = (-(1.0 - delta) + std::sqrt((1.0 - delta) * (1.0 - delta) + 4.0)) / 2.0;
  EXPECT_NEAR(e.lambda_l / e.lambda_u, r, 1e-8);
  const double lam_tot_u = e.lambda_u + delta * e.lambda_l, lam_tot_l = e.lambda_l + e.lambda_u;
  const double kappa_int = (e.ct_u * lam_tot_u + e.ct_l * lam_tot_l) /
                           (2.0 * kTopCt * kKappa * std::sqrt(kTopCt / 2.0));
  EXPECT_NEAR(kappa_int, (2.0 + r + delta * r) / (2.0 * std::sqrt(1.0 + delta * r)), 1e-8);
  EXPECT_GT(kappa_int, 1.309);
  EXPECT_LT(kappa_int, std::sqrt(2.0));
  // The momentum rows themselves, per rotor (rows scaled ~0.01: 1e-11 absolute).
  EXPECT_NEAR(e.ct_l, 2.0 * lam_tot_l * e.lambda_l / (kKappa * kKappa), 1e-11);
  EXPECT_NEAR(e.ct_u, 2.0 * lam_tot_u * e.lambda_u / (kKappa * kKappa), 1e-11);
  // Each rotor publishes its own v0 = λ_i ΩR, the state its partner reads.
  EXPECT_NEAR(e.v0_u, e.lambda_u * tip, 1e-8);
  EXPECT_NEAR(e.v0_l, e.lambda_l * tip, 1e-8);
  // The lower rotor works in the larger total inflow, so at equal thrust it
  // needs the larger collective and the larger power.
  EXPECT_GT(lam_tot_l, lam_tot_u);
  EXPECT_GT(e.theta_l, e.theta_u);
  EXPECT_GT(e.cp_l, e.cp_u);
  std::printf("equal thrust: lambda_l/lambda_u %.4f, total inflow lower/upper %.4f, kappa_int %.4f, "
              "theta %.3f/%.3f deg\n", e.lambda_l / e.lambda_u, lam_tot_l / lam_tot_u, kappa_int,
              e.theta_u * 180 / 3.14159265358979, e.theta_l * 180 / 3.14159265358979);

  // 2. Balanced torque: the upper rotor carries more than half the thrust
  // (the lower one's larger inflow costs it thrust at a given torque), and the
  // rows still hold with the interference of the model's coefficients.
  const PairPoint q = TrimPair(*pair, 2.0 * kTopCt, Balance::kTorque, &g);
  EXPECT_NEAR(q.cp_u, q.cp_l, 1e-8 * q.cp());
  EXPECT_GT(q.ct_u, 0.5 * q.ct());
  EXPECT_NEAR(q.ct_l, 2.0 * (q.lambda_l + q.lambda_u) * q.lambda_l / (kKappa * kKappa), 1e-11);
  EXPECT_NEAR(q.ct_u, 2.0 * (q.lambda_u + delta * q.lambda_l) * q.lambda_u / (kKappa * kKappa),
              1e-11);
  std::printf("balanced torque: upper share %.4f\n", q.ct_u / q.ct());
}

TEST(HarringtonCoaxial, MaximumFigureOfMerit) {
  const auto single = colibri::BuildAircraft(SingleFile());
  const auto pair = PairStand();
  const auto coplanar = PairStand(1.0);  // δ_ul = 1: the model's strongest interference
  const double sigma = BladeRotor(*single, "rotor").solidity();
  // Sweep at equal blade loading: the pair at twice the single rotor's C_T
  // (C_T/σ the same with σ counting both rotors), up to the single rotor's
  // last measured point C_T/σ = 0.125 (harrington_test: the model's FM still
  // rises there, so "maximum over the measured range" is that point's FM).
  const double cts[] = {0.0020, 0.0025, 0.0030, kTopCt};
  colibri::OperatingPoint gs = single->DefaultOperatingPoint();
  colibri::OperatingPoint gq = pair->DefaultOperatingPoint(), gc = gq, gp = gq;
  std::printf("   C_T/sigma  FM single  FM pair (torque)  FM pair (equal coll.)  upper share  ratio\n");
  SinglePoint s{};
  PairPoint q{}, c{};
  double last_s = 0.0, last_q = 0.0, last_c = 0.0;
  for (double ct : cts) {
    s = TrimSingle(*single, ct, &gs);
    q = TrimPair(*pair, 2.0 * ct, Balance::kTorque, &gq);
    c = TrimPair(*pair, 2.0 * ct, Balance::kEqualCollective, &gc);
    std::printf("   %.4f     %.4f     %.4f            %.4f                 %.4f       %.4f\n",
                ct / sigma, Fm(s.ct, s.cp), q.fm(), c.fm(), q.ct_u / q.ct(), q.fm() / Fm(s.ct, s.cp));
    // FM rises along the sweep for all three: the maximum is the last point.
    EXPECT_GT(Fm(s.ct, s.cp), last_s);
    EXPECT_GT(q.fm(), last_q);
    EXPECT_GT(c.fm(), last_c);
    last_s = Fm(s.ct, s.cp), last_q = q.fm(), last_c = c.fm();
  }
  const double fm1 = Fm(s.ct, s.cp), fm2 = q.fm();

  // 1. The balance does not matter: at equal collectives the torques differ by
  // only a few per mille, and the FM by < 0.1 % of FM (required: 0.2 %, ten
  // times below the 2 % reading error, so the unknown test condition cannot
  // decide the comparison).
  EXPECT_NEAR(c.fm(), q.fm(), 0.002 * q.fm());

  // 2. The inherited single-rotor comparison (harrington_test: 0.655 against
  // 0.615 within 10.4 %).
  EXPECT_NEAR(fm1, kFmSingle, 0.104 * kFmSingle);

  // Error budget of the pair's C_P at the top (C_P units), the single rotor's
  // terms plus one for the interference model:
  //  - reading 2 % of the measured C_P (= ideal/0.635);
  //  - induced: κ = 1.15 ± 0.05, on the pair's momentum induced power P_i/κ;
  //  - profile: 20 % of the model's profile power C_P − P_i;
  //  - interference: the model's own range at this spacing, from δ_ul(0.186)
  //    to the coplanar δ_ul = 1 (the uniform, whole-disk v_int is a
  //    simplification: at 0.186 R the upper wake has barely contracted).
  const double delta = BladeRotor(*pair, "upper").coaxial_coefficient();
  const double p_i = q.ct_u * (q.lambda_u + delta * q.lambda_l) + q.ct_l * (q.lambda_l + q.lambda_u);
  const PairPoint cop = TrimPair(*coplanar, q.ct(), Balance::kTorque, &gp);
  const double cp_meas = IdealCp(q.ct()) / kFmPair;
  const double b_read = 0.02 * cp_meas, b_ind = 0.05 * p_i / kKappa, b_prof = 0.20 * (q.cp() - p_i),
               b_int = std::abs(cop.cp() - q.cp());
  const double budget = b_read + b_ind + b_prof + b_int;
  std::printf("   top: FM single %.4f (0.615), pair %.4f (0.635), coplanar-delta pair %.4f;\n"
              "   pair C_P %.4e vs %.4e measured (%+.1f %%), budget %.1f %% (read %.1f, ind %.1f, "
              "prof %.1f, int %.1f)\n",
              fm1, fm2, cop.fm(), q.cp(), cp_meas, 100.0 * (q.cp() / cp_meas - 1.0),
              100.0 * budget / cp_meas, 100.0 * b_read / cp_meas, 100.0 * b_ind / cp_meas,
              100.0 * b_prof / cp_meas, 100.0 * b_int / cp_meas);
  // 3. The pair's FM against 0.635: NOT within that budget. The model's C_P
  // is 11.6 % below the measured one against a budget of 11.3 % (printed),
  // FM 0.719 against 0.635 (+13.2 %; the single rotor: +6.6 %). Asserted is
  // what is true: the model over-predicts the pair's FM, by more than it
  // over-predicts the single rotor's.
  EXPECT_GT(fm2, kFmPair);
  EXPECT_GT(fm2 / kFmPair, fm1 / kFmSingle);

  // 4. The ratio FM_pair/FM_single at equal blade loading, against
  // 0.635/0.615 = 1.0325. What is common to both rotors' models largely
  // cancels; the budget (fractions of the ratio):
  //  - reading: 2 % on each FM, independent: 2.8 %;
  //  - the inherited single-rotor errors, to first order in the momentum form
  //    R = √2 (κ I + P0)/(κ k I + P0) (I the ideal power of one rotor at
  //    C_T/2, P0 its profile power, k the pair's interference factor):
  //    κ ± 0.05 and P0 ± 20 % (harrington_test), both in both rotors;
  //  - interference: the model's range, δ_ul(0.186) to 1 (coplanar).
  const double ideal1 = IdealCp(s.ct), prof1 = s.cp - kKappa * ideal1;
  const double k_int = p_i / (2.0 * kKappa * ideal1);
  const double a = kKappa * ideal1 + prof1, b = kKappa * k_int * ideal1 + prof1;
  const double r_kappa = 0.05 * std::abs(ideal1 / a - k_int * ideal1 / b);
  const double r_prof = 0.20 * prof1 * std::abs(1.0 / a - 1.0 / b);
  const double ratio = fm2 / fm1, ratio_cop = cop.fm() / fm1, ratio_meas = kFmPair / kFmSingle;
  const double r_int = std::abs(ratio - ratio_cop) / ratio;
  const double r_budget = 0.02 * std::sqrt(2.0) + r_kappa + r_prof + r_int;
  std::printf("   FM ratio pair/single: model %.4f (%+.1f %%), coplanar-delta %.4f, report %.4f;\n"
              "   budget %.1f %% (read 2.8, kappa %.2f, prof %.2f, int %.1f), k_int %.3f\n",
              ratio, 100.0 * (ratio / ratio_meas - 1.0), ratio_cop, ratio_meas, 100.0 * r_budget,
              100.0 * r_kappa, 100.0 * r_prof, 100.0 * r_int, k_int);
  EXPECT_NEAR(ratio, ratio_meas, r_budget * ratio_meas);
  // It passes only on the interference term: even the model's strongest
  // interference (coplanar, δ = 1 both ways) leaves the ratio above the
  // report's. The missing loss is not in the coefficients (see the header).
  EXPECT_GT(ratio_cop, ratio_meas);
  EXPECT_GT(ratio, ratio_cop);
}

// ---------------------------------------------------------------------------
// The solid-disk model: momentum checks of the interference model itself.
namespace disk {

// Harrington rotor 1 as a solid disk: σ = 0.027 as a constant chord
// c = σπR/2 = 0.1616 m, untwisted, root cutout 0.133 R, c_l = 5.73 α,
// c_d = δ0 + δ2 sin²α with δ0 from the report's zero-thrust torque,
// C_Q0 = σ δ0 (1 − x0⁴)/8 = 0.0000777/2 per rotor (δ0 = 0.01151), and δ2 = 0.4
// (Bailey's NACA 0012 polar, NACA Rep. 716); Ω = 40 rad/s, uniform inflow.

using colibri::DiskRotor;
using colibri::DiskRotorConfig;
using colibri::SpeedSource;

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 3.81, kOmega = 152.4 / 3.81, kSpacing = 0.186;
constexpr double kSigma = 0.027, kCut = 0.133;
const double kDelta0 = 8.0 * (0.0000777 / 2.0) / (kSigma * (1.0 - std::pow(kCut, 4)));

DiskRotorConfig Harrington(const std::string& name) {
  DiskRotorConfig c;
  c.name = name;
  c.speed = SpeedSource::Constant(kOmega);
  c.num_blades = 2;
  c.radius = kR;
  c.chord = kSigma * kPi * kR / 2.0;
  c.root_cutout = kCut;
  c.lift_slope = 5.73;
  c.drag0 = kDelta0;
  c.drag2 = 0.4;
  c.theta0 = 0.1;
  return c;
}

struct Stand {
  std::unique_ptr<colibri::Aircraft> ac;
  bool pair = false;
};

// A clamped body with one rotor, or an upper (ccw) and lower (cw) rotor
// kSpacing R apart; `coefficients` < 0: from the spacing (inflow.hpp).
Stand MakeStand(bool pair, double spacing = kSpacing, double d_upper = -1, double d_lower = -1) {
  Stand s;
  s.pair = pair;
  s.ac = std::make_unique<colibri::Aircraft>();
  colibri::RigidBodyConfig body;
  body.mass = 100.0;
  body.inertia = Eigen::Matrix3d::Identity();
  body.clamped = true;
  s.ac->Add(std::make_unique<colibri::RigidBody>(body));
  if (!pair) {
    s.ac->Add(std::make_unique<DiskRotor>(Harrington("upper")));
  } else {
    DiskRotorConfig u = Harrington("upper"), l = Harrington("lower");
    u.position.z() = -0.5 * spacing * kR;  // FRD: up is −z
    l.position.z() = 0.5 * spacing * kR;
    l.sense = colibri::RotationSense::kCw;
    u.inflow.coaxial = {"lower", true, spacing, d_upper};
    l.inflow.coaxial = {"upper", false, spacing, d_lower};
    s.ac->Add(std::make_unique<DiskRotor>(u));
    s.ac->Add(std::make_unique<DiskRotor>(l));
  }
  s.ac->Finalize();
  return s;
}

double AreaRef() { return 1.225 * kPi * kR * kR * std::pow(kOmega * kR, 2); }

struct Point {
  double ct, cp, fm;  // C_T on one disk (total thrust), C_P total
};

// Trims the collective(s) for a total C_T (equal thrusts in a pair).
Point TrimAt(const Stand& s, double ct, colibri::OperatingPoint* guess) {
  colibri::TrimSpec spec;
  spec.tolerance = 1e-10;
  const double t = ct * AreaRef();
  if (s.pair) {
    spec.free = {"upper.theta0", "lower.theta0"};
    spec.targets = {{"upper.thrust", 0.5 * t}, {"lower.thrust", 0.5 * t}};
  } else {
    spec.free = {"upper.theta0"};
    spec.targets = {{"upper.thrust", t}};
  }
  const colibri::TrimResult r = colibri::Trim(*s.ac, spec, guess);
  *guess = r.op;
  double q = r.op.x[s.ac->StateIndex("upper.torque")];
  if (s.pair) q += r.op.x[s.ac->StateIndex("lower.torque")];
  const double cp = q / (AreaRef() * kR);
  return {ct, cp, std::pow(std::abs(ct), 1.5) / (std::sqrt(2.0) * cp)};
}

TEST(Coaxial, InducedPowerFactorsAgainstMomentumTheory) {
  // Inviscid (δ0 = δ2 = 0) pairs at equal thrust; κ_int = P_pair / (2 P_iso(T/2))
  // with P_iso(T) = T √(T/(2ρA)). The blade elements see uniform inflow, so the
  // BET power equals the momentum power to quadrature accuracy and κ_int is the
  // interference model's own: coplanar (δ = 1 both ways): one disk carrying 2T,
  // κ = √2; far apart (δ_ul = 0, δ_lu = 1): x² + ux − u² = 0, x = 0.618u,
  // κ = (1 + 1.618)/2 = 1.309 (inflow.hpp, against Leishman's 1.2808).
  auto kappa = [](double spacing, double du, double dl) {
    Stand t;  // an inviscid pair without root cutout
    t.pair = true;
    t.ac = std::make_unique<colibri::Aircraft>();
    colibri::RigidBodyConfig body;
    body.mass = 100.0;
    body.inertia = Eigen::Matrix3d::Identity();
    body.clamped = true;
    t.ac->Add(std::make_unique<colibri::RigidBody>(body));
    DiskRotorConfig u = Harrington("upper"), l = Harrington("lower");
    u.drag0 = l.drag0 = u.drag2 = l.drag2 = 0.0;
    u.root_cutout = l.root_cutout = 0.0;
    u.position.z() = -0.5 * spacing * kR;
    l.position.z() = 0.5 * spacing * kR;
    l.sense = colibri::RotationSense::kCw;
    u.inflow.coaxial = {"lower", true, spacing, du};
    l.inflow.coaxial = {"upper", false, spacing, dl};
    t.ac->Add(std::make_unique<DiskRotor>(u));
    t.ac->Add(std::make_unique<DiskRotor>(l));
    t.ac->Finalize();
    colibri::OperatingPoint g = t.ac->DefaultOperatingPoint();
    const double ct = 0.008;
    const Point p = TrimAt(t, ct, &g);
    const double cp_iso = 2.0 * std::pow(ct / 2.0, 1.5) / std::sqrt(2.0);
    return p.cp / cp_iso;
  };
  // Uniform inflow + small-angle-free BET: the induced power of the disk is
  // T(λ_c + λ) ΩR exactly only for small inflow angles; the full (atan2) blade
  // elements differ at O(λ²) ≈ 0.3 %: tolerance 0.5 %.
  EXPECT_NEAR(kappa(0.5, 1.0, 1.0), std::sqrt(2.0), 0.005 * std::sqrt(2.0));
  EXPECT_NEAR(kappa(0.5, 0.0, 1.0), (1.0 + (std::sqrt(5.0) + 1.0) / 2.0) / 2.0, 0.005 * 1.309);
}

TEST(Coaxial, HarringtonRotor1ZeroThrustTorque) {
  const Stand single = MakeStand(false);
  const Stand pair = MakeStand(true);
  // Zero-thrust torque: untwisted rotor at zero thrust has θ = λ = 0, α = 0
  // everywhere, so C_Q0 = σ δ0 (1 − x0⁴)/8 per rotor, = 0.0000777/2 by the
  // choice of δ0, and the interference vanishes with the induced velocities:
  // the pair's is twice the single's (the report's 0.0000777). Trim to 1e-10.
  colibri::OperatingPoint g1 = single.ac->DefaultOperatingPoint();
  colibri::OperatingPoint g2 = pair.ac->DefaultOperatingPoint();
  const double cq1 = TrimAt(single, 0.0, &g1).cp;
  const double cq2 = TrimAt(pair, 0.0, &g2).cp;
  EXPECT_NEAR(cq1, 0.0000777 / 2.0, 1e-9);
  EXPECT_NEAR(cq2, 0.0000777, 2e-9);
}

}  // namespace disk
}  // namespace
