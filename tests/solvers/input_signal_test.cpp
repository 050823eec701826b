// Verification of InputSignal: the value and the breakpoints of every kind,
// the command-line form parsed by Parse(), and the CSV tables read by ReadCsv().
//
// Every expected value below is a hand evaluation of the shape table in
// include/colibri/solvers/input_signal.hpp. Piecewise-constant shapes are
// compared exactly (the implementation returns the amplitude itself, no
// arithmetic); interpolated values are compared to a few ulps (1e-12 absolute
// on values of order one), because one division and one multiplication are
// involved.

#include "colibri/solvers/input_signal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "colibri/core/errors.hpp"
#include "support/matchers.hpp"

namespace colibri {
namespace {

InputSignal Make(InputSignal::Kind kind, double amplitude, double start, double duration) {
  InputSignal s;
  s.channel = "lon";
  s.kind = kind;
  s.amplitude = amplitude;
  s.start = start;
  s.duration = duration;
  return s;
}

// Round-off allowance for values obtained with a handful of floating-point
// operations on numbers of order one.
constexpr double kRound = 1e-12;

TEST(InputSignalValue, StepIsZeroBeforeAndAmplitudeFromTheStartOn) {
  const InputSignal s = Make(InputSignal::Kind::kStep, 0.3, 1.0, 0.5);
  EXPECT_EQ(s.Value(0.0), 0.0);
  EXPECT_EQ(s.Value(0.999999), 0.0);
  EXPECT_EQ(s.Value(1.0), 0.3);  // right-continuous: the jump belongs to t0
  EXPECT_EQ(s.Value(100.0), 0.3);
  EXPECT_EQ(s.Breakpoints(), std::vector<double>({1.0}));
}

TEST(InputSignalValue, PulseLastsOneDuration) {
  const InputSignal s = Make(InputSignal::Kind::kPulse, -2.0, 0.5, 0.25);
  EXPECT_EQ(s.Value(0.49), 0.0);
  EXPECT_EQ(s.Value(0.5), -2.0);
  EXPECT_EQ(s.Value(0.7), -2.0);
  EXPECT_EQ(s.Value(0.75), 0.0);  // [t0, t0 + τ): the end is excluded
  EXPECT_EQ(s.Value(3.0), 0.0);
  EXPECT_EQ(s.Breakpoints(), std::vector<double>({0.5, 0.75}));
}

TEST(InputSignalValue, DoubletIsPlusThenMinus) {
  const InputSignal s = Make(InputSignal::Kind::kDoublet, 0.05, 1.0, 0.5);
  EXPECT_EQ(s.Value(0.9), 0.0);
  EXPECT_EQ(s.Value(1.0), 0.05);
  EXPECT_EQ(s.Value(1.49), 0.05);
  EXPECT_EQ(s.Value(1.5), -0.05);
  EXPECT_EQ(s.Value(1.99), -0.05);
  EXPECT_EQ(s.Value(2.0), 0.0);
  EXPECT_EQ(s.Breakpoints(), std::vector<double>({1.0, 1.5, 2.0}));
}

TEST(InputSignalValue, ThreeTwoOneOneHasPulsesOfThreeTwoOneAndOneDurations) {
  // Edges at t0 + {0, 3, 5, 6, 7} τ with t0 = 2, τ = 0.5: 2, 3.5, 4.5, 5, 5.5.
  const InputSignal s = Make(InputSignal::Kind::k3211, 1.5, 2.0, 0.5);
  EXPECT_EQ(s.Value(1.99), 0.0);
  EXPECT_EQ(s.Value(2.0), 1.5);
  EXPECT_EQ(s.Value(3.49), 1.5);
  EXPECT_EQ(s.Value(3.5), -1.5);
  EXPECT_EQ(s.Value(4.49), -1.5);
  EXPECT_EQ(s.Value(4.5), 1.5);
  EXPECT_EQ(s.Value(4.99), 1.5);
  EXPECT_EQ(s.Value(5.0), -1.5);
  EXPECT_EQ(s.Value(5.49), -1.5);
  EXPECT_EQ(s.Value(5.5), 0.0);
  EXPECT_EQ(s.Breakpoints(), std::vector<double>({2.0, 3.5, 4.5, 5.0, 5.5}));
}

TEST(InputSignalValue, SweepPhaseAndInstantaneousFrequency) {
  // f(s) = f0 + (f1 − f0) s / τ, phase φ(s) = 2π (f0 s + ½ (f1 − f0) s² / τ).
  // With f0 = 0.5 Hz, f1 = 1.5 Hz, τ = 4 s: at mid-sweep (s = 2 s) φ = 2π (1 + 0.5) = 3π,
  // a zero of the sine, and f = 1 Hz.
  InputSignal s = Make(InputSignal::Kind::kSweep, 0.2, 1.0, 4.0);
  s.f0 = 0.5;
  s.f1 = 1.5;
  const double t_mid = 3.0;
  EXPECT_EQ(s.Value(0.99), 0.0);
  EXPECT_NEAR(s.Value(1.0), 0.0, kRound);  // sin(0)
  EXPECT_NEAR(s.Value(t_mid), 0.0, kRound);  // sin(3π): |sin| of a rounded 3π is ~4e-16
  // A closed-form point: s = 1 s, φ = 2π (0.5 + 0.125) = 1.25π, value 0.2 sin(1.25π).
  EXPECT_NEAR(s.Value(2.0), 0.2 * std::sin(1.25 * M_PI), kRound);
  EXPECT_EQ(s.Value(5.0), 0.0);  // after the sweep

  // Instantaneous frequency at mid-sweep from the slope at the zero crossing:
  // dV/dt = A 2π f cos φ = −A 2π f at φ = 3π. Central difference with h = 1e-5 s:
  // truncation A (2π f)³ h² / 6 ≈ 1e-9, rounding ~1e-16 / 1e-5 = 1e-11; tolerance 1e-7
  // on a slope of 1.26 is therefore 1e-7 relative, far above both.
  const double h = 1e-5;
  const double slope = (s.Value(t_mid + h) - s.Value(t_mid - h)) / (2.0 * h);
  const double f_mid = -slope / (2.0 * M_PI * 0.2);
  EXPECT_NEAR(f_mid, 1.0, 1e-7);

  // Independent check of the linear law: the phase grows by π between two
  // consecutive zeros s_a < s_b, and for a quadratic phase the mean frequency
  // over [s_a, s_b] is exactly f((s_a + s_b)/2), so f((s_a+s_b)/2) = 1/(2 (s_b − s_a)).
  // The next zero after mid-sweep is at φ = 4π: solve 2π(f0 s + (f1−f0) s²/(2τ)) = 4π
  // by bisection on the signal itself (bracket [2.1, 2.8] s after the start:
  // φ = 3.20π there and 4.76π, so the sine changes sign once, at 4π). Bisection to 1e-13 s makes the frequency error
  // ~1e-13 relative; the 1e-9 tolerance covers the rounding of the value near zero.
  auto zero = [&](double lo, double hi) {
    const double vlo = s.Value(lo);
    for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
      const double mid = 0.5 * (lo + hi);
      if ((s.Value(mid) > 0.0) == (vlo > 0.0)) lo = mid;
      else hi = mid;
    }
    return 0.5 * (lo + hi);
  };
  const double t_next = zero(1.0 + 2.1, 1.0 + 2.8);
  const double s_center = 0.5 * (t_mid + t_next) - 1.0;
  EXPECT_NEAR(1.0 / (2.0 * (t_next - t_mid)), 0.5 + (1.5 - 0.5) * s_center / 4.0, 1e-9);
  EXPECT_EQ(s.Breakpoints(), std::vector<double>({1.0, 5.0}));
}

TEST(InputSignalValue, RampRisesLinearlyThenHolds) {
  const InputSignal s = Make(InputSignal::Kind::kRamp, 2.0, 1.0, 4.0);
  EXPECT_EQ(s.Value(0.5), 0.0);
  EXPECT_EQ(s.Value(1.0), 0.0);
  EXPECT_NEAR(s.Value(2.0), 0.5, kRound);  // 2 · (2 − 1)/4
  EXPECT_NEAR(s.Value(4.0), 1.5, kRound);  // 2 · 3/4
  EXPECT_EQ(s.Value(5.0), 2.0);
  EXPECT_EQ(s.Value(50.0), 2.0);
  // The slope changes at both ends.
  EXPECT_EQ(s.Breakpoints(), std::vector<double>({1.0, 5.0}));
}

TEST(InputSignalValue, TableInterpolatesLinearlyAndHoldsOutside) {
  InputSignal s;
  s.channel = "col";
  s.kind = InputSignal::Kind::kTable;
  s.times = {1.0, 2.0, 4.0};
  s.values = {0.0, 1.0, -1.0};
  EXPECT_EQ(s.Value(0.0), 0.0);      // held before the first row
  EXPECT_EQ(s.Value(1.0), 0.0);
  EXPECT_NEAR(s.Value(1.25), 0.25, kRound);
  EXPECT_EQ(s.Value(2.0), 1.0);      // exactly at a row
  EXPECT_NEAR(s.Value(3.0), 0.0, kRound);   // midway between 1 and −1
  EXPECT_NEAR(s.Value(3.5), -0.5, kRound);  // 1 + 0.75 · (−2)
  EXPECT_EQ(s.Value(4.0), -1.0);
  EXPECT_EQ(s.Value(9.0), -1.0);     // held after the last row
  EXPECT_EQ(s.Breakpoints(), s.times);  // every row is a slope change

  InputSignal empty;
  empty.kind = InputSignal::Kind::kTable;
  EXPECT_EQ(empty.Value(1.0), 0.0);
}

TEST(InputSignalParse, FullForm) {
  const InputSignal s = InputSignal::Parse("lon:doublet:0.05:1.5:0.25");
  EXPECT_EQ(s.channel, "lon");
  EXPECT_EQ(s.kind, InputSignal::Kind::kDoublet);
  EXPECT_EQ(s.amplitude, 0.05);
  EXPECT_EQ(s.start, 1.5);
  EXPECT_EQ(s.duration, 0.25);
}

TEST(InputSignalParse, EveryKindAndTheDefaults) {
  struct Case {
    const char* text;
    InputSignal::Kind kind;
  };
  const Case cases[] = {{"ped:step:0.1", InputSignal::Kind::kStep},
                        {"ped:pulse:0.1", InputSignal::Kind::kPulse},
                        {"ped:doublet:0.1", InputSignal::Kind::kDoublet},
                        {"ped:3211:0.1", InputSignal::Kind::k3211},
                        {"ped:ramp:0.1", InputSignal::Kind::kRamp}};
  for (const Case& c : cases) {
    const InputSignal s = InputSignal::Parse(c.text);
    EXPECT_EQ(s.kind, c.kind) << c.text;
    EXPECT_EQ(s.channel, "ped");
    EXPECT_EQ(s.amplitude, 0.1);
    EXPECT_EQ(s.start, 1.0) << c.text;     // documented default start: 1 s
    EXPECT_EQ(s.duration, 0.5) << c.text;  // default duration: 0.5 s
  }
  const InputSignal sweep = InputSignal::Parse("rotor1.omega:sweep:-3");
  EXPECT_EQ(sweep.kind, InputSignal::Kind::kSweep);
  EXPECT_EQ(sweep.channel, "rotor1.omega");  // a dotted parameter name is one channel
  EXPECT_EQ(sweep.amplitude, -3.0);
  EXPECT_EQ(sweep.duration, 10.0);  // sweeps default to 10 s
  const InputSignal with_start = InputSignal::Parse("col:step:2e-2:0");
  EXPECT_EQ(with_start.start, 0.0);
  EXPECT_EQ(with_start.amplitude, 0.02);
}

TEST(InputSignalParse, BadStringsNameTheProblemAndTheAcceptedForm) {
  const char* form = "CHANNEL:KIND:AMPLITUDE[:START[:DURATION]]";
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon:step"), ConfigError, "'lon:step'", form);
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon"), ConfigError, form);
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon:step:1:2:3:4"), ConfigError, form);
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse(":step:1"), ConfigError, form);
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon:square:1"), ConfigError,
                            "unknown kind 'square'", form, "step, pulse, doublet, 3211");
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon:step:abc"), ConfigError,
                            "amplitude 'abc' is not a number");
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon:step:0.1x"), ConfigError,
                            "amplitude '0.1x' is not a number");
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon:step:inf"), ConfigError,
                            "amplitude 'inf' is not a number");
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon:step:1:soon"), ConfigError,
                            "start 'soon' is not a number");
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon:pulse:1:1:long"), ConfigError,
                            "duration 'long' is not a number");
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon:step:1:-1"), ConfigError,
                            "start must be >= 0 s");
  COLIBRI_EXPECT_THROW_WITH(InputSignal::Parse("lon:pulse:1:1:0"), ConfigError,
                            "duration must be > 0 s");
}

