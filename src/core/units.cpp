#include "colibri/core/units.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace colibri {
namespace {

struct Unit {
  const char* name;
  double factor;  // SI value of one unit
};

// Exact definitions: 1 in = 0.0254 m, 1 ft = 0.3048 m, 1 lb = 0.45359237 kg,
// 1 slug = 1 lbf s²/ft = 14.593902937 kg, 1 lbf = 4.4482216152605 N,
// 1 kt = 1852/3600 m/s.
constexpr double kFt = 0.3048, kLb = 0.45359237, kSlug = 14.593902937206364,
                 kLbf = 4.4482216152605;

const std::vector<Unit>& Table(Dimension d) {
  static const std::vector<Unit> none = {{"", 1.0}, {"-", 1.0}};
  static const std::vector<Unit> length = {
      {"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"ft", kFt}};
  static const std::vector<Unit> area = {
      {"m^2", 1.0}, {"cm^2", 1e-4}, {"in^2", 0.0254 * 0.0254}, {"ft^2", kFt * kFt}};
  static const std::vector<Unit> angle = {{"rad", 1.0}, {"deg", M_PI / 180.0}};
  static const std::vector<Unit> angvel = {
      {"rad/s", 1.0}, {"rpm", M_PI / 30.0}, {"deg/s", M_PI / 180.0}, {"Hz", 2.0 * M_PI}};
  static const std::vector<Unit> vel = {
      {"m/s", 1.0}, {"km/h", 1.0 / 3.6}, {"ft/s", kFt}, {"kt", 1852.0 / 3600.0}};
  static const std::vector<Unit> acc = {{"m/s^2", 1.0}, {"ft/s^2", kFt}};
  static const std::vector<Unit> mass = {{"kg", 1.0}, {"g", 1e-3}, {"lb", kLb}, {"slug", kSlug}};
  static const std::vector<Unit> inertia = {{"kg*m^2", 1.0},
                                            {"g*cm^2", 1e-7},
                                            {"slug*ft^2", kSlug * kFt * kFt},
                                            {"lb*ft^2", kLb * kFt * kFt}};
  static const std::vector<Unit> stiff = {{"N*m/rad", 1.0}, {"ft*lbf/rad", kFt * kLbf}};
  static const std::vector<Unit> dtemp = {{"K", 1.0}, {"degC", 1.0}};
  static const std::vector<Unit> dens = {{"kg/m^3", 1.0}, {"slug/ft^3", kSlug / (kFt * kFt * kFt)}};
  static const std::vector<Unit> time = {{"s", 1.0}, {"ms", 1e-3}};
  static const std::vector<Unit> volt = {{"V", 1.0}, {"mV", 1e-3}};
  static const std::vector<Unit> amp = {{"A", 1.0}, {"mA", 1e-3}};
  static const std::vector<Unit> ohm = {{"ohm", 1.0}, {"mohm", 1e-3}};
  static const std::vector<Unit> henry = {{"H", 1.0}, {"mH", 1e-3}, {"uH", 1e-6}};
  // 1 V/krpm = 1 V per 1000·π/30 rad/s.
  static const std::vector<Unit> emf = {{"V*s/rad", 1.0}, {"N*m/A", 1.0}, {"V/krpm", 30.0 / (1000.0 * M_PI)}};
  static const std::vector<Unit> visc = {{"N*m*s/rad", 1.0}};
  static const std::vector<Unit> moment1 = {
      {"kg*m", 1.0}, {"g*cm", 1e-5}, {"slug*ft", kSlug * kFt}, {"lb*ft", kLb * kFt}};
  static const std::vector<Unit> omega2 = {{"rad^2/s^2", 1.0}};
  static const std::vector<Unit> power = {{"W", 1.0}, {"kW", 1e3}};
  static const std::vector<Unit> charge = {{"C", 1.0}, {"A*h", 3600.0}, {"mA*h", 3.6}};
  switch (d) {
    case Dimension::kNone: return none;
    case Dimension::kLength: return length;
    case Dimension::kArea: return area;
    case Dimension::kAngle: return angle;
    case Dimension::kAngularVelocity: return angvel;
    case Dimension::kVelocity: return vel;
    case Dimension::kAcceleration: return acc;
    case Dimension::kMass: return mass;
    case Dimension::kInertia: return inertia;
    case Dimension::kStiffness: return stiff;
    case Dimension::kTemperatureDifference: return dtemp;
    case Dimension::kDensity: return dens;
    case Dimension::kTime: return time;
    case Dimension::kVoltage: return volt;
    case Dimension::kCurrent: return amp;
    case Dimension::kResistance: return ohm;
    case Dimension::kInductance: return henry;
    case Dimension::kBackEmf: return emf;
    case Dimension::kViscousFriction: return visc;
    case Dimension::kFirstMoment: return moment1;
    case Dimension::kSquaredAngularVelocity: return omega2;
    case Dimension::kPower: return power;
    case Dimension::kCharge: return charge;
  }
  return none;
}

}  // namespace

std::string SiUnit(Dimension d) {
  const auto& t = Table(d);
  return d == Dimension::kNone ? "-" : t.front().name;
}

std::string AcceptedUnits(Dimension d) {
  std::string out;
  for (const Unit& u : Table(d)) {
    if (u.name[0] == '\0') continue;
    out += (out.empty() ? "" : ", ") + std::string(u.name);
  }
  return out;
}

bool ConvertToSi(double value, const std::string& unit, Dimension d, double* si) {
  if (unit.empty()) {
    *si = value;
    return true;
  }
  for (const Unit& u : Table(d))
    if (unit == u.name) {
      *si = value * u.factor;
      return true;
    }
  return false;
}

bool UnitDimension(const std::string& unit, Dimension* d, double* si_factor) {
  std::string u = unit;
  for (char& c : u)
    if (c == ' ') c = '*';
  for (int k = 0; k <= static_cast<int>(kLastDimension); ++k) {
    const Dimension dim = static_cast<Dimension>(k);
    for (const Unit& e : Table(dim))
      if (u == e.name) {
        *d = dim;
        *si_factor = e.factor;
        return true;
      }
  }
  return false;
}

}  // namespace colibri
