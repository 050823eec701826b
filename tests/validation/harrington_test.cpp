// Validation of the individual-blade rotor (BladeElementRotor) against
// Harrington rotor 1, single rotor in hover (R. D. Harrington, "Full-scale-
// tunnel investigation of the static-thrust performance of a coaxial helicopter
// rotor", NACA TN-2318, 1951): ../shared/data/harrington_rotor1.md and its
// digitized C_P, C_T points ../shared/data/harrington_rotor1_single_hover.csv
// (copied unchanged to tests/validation/data/ so the test runs from any checkout;
// ±2 % reading error).
//
// The rotor is read from its description, tests/validation/data/
// harrington_rotor1.urdf (geometry, chord-law choice and all parameters are
// explained there): 2 blades, R = 3.81 m, untwisted, root cutout 0.133 R,
// chord 0.287 → 0.112 m linear, thickness 30 % → 20 % (0.8 R) → 16 % (0.933 R)
// → 12 % (tip) as four <colibri:section>s, flap="rigid" (teetering hub: no
// teeter in axial hover), Ω = 40 rad/s (ΩR = 152.4 m/s), on a clamped stand.
// Each point is a periodic trim (colibri::Trim) of the collective for a target
// on the revolution-averaged output rotor.ct.
//
// Two model variants (SPEC §5.3; the rotor's header comment):
//  A. "table" (the one validated, asserted tightly): the generic symmetric
//     airfoil table set (data/airfoils, textbook formulas, nothing fitted to this
//     rotor) interpolated in thickness, Prandtl tip loss, uniform inflow with the
//     induced-power factor 1.15 of Leishman (Principles of Helicopter
//     Aerodynamics, 2nd ed., §3.3: typical hover value). The factor scales the
//     momentum induced velocity, so the hover inflow is λ_i = κ √(C_T/2) and the
//     induced power κ times the ideal (checked below). Prandtl's F does not change the induced power of a uniform-inflow
//     rotor (P_i = λ_i C_T whatever the lift distribution), so κ carries the tip
//     and nonuniform-inflow losses together and nothing is counted twice.
//  B. "report's theory" (checked within its own, wider bound): Harrington's
//     own hovering theory as the data file states it: c_l = 5.73 α, no lift
//     outboard of B = 0.97 (tip_loss="factor"), ideal momentum inflow (κ = 1),
//     quadratic polar c_d = δ0 + δ2 α² with δ0 from the report's zero-thrust
//     torque, C_Q0 = 0.0000777/2 per rotor, through the closed form
//     C_Q0 = Nb δ0 ∫ c x³ dx /(2πR) of the tapered blade (δ0 = 0.01221), and
//     δ2 = 0.4 (Bailey's NACA 0012 polar, NACA Rep. 716; no polar of these thick
//     sections is given).
//
// Results (printed by the tests; C_P model at the measured C_T):
//
//     C_T       C_P meas    C_P A      err A    C_P B      err B
//     0.000042  3.043e-05   3.529e-05  +15.9%   3.906e-05  +28.3%
//     0.000139  2.931e-05   3.648e-05  +24.4%   4.012e-05  +36.9%
//     0.000198  3.268e-05   3.746e-05  +14.6%   4.101e-05  +25.5%
//     0.000355  4.053e-05   4.079e-05   +0.6%   4.406e-05   +8.7%
//     0.000452  3.604e-05   4.332e-05  +20.2%   4.640e-05  +28.7%
//     0.000726  4.614e-05   5.197e-05  +12.6%   5.439e-05  +17.9%
//     0.000746  5.512e-05   5.266e-05   -4.5%   5.503e-05   -0.2%
//     0.000941  5.849e-05   6.011e-05   +2.8%   6.198e-05   +6.0%
//     0.001039  6.410e-05   6.417e-05   +0.1%   6.577e-05   +2.6%
//     0.001235  6.522e-05   7.289e-05  +11.8%   7.396e-05  +13.4%
//     0.001372  7.644e-05   7.946e-05   +4.0%   8.015e-05   +4.9%
//     0.001528  8.766e-05   8.741e-05   -0.3%   8.766e-05   -0.0%
//     0.001782  1.000e-04   1.013e-04   +1.3%   1.008e-04   +0.8%
//     0.001841  1.045e-04   1.046e-04   +0.1%   1.040e-04   -0.5%
//     0.002037  1.157e-04   1.163e-04   +0.5%   1.151e-04   -0.6%
//     0.002134  1.258e-04   1.223e-04   -2.8%   1.208e-04   -4.0%
//     0.002291  1.370e-04   1.323e-04   -3.4%   1.304e-04   -4.8%
//     0.002584  1.561e-04   1.521e-04   -2.6%   1.493e-04   -4.3%
//     0.002721  1.741e-04   1.618e-04   -7.1%   1.586e-04   -8.9%
//     0.002800  1.718e-04   1.674e-04   -2.6%   1.640e-04   -4.5%
//     0.002976  1.931e-04   1.805e-04   -6.5%   1.766e-04   -8.6%
//     0.003073  1.920e-04   1.880e-04   -2.1%   1.837e-04   -4.3%
//     0.003406  2.346e-04   2.144e-04   -8.6%   2.091e-04  -10.9%
//
//   FM_max over the measured C_T range: A 0.655, B 0.672, report 0.615.
//   Zero-thrust C_P: A 3.50e-5, B 3.885e-5 (by its δ0); the CSV's three lowest
//   points 2.9–3.3e-5, the report's text 3.885e-5.
//
// Reading the table: above C_T ≈ 0.0009 (FM > 0.3, induced power ≥ 40 %) A is
// within ±5 % except the three points near C_T = 0.003 (−6.5 to −8.6 %), where
// the thick sections' drag rise is probably larger than the generic table's;
// below, the power is nearly all profile power and the points scatter by more
// than the reading error (C_P falls from 4.05e-5 to 3.60e-5 between
// C_T = 0.000355 and 0.000452: measurement scatter of ±6 % or more), and the
// data's own zero-thrust torque (≈ 3.0e-5) is 23 % below the report's text
// (3.885e-5): the table model (3.50e-5) lies between the two.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/colibri.hpp"
#include "colibri/description/aircraft_description.hpp"