// A CSV file in the test's temporary folder, removed at the end of the test.
class CsvFile {
 public:
  CsvFile(const std::string& name, const std::string& text)
      : path_(::testing::TempDir() + "colibri_input_signal_" + name + ".csv") {
    std::ofstream(path_) << text;
  }
  ~CsvFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }
  /// "path:line:" as the error messages write it (kept alive by the caller).
  std::string At(int line) const { return path_ + ":" + std::to_string(line) + ":"; }

 private:
  std::string path_;
};

TEST(InputSignalReadCsv, OneTableSignalPerColumn) {
  const CsvFile f("good", "time, lon ,col\r\n0,0,1\n\n1,0.5,1\n3,-0.5,0\n");
  const std::vector<InputSignal> s = InputSignal::ReadCsv(f.path());
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].channel, "lon");  // spaces and the CR are trimmed
  EXPECT_EQ(s[1].channel, "col");
  for (const auto& sig : s) {
    EXPECT_EQ(sig.kind, InputSignal::Kind::kTable);
    EXPECT_EQ(sig.times, std::vector<double>({0.0, 1.0, 3.0}));  // the blank line is skipped
  }
  EXPECT_EQ(s[0].values, std::vector<double>({0.0, 0.5, -0.5}));
  EXPECT_EQ(s[1].values, std::vector<double>({1.0, 1.0, 0.0}));
  EXPECT_NEAR(s[0].Value(2.0), 0.0, kRound);   // midway between 0.5 and −0.5
  EXPECT_NEAR(s[1].Value(2.5), 0.25, kRound);  // 1 − 0.75 · 1
  EXPECT_EQ(s[1].Value(10.0), 0.0);            // held
}

