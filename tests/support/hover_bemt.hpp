#pragma once
// An independent hover model of a rotor for the TRV-80 tests: blade-element
// theory with uniform momentum inflow (optionally the coaxial interference),
// written here from the textbook relations, not from the library's code.
//
// A blade section at r (fraction of R) in hover with uniform inflow V [m/s]
// through the disk: U_T = Omega r R, U_P = V, U^2 = U_T^2 + U_P^2,
// phi = atan(U_P / U_T), alpha = theta0 + theta_tw r - phi, the linear airfoil
// c_l = a alpha, c_d = d0 + d2 alpha^2; L = 1/2 rho U^2 c c_l, D = 1/2 rho U^2
// c c_d; per unit span thrust dT = L cos phi - D sin phi and in-plane force
// dH = L sin phi + D cos phi (Leishman, Principles of Helicopter Aerodynamics,
// 2nd ed., section 3.2; Johnson, Helicopter Theory, section 5.1), integrated
// over the blade from the root cutout x0 to the tip (no tip loss) by Simpson's
// rule on 400 intervals (error ~1e-10 relative for these smooth integrands).
// Blade coning is left out: about an offset hinge it changes U_T, U_P and the
// thrust direction by (1 - cos beta) ~ beta^2 / 2 = 6-8e-5 at the TRV-80's
// 0.6-0.7 deg in hover (1.2e-4 at the stand's 0.9 deg), which bounds how
// closely this model can match the library's blade model (which keeps it). Momentum theory in hover: T = 2 rho A v (v + delta
// v_partner), V = v + delta v_partner (the coaxial model of docs/theory.md
// §7.3 with its coefficients delta passed in).

#include <cmath>

#include <Eigen/Dense>

namespace colibri::testing {

struct HoverBlade {
  int blades = 2;
  double radius = 0.0, chord = 0.0;  // [m]
  double lift_slope = 5.73, drag0 = 0.0, drag2 = 0.0;
  double theta0 = 0.0, twist = 0.0;  // [rad] at the axis, and root to tip (linear)
  double root_cutout = 0.0;          // x0
  double rho = 1.225;
};

struct HoverLoads {
  double thrust = 0.0;  // [N], all blades
  double torque = 0.0;  // [N m], all blades
  double flap_moment = 0.0;  // [N m] one blade's thrust moment about a hinge at e R
};

inline HoverLoads BladeElementHover(const HoverBlade& b, double omega, double inflow,
                                    double hinge_offset = 0.0) {
  constexpr int kN = 400;  // Simpson intervals (even)
  const double x0 = b.root_cutout, h = (1.0 - x0) / kN;
  HoverLoads out;
  for (int i = 0; i <= kN; ++i) {
    const double r = x0 + i * h;
    const double w = (i == 0 || i == kN) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    const double ut = omega * r * b.radius, up = inflow;
    const double u2 = ut * ut + up * up, phi = std::atan2(up, ut);
    const double alpha = b.theta0 + b.twist * r - phi;
    const double q = 0.5 * b.rho * u2 * b.chord;
    const double lift = q * b.lift_slope * alpha;
    const double drag = q * (b.drag0 + b.drag2 * alpha * alpha);
    const double dt = lift * std::cos(phi) - drag * std::sin(phi);
    const double dh = lift * std::sin(phi) + drag * std::cos(phi);
    const double ds = w * h / 3.0 * b.radius;  // Simpson weight times dr R
    out.thrust += b.blades * dt * ds;
    out.torque += b.blades * dh * r * b.radius * ds;
    out.flap_moment += dt * (r - hinge_offset) * b.radius * ds;
  }
  return out;
}

// A coaxial pair in hover carrying `thrust` [N] together with equal torques
// (no net yaw moment): the unknowns Omega_lower, Omega_upper [rad/s] and the
// rotors' own induced velocities v_lower, v_upper [m/s], from
//   T_l + T_u = thrust,   Q_l = Q_u,
//   T_i = 2 rho A v_i (v_i + delta_i v_j)   (momentum, i = l, u),
// with the thrusts and torques of BladeElementHover at V_i = v_i + delta_i v_j.
// Newton's method with a central-difference Jacobian, to 1e-12 relative.
struct CoaxialHover {
  double omega[2] = {0, 0};  // lower, upper
  double v[2] = {0, 0};      // own induced velocity
  double total[2] = {0, 0};  // v_i + delta_i v_j
  HoverLoads loads[2];
  bool converged = false;
};

inline CoaxialHover SolveCoaxialHover(const HoverBlade& b, double thrust, double delta_lower,
                                      double delta_upper, double omega_guess) {
  const double area = 3.14159265358979323846 * b.radius * b.radius;
  const double delta[2] = {delta_lower, delta_upper};
  const auto residual = [&](const Eigen::Vector4d& y, CoaxialHover* s) {
    CoaxialHover c;
    for (int i = 0; i < 2; ++i) {
      c.omega[i] = y[i];
      c.v[i] = y[2 + i];
    }
    for (int i = 0; i < 2; ++i) {
      c.total[i] = c.v[i] + delta[i] * c.v[1 - i];
      c.loads[i] = BladeElementHover(b, c.omega[i], c.total[i]);
    }
    Eigen::Vector4d f;
    f[0] = (c.loads[0].thrust + c.loads[1].thrust - thrust) / thrust;
    f[1] = (c.loads[0].torque - c.loads[1].torque) / c.loads[0].torque;
    for (int i = 0; i < 2; ++i)
      f[2 + i] = (c.loads[i].thrust - 2 * b.rho * area * c.v[i] * c.total[i]) / thrust;
    if (s) *s = c;
    return f;
  };
  // Start: both rotors at the guess, each with momentum theory's share.
  const double v0 = std::sqrt(thrust / 2 / (2 * b.rho * area * 1.8));
  Eigen::Vector4d y(omega_guess, omega_guess, v0, v0);
  CoaxialHover out;
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector4d f = residual(y, &out);
    if (f.cwiseAbs().maxCoeff() < 1e-12) {
      out.converged = true;
      break;
    }
    Eigen::Matrix4d j;
    for (int k = 0; k < 4; ++k) {
      const double hk = 1e-6 * std::abs(y[k]);
      Eigen::Vector4d yp = y, ym = y;
      yp[k] += hk;
      ym[k] -= hk;
      j.col(k) = (residual(yp, nullptr) - residual(ym, nullptr)) / (2 * hk);
    }
    y -= j.partialPivLu().solve(f);
  }
  return out;
}

}  // namespace colibri::testing
