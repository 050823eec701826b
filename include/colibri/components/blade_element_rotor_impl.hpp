#pragma once
// Template definitions of BladeElementRotor (included by blade_element_rotor.hpp).

#include <cmath>
#include <string>

#include "colibri/aero/section.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/core/rotation.hpp"

namespace colibri {

template <typename T>
BladeElementRotor::Loads<T> BladeElementRotor::CalcLoads(const EvalContext& ctx,
                                                          const LocalView<T>& in,
                                                          T* flap_rows) const {
  using std::acos;
  using std::atan2;
  using std::cos;
  using std::exp;
  using std::sin;
  using std::sqrt;
  const BladeElementRotorConfig& c = config_;
  Loads<T> out;

  // Speed, pitch and hub motion relative to the air, in H (Rotor).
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
  // interference v_int (inflow.hpp): Pitt–Peters states as they are, uniform
  // v0 = λ_i ΩR without harmonics.
  const bool pitt_peters = c.inflow.model == InflowModel::kPittPeters;
  T v_own[3];
  OwnInflow(in, lambda_, pitt_peters, tip_speed, v_own);
  const inflow::DiskFlow<T> flow{v_h[0] / tip_speed, v_h[1] / tip_speed, v_h[2] / tip_speed};
  const T v_int = Interference(flow, T(flow.lambda_c + v_own[0] / tip_speed), in);

  const bool hinged = c.flap == FlapModel::kHinged;
  const double e_r = c.hinge_offset * radius;
  const double ib = i_beta_, sb_m = s_beta_, mb = m_blade_;
  const T psi = in.x(psi_);
  const T om2 = omega * omega;
  // The hub's absolute acceleration less gravity, in H: what the blades' mass
  // feels as a whole (v̇ + ω × v + ω̇ × r_hub + ω × (ω × r_hub) − g, body axes;
  // v the body's inertial velocity, not the air-relative one).
  Vector3<T> acc_hub = Vector3<T>::Zero();
  if (mb > 0.0 || sb_m > 0.0) {
    const int b = ref_body_;
    const Vector3<T> v_b(in.ref(b + 0), in.ref(b + 1), in.ref(b + 2));
    const Vector3<T> w_b(in.ref(b + 3), in.ref(b + 4), in.ref(b + 5));
    const Matrix3<T> r_eb = RotationEarthFromBody(in.ref(b + 6), in.ref(b + 7), in.ref(b + 8));
    Vector3<T> a_b = Cross(w_b, v_b) + Cross(w_b, Vector3<T>(Cross(w_b, pos)));
    if (ref_vdot_ >= 0)
      a_b += Vector3<T>(in.ref(ref_vdot_), in.ref(ref_vdot_ + 1), in.ref(ref_vdot_ + 2));
    if (ref_body_dot_ >= 0)
      a_b += Cross(Vector3<T>(in.ref(ref_body_dot_), in.ref(ref_body_dot_ + 1),
                              in.ref(ref_body_dot_ + 2)),
                   pos);
    a_b -= r_eb.transpose() * Vector3<T>(T(0), T(0), T(ctx.env->gravity));
    acc_hub = g.transpose() * a_b;
  }
  const double tip_loss_k = 0.5 * c.num_blades;

  Vector3<T> f_aero = Vector3<T>::Zero(), m_aero = Vector3<T>::Zero();
  Vector3<T> f_flap = Vector3<T>::Zero(), m_flap = Vector3<T>::Zero();
  for (int k = 0; k < c.num_blades; ++k) {
    const T psi_k = psi + (2.0 * M_PI * k) / c.num_blades;
    const T cp = cos(psi_k), sp = sin(psi_k);
    const T beta = hinged ? in.x(beta_ + 2 * k) : T(c.precone);
    const T bdot = hinged ? in.x(beta_ + 2 * k + 1) : T(0);
    const T bddot = hinged ? in.xdot(beta_ + 2 * k + 1) : T(0);
    const T cb = cos(beta), sb = sin(beta);
    const Vector3<T> er(cp, sp, T(0));
    const Vector3<T> t(-sp, cp, T(0));
    const Vector3<T> eb(cb * cp, cb * sp, sb);
    const Vector3<T> n(-sb * cp, -sb * sp, cb);
    const Vector3<T> hinge = e_r * er;
    const T theta_cyc = th[0] + th[1] * cp + th[2] * sp;

    Vector3<T> f_blade = Vector3<T>::Zero(), m_blade = Vector3<T>::Zero();
    T m_hinge(0);  // aerodynamic moment about the flap axis
    for (const Station& st : stations_) {
      const double s = (st.r - c.hinge_offset) * radius;
      const Vector3<T> rho_vec = hinge + s * eb;
      const T vi = InducedVelocity(v_own[0], v_own[1], v_own[2], st.r, cp, sp) + v_int;
      const Vector3<T> wv = v_h + Cross(w_h, rho_vec) + (omega * (e_r + s * cb)) * t +
                            (bdot * s) * n + Vector3<T>(T(0), T(0), vi);
      const T ut = wv.dot(t);
      const T up = wv.dot(n);
      const T theta = theta_cyc + st.twist;
      T f_tip(1);
      if (!st.lift) {
        f_tip = T(0);
      } else if (c.tip_loss == TipLossModel::kPrandtl) {
        const T phi = atan2(up, ut);
        const T phi_s = sqrt(phi * phi + 1e-8);
        const T f = tip_loss_k * (1.0 - st.r) / (st.r * phi_s);
        f_tip = (2.0 / M_PI) * acos(exp(-f));
      }
      T fn, ft;
      const double q_c = 0.5 * st.chord;  // ½ c (ρ below)
      if (c.airfoil == AirfoilModel::kLinear && c.small_angle) {
        // Valid for either sign of U_T (reverse flow), C¹ (aero/section.hpp).
        const double eps = section::kReverseFlowBand * c.speed.omega * radius;
        const T ut_abs = section::SmoothAbs(ut, eps);
        const T ut_sgn = section::SmoothSign(ut, eps);
        fn = rho * q_c * c.lift_slope * (theta * ut * ut_abs - up * ut_abs) * f_tip;
        ft = rho * q_c * c.lift_slope * (theta * up * ut_abs - up * up * ut_sgn) * f_tip +
             rho * q_c * c.drag0 * ut * ut_abs;
      } else {
        const T u2 = ut * ut + up * up;
        const T u = sqrt(u2);
        const T alpha = theta - atan2(up, ut);
        T cl, cd;
        if (c.airfoil == AirfoilModel::kLinear) {
          // α reduced to the attached-flow angle from the leading edge,
          // π-periodic and C¹ (aero/section.hpp): = α for |α| ≤ 45°.
          T s_a, q_a;
          section::LinearAirfoilAngles(alpha, &s_a, &q_a);
          cl = c.lift_slope * s_a;
          cd = c.drag0 + c.drag1 * s_a + c.drag2 * q_a;
        } else {
          // The table spans ±180° and is periodic (airfoil.hpp): continuous
          // where atan2 wraps at U_T < 0.
          c.table->Eval(st.polar, st.blend, alpha, &cl, &cd);
        }
        const T lift = rho * q_c * u2 * cl * f_tip;
        const T drag = rho * q_c * u2 * cd;
        fn = (lift * ut - drag * up) / u;
        ft = (lift * up + drag * ut) / u;
      }
      const Vector3<T> df = fn * n - ft * t;
      f_blade += st.weight * df;
      m_blade += st.weight * Cross(rho_vec, df);
      m_hinge += (st.weight * s) * fn;
    }
    f_aero += f_blade;
    m_aero += m_blade;

    if (mb > 0.0 || ib > 0.0 || sb_m > 0.0) {
      // The blade's whole inertial load and weight (header comment): with
      // a = A0 + s A1 along the blade, ∫ m a ds = M A0 + S_β A1 and
      // ∫ m s a ds = S_β A0 + I_β A1; F = −∫ m a ds, M = −∫ m ρ × a ds.
      const Vector3<T> wxn = Cross(w_h, n);
      const T r1m = e_r * mb + sb_m * cb, r1s = e_r * sb_m + ib * cb;  // ∫ m (eR + s cos β) (s)
      const Vector3<T> p0m = mb * hinge + sb_m * eb;  // ∫ m ρ ds
      const Vector3<T> p0s = sb_m * hinge + ib * eb;  // ∫ m s ρ ds
      // Relative motion: centrifugal, flap Coriolis, flap acceleration, spin-up.
      Vector3<T> a1 = (-om2 * r1m) * er + (-2.0 * omega * bdot * sb_m * sb) * t -
                      (bdot * bdot * sb_m) * eb + (bddot * sb_m) * n + (omega_dot * r1m) * t;
      Vector3<T> a2 = (-om2 * r1s) * er + (-2.0 * omega * bdot * ib * sb) * t -
                      (bdot * bdot * ib) * eb + (bddot * ib) * n + (omega_dot * r1s) * t;
      // Coriolis of the body rate with the spin and flap rates, and the
      // rigid-body terms of the hub's rotation and translation (and gravity).
      a1 += 2.0 * Cross(w_h, Vector3<T>((omega * r1m) * t)) + (2.0 * bdot * sb_m) * wxn +
            Cross(wdot_h, p0m) + Cross(w_h, Vector3<T>(Cross(w_h, p0m))) + mb * acc_hub;
      a2 += 2.0 * Cross(w_h, Vector3<T>((omega * r1s) * t)) + (2.0 * bdot * ib) * wxn +
            Cross(wdot_h, p0s) + Cross(w_h, Vector3<T>(Cross(w_h, p0s))) + sb_m * acc_hub;
      f_flap -= a1;
      m_flap -= Cross(hinge, a1) + Cross(eb, a2);
    }
    if (hinged && flap_rows) {
      const Vector3<T> p0 = sb_m * hinge + ib * eb;
      const Vector3<T> p1 = (omega * (e_r * sb_m + ib * cb)) * t + (bdot * ib) * n;
      const T body = (2.0 * Cross(w_h, p1) + Cross(wdot_h, p0) +
                      Cross(w_h, Vector3<T>(Cross(w_h, p0))) + sb_m * acc_hub)
                         .dot(n);
      flap_rows[k] = bddot + (om2 * sb * (e_r * sb_m + ib * cb) + body +
                              c.flap_stiffness * (beta - c.precone) + c.flap_damping * bdot -
                              m_hinge) /
                                 ib;
    }
  }
  out.thrust = f_aero[2];
  out.torque = -m_aero[2];
  Vector3<T> f_h = f_aero + f_flap;
  Vector3<T> m_h = m_aero + m_flap;
  // The blades' own inertia is in m_flap, blade by blade (their spin-up,
  // gyroscopic and 2/rev moments included); the rest of the spinning parts —
  // hub and geared drive, I_hub + s J r — act as a whole: the drive reaction
  // −I_spin Ω̇ ẑ_H and the gyroscopic −ω_H × I_spin Ω ẑ_H. The z_H component
  // −Q_A + m_flap,z − I_spin Ω̇ is what the drive's stator and mounts pass on.
  const T spin_inertia = SpinMomentum(in, hub_inertia_);
  m_h[2] -= spin_inertia * omega_dot;
  const Vector3<T> h(T(0), T(0), spin_inertia * omega);
  m_h -= Cross(w_h, h);
  // The drive's load: the torque the shaft delivers to the blades, Q_A −
  // m_flap,z, less the part I_blades Ω̇ that the speed equation's inertia
  // (rotor_inertia, blades included) already carries — what is left is the
  // flap Coriolis torque (the blades' polar inertia changing with β) and the
  // body-rate couplings: it loads the drive, not the airframe directly.
  out.load_torque = out.torque - m_flap[2] - (c.rotor_inertia - hub_inertia_) * omega_dot;
  out.force_b = g * f_h;
  out.moment_b = det_g_ * (g * m_h) + Cross(pos, out.force_b);

  const T area_ref = rho * (M_PI * radius * radius) * tip_speed * tip_speed;
  out.ct = out.thrust / area_ref;
  out.mu = sqrt((v_h[0] * v_h[0] + v_h[1] * v_h[1]) / (tip_speed * tip_speed) + 1e-24);
  out.lambda = flow.lambda_c + (v_own[0] + v_int) / tip_speed;
  out.c_roll = m_aero[0] / (area_ref * radius);
  out.c_pitch = m_aero[1] / (area_ref * radius);
  out.v_int = v_int;
  // The inflow rows. The induced-power factor κ scales the induced velocity
  // that momentum theory gives (Leishman §3.3: P_i = κ T v_ideal): the rows of
  // either model hold for v/κ, and the blades see v. In hover
  // λ_i = κ √(C_T/2), so the induced power is κ times the ideal.
  const double inv_kappa = 1.0 / c.induced_power_factor;
  if (pitt_peters) {
    const T v_dot[3] = {in.xdot(lambda_) * inv_kappa, in.xdot(lambda_ + 1) * inv_kappa,
                        in.xdot(lambda_ + 2) * inv_kappa};
    const T v_mom[3] = {v_own[0] * inv_kappa, v_own[1] * inv_kappa, v_own[2] * inv_kappa};
    inflow::PittPetersResidual(flow, v_mom, v_dot, T(v_int * inv_kappa), omega, radius, out.ct,
                               out.c_roll, out.c_pitch, out.inflow);
  } else {
    // Glauert momentum row; the 1e-12 under V_T keeps the square root
    // differentiable at μ = λ = 0 (as DiskRotor).
    out.inflow[0] = inflow::UniformResidual(flow, T(in.x(lambda_) * inv_kappa),
                                            T(v_int * inv_kappa / tip_speed), out.ct);
    out.inflow[1] = num_inflow_ > 1 ? in.x(lambda_ + 1) / tip_speed - in.x(lambda_) : T(0);
    out.inflow[2] = T(0);
  }
  out.omega = omega;
  out.rho = rho;
  return out;
}

template <typename T>
void BladeElementRotor::Residual(const EvalContext& ctx, const LocalView<T>& in, T* r) const {
  const bool hinged = config_.flap == FlapModel::kHinged;
  // Flap rows go to the β_dot rows directly (r is ns long); the loads after.
  T* flap = hinged ? r + beta_ : nullptr;
  const Loads<T> l = CalcLoads(ctx, in, flap);
  if (hinged) {
    // CalcLoads wrote Nb flap rows contiguously at r[beta_ ...]: spread them to
    // the β_dot rows (from the last blade down, so nothing is overwritten).
    const int nb = config_.num_blades;
    for (int k = nb - 1; k >= 0; --k) r[beta_ + 2 * k + 1] = r[beta_ + k];
    for (int k = 0; k < nb; ++k)
      r[beta_ + 2 * k] = in.xdot(beta_ + 2 * k) - in.x(beta_ + 2 * k + 1);
  }
  r[psi_] = in.xdot(psi_) - l.omega;
  for (int k = 0; k < num_inflow_; ++k) r[lambda_ + k] = l.inflow[k];
  SpeedLoopRow(in, r);
  r[thrust_] = in.x(thrust_) - l.thrust;
  r[torque_] = in.x(torque_) - l.torque;
  r[load_torque_] = in.x(load_torque_) - l.load_torque;
  for (int i = 0; i < 3; ++i) {
    r[force_ + i] = in.x(force_ + i) - l.force_b[i];
    r[moment_ + i] = in.x(moment_ + i) - l.moment_b[i];
  }
}

template <typename T>
void BladeElementRotor::Outputs(const EvalContext& ctx, const LocalView<T>& in, T* y) const {
  using std::cos;
  using std::sin;
  const BladeElementRotorConfig& c = config_;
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
  y[6] = c.inflow.model == InflowModel::kPittPeters ? in.x(lambda_) / tip : in.x(lambda_);
  T b0(0), b1c(0), b1s(0);
  const int nb = c.num_blades;
  for (int k = 0; k < nb; ++k) {
    const T beta = c.flap == FlapModel::kHinged ? in.x(beta_ + 2 * k) : T(c.precone);
    const T psi_k = in.x(psi_) + (2.0 * M_PI * k) / nb;
    b0 += beta / double(nb);
    b1c += (2.0 / nb) * beta * cos(psi_k);
    b1s += (2.0 / nb) * beta * sin(psi_k);
  }
  y[7] = b0;
  y[8] = b1c;
  y[9] = b1s;
}

}  // namespace colibri
