// AirfoilTable: CSV parsing and its errors, the C¹ monotone interpolation in α
// (nodes reproduced, no overshoot, continuous slope, periodic across ±180°),
// the thickness blend, and the shipped generic table against the formulas of
// scripts/make_generic_airfoil.py.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "colibri/aero/airfoil.hpp"
#include "colibri/core/errors.hpp"
#include "support/matchers.hpp"

namespace {

using colibri::AirfoilTable;
using colibri::ConfigError;
using colibri::Jet;

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// A coarse polar: c_l = sin 2α-like values at 45° steps, c_d = 1 − cos²-like.
std::string Block(const std::string& t, double scale) {
  std::string s;
  const int a[] = {-180, -135, -90, -45, 0, 45, 90, 135, 180};
  const double cl[] = {0, 1, 0, -1, 0, 1, 0, -1, 0};
  const double cd[] = {0.02, 1, 2, 1, 0.01, 1, 2, 1, 0.02};
  for (int i = 0; i < 9; ++i)
    s += t + "," + std::to_string(a[i]) + "," + std::to_string(scale * cl[i]) + "," +
         std::to_string(cd[i]) + "\n";
  return s;
}

const std::string kHeader = "# test table\nthickness,alpha_deg,cl,cd\n";

TEST(AirfoilTable, ReproducesNodesAndInterpolatesMonotonically) {
  const AirfoilTable t = AirfoilTable::Load(WriteTemp("a1.csv", kHeader + Block("0.12", 1.0)));
  ASSERT_EQ(t.num_polars(), 1);
  double cl = 0, cd = 0;
  // Hermite interpolation passes through the nodes (rounding only).
  t.EvalPolar(0, M_PI / 4, &cl, &cd);
  EXPECT_NEAR(cl, 1.0, 1e-14);
  EXPECT_NEAR(cd, 1.0, 1e-14);
  t.EvalPolar(0, 0.0, &cl, &cd);
  EXPECT_NEAR(cd, 0.01, 1e-14);
  // Monotone (Fritsch–Carlson): between the nodes 0 and 45° (c_l 0 → 1) the
  // interpolant stays within [0, 1]; at the extremum 45° the slope is zero, so
  // nothing exceeds 1 on [45°, 90°] either.
  for (int i = 1; i < 90; ++i) {
    t.EvalPolar(0, i * M_PI / 180.0, &cl, &cd);
    EXPECT_GE(cl, 0.0);
    EXPECT_LE(cl, 1.0 + 1e-15);
  }
}

TEST(AirfoilTable, SlopeIsContinuousAtNodesAndAcrossPlusMinus180) {
  const AirfoilTable t = AirfoilTable::Load(WriteTemp("a2.csv", kHeader + Block("0.12", 1.0)));
  auto slope = [&](double a) {
    Jet x(a, 0);
    Jet cl, cd;
    t.EvalPolar(0, x, &cl, &cd);
    return cl.v[0];
  };
  // C¹: the slopes just left and right of a node differ by O(h) only; with
  // h = 1e-9 rad and curvatures of O(10) 1/rad², 1e-7 is far above that and far
  // below the slope itself (O(1) per rad).
  for (double node : {-M_PI / 4, 0.0, M_PI / 4, M_PI / 2}) {
    EXPECT_NEAR(slope(node - 1e-9), slope(node + 1e-9), 1e-7) << node;
  }
  // Periodic: −180° + ε and +180° − ε belong to the first and last intervals,
  // whose end slopes are shared: same slope; and α + 2π gives the same value.
  EXPECT_NEAR(slope(-M_PI + 1e-9), slope(M_PI - 1e-9), 1e-7);
  double c1, d1, c2, d2;
  t.EvalPolar(0, 0.3, &c1, &d1);
  t.EvalPolar(0, 0.3 + 2.0 * M_PI, &c2, &d2);
  EXPECT_NEAR(c1, c2, 1e-13);  // wrap is exact up to rounding of 2π
  t.EvalPolar(0, 0.3 - 4.0 * M_PI, &c2, &d2);
  EXPECT_NEAR(d1, d2, 1e-13);
}

TEST(AirfoilTable, BlendsLinearlyInThicknessAndClampsOutside) {
  const AirfoilTable t = AirfoilTable::Load(
      WriteTemp("a3.csv", kHeader + Block("0.12", 1.0) + Block("0.20", 0.5)));
  ASSERT_EQ(t.num_polars(), 2);
  int i0 = -1;
  double w = -1;
  t.Blend(0.14, &i0, &w);
  // (0.14 − 0.12)/(0.20 − 0.12) = 0.25 of the thicker polar.
  EXPECT_EQ(i0, 0);
  EXPECT_NEAR(w, 0.25, 1e-15);
  double cl, cd;
  t.Eval(i0, w, M_PI / 4, &cl, &cd);
  EXPECT_NEAR(cl, 0.75 * 1.0 + 0.25 * 0.5, 1e-14);
  t.Blend(0.05, &i0, &w);
  EXPECT_EQ(i0, 0);
  EXPECT_EQ(w, 0.0);
  t.Blend(0.4, &i0, &w);
  EXPECT_EQ(i0, 1);
  EXPECT_EQ(w, 0.0);
}

TEST(AirfoilTable, FileErrorsNameTheFileAndLine) {
  COLIBRI_EXPECT_THROW_WITH(AirfoilTable::Load("/nonexistent/x.csv"), ConfigError,
                            "/nonexistent/x.csv", "cannot open");
  COLIBRI_EXPECT_THROW_WITH(AirfoilTable::Load(WriteTemp("e1.csv", "alpha,cl\n")), ConfigError,
                            "e1.csv:1:", "header 'thickness,alpha_deg,cl,cd'");
  COLIBRI_EXPECT_THROW_WITH(AirfoilTable::Load(WriteTemp("e2.csv", "# only a comment\n")),
                            ConfigError, "e2.csv", "no header");
  // Line 4 (two comment/header lines, one good row) is malformed.
  COLIBRI_EXPECT_THROW_WITH(
      AirfoilTable::Load(WriteTemp("e3.csv", kHeader + "0.12,-180,0,0.02\n0.12,-90,abc,1\n")),
      ConfigError, "e3.csv:4:", "'abc' is not a finite number");
  COLIBRI_EXPECT_THROW_WITH(
      AirfoilTable::Load(WriteTemp("e4.csv", kHeader + "0.12,-180,0,0.02\n0.12,-90,0\n")),
      ConfigError, "e4.csv:4:", "expected 4 comma-separated values");
  COLIBRI_EXPECT_THROW_WITH(
      AirfoilTable::Load(WriteTemp("e5.csv", kHeader + "0.12,-180,0,0.02\n0.12,-180,0,0.02\n")),
      ConfigError, "e5.csv:4:", "alpha must increase strictly");
  COLIBRI_EXPECT_THROW_WITH(
      AirfoilTable::Load(WriteTemp("e6.csv", kHeader + "0.12,-180,0,-0.02\n")), ConfigError,
      "e6.csv:3:", "negative");
  COLIBRI_EXPECT_THROW_WITH(
      AirfoilTable::Load(WriteTemp("e7.csv", kHeader + Block("0.20", 1) + Block("0.12", 1))),
      ConfigError, "e7.csv:12:", "must increase in thickness");
  // α not covering ±180°: drop the last row of a block.
  std::string partial = Block("0.12", 1.0);
  partial = partial.substr(0, partial.rfind("0.12,180"));
  COLIBRI_EXPECT_THROW_WITH(AirfoilTable::Load(WriteTemp("e8.csv", kHeader + partial)),
                            ConfigError, "e8.csv", "from exactly -180 deg to exactly +180 deg");
  std::string nonper = Block("0.12", 1.0);
  nonper.replace(nonper.rfind("0.12,180,0.000000,0.020000"), 26, "0.12,180,0.000000,0.030000");
  COLIBRI_EXPECT_THROW_WITH(AirfoilTable::Load(WriteTemp("e9.csv", kHeader + nonper)),
                            ConfigError, "e9.csv", "same at -180 and +180 deg");
  COLIBRI_EXPECT_THROW_WITH(
      AirfoilTable::Load(WriteTemp("e10.csv", kHeader + "0.12,-180,0,0.02\n0.12,180,0,0.02\n")),
      ConfigError, "e10.csv", "at least 5 points");
}

// The generic table is found next to the running libcolibri — in this build
// tree, <build>/<datadir>/colibri, a copy of data/ made at configure time —
// and never through a path fixed at configure time (an installed colibri finds
// its own copy the same way); COLIBRI_DATA_DIR, when set, comes first.
TEST(AirfoilTable, GenericTableIsFoundNextToTheLibraryOrWhereTheUserSays) {
  const char* saved = std::getenv("COLIBRI_DATA_DIR");
  const std::string keep = saved ? saved : "";
  unsetenv("COLIBRI_DATA_DIR");
  EXPECT_EQ(colibri::GenericAirfoilPath(),
            std::string(COLIBRI_BUILD_DATA_DIR) + "/airfoils/generic_symmetric.csv");
  // A folder of the user's, holding airfoils/generic_symmetric.csv, is used first.
  const std::string mine = ::testing::TempDir() + "colibri_data_dir_test";
  std::filesystem::create_directories(mine + "/airfoils");
  std::filesystem::copy_file(colibri::GenericAirfoilPath(), mine + "/airfoils/generic_symmetric.csv",
                             std::filesystem::copy_options::overwrite_existing);
  setenv("COLIBRI_DATA_DIR", mine.c_str(), 1);
  EXPECT_EQ(colibri::GenericAirfoilPath(), mine + "/airfoils/generic_symmetric.csv");
  // One that lacks the table is passed over for the next place.
  setenv("COLIBRI_DATA_DIR", (mine + "/nothing").c_str(), 1);
  EXPECT_EQ(colibri::GenericAirfoilPath(),
            std::string(COLIBRI_BUILD_DATA_DIR) + "/airfoils/generic_symmetric.csv");
  if (saved) setenv("COLIBRI_DATA_DIR", keep.c_str(), 1);
  else unsetenv("COLIBRI_DATA_DIR");
}

TEST(AirfoilTable, GenericTableMatchesItsFormulas) {
  const AirfoilTable t = AirfoilTable::Load(colibri::GenericAirfoilPath());
  // scripts/make_generic_airfoil.py: thicknesses 12, 15, 18, 21, 24, 30 %.
  ASSERT_EQ(t.num_polars(), 6);
  EXPECT_DOUBLE_EQ(t.polar(0).thickness, 0.12);
  EXPECT_DOUBLE_EQ(t.polar(5).thickness, 0.30);
  for (int i : {0, 5}) {
    const double th = t.polar(i).thickness;
    // Zero-lift drag c_d0 = 2 C_f (1 + 2t + 60t⁴), C_f = 0.455/(log10 3e6)^2.58;
    // the file holds 6 decimals: 1e-6.
    const double cf = 0.455 / std::pow(std::log10(3.0e6), 2.58);
    double cl, cd;
    t.EvalPolar(i, 0.0, &cl, &cd);
    EXPECT_NEAR(cd, 2.0 * cf * (1.0 + 2.0 * th + 60.0 * std::pow(th, 4)), 1e-6);
    EXPECT_NEAR(cl, 0.0, 1e-6);
    // Lift slope at α = 0: 0.9·2π(1 + 0.77t) less the stall blend's share at
    // 1°-3° (1 − s with M = 50/rad, s ~ e^{−50·(0.28−0.05)} ~ 1e-5) and the
    // Hermite slope error of 1° steps on a straight line (none): 1e-3 relative.
    Jet a(0.0, 0), jl, jd;
    t.EvalPolar(i, a, &jl, &jd);
    const double slope = 0.9 * 2.0 * M_PI * (1.0 + 0.77 * th);
    EXPECT_NEAR(jl.v[0], slope, 1e-3 * slope);
    // Flat plate at 90°: c_d = c_d0 + 1.98 (Hoerner), c_l = 0.
    t.EvalPolar(i, M_PI / 2, &cl, &cd);
    EXPECT_NEAR(cd, 1.98 + 2.0 * cf * (1.0 + 2.0 * th + 60.0 * std::pow(th, 4)), 1e-5);
    EXPECT_NEAR(cl, 0.0, 1e-6);
  }
}

}  // namespace