namespace {

using colibri::AirfoilModel;
using colibri::BladeElementRotor;
using colibri::TipLossModel;

const std::string kData = std::string(COLIBRI_SOURCE_DIR) + "/tests/validation/data/";
constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 3.81;             // m, 12.5 ft
constexpr double kKappa = 1.15;         // Leishman §3.3, hover (variant A)
constexpr double kCq0Report = 0.0000777 / 2.0;  // report's text, per rotor

struct Measured {
  double ct, cp;
};

std::vector<Measured> ReadData() {
  std::ifstream in(kData + "harrington_rotor1_single_hover.csv");
  EXPECT_TRUE(in.good()) << "cannot read the Harrington data";
  std::vector<Measured> out;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      EXPECT_EQ(line, "CP,CT");
      header = true;
      continue;
    }
    std::stringstream ss(line);
    Measured m{};
    char comma = 0;
    ss >> m.cp >> comma >> m.ct;
    EXPECT_TRUE(ss && comma == ',') << line;
    out.push_back(m);
  }
  return out;
}

// ∫ c x³ dx over the blade (x = r/R, c in m) for the four sections of the
// description: c is linear in x (all four lie on one line), so ∫ (A + Bx) x³.
double ChordMoment3() {
  const double b = (0.112 - 0.287) / 0.867, a = 0.287 - 0.133 * b, x0 = 0.133;
  return a * (1.0 - std::pow(x0, 4)) / 4.0 + b * (1.0 - std::pow(x0, 5)) / 5.0;
}

// Variant B's δ0 from the report's zero-thrust torque (header comment).
double Delta0ReportTheory() { return kCq0Report * 2.0 * kPi * kR / (2.0 * ChordMoment3()); }

enum class Variant { kTable, kReportTheory };

std::unique_ptr<colibri::Aircraft> Stand(Variant v) {
  colibri::AircraftDescription d = colibri::ParseAircraftFile(kData + "harrington_rotor1.urdf");
  if (v == Variant::kReportTheory) {
    colibri::BladeElementRotorConfig& r = d.All<colibri::BladeElementRotorElement>().at(0)->config;
    r.airfoil = AirfoilModel::kLinear;
    r.table.reset();
    r.tip_loss = TipLossModel::kFactor;
    r.tip_loss_factor = 0.97;    // the report's B
    r.induced_power_factor = 1.0;
    r.lift_slope = 5.73;         // the report's c_l = 5.73 α
    r.drag0 = Delta0ReportTheory();
    r.drag2 = 0.4;               // Bailey, NACA Rep. 716 (NACA 0012)
  }
  return colibri::BuildAircraft(d);
}

