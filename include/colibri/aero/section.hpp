#pragma once
/// @file
/// Section-aerodynamics helpers shared by the rotor models (DiskRotor,
/// BladeElementRotor) for flow that may reach the blade from its trailing
/// edge (reverse flow, U_T < 0, on the retreating side at μ > r).
///
/// **Smooth sign and magnitude.** The small-angle section loads of a thin
/// section valid for either sign of U_T are (Johnson, *Helicopter Theory*,
/// 1980, ch. 5, the reverse-flow region)
///
///     dF_n = ½ρca (θ U_T|U_T| − U_P|U_T|),
///     dF_t = ½ρca (θ U_P|U_T| − U_P² sgn U_T) + ½ρc δ0 U_T|U_T|,
///
/// lift normal to W and drag along W; for U_T > 0 they are the classical
/// forms. |·| and sgn have a kink and a jump at U_T = 0, which would give the
/// Newton and IDA Jacobians a discontinuity. `SmoothSign` replaces sgn x inside
/// a band |x| < ε by the cubic (3t − t³)/2, t = x/ε (value ±1 and slope 0 at
/// t = ±1), and `SmoothAbs` is x · SmoothSign(x): both are C¹, exact outside
/// the band (so forward-flow results are unchanged to the last bit), and their
/// slopes are bounded (|d sgn/dx| ≤ 3/(2ε), |d|x|/dx| ≤ 1). The rotors use
/// ε = `kReverseFlowBand` Ω_nom R, 0.2 m/s at ΩR = 200 m/s: the loads inside
/// the band are O(ε U_P) per unit span, far below anything resolved by the
/// radial quadrature.
///
/// **Linear airfoil at any angle.** A thin symmetric section has the same
/// attached-flow lift whichever edge leads, so the angle that matters is the
/// angle between W and the chord line, α reduced modulo π into [−π/2, π/2]
/// (α_e = α − π round(α/π)). `LinearAirfoilAngles` returns the lift angle s
/// and drag angle² q of the linear airfoil c_l = a s, c_d = δ0 + δ1 s + δ2 q:
/// s = α_e and q = α_e² for |α_e| ≤ π/4 (forward flow unchanged there), and on
/// π/4 < |α_e| ≤ π/2, with h = π/4 and t = (|α_e| − h)/h ∈ (0, 1],
///
///     s = sgn(α_e) h (t³ − 3t² + t + 1),   q = h² (1 + 2t − t²),
///
/// cubic Hermite arcs that match s, q and their slopes at π/4, bring s to 0
/// with slope −2 (and zero curvature) and q to its maximum π²/8 with zero slope
/// at |α_e| = π/2, where the flow is normal to the chord and neither edge
/// leads. s is odd and q even about α_e = π/2, so both are π-periodic and C¹
/// in α: no jump of 2πa when atan2(U_P, U_T) wraps at U_T < 0, |s| ≤ 0.855,
/// q ≤ π²/8. This is not a stall model (a linear airfoil has none; use an
/// airfoil table for post-stall behaviour): it only keeps the loads bounded
/// and smooth beyond 45°.

#include <cmath>

#include "colibri/core/types.hpp"

namespace colibri::section {

/// ε / (Ω_nom R): half-width of the band around U_T = 0 where sgn and |·| are
/// smoothed (see the file comment).
constexpr double kReverseFlowBand = 1e-3;

/// C¹ sign: ±1 for |x| ≥ eps, (3t − t³)/2 with t = x/eps inside.
template <typename T>
T SmoothSign(const T& x, double eps) {
  const double v = ValueOf(x);
  if (v >= eps) return T(1.0);
  if (v <= -eps) return T(-1.0);
  const T t = x / eps;
  return 0.5 * t * (3.0 - t * t);
}

/// C¹ magnitude x · SmoothSign(x): |x| for |x| ≥ eps.
template <typename T>
T SmoothAbs(const T& x, double eps) {
  const double v = ValueOf(x);
  if (v >= eps) return x;
  if (v <= -eps) return -x;
  return x * SmoothSign(x, eps);
}

/// Lift angle s (c_l = a s) and squared drag angle q of a linear airfoil at
/// angle of attack alpha (rad, any value); see the file comment.
template <typename T>
void LinearAirfoilAngles(const T& alpha, T* s, T* q) {
  // Reduce modulo π: the shift is a constant, so derivatives pass through.
  const double turns = std::floor(ValueOf(alpha) / M_PI + 0.5);
  const T a = alpha - M_PI * turns;
  const double h = 0.25 * M_PI;
  const double av = ValueOf(a);
  if (std::abs(av) <= h) {
    *s = a;
    *q = a * a;
    return;
  }
  const double sign = av > 0.0 ? 1.0 : -1.0;
  const T t = (sign * a - h) / h;
  *s = (sign * h) * (((t - 3.0) * t + 1.0) * t + 1.0);
  *q = (h * h) * (1.0 + (2.0 - t) * t);
}

}  // namespace colibri::section