TEST(InputSignalReadCsv, BadFilesNameFileAndLine) {
  {
    const CsvFile f("header", "t,lon\n0,1\n");
    const std::string at = f.At(1);
    COLIBRI_EXPECT_THROW_WITH(InputSignal::ReadCsv(f.path()), ConfigError, at.c_str(),
                              "time,<channel>");
  }
  {
    const CsvFile f("header_only_time", "time\n0\n");  // no channel column
    const std::string at = f.At(1);
    COLIBRI_EXPECT_THROW_WITH(InputSignal::ReadCsv(f.path()), ConfigError, at.c_str());
  }
  {
    const CsvFile f("order", "time,lon\n0,1\n1,2\n1,3\n");
    const std::string at = f.At(4);
    COLIBRI_EXPECT_THROW_WITH(InputSignal::ReadCsv(f.path()), ConfigError, at.c_str(),
                              "increase strictly");
  }
  {
    const CsvFile f("decreasing", "time,lon\n0,1\n2,2\n\n1,3\n");
    // Line 4 is blank; the offending row is line 5.
    const std::string at = f.At(5);
    COLIBRI_EXPECT_THROW_WITH(InputSignal::ReadCsv(f.path()), ConfigError, at.c_str(),
                              "increase strictly");
  }
  {
    const CsvFile f("columns", "time,lon,col\n0,1,2\n1,2\n");
    const std::string at = f.At(3);
    COLIBRI_EXPECT_THROW_WITH(InputSignal::ReadCsv(f.path()), ConfigError, at.c_str(),
                              "expected 3 columns, found 2");
  }
  {
    const CsvFile f("number", "time,lon\n0,1\n1,fast\n");
    const std::string at = f.path() + ":3'";  // quoted as the place of the bad number
    COLIBRI_EXPECT_THROW_WITH(InputSignal::ReadCsv(f.path()), ConfigError, at.c_str(),
                              "'fast' is not a number");
  }
  {
    const CsvFile f("empty", "");
    COLIBRI_EXPECT_THROW_WITH(InputSignal::ReadCsv(f.path()), ConfigError, f.path().c_str(),
                              "empty");
  }
  {
    const CsvFile f("no_rows", "time,lon\n");
    COLIBRI_EXPECT_THROW_WITH(InputSignal::ReadCsv(f.path()), ConfigError, f.path().c_str(),
                              "no data rows");
  }
  COLIBRI_EXPECT_THROW_WITH(InputSignal::ReadCsv("/nonexistent/colibri/inputs.csv"), ConfigError,
                            "cannot open", "/nonexistent/colibri/inputs.csv");
}

}  // namespace
}  // namespace colibri

namespace {

// Review additions: a trailing colon and malformed CSV headers are errors.
TEST(InputSignalReview, TrailingColonAndBadHeadersAreRejected) {
  EXPECT_THROW(colibri::InputSignal::Parse("lon:step:1:"), colibri::ConfigError);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "colibri_csv_review";
  std::filesystem::create_directories(dir);
  const std::string dup = (dir / "dup.csv").string(), empty = (dir / "empty.csv").string();
  std::ofstream(dup) << "time,lat,lat\n0,0,0\n1,1,1\n";
  std::ofstream(empty) << "time,,lat\n0,0,0\n";
  COLIBRI_EXPECT_THROW_WITH(colibri::InputSignal::ReadCsv(dup), colibri::ConfigError,
                            "dup.csv:1:", "'lat' appears twice");
  COLIBRI_EXPECT_THROW_WITH(colibri::InputSignal::ReadCsv(empty), colibri::ConfigError,
                            "empty.csv:1:", "column 2 has no channel name");
}

}  // namespace
