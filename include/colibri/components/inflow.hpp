#pragma once
/// @file
/// Rotor inflow models (SPEC §5.4, §5.5), independent of the rotor model: any
/// rotor block whose aerodynamics give C_T and the aerodynamic roll and pitch
/// moment coefficients in its hub frame H (rotor_common.hpp) can use them. All
/// functions are templates on the scalar (double and colibri::Jet).
///
/// Notation. ΩR tip speed; in the hub frame H (z_H = thrust axis) the hub moves
/// relative to the air with velocity v_H, and
///     μ_x = v_H,x/(ΩR), μ_y = v_H,y/(ΩR), μ = √(μ_x² + μ_y²),  λ_c = v_H,z/(ΩR)
/// (λ_c > 0 in climb). Induced velocities are positive down through the disk
/// (along −z_H). C_T = T/(ρπR²(ΩR)²); the aerodynamic hub moments M_x,H, M_y,H
/// give C_L = M_x,H/(ρπR²(ΩR)²R), C_M = M_y,H/(ρπR²(ΩR)²R).
///
/// **Uniform momentum inflow** (`InflowModel::kUniform`): one algebraic state,
/// the ratio λ_i = v_i/(ΩR) of the rotor that owns it, with the Glauert row
///     2 λ_i V_T − C_T = 0,   V_T = √(μ² + λ²),  λ = λ_c + λ_i + λ_int
/// (λ_int: coaxial interference, below). It stays regular at zero thrust in
/// hover because C_T comes from blade elements in the same λ (∂C_T/∂λ_i ≠ 0).
///
/// **Pitt–Peters dynamic inflow** (`InflowModel::kPittPeters`; Pitt & Peters,
/// Vertica 5, 1981; Peters & HaQuang, J. AHS 33(4), 1988, the form with the
/// mass-flow matrix [V]; Chen, NASA TM-102219, 1990, eq. for [L] with tan(χ/2)).
/// Three **dimensional** differential states, in m/s, in hub axes:
///     `<rotor>.v0`, `<rotor>.v1c`, `<rotor>.v1s`,
///     v(r, ψ) = v0 + r (v1c cos ψ + v1s sin ψ),   r = radius/R, ψ as in H.
/// In nondimensional time ψ = Ωt the model reads M λ' + L⁻¹ λ = C with
/// λ = v/(ΩR). With Ω a state that form is wrong (it drops Ω̇); the apparent
/// mass is a physical force ρ·(volume)·dv/dt, so the dimensional form is
///     M (R/(ΩR)²) dv/dt + L⁻¹ (v/(ΩR)) = C,                            (PP)
/// which reduces to the classical one for constant Ω and carries no Ω̇ term.
/// Apparent mass M = diag(8/(3π), 16/(45π), 16/(45π)) (Pitt & Peters 1981;
/// data/trv80.md quotes the same values).
///
/// *Forcing.* C = (C_T, C_1c, C_1s): C_1s = C_L (more lift at ψ = 90° rolls about
/// +x_H) and C_1c = −C_M (more lift at ψ = 0 pitches about −y_H); C_1c and C_1s
/// are the first moments r cos ψ, r sin ψ of the disk loading, positive where
/// the loading is higher, so that hover momentum theory gives λ1c = 2C_1c/V.
/// (Peters' own C_L, C_M carry the opposite-sign relation to λs, λc, which is
/// why his M and L have negative harmonic entries; the model is the same.)
///
/// *Gain matrix, in hub wind axes.* With the wake skew angle χ (from the wake
/// axis: tan χ = μ/|λ|), X = tan(χ/2) = μ/(V_T + |λ|), k = 15π/64, and the
/// harmonics in wind axes (x_W along the in-plane wind, i.e. opposite to the
/// hub's in-plane motion), in the sign convention above
///     L = L̃ [V]⁻¹,  [V] = diag(V_T, V, V),
///     L̃ = | 1/2    −kX         0       |     rows/columns (0, 1c, 1s)
///         | kX     2(1 − X²)   0       |
///         | 0      0           2(1 + X²) |
/// i.e. Peters' matrix [[1/2, 0, kX], [0, −2(1+X²), 0], [kX, 0, −2(1−X²)]]
/// (4/(1+cos χ) = 2(1+X²), 4 cos χ/(1+cos χ) = 2(1−X²)) in the convention of C
/// above. The λ0 column uses V_T = √(μ² + λ²), so steady hover gives
/// C_T = 2λ0² (λ_c = 0); the harmonics use V = (μ² + λ(λ + λ0))/V_T, the
/// derivative ∂(λ0 V_T)/∂λ0 (Peters & HaQuang). L̃ is invertible for every χ:
/// det of its (0,1c) block = 1 − X² + k²X² ≥ k² > 0.
///
/// *Rotation to hub axes.* Because M is isotropic in the harmonics, the states
/// can be kept in hub axes and the wind-axis law rotated: with the skew vector
/// w = X ê_W = −(μ_x, μ_y)/(V_T + |λ|) (|w| = X), h = (λ1c, λ1s), D = 1 − (1−k²)|w|²,
/// b = 2(1 + |w|²),
///     (L⁻¹λ)_0 = (V_T/D) (2(1 − |w|²) λ0 + k w·h),
///     (L⁻¹λ)_h = (V/b) h + V(4 − 2k²)/(2Db) w (w·h) − (V k/D) λ0 w.
/// This is the wind-axis law exactly (sideslip rotates the harmonics), but smooth
/// through hover, where the wind direction is undefined and wind-axis states
/// would jump; it uses no angle, only μ_x, μ_y, λ. In steady flight with
/// C_1c = C_1s = 0 it gives λ_h = 2k λ0 w: λ1c = (15π/32) tan(χ/2) λ0 along the
/// wind (Coleman's longitudinal gradient), zero across it.
///
/// *Regularity and validity.* V_T and |λ| are computed with a 1e-6 floor
/// (√(x² + 1e-12)), which changes λ by < 1e-9 relative at any working point.
/// The λ0 row is regular wherever the Glauert row is (hover, climb, forward
/// flight, windmill-brake descent). V drops below V_T in descent and changes
/// sign inside the vortex-ring state (λ between −λ0 and 0), where momentum
/// theory does not hold; the harmonic rows use V_h = V for V ≥ V_T/4 and the C¹
/// positive continuation V_T/4 · exp(4V/V_T − 1) below, so that they stay
/// stable. Results in the vortex-ring state (roughly 0.5 v_h < descent rate
/// < 2 v_h) are not valid with either model. For λ < 0 (windmill brake, wake
/// above the disk) χ is measured from the wake axis on that side; the sign of
/// the harmonics there is not validated.
///
/// *cw rotors.* Everything is written in H. For a `cw` rotor H is the mirror
/// image of the `ccw` hub frame (y_H = −y_L), so the harmonic states mirror with
/// it like θ1s and β1s: v1c keeps its physical meaning (fore/aft gradient of a
/// level rotor), and a positive v1s means more inflow on the side y_H, which is
/// the left (−y_L) side of a level cw rotor and the right side of a ccw one. Two
/// mirror-image rotors in mirror-image flight have identical states.
///
/// **Coaxial interference** (SPEC §5.5). A rotor of a coaxial pair adds to its
/// own induced velocity the uniform interference velocity
///     v_int = δ f v0_partner,   λ_int = v_int/(ΩR),
/// where v0_partner is the partner's *own* uniform induced velocity — the state
/// `<partner>.v0` (m/s), which every rotor of a pair owns (with uniform inflow
/// an algebraic `v0 = λ_i ΩR`). v_int adds to the blade-element inflow over
/// the whole disk and to the mass flow through it (λ above): the rotor works in
/// the partner's induced flow as in an axial climb at v_int.
///   - On the *lower* rotor, δ_lu = 1 at any spacing: by continuity the upper
///     rotor's wake carries the flux πR² v0_u through the lower disk, whatever its
///     contraction (v_w = v0_u A/A_w on the contracted area A_w), and v_int is its
///     disk average.
///   - On the *upper* rotor, δ_ul(s) is the flux average over the upper disk of
///     the axial velocity that the lower rotor's actuator disk (a semi-infinite
///     vortex cylinder of strength 2 v0_l, linearized momentum theory) induces a
///     distance s = spacing/R upstream:
///         δ_ul(s) = (2/π) ∫_s^∞ [(2/k − k) K(k) − (2/k) E(k)] dh,  k² = 4/(4 + h²)
///     (flux 2πψ of a vortex ring through a coaxial circle of its own radius;
///     Lamb, Hydrodynamics, §161). δ_ul(0) = 1 (coplanar), δ_ul → 0 far apart.
///   - f = the overlap fraction of the partner's wake in forward flight: the
///     wake, skewed by χ, is displaced by d₀ = s tan χ = s μ/|λ| at the other
///     disk; f = (2/π)(acos(d/2) − (d/2)√(1 − d²/4)) for d < 2 (two unit circles
///     d apart), 0 beyond. f = 1 in hover and axial flight. Two sharp circles
///     overlap with a kink at d₀ = 0 (f = 1 − (2/π)|d₀|), which a linear model
///     about hover cannot carry (an edgewise speed of either sign lowers f:
///     a yaw rate then shifts the pair's torque balance in proportion to |r|).
///     A real wake's edge is not sharp (tip-vortex cores and mixing of a few
///     per cent of R), so the displacement is taken smooth on that scale,
///     d = d₀²/√(d₀² + ε²), ε = 0.02 (2 % of R): d = d₀ (1 − O(ε²/d₀²)) beyond
///     a few ε (0.2 % at d₀ = 0.32, μ = 0.1 on the TRV-80), d ≈ d₀²/ε below.
/// Checks (tests/validation/coaxial_test.cpp): coplanar (s = 0, δ = 1 both ways)
/// the pair is one disk carrying 2T, κ_int = √2; far apart (δ_ul = 0, δ_lu = 1)
/// at equal thrust, C_T = 2x(x + u) on the lower rotor gives x = 0.618 u and the
/// induced power factor of the pair κ_int = (1 + 1.618)/2 = 1.309, against
/// 1.2808 of Leishman's momentum analysis with the lower rotor in the fully
/// contracted wake (Principles of Helicopter Aerodynamics, 2nd ed., §2.14; the
/// 2 % difference is that model's concentrated inner-wake energy flux, which
/// the uniform v_int here spreads over the disk). The coefficients may also be
/// given explicitly.

