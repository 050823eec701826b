// UnitDimension (description/units.hpp): the dimension and SI factor of the
// unit strings the code declares for states, inputs, parameters and outputs,
// which the command line uses to accept a value in any unit of that dimension.

#include <gtest/gtest.h>

#include <cmath>

#include "colibri/core/units.hpp"

namespace {

using colibri::Dimension;

struct Expected {
  const char* unit;
  Dimension dimension;
  double factor;  // SI value of one unit, from the unit's definition
};

TEST(UnitDimension, DeclaredUnitsMapToTheirDimension) {
  const Expected cases[] = {
      {"", Dimension::kNone, 1.0},
      {"-", Dimension::kNone, 1.0},
      {"m", Dimension::kLength, 1.0},
      {"rad", Dimension::kAngle, 1.0},
      {"rad/s", Dimension::kAngularVelocity, 1.0},
      {"rpm", Dimension::kAngularVelocity, M_PI / 30.0},  // 2π rad per 60 s
      {"m/s", Dimension::kVelocity, 1.0},
      {"m/s^2", Dimension::kAcceleration, 1.0},
      {"V", Dimension::kVoltage, 1.0},
      {"A", Dimension::kCurrent, 1.0},
      {"ohm", Dimension::kResistance, 1.0},
      {"s", Dimension::kTime, 1.0},
      {"K", Dimension::kTemperatureDifference, 1.0},
      {"kg/m^3", Dimension::kDensity, 1.0},
      {"V*s/rad", Dimension::kBackEmf, 1.0},
      {"N*m*s/rad", Dimension::kViscousFriction, 1.0},
      {"kg*m^2", Dimension::kInertia, 1.0},
      {"kg m^2", Dimension::kInertia, 1.0},  // a space separates factors like '*'
      {"rad^2/s^2", Dimension::kSquaredAngularVelocity, 1.0},
      {"W", Dimension::kPower, 1.0},
      {"kW", Dimension::kPower, 1000.0},
      {"A*h", Dimension::kCharge, 3600.0},   // 1 A for 3600 s
      {"mA*h", Dimension::kCharge, 3.6},     // 1e-3 A for 3600 s
  };
  for (const Expected& e : cases) {
    Dimension d = Dimension::kMass;
    double f = 0.0;
    ASSERT_TRUE(colibri::UnitDimension(e.unit, &d, &f)) << e.unit;
    EXPECT_EQ(d, e.dimension) << e.unit;
    EXPECT_DOUBLE_EQ(f, e.factor) << e.unit;
  }
}

TEST(UnitDimension, UnitsWithoutADimensionTableAreNotMapped) {
  Dimension d = Dimension::kNone;
  double f = 0.0;
  // (W and rad^2/s^2 have a table now, kPower and kSquaredAngularVelocity:
  // they are among the mapped units above.)
  for (const char* u : {"N", "N m", "furlongs"})
    EXPECT_FALSE(colibri::UnitDimension(u, &d, &f)) << u;
}

}  // namespace

namespace {
// Every dimension's own SI unit (SiUnit) maps back to that dimension with the
// factor 1 exactly: the look-up covers every Dimension up to kLastDimension,
// so a dimension added to the enum cannot be left out of it. The blade's
// first moment of mass (kg*m; 1 g*cm = 1e-3 kg × 1e-2 m = 1e-5 kg m) is the
// one added with flap_moment.
TEST(UnitDimension, EveryDimensionsSiUnitMapsBack) {
  for (int k = 1; k <= static_cast<int>(colibri::kLastDimension); ++k) {
    const auto dim = static_cast<colibri::Dimension>(k);
    colibri::Dimension d{};
    double f = 0.0;
    ASSERT_TRUE(colibri::UnitDimension(colibri::SiUnit(dim), &d, &f)) << colibri::SiUnit(dim);
    EXPECT_EQ(d, dim) << colibri::SiUnit(dim);
    EXPECT_EQ(f, 1.0) << colibri::SiUnit(dim);
  }
  colibri::Dimension d{};
  double f = 0.0;
  ASSERT_TRUE(colibri::UnitDimension("g*cm", &d, &f));
  EXPECT_EQ(d, colibri::Dimension::kFirstMoment);
  EXPECT_DOUBLE_EQ(f, 1e-5);
}
}  // namespace
