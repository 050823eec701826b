// Units accepted in aircraft descriptions (src/core/units.cpp) against
// their exact definitions:
//   1 in = 0.0254 m and 1 ft = 0.3048 m (international yard and pound, 1959),
//   1 lb = 0.45359237 kg (same agreement),
//   1 lbf = 1 lb × g0 with g0 = 9.80665 m/s² (standard gravity, exact),
//   1 slug = 1 lbf s²/ft = 0.45359237 × 9.80665 / 0.3048 kg = 14.593902937206... kg,
//   1 kt = 1852 m/h = 1852/3600 m/s (international nautical mile),
//   1 km/h = 1/3.6 m/s, 1 rpm = 2π/60 = π/30 rad/s, 1 Hz = 1 rev/s = 2π rad/s,
//   1 deg = π/180 rad, 1 g = 1e-3 kg, 1 ms = 1e-3 s,
//   a temperature difference of 1 °C is 1 K.
//
// Tolerance: the library multiplies the value by one double factor; the test
// builds the same factor from the definitions, possibly in another order, so
// the two differ by a few rounding errors, ≤ 4 ulp. Every comparison is
// relative at 1e-15 (≈ 4.5 ulp of 2.2e-16).

#include "colibri/core/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace colibri {
namespace {

constexpr double kIn = 0.0254;        // m, exact
constexpr double kFt = 0.3048;        // m, exact
constexpr double kLb = 0.45359237;    // kg, exact
constexpr double kG0 = 9.80665;       // m/s², exact
constexpr double kLbf = kLb * kG0;    // N
constexpr double kSlug = kLbf / kFt;  // kg = lbf s²/ft
constexpr double kPi = 3.14159265358979323846;
constexpr double kRel = 1e-15;  // see the file comment

// The SI value of `value` `unit` of dimension `d`; fails the test if the unit
// is refused.
double Si(double value, const std::string& unit, Dimension d) {
  double si = std::nan("");
  EXPECT_TRUE(ConvertToSi(value, unit, d, &si)) << "unit '" << unit << "' refused";
  return si;
}

void ExpectRel(double actual, double expected) {
  EXPECT_NEAR(actual, expected, kRel * std::abs(expected)) << "expected " << expected;
}

std::vector<std::string> Split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    const size_t b = item.find_first_not_of(' ');
    out.push_back(b == std::string::npos ? "" : item.substr(b));
  }
  return out;
}

TEST(Units, SlugIsFourteenPointFiveNineKilograms) {
  // The derived constant the other tests rely on, against its published value
  // 14.59390294 kg (NIST SP 811, appendix B.8, 10 significant digits): the
  // comparison is at the last quoted digit, 5e-9 kg.
  EXPECT_NEAR(kSlug, 14.59390294, 5e-9);
}

TEST(Units, Length) {
  ExpectRel(Si(2.0, "m", Dimension::kLength), 2.0);
  ExpectRel(Si(2.0, "cm", Dimension::kLength), 0.02);
  ExpectRel(Si(2.0, "mm", Dimension::kLength), 0.002);
  ExpectRel(Si(5.0, "in", Dimension::kLength), 5.0 * kIn);  // 0.127 m, a 10-inch propeller's radius
  ExpectRel(Si(5.0, "in", Dimension::kLength), 0.127);
  ExpectRel(Si(1000.0, "ft", Dimension::kLength), 304.8);
}

TEST(Units, Area) {
  ExpectRel(Si(3.0, "m^2", Dimension::kArea), 3.0);
  ExpectRel(Si(3.0, "cm^2", Dimension::kArea), 3e-4);
  ExpectRel(Si(100.0, "in^2", Dimension::kArea), 100.0 * kIn * kIn);  // 0.064516 m²
  ExpectRel(Si(1.0, "ft^2", Dimension::kArea), 0.09290304);           // 0.3048², exact
}

TEST(Units, Angle) {
  ExpectRel(Si(0.3, "rad", Dimension::kAngle), 0.3);
  ExpectRel(Si(180.0, "deg", Dimension::kAngle), kPi);
  // −0.2 rad written in degrees with 17 significant digits (−0.2 × 180/π).
  ExpectRel(Si(-11.459155902616465, "deg", Dimension::kAngle), -0.2);
}

