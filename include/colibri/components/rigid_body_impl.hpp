#pragma once
// Template definitions of RigidBody (included by rigid_body.hpp).

#include <cmath>

#include "colibri/core/rotation.hpp"

namespace colibri {

template <typename T>
void RigidBody::Residual(const EvalContext& ctx, const LocalView<T>& in, T* r) const {
  if (config_.clamped) {
    for (int i = 0; i < kNumStates; ++i) r[i] = in.x(i) - config_.initial[i];
    return;
  }
  using std::cos;
  using std::sin;
  using std::sqrt;
  using std::tan;
  const Vector3<T> vel(in.x(kU), in.x(kV), in.x(kW));
  const Vector3<T> w(in.x(kP), in.x(kQ), in.x(kR));
  const T& phi = in.x(kPhi);
  const T& theta = in.x(kTheta);
  const T& psi = in.x(kPsi);
  const Matrix3<T> r_eb = RotationEarthFromBody(phi, theta, psi);

  Vector3<T> force = Vector3<T>::Zero();
  Vector3<T> moment = Vector3<T>::Zero();
  const int nsrc = static_cast<int>(config_.load_sources.size());
  for (int k = 0; k < nsrc; ++k) {
    const int o = first_load_ref_ + 6 * k;
    for (int i = 0; i < 3; ++i) {
      force[i] += in.ref(o + i);
      moment[i] += in.ref(o + 3 + i);
    }
  }
  if (config_.drag_area.squaredNorm() > 0.0) {
    const Eigen::Vector3d wind_e = ctx.env->Wind(ctx.t);
    const Vector3<T> air = vel - r_eb.transpose() * wind_e.cast<T>();
    // Smooth norm: |V_a| without a singular derivative at V_a = 0.
    const T speed = sqrt(air.squaredNorm() + 1e-12);
    const T rho = ctx.env->Density(in.x(kZ));
    for (int i = 0; i < 3; ++i) force[i] -= 0.5 * rho * speed * config_.drag_area[i] * air[i];
  }
  const Vector3<T> g_b = r_eb.transpose() * Vector3<T>(T(0), T(0), T(ctx.env->gravity));
  const Vector3<T> vdot(in.xdot(kU), in.xdot(kV), in.xdot(kW));
  const Vector3<T> wdot(in.xdot(kP), in.xdot(kQ), in.xdot(kR));
  const Vector3<T> lin = vdot + Cross(w, vel) - force / config_.mass - g_b;
  const Matrix3<T> inertia = config_.inertia.cast<T>();
  const Vector3<T> ang = inertia * wdot + Cross(w, Vector3<T>(inertia * w)) - moment;
  for (int i = 0; i < 3; ++i) {
    r[kU + i] = lin[i];
    r[kP + i] = ang[i];
  }
  const T sf = sin(phi), cf = cos(phi);
  r[kPhi] = in.xdot(kPhi) - (w[0] + (w[1] * sf + w[2] * cf) * tan(theta));
  r[kTheta] = in.xdot(kTheta) - (w[1] * cf - w[2] * sf);
  r[kPsi] = in.xdot(kPsi) - (w[1] * sf + w[2] * cf) / cos(theta);
  const Vector3<T> pdot = r_eb * vel;
  for (int i = 0; i < 3; ++i) r[kX + i] = in.xdot(kX + i) - pdot[i];
}

template <typename T>
void RigidBody::Outputs(const EvalContext& ctx, const LocalView<T>& in, T* y) const {
  using std::asin;
  using std::atan2;
  using std::sqrt;
  const Vector3<T> vel(in.x(kU), in.x(kV), in.x(kW));
  const Matrix3<T> r_eb = RotationEarthFromBody(in.x(kPhi), in.x(kTheta), in.x(kPsi));
  const Eigen::Vector3d wind_e = ctx.env->Wind(ctx.t);
  const Vector3<T> air = vel - r_eb.transpose() * wind_e.cast<T>();
  const T speed2 = air.squaredNorm();
  const bool moving = ValueOf(speed2) > 1e-12;
  y[0] = moving ? sqrt(speed2) : T(0);                              // airspeed
  y[1] = moving ? atan2(air[2], air[0]) : T(0);                     // alpha
  y[2] = moving ? asin(air[1] / sqrt(speed2)) : T(0);               // sideslip
  y[3] = -in.xdot(kZ);                                              // climb rate
  // Specific force (accelerometer reading) in body axes: V̇ + ω × V − g_B.
  const Vector3<T> w(in.x(kP), in.x(kQ), in.x(kR));
  const Vector3<T> vdot(in.xdot(kU), in.xdot(kV), in.xdot(kW));
  const Vector3<T> g_b = r_eb.transpose() * Vector3<T>(T(0), T(0), T(ctx.env->gravity));
  const Vector3<T> a = vdot + Cross(w, vel) - g_b;
  y[4] = a[0];
  y[5] = a[1];
  y[6] = a[2];
  y[7] = T(ctx.env->datum_altitude) - in.x(kZ);                     // altitude
}

}  // namespace colibri
