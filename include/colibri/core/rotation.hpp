#pragma once
/// @file
/// Rotations templated on the scalar. Euler angles are the aerospace 3-2-1
/// sequence (yaw ψ, pitch θ, roll φ); `R_EB` maps body (FRD) components to
/// earth (NED) components: v_E = R_EB v_B.

#include <cmath>

#include "colibri/core/types.hpp"

namespace colibri {

template <typename T>
Matrix3<T> RotationEarthFromBody(const T& phi, const T& theta, const T& psi) {
  using std::cos;
  using std::sin;
  const T cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta), cp = cos(psi),
          sp = sin(psi);
  Matrix3<T> r;
  r << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
      ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,   //
      -st, sf * ct, cf * ct;
  return r;
}

/// Rotation matrix from roll-pitch-yaw angles as URDF defines `rpy` (fixed axes
/// x, then y, then z: R = Rz(yaw) Ry(pitch) Rx(roll)) — the same matrix as the
/// 3-2-1 Euler sequence.
inline Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw) {
  return RotationEarthFromBody(roll, pitch, yaw);
}

template <typename T>
Vector3<T> Cross(const Vector3<T>& a, const Vector3<T>& b) {
  return Vector3<T>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0]);
}

}  // namespace colibri
