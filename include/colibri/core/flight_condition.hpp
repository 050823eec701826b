#pragma once
/// @file
/// `FlightCondition`: the steady flight a trim is asked for (solvers/trim.hpp),
/// and the default one an aircraft description gives.

#include <limits>

namespace colibri {

/// Steady flight condition. Speeds are relative to the air mass.
struct FlightCondition {
  double airspeed = 0.0;    ///< m/s; 0 is hover (or a vertical climb)
  double climb_rate = 0.0;  ///< m/s, positive up
  double sideslip = 0.0;    ///< rad (forward flight only)
  double turn_rate = 0.0;   ///< rad/s, ψ̇ (positive: turning right)
  double heading = 0.0;     ///< rad: air-relative course in forward flight, heading in hover
  double altitude = std::numeric_limits<double>::quiet_NaN();  ///< m; NaN keeps the guess
};

}  // namespace colibri