#include <cmath>
#include <string>
#include <vector>

#include "colibri/core/block.hpp"
#include "colibri/core/types.hpp"

namespace colibri {

enum class InflowModel { kUniform, kPittPeters };

/// A rotor's coaxial partner (empty `partner`: not part of a pair).
struct CoaxialConfig {
  std::string partner;        ///< name of the partner rotor block
  bool upper = false;         ///< this rotor is the upper one of the pair
  double spacing = 0.0;       ///< hub spacing / R (used when coefficient < 0)
  double coefficient = -1.0;  ///< δ explicitly (≥ 0); < 0: from the spacing
  /// The partner's state holding its own uniform induced velocity [m/s].
  std::string partner_state() const { return partner + ".v0"; }
};

struct InflowConfig {
  InflowModel model = InflowModel::kUniform;
  CoaxialConfig coaxial;
  bool is_coaxial() const { return !coaxial.partner.empty(); }
};

namespace inflow {

constexpr double kPi = 3.14159265358979323846;
constexpr double kApparentMass0 = 8.0 / (3.0 * kPi);    ///< M_00 (Pitt & Peters 1981)
constexpr double kApparentMass1 = 16.0 / (45.0 * kPi);  ///< M_11 = M_22
constexpr double kSkewGain = 15.0 * kPi / 64.0;         ///< k in L̃ (Coleman gradient / 2)
constexpr double kFloor2 = 1e-12;                       ///< floor under V_T², λ²

/// Hub-frame motion of the disk relative to the air, nondimensional on ΩR.
template <typename T>
struct DiskFlow {
  T mu_x, mu_y, lambda_c;
};

/// Mass-flow quantities for an own uniform inflow λ0 and an interference λ_int.
template <typename T>
struct MassFlow {
  T lambda;      ///< total through-flow λ_c + λ0 + λ_int
  T v_t;         ///< V_T = √(μ² + λ²)
  T v;           ///< V = (μ² + λ(λ + λ0))/V_T
  T v_h;         ///< V floored for the harmonic rows (file comment)
  T skew_x, skew_y;  ///< w = −(μ_x, μ_y)/(V_T + |λ|), |w| = tan(χ/2)
};

template <typename T>
MassFlow<T> ComputeMassFlow(const DiskFlow<T>& f, const T& lambda0, const T& lambda_int) {
  using std::exp;
  using std::sqrt;
  MassFlow<T> m;
  const T mu2 = f.mu_x * f.mu_x + f.mu_y * f.mu_y;
  m.lambda = f.lambda_c + lambda0 + lambda_int;
  m.v_t = sqrt(mu2 + m.lambda * m.lambda + kFloor2);
  m.v = (mu2 + m.lambda * (m.lambda + lambda0)) / m.v_t;
  const T v_min = 0.25 * m.v_t;
  m.v_h = ValueOf(m.v) >= ValueOf(v_min) ? m.v : v_min * exp(m.v / v_min - 1.0);
  const T abs_lambda = sqrt(m.lambda * m.lambda + kFloor2);
  m.skew_x = -f.mu_x / (m.v_t + abs_lambda);
  m.skew_y = -f.mu_y / (m.v_t + abs_lambda);
  return m;
}

/// Uniform momentum row 2 λ0 V_T − C_T (algebraic; see file comment).
template <typename T>
T UniformResidual(const DiskFlow<T>& f, const T& lambda0, const T& lambda_int, const T& ct) {
  const MassFlow<T> m = ComputeMassFlow(f, lambda0, lambda_int);
  return 2.0 * lambda0 * m.v_t - ct;
}

/// L⁻¹ λ in hub axes (order 0, 1c, 1s) for nondimensional own harmonics lam.
template <typename T>
void PittPetersInverseGain(const MassFlow<T>& m, const T lam[3], T out[3]) {
  const double k = kSkewGain;
  const T w2 = m.skew_x * m.skew_x + m.skew_y * m.skew_y;
  const T d = 1.0 - (1.0 - k * k) * w2;
  const T b = 2.0 * (1.0 + w2);
  const T wh = m.skew_x * lam[1] + m.skew_y * lam[2];
  out[0] = (m.v_t / d) * (2.0 * (1.0 - w2) * lam[0] + k * wh);
  const T aniso = m.v_h * (4.0 - 2.0 * k * k) / (2.0 * d * b) * wh;
  const T coupling = (m.v_h * k / d) * lam[0];
  out[1] = (m.v_h / b) * lam[1] + aniso * m.skew_x - coupling * m.skew_x;
  out[2] = (m.v_h / b) * lam[2] + aniso * m.skew_y - coupling * m.skew_y;
}

/// Pitt–Peters rows (PP), nondimensional (scale ~ C_T):
///     r = M (R/(ΩR)²) v̇ + L⁻¹ v/(ΩR) − C,
/// v, v̇ the own states [m/s], [m/s²] (order v0, v1c, v1s), v_int the coaxial
/// interference [m/s], c_l, c_m the hub-frame aerodynamic roll/pitch moment
/// coefficients (C_1s = C_L, C_1c = −C_M).
template <typename T>
void PittPetersResidual(const DiskFlow<T>& f, const T v[3], const T v_dot[3], const T& v_int,
                        const T& omega, double radius, const T& ct, const T& c_l, const T& c_m,
                        T r[3]) {
  const T tip = omega * radius;
  const T lam[3] = {v[0] / tip, v[1] / tip, v[2] / tip};
  const MassFlow<T> m = ComputeMassFlow(f, lam[0], v_int / tip);
  T gain[3];
  PittPetersInverseGain(m, lam, gain);
  const T tau = radius / (tip * tip);
  r[0] = kApparentMass0 * tau * v_dot[0] + gain[0] - ct;
  r[1] = kApparentMass1 * tau * v_dot[1] + gain[1] + c_m;
  r[2] = kApparentMass1 * tau * v_dot[2] + gain[2] - c_l;
}

/// Induced velocity [m/s] at radius r/R and azimuth (cos ψ, sin ψ).
template <typename T>
T InducedVelocity(const T v[3], double r, double cos_psi, double sin_psi) {
  return v[0] + r * (v[1] * cos_psi + v[2] * sin_psi);
}

/// δ_ul(s): flux average over a disk of radius R a distance s R upstream of an
/// actuator disk of its radius, of the axial induced velocity, per unit disk
/// induced velocity (file comment). δ_ul(0) = 1.
double UpstreamFluxFraction(double spacing);

/// The default coefficient δ of a rotor of a pair: 1 on the lower rotor, the
/// upstream flux fraction on the upper one; an explicit coefficient wins.
double CoaxialCoefficient(const CoaxialConfig& c);

/// Forward-flight overlap fraction f of the partner's wake (file comment):
/// d₀ = s μ/|λ| with this rotor's μ and λ = λ_c + its own λ0 (the rotors pass
/// that; the interference is left out to avoid a circular definition), made
/// smooth at hover on the wake edge's scale, d = d₀²/√(d₀² + ε²), ε = 0.02:
/// f = 1 − (2/π) d₀²/ε + ... near hover, C∞ in μ_x, μ_y (no floor needed).
constexpr double kWakeEdge = 0.02;
template <typename T>
T WakeOverlap(double spacing, const DiskFlow<T>& f, const T& lambda) {
  using std::acos;
  using std::sqrt;
  if (spacing <= 0.0) return T(1.0);
  const T d0_sq =
      (spacing * spacing) * (f.mu_x * f.mu_x + f.mu_y * f.mu_y) / (lambda * lambda + kFloor2);
  const T d = d0_sq / sqrt(d0_sq + kWakeEdge * kWakeEdge);
  if (!(ValueOf(d) < 2.0)) return T(0.0);
  const T h = 0.5 * d;
  return (2.0 / kPi) * (acos(h) - h * sqrt(1.0 - h * h));
}

/// The inflow states a rotor declares, in order (scales for a tip speed ΩR):
/// uniform: `lambda_i` (algebraic) and, in a coaxial pair, `v0` (algebraic,
/// v0 − λ_i ΩR = 0); Pitt–Peters: `v0`, `v1c`, `v1s` (differential, m/s).
std::vector<StateSpec> StateSpecs(const std::string& rotor, const InflowConfig& c,
                                  double tip_speed);

/// Validates an inflow configuration; throws ConfigError naming `rotor`.
void Validate(const std::string& rotor, const InflowConfig& c);

}  // namespace inflow
}  // namespace colibri