struct ModelPoint {
  double ct, cp, lambda_i;
};

// The stand's rotor is rigid in axial flow on a clamped body: its loads do not
// depend on the azimuth, so a few samples per revolution average exactly (the
// test `FewAzimuthSamplesAverageExactly` checks it against the default 24).
colibri::PeriodicOptions Samples(int m = 4) {
  colibri::PeriodicOptions o;
  o.harmonics = 1;
  o.azimuth_points = m;
  return o;
}

// Periodic trim of the collective for a revolution-averaged C_T.
ModelPoint TrimAt(const colibri::Aircraft& ac, double ct, colibri::OperatingPoint* guess,
                  const colibri::PeriodicOptions& opt = Samples()) {
  colibri::TrimSpec spec;
  spec.free = {"rotor.theta0"};
  spec.targets = {{"rotor.ct", ct}};
  spec.periodic = opt;
  spec.tolerance = 1e-10;
  const colibri::TrimResult r = colibri::Trim(ac, spec, guess);
  *guess = r.op;
  const Eigen::VectorXd y = colibri::RevolutionAveragedOutputs(ac, r.op, opt);
  return {y[ac.OutputIndex("rotor.ct")], y[ac.OutputIndex("rotor.cp")],
          y[ac.OutputIndex("rotor.lambda_i")]};
}

double Fm(double ct, double cp) { return std::pow(ct, 1.5) / (std::sqrt(2.0) * cp); }
double IdealCp(double ct) { return std::pow(ct, 1.5) / std::sqrt(2.0); }

// Model power at every measured C_T.
std::vector<ModelPoint> Sweep(const colibri::Aircraft& ac, const std::vector<Measured>& data) {
  colibri::OperatingPoint g = ac.DefaultOperatingPoint();
  std::vector<ModelPoint> out;
  for (const Measured& m : data) out.push_back(TrimAt(ac, m.ct, &g));
  return out;
}

// Error budget of a model point (C_P units): reading error 2 % of the measured
// value, plus the model's induced-power uncertainty `dk` times the ideal power,
// plus the profile-power uncertainty `dp` times the model's profile power
// (C_P − κ_model · ideal).
double Bound(const Measured& m, const ModelPoint& p, double kappa_model, double dk, double dp) {
  const double ideal = IdealCp(p.ct);
  const double profile = p.cp - kappa_model * ideal;
  return 0.02 * m.cp + dk * ideal + dp * profile;
}

const std::vector<Measured>& Data() {
  static const std::vector<Measured> d = ReadData();
  return d;
}

TEST(HarringtonRotor1, DataAndDescription) {
  // The CSV holds 23 points from C_T = 4.2e-5 to 3.4e-3 (data file).
  ASSERT_EQ(Data().size(), 23u);
  EXPECT_NEAR(Data().back().ct, 0.0034059, 1e-7);
  const auto ac = Stand(Variant::kTable);
  const auto* rotor = dynamic_cast<const BladeElementRotor*>(ac->FindBlock("rotor"));
  ASSERT_NE(rotor, nullptr);
  const colibri::BladeElementRotorConfig& c = rotor->config();
  // 12.5 ft = 3.81 m exactly; Ω R = 40 · 3.81 = 152.4 m/s (500 ft/s) exactly.
  EXPECT_DOUBLE_EQ(c.radius, kR);
  EXPECT_DOUBLE_EQ(c.speed.omega * c.radius, 152.4);
  ASSERT_EQ(c.sections.size(), 4u);
  EXPECT_NEAR(c.sections[1].chord, 0.15237, 1e-12);  // 15.237 cm in the file
  EXPECT_EQ(c.sections[3].thickness, 0.12);
  // Thrust-weighted solidity of the chord law (the file's comment; σ = 2 c_e/(πR),
  // c_e = A + 3B/4): 0.02715, the report's σ = 0.027 to its two figures (±0.0005).
  // The sections are rounded to 5 digits: 1e-5.
  const double b = (0.112 - 0.287) / 0.867, a = 0.287 - 0.133 * b;
  EXPECT_NEAR(rotor->solidity(), 2.0 * (a + 0.75 * b) / (kPi * kR), 1e-5);
  EXPECT_NEAR(rotor->solidity(), 0.027, 0.0005);
}

