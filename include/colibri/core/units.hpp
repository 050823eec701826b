#pragma once
/// @file
/// Units accepted in aircraft descriptions, converted to SI once, at load.

#include <string>

namespace colibri {

enum class Dimension {
  kNone,             ///< dimensionless: "" or "-"
  kLength,           ///< m, cm, mm, in, ft
  kArea,             ///< m^2, cm^2, in^2, ft^2
  kAngle,            ///< rad, deg
  kAngularVelocity,  ///< rad/s, rpm, deg/s, Hz (revolutions per second)
  kVelocity,         ///< m/s, km/h, ft/s, kt
  kAcceleration,     ///< m/s^2, ft/s^2
  kMass,             ///< kg, g, lb, slug
  kInertia,          ///< kg*m^2, g*cm^2, slug*ft^2, lb*ft^2
  kStiffness,        ///< N*m/rad, ft*lbf/rad
  kTemperatureDifference,  ///< K, degC
  kDensity,          ///< kg/m^3, slug/ft^3
  kTime,             ///< s, ms
  kVoltage,          ///< V, mV
  kCurrent,          ///< A, mA
  kResistance,       ///< ohm, mohm
  kInductance,       ///< H, mH, uH
  kBackEmf,          ///< V*s/rad (= N*m/A), V/krpm
  kViscousFriction,  ///< N*m*s/rad
  kFirstMoment,      ///< kg*m, g*cm, slug*ft, lb*ft (a mass moment, e.g. a blade's S_beta)
  kSquaredAngularVelocity,  ///< rad^2/s^2 (an omega_squared effector)
  kPower,            ///< W, kW
  kCharge,           ///< C, A*h, mA*h (a battery's capacity)
};
/// The last Dimension: every value from kNone to it is a dimension (loops over
/// all of them use it; a new dimension goes at the end and moves it).
inline constexpr Dimension kLastDimension = Dimension::kCharge;

/// The SI unit of a dimension, as written in messages ("m", "rad/s", ...).
std::string SiUnit(Dimension d);
/// The accepted spellings of a dimension's units, comma separated.
std::string AcceptedUnits(Dimension d);
/// Converts `value` given in `unit` to SI. An empty unit means SI. Returns
/// false if the unit is not one of the dimension's accepted units.
bool ConvertToSi(double value, const std::string& unit, Dimension d, double* si);
/// The dimension of a unit string as the code declares it (a StateSpec's,
/// InputSpec's, ParamSpec's or OutputSpec's `unit`) and the SI value of one of
/// that unit: "rad/s" → kAngularVelocity, 1; "rpm" → kAngularVelocity, π/30;
/// "" and "-" → kNone, 1. A space separates factors as '*' does ("kg m^2" is
/// "kg*m^2"). Returns false for a unit of no dimension above ("N", "N m", "W",
/// "rad^2/s^2"): such a quantity accepts no unit other than its own.
bool UnitDimension(const std::string& unit, Dimension* d, double* si_factor);

}  // namespace colibri