TEST(Units, AngularVelocity) {
  ExpectRel(Si(620.0, "rad/s", Dimension::kAngularVelocity), 620.0);
  ExpectRel(Si(6000.0, "rpm", Dimension::kAngularVelocity), 200.0 * kPi);          // 100 rev/s
  // ≈ 620.03 rad/s, the example quadrotor's nominal speed in rpm.
  ExpectRel(Si(5920.9, "rpm", Dimension::kAngularVelocity), 5920.9 * kPi / 30.0);
  ExpectRel(Si(90.0, "deg/s", Dimension::kAngularVelocity), kPi / 2.0);
  ExpectRel(Si(100.0, "Hz", Dimension::kAngularVelocity), 200.0 * kPi);  // revolutions per second
}

TEST(Units, Velocity) {
  ExpectRel(Si(7.0, "m/s", Dimension::kVelocity), 7.0);
  ExpectRel(Si(36.0, "km/h", Dimension::kVelocity), 10.0);
  ExpectRel(Si(10.0, "ft/s", Dimension::kVelocity), 3.048);
  ExpectRel(Si(3600.0, "kt", Dimension::kVelocity), 1852.0);  // 3600 nmi/h = 1 nmi/s = 1852 m/s
  ExpectRel(Si(1.0, "kt", Dimension::kVelocity), 1852.0 / 3600.0);
}

TEST(Units, Acceleration) {
  ExpectRel(Si(9.80665, "m/s^2", Dimension::kAcceleration), 9.80665);
  ExpectRel(Si(32.174, "ft/s^2", Dimension::kAcceleration), 32.174 * kFt);  // ≈ g0
}

TEST(Units, Mass) {
  ExpectRel(Si(1.5, "kg", Dimension::kMass), 1.5);
  ExpectRel(Si(1500.0, "g", Dimension::kMass), 1.5);
  ExpectRel(Si(1.0, "lb", Dimension::kMass), kLb);
  ExpectRel(Si(2.0, "slug", Dimension::kMass), 2.0 * kSlug);
}

TEST(Units, Inertia) {
  ExpectRel(Si(0.029, "kg*m^2", Dimension::kInertia), 0.029);
  ExpectRel(Si(1e7, "g*cm^2", Dimension::kInertia), 1.0);  // 1e-3 kg × 1e-4 m²
  // 1 slug ft² = 1 lbf s² ft = 1.3558179483314004 kg m² (1 ft lbf in joules).
  ExpectRel(Si(1.0, "slug*ft^2", Dimension::kInertia), kSlug * kFt * kFt);
  ExpectRel(Si(1.0, "slug*ft^2", Dimension::kInertia), 1.3558179483314004);
  ExpectRel(Si(1.0, "lb*ft^2", Dimension::kInertia), kLb * kFt * kFt);  // 0.0421401100938048 kg m²
}

TEST(Units, Stiffness) {
  ExpectRel(Si(200.0, "N*m/rad", Dimension::kStiffness), 200.0);
  ExpectRel(Si(1.0, "ft*lbf/rad", Dimension::kStiffness),
            kFt * kLbf);  // 1.3558179483314004 N m/rad
}

TEST(Units, TemperatureDifference) {
  // A difference: 1 °C of difference is 1 K, with no 273.15 offset.
  ExpectRel(Si(20.0, "K", Dimension::kTemperatureDifference), 20.0);
  ExpectRel(Si(20.0, "degC", Dimension::kTemperatureDifference), 20.0);
}

TEST(Units, Density) {
  ExpectRel(Si(1.225, "kg/m^3", Dimension::kDensity), 1.225);
  // 1 slug/ft³ = 515.3788183931961 kg/m³.
  ExpectRel(Si(1.0, "slug/ft^3", Dimension::kDensity), kSlug / (kFt * kFt * kFt));
}

TEST(Units, Time) {
  ExpectRel(Si(0.5, "s", Dimension::kTime), 0.5);
  ExpectRel(Si(20.0, "ms", Dimension::kTime), 0.02);
}

TEST(Units, DimensionlessAcceptsEmptyAndDash) {
  ExpectRel(Si(0.15, "-", Dimension::kNone), 0.15);
  ExpectRel(Si(0.15, "", Dimension::kNone), 0.15);
  double si = 0.0;
  EXPECT_FALSE(ConvertToSi(0.15, "m", Dimension::kNone, &si));
}