TEST(HarringtonRotor1, FewAzimuthSamplesAverageExactly) {
  // Axisymmetric loads: 4 samples per revolution give the default 24's result
  // to the trim tolerance (1e-10 scaled: 1e-8 relative is ample).
  const auto ac = Stand(Variant::kTable);
  colibri::OperatingPoint g1 = ac->DefaultOperatingPoint(), g2 = g1;
  const ModelPoint p4 = TrimAt(*ac, 0.002, &g1, Samples(4));
  const ModelPoint p24 = TrimAt(*ac, 0.002, &g2, colibri::PeriodicOptions{});
  EXPECT_NEAR(p4.cp, p24.cp, 1e-8 * p24.cp);
}

TEST(HarringtonRotor1, TableAirfoilWithPrandtlTipLossPredictsThePower) {
  const auto ac = Stand(Variant::kTable);
  const std::vector<ModelPoint> model = Sweep(*ac, Data());
  const double sigma =
      dynamic_cast<const BladeElementRotor*>(ac->FindBlock("rotor"))->solidity();

  // 1. The induced-power factor: hover momentum with κ = 1.15 gives
  // λ_i = 1.15 √(C_T/2) (the rotor's header comment), to the trim tolerance (1e-6).
  for (const ModelPoint& p : model)
    EXPECT_NEAR(p.lambda_i / std::sqrt(p.ct / 2.0), kKappa, 1e-6) << "C_T " << p.ct;

  // 2. C_P at each measured C_T. Error budget (Bound):
  //  - reading error 2 % (data file);
  //  - induced power: Leishman's κ for hover rotors spans about 1.10–1.20, so
  //    ±0.05 on 1.15: 0.05 × the ideal power;
  //  - profile power: 20 % of the model's. The table's zero-thrust C_P (3.50e-5)
  //    sits 14 % above the data's own zero-thrust points (mean of the three
  //    lowest 3.08e-5) and 10 % below the
  //    report's text C_Q0 (3.885e-5); 20 % covers that spread and the table's
  //    generic drag rise with α (Hoerner's c_d0, 80 % growth at 10°: not
  //    measured for these 16–30 % sections).
  // The largest share of its bound a point uses is printed (0.93, at
  // C_T = 0.000139: the bound was set from the budget above, not widened).
  std::printf("variant A (table, Prandtl, kappa 1.15)\n   C_T       C_T/sigma  C_P meas   C_P model  err     FM meas FM model\n");
  double worst = 0.0;
  for (size_t i = 0; i < model.size(); ++i) {
    const Measured& m = Data()[i];
    const ModelPoint& p = model[i];
    EXPECT_NEAR(p.ct, m.ct, 1e-9 * m.ct);  // trimmed to the target
    const double bound = Bound(m, p, kKappa, 0.05, 0.20);
    EXPECT_NEAR(p.cp, m.cp, bound) << "C_T " << m.ct;
    worst = std::max(worst, std::abs(p.cp - m.cp) / bound);
    std::printf("   %.6f  %.4f     %.3e  %.3e  %+5.1f%%  %.3f   %.3f\n", m.ct, m.ct / sigma, m.cp,
                p.cp, 100.0 * (p.cp / m.cp - 1.0), Fm(m.ct, m.cp), Fm(p.ct, p.cp));
  }
  std::printf("   largest share of the bound used: %.2f\n", worst);

  // 3. Figure of merit against C_T/σ where it means something (C_T/σ ≥ 0.05,
  // FM ≥ 0.45): at equal C_T, FM_model/FM_meas = C_P,meas/C_P,model, so the
  // same budget applies, as a fraction of the model's C_P.
  for (size_t i = 0; i < model.size(); ++i) {
    const Measured& m = Data()[i];
    if (m.ct / sigma < 0.05) continue;
    const double rel = Bound(m, model[i], kKappa, 0.05, 0.20) / model[i].cp;
    EXPECT_NEAR(Fm(model[i].ct, model[i].cp), Fm(m.ct, m.cp), rel * Fm(m.ct, m.cp))
        << "C_T/sigma " << m.ct / sigma;
  }

  // 4. Maximum FM over the measured range against the report's 0.615. The
  // model's FM still rises at the last point (C_T = 0.0034), where the bound
  // above is 10.4 % of C_P: the FM tolerance is 10.4 % of 0.615.
  double fm_max = 0.0;
  for (const ModelPoint& p : model) fm_max = std::max(fm_max, Fm(p.ct, p.cp));
  const double rel_top = Bound(Data().back(), model.back(), kKappa, 0.05, 0.20) / model.back().cp;
  std::printf("   FM_max over the measured range %.3f (report 0.615), tolerance %.1f %%\n", fm_max,
              100.0 * rel_top);
  EXPECT_NEAR(fm_max, 0.615, rel_top * 0.615);
  EXPECT_GT(rel_top, 0.10);  // the budget is what the comment says (10.4 %)
  EXPECT_LT(rel_top, 0.11);
}

