#pragma once
// Template definitions of DiskRotor (included by disk_rotor.hpp).

#include <cmath>
#include <string>

#include "colibri/aero/section.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/core/rotation.hpp"

namespace colibri {

template <typename T>
DiskRotor::Loads<T> DiskRotor::CalcLoads(const EvalContext& ctx, const LocalView<T>& in) const {
  using std::atan2;
  using std::cos;
  using std::sin;
  using std::sqrt;
  const DiskRotorConfig& c = config_;
  Loads<T> out;

  // Speed, pitch and hub motion relative to the air, in the hub frame H.
  const Motion<T> hub = HubMotion(ctx, in);
  const T omega = hub.omega, omega_dot = hub.omega_dot, rho = hub.rho;
  const T* th = hub.theta;
  const Vector3<T>& v_h = hub.v_h;
  const Vector3<T>& w_h = hub.w_h;
  const Vector3<T>& wdot_h = hub.wdot_h;
  const Matrix3<T> g = g_.cast<T>();
  const Vector3<T> pos = c.position.cast<T>();
  const double radius = c.radius;
  const T tip_speed = omega * radius;
  // Own induced velocity v0 + r (v1c cos ψ + v1s sin ψ) [m/s] and the coaxial
  // interference v_int (inflow.hpp).
  const bool pitt_peters = c.inflow.model == InflowModel::kPittPeters;
  T v_own[3];
  OwnInflow(in, 0, pitt_peters, tip_speed, v_own);
  const inflow::DiskFlow<T> flow{v_h[0] / tip_speed, v_h[1] / tip_speed, v_h[2] / tip_speed};
  const T v_int = Interference(flow, T(flow.lambda_c + v_own[0] / tip_speed), in);

  const bool hinged = c.flap == FlapModel::kHinged;
  const T b0 = hinged ? in.x(beta_) : T(c.precone);
  const T b1c = hinged ? in.x(beta_ + 1) : T(0);
  const T b1s = hinged ? in.x(beta_ + 2) : T(0);

  Vector3<T> f_sum = Vector3<T>::Zero(), m_sum = Vector3<T>::Zero();
  Vector3<T> spring_sum = Vector3<T>::Zero();
  T harm[3] = {T(0), T(0), T(0)};
  const int npsi = c.azimuth_points;
  const int nr = static_cast<int>(r_nodes_.size());
  for (int k = 0; k < npsi; ++k) {
    const double cp = cos_psi_[k], sp = sin_psi_[k];
    const T beta = b0 + b1c * cp + b1s * sp;
    const T db = -b1c * sp + b1s * cp;   // dβ/dψ
    const T ddb = -b1c * cp - b1s * sp;  // d²β/dψ²
    const T cb = cos(beta), sb = sin(beta);
    const Vector3<T> e(cb * cp, cb * sp, sb);
    const Vector3<T> t(T(-sp), T(cp), T(0));
    const Vector3<T> n(-sb * cp, -sb * sp, cb);
    const Vector3<T> de(-cb * sp - sb * db * cp, cb * cp - sb * db * sp, cb * db);
    const Vector3<T> dde(-cb * cp - cb * db * db * cp - sb * ddb * cp + 2.0 * sb * db * sp,
                         -cb * sp - cb * db * db * sp - sb * ddb * sp - 2.0 * sb * db * cp,
                         -sb * db * db + cb * ddb);
    const T theta_cyc = th[0] + th[1] * cp + th[2] * sp;
    Vector3<T> f_blade = Vector3<T>::Zero(), m_blade = Vector3<T>::Zero();
    for (int j = 0; j < nr; ++j) {
      const double r = r_nodes_[j];
      const double wgt = r_weights_[j] * radius;
      const Vector3<T> rho_vec = (r * radius) * e;
      const T v_i = inflow::InducedVelocity(v_own, r, cp, sp) + v_int;
      const Vector3<T> wv = v_h + Cross(w_h, rho_vec) + (tip_speed * r) * de +
                            Vector3<T>(T(0), T(0), v_i);
      const T ut = wv.dot(t);
      const T up = wv.dot(n);
      const T theta = theta_cyc + c.twist * r;
      T fn, ft;
      if (c.small_angle) {
        // Valid for either sign of U_T (reverse flow), C¹ (aero/section.hpp).
        const double eps = section::kReverseFlowBand * c.speed.omega * radius;
        const T ut_abs = section::SmoothAbs(ut, eps);
        const T ut_sgn = section::SmoothSign(ut, eps);
        fn = 0.5 * rho * c.chord * c.lift_slope * (theta * ut * ut_abs - up * ut_abs);
        ft = 0.5 * rho * c.chord * c.lift_slope * (theta * up * ut_abs - up * up * ut_sgn) +
             0.5 * rho * c.chord * c.drag0 * ut * ut_abs;
      } else {
        // c_l, c_d are π-periodic in α: continuous where atan2 wraps at U_T < 0.
        const T u2 = ut * ut + up * up;
        const T u = sqrt(u2);
        const T alpha = theta - atan2(up, ut);
        const T s_a = sin(alpha);
        const T cl = 0.5 * c.lift_slope * sin(2.0 * alpha);
        const T cd = c.drag0 + c.drag2 * s_a * s_a;
        const T lift = 0.5 * rho * u2 * c.chord * cl;
        const T drag = 0.5 * rho * u2 * c.chord * cd;
        fn = (lift * ut - drag * up) / u;
        ft = (lift * up + drag * ut) / u;
      }
      const Vector3<T> df = fn * n - ft * t;
      f_blade += wgt * df;
      m_blade += wgt * Cross(rho_vec, df);
    }
    f_sum += f_blade;
    m_sum += m_blade;
    if (hinged) {
      const Vector3<T> axis = -t;  // positive flap rotation raises the blade
      const Vector3<T> acc = (omega * omega) * dde + omega_dot * de +
                             (2.0 * omega) * Cross(w_h, de) + Cross(wdot_h, e) +
                             Cross(w_h, Vector3<T>(Cross(w_h, e)));
      const T m_aero = m_blade.dot(axis);
      const T m_inertia = -c.flap_inertia * Cross(e, acc).dot(axis);
      const T m_spring = -c.flap_stiffness * (beta - c.precone);
      const T mf = m_aero + m_inertia + m_spring;
      harm[0] += mf;
      harm[1] += 2.0 * cp * mf;
      harm[2] += 2.0 * sp * mf;
      spring_sum += (c.flap_stiffness * (beta - c.precone)) * axis;
    }
  }
  const double per_blade = static_cast<double>(c.num_blades) / npsi;
  const Vector3<T> f_h = per_blade * f_sum;
  const Vector3<T> m_aero_h = per_blade * m_sum;
  out.torque = -m_aero_h[2];
  out.thrust = f_h[2];
  Vector3<T> m_body_h;
  if (hinged) {
    m_body_h = per_blade * spring_sum;
  } else {
    m_body_h = m_aero_h;
  }
  // Shaft torque reaches the airframe through the drive: −(Q_A + I_r Ω̇) ẑ_H;
  // gyroscopic moment of the spinning parts: −ω_H × h_H, h_H = I_r Ω ẑ_H.
  const T spin_inertia = SpinMomentum(in, c.rotor_inertia);
  m_body_h[2] = -out.torque - spin_inertia * omega_dot;
  // A hinged rotor's blades (polar inertia N_b I_β about the shaft, central
  // hinge) transmit their own gyroscopic moment through the flap equation and
  // the springs; only the rest of the spinning parts act directly.
  const T gyro_inertia = hinged ? spin_inertia - c.num_blades * c.flap_inertia : spin_inertia;
  const Vector3<T> h(T(0), T(0), gyro_inertia * omega);
  m_body_h -= Cross(w_h, h);
  out.force_b = g * f_h;
  out.moment_b = det_g_ * (g * m_body_h) + Cross(pos, out.force_b);

  const T area_ref = rho * (M_PI * radius * radius) * tip_speed * tip_speed;
  out.ct = out.thrust / area_ref;
  out.mu = sqrt((v_h[0] * v_h[0] + v_h[1] * v_h[1]) / (tip_speed * tip_speed) + 1e-24);
  out.lambda = flow.lambda_c + (v_own[0] + v_int) / tip_speed;
  out.c_roll = m_aero_h[0] / (area_ref * radius);
  out.c_pitch = m_aero_h[1] / (area_ref * radius);
  if (pitt_peters) {
    const T v_dot[3] = {in.xdot(0), in.xdot(1), in.xdot(2)};
    inflow::PittPetersResidual(flow, v_own, v_dot, v_int, omega, radius, out.ct, out.c_roll,
                               out.c_pitch, out.inflow);
  } else {
    // Glauert momentum row; the 1e-12 under V_T keeps the square root
    // differentiable at μ = λ = 0 and shifts λ by less than 1e-9 relative at
    // any working point.
    out.inflow[0] = inflow::UniformResidual(flow, in.x(0), v_int / tip_speed, out.ct);
    if (num_inflow_ > 1) out.inflow[1] = in.x(1) / tip_speed - in.x(0);  // v0 = λ_i ΩR
  }
  const T flap_scale = (c.flap_inertia * npsi) * omega * omega;
  for (int k = 0; k < 3; ++k) out.flap[k] = hinged ? harm[k] / flap_scale : T(0);
  out.omega = omega;
  out.rho = rho;
  return out;
}

template <typename T>
void DiskRotor::Residual(const EvalContext& ctx, const LocalView<T>& in, T* r) const {
  const Loads<T> l = CalcLoads(ctx, in);
  for (int k = 0; k < num_inflow_; ++k) r[k] = l.inflow[k];
  if (beta_ >= 0)
    for (int k = 0; k < 3; ++k) r[beta_ + k] = l.flap[k];
  SpeedLoopRow(in, r);
  r[thrust_] = in.x(thrust_) - l.thrust;
  r[torque_] = in.x(torque_) - l.torque;
  for (int i = 0; i < 3; ++i) {
    r[force_ + i] = in.x(force_ + i) - l.force_b[i];
    r[moment_ + i] = in.x(moment_ + i) - l.moment_b[i];
  }
}

template <typename T>
void DiskRotor::Outputs(const EvalContext& ctx, const LocalView<T>& in, T* y) const {
  const DiskRotorConfig& c = config_;
  const T omega = Speed(in);
  const T rho = ctx.env->Density(in.ref(ref_body_ + 9));
  const T tip = omega * c.radius;
  const T area_ref = rho * (M_PI * c.radius * c.radius) * tip * tip;
  const T thrust = in.x(thrust_);
  const T torque = in.x(torque_);
  y[0] = omega;
  y[1] = omega * (30.0 / M_PI);
  y[2] = torque * omega;
  y[3] = thrust / area_ref;
  y[4] = torque / (area_ref * c.radius);
  y[5] = y[3] / sigma_;
  // induced inflow ratio (own, uniform part)
  y[6] = c.inflow.model == InflowModel::kPittPeters ? in.x(0) / tip : in.x(0);
}

}  // namespace colibri