TEST(Units, EmptyUnitMeansSiForEveryDimension) {
  for (Dimension d : {Dimension::kNone, Dimension::kLength, Dimension::kArea, Dimension::kAngle,
                      Dimension::kAngularVelocity, Dimension::kVelocity, Dimension::kAcceleration,
                      Dimension::kMass, Dimension::kInertia, Dimension::kStiffness,
                      Dimension::kTemperatureDifference, Dimension::kDensity, Dimension::kTime}) {
    double si = 0.0;
    EXPECT_TRUE(ConvertToSi(-3.25, "", d, &si));
    EXPECT_EQ(si, -3.25);  // no conversion at all: exact
    // The SI unit's own spelling is accepted and is also the identity.
    EXPECT_TRUE(ConvertToSi(-3.25, SiUnit(d) == "-" ? "-" : SiUnit(d), d, &si)) << SiUnit(d);
    EXPECT_EQ(si, -3.25);
  }
}

TEST(Units, UnknownOrWrongDimensionUnitIsRefused) {
  double si = 42.0;
  EXPECT_FALSE(ConvertToSi(1.0, "furlong", Dimension::kLength, &si));
  EXPECT_FALSE(ConvertToSi(1.0, "kg", Dimension::kLength, &si));  // a mass unit on a length
  EXPECT_FALSE(ConvertToSi(1.0, "rpm", Dimension::kAngle, &si));  // an angular velocity on an angle
  EXPECT_FALSE(ConvertToSi(1.0, "M", Dimension::kLength, &si));   // spellings are case sensitive
  EXPECT_FALSE(ConvertToSi(1.0, "deg ", Dimension::kAngle, &si));  // and exact (no trimming)
  EXPECT_EQ(si, 42.0);  // a refused unit leaves the output untouched
}

TEST(Units, SiUnitNames) {
  EXPECT_EQ(SiUnit(Dimension::kNone), "-");
  EXPECT_EQ(SiUnit(Dimension::kLength), "m");
  EXPECT_EQ(SiUnit(Dimension::kArea), "m^2");
  EXPECT_EQ(SiUnit(Dimension::kAngle), "rad");
  EXPECT_EQ(SiUnit(Dimension::kAngularVelocity), "rad/s");
  EXPECT_EQ(SiUnit(Dimension::kVelocity), "m/s");
  EXPECT_EQ(SiUnit(Dimension::kAcceleration), "m/s^2");
  EXPECT_EQ(SiUnit(Dimension::kMass), "kg");
  EXPECT_EQ(SiUnit(Dimension::kInertia), "kg*m^2");
  EXPECT_EQ(SiUnit(Dimension::kStiffness), "N*m/rad");
  EXPECT_EQ(SiUnit(Dimension::kTemperatureDifference), "K");
  EXPECT_EQ(SiUnit(Dimension::kDensity), "kg/m^3");
  EXPECT_EQ(SiUnit(Dimension::kTime), "s");
}

TEST(Units, AcceptedUnitsListsEverySpellingAndEachIsAccepted) {
  const std::vector<std::pair<Dimension, std::vector<std::string>>> expected = {
      {Dimension::kNone, {"-"}},
      {Dimension::kLength, {"m", "cm", "mm", "in", "ft"}},
      {Dimension::kArea, {"m^2", "cm^2", "in^2", "ft^2"}},
      {Dimension::kAngle, {"rad", "deg"}},
      {Dimension::kAngularVelocity, {"rad/s", "rpm", "deg/s", "Hz"}},
      {Dimension::kVelocity, {"m/s", "km/h", "ft/s", "kt"}},
      {Dimension::kAcceleration, {"m/s^2", "ft/s^2"}},
      {Dimension::kMass, {"kg", "g", "lb", "slug"}},
      {Dimension::kInertia, {"kg*m^2", "g*cm^2", "slug*ft^2", "lb*ft^2"}},
      {Dimension::kStiffness, {"N*m/rad", "ft*lbf/rad"}},
      {Dimension::kTemperatureDifference, {"K", "degC"}},
      {Dimension::kDensity, {"kg/m^3", "slug/ft^3"}},
      {Dimension::kTime, {"s", "ms"}},
  };
  for (const auto& [d, units] : expected) {
    EXPECT_EQ(Split(AcceptedUnits(d)), units) << AcceptedUnits(d);
    for (const auto& u : units) {
      double si = 0.0;
      EXPECT_TRUE(ConvertToSi(1.0, u, d, &si)) << u;
      EXPECT_GT(si, 0.0) << u;  // every factor is positive
    }
  }
}

}  // namespace
}  // namespace colibri