TEST(HarringtonRotor1, TableAirfoilZeroThrustTorqueLiesBetweenTheTwoMeasurements) {
  // At C_T = 0 only profile torque is left. The data's three lowest points
  // (C_T < 2e-4, induced part < 2e-6) give C_P of 2.93–3.27e-5; the report's
  // text gives 3.885e-5. The table model must lie between the lower of the
  // first and the second, each widened by the 2 % reading error.
  const auto ac = Stand(Variant::kTable);
  colibri::OperatingPoint g = ac->DefaultOperatingPoint();
  const double cp0 = TrimAt(*ac, 0.0, &g).cp;
  std::printf("zero-thrust C_P: table %.4e, data >= %.4e, report %.4e\n", cp0, Data()[1].cp,
              kCq0Report);
  EXPECT_GT(cp0, 0.98 * Data()[1].cp);
  EXPECT_LT(cp0, 1.02 * kCq0Report);
}

TEST(HarringtonRotor1, ReportTheoryVariantWithinItsOwnBound) {
  const auto ac = Stand(Variant::kReportTheory);
  // Its δ0 reproduces the report's zero-thrust torque: at C_T = 0 the untwisted
  // blade has α = 0 everywhere (θ = λ = 0), so C_Q0 = Nb δ0 ∫c x³dx/(2πR)
  // exactly (the Gauss rule is exact for the linear-times-cubic integrand), but
  // the description's section chords are rounded to 5 digits (up to 3e-5
  // relative at 0.933 R) while δ0 uses the exact line: 5e-5 relative.
  colibri::OperatingPoint g = ac->DefaultOperatingPoint();
  EXPECT_NEAR(TrimAt(*ac, 0.0, &g).cp, kCq0Report, 5e-5 * kCq0Report);
  EXPECT_NEAR(Delta0ReportTheory(), 0.01221, 0.00001);  // the header's value

  const std::vector<ModelPoint> model = Sweep(*ac, Data());
  // Error budget: reading 2 %; induced power: the theory's κ = 1 leaves out the
  // nonuniform-inflow and tip losses of a real rotor, κ up to 1.20 (Leishman
  // §3.3): 0.20 × ideal; profile power: 30 % of the model's, because δ0 comes
  // from the report's text C_Q0, 28 % above the data's own zero-thrust points,
  // and δ2 from another section (NACA 0012).
  std::printf("variant B (report's theory: 5.73 alpha, B = 0.97, kappa 1)\n   C_T       C_P meas   C_P model  err\n");
  double fm_max = 0.0, worst = 0.0;
  for (size_t i = 0; i < model.size(); ++i) {
    const Measured& m = Data()[i];
    const ModelPoint& p = model[i];
    const double bound = Bound(m, p, 1.0, 0.20, 0.30);
    EXPECT_NEAR(p.cp, m.cp, bound) << "C_T " << m.ct;
    worst = std::max(worst, std::abs(p.cp - m.cp) / bound);
    fm_max = std::max(fm_max, Fm(p.ct, p.cp));
    std::printf("   %.6f  %.3e  %.3e  %+5.1f%%\n", m.ct, m.cp, p.cp, 100.0 * (p.cp / m.cp - 1.0));
  }
  // κ = 1 over-predicts FM: at the top point the budget is 25 % of C_P (printed).
  const double rel_top = Bound(Data().back(), model.back(), 1.0, 0.20, 0.30) / model.back().cp;
  std::printf("   largest share of the bound used: %.2f; FM_max %.3f (report 0.615), tolerance %.1f %%\n",
              worst, fm_max, 100.0 * rel_top);
  EXPECT_NEAR(fm_max, 0.615, rel_top * 0.615);
  // The theory, with its ideal inflow, gives more FM than the table variant's
  // 0.655 at the same top C_T (the κ difference dominates the profile one).
  EXPECT_GT(fm_max, 0.655);
}

}  // namespace
