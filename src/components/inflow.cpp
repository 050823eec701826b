#include "colibri/components/inflow.hpp"

#include <cmath>

#include <Eigen/Core>

#include "colibri/components/rotor_common.hpp"
#include "colibri/core/errors.hpp"

namespace colibri {
namespace inflow {

double UpstreamFluxFraction(double spacing) {
  // δ_ul(s) = (2/π) ∫_s^∞ g(h) dh, g = (2/k − k) K(k) − (2/k) E(k), k² = 4/(4 + h²).
  // Substitution h = s + (t/(1 − t))² removes the logarithmic singularity of K
  // at h = 0 (dh = 2t/(1 − t)³ dt) and maps [s, ∞) onto [0, 1).
  static const int kPoints = 200;
  Eigen::VectorXd t, wt;
  GaussLegendre(kPoints, 0.0, 1.0, &t, &wt);
  double sum = 0.0;
  for (int i = 0; i < kPoints; ++i) {
    const double q = t[i] / (1.0 - t[i]);
    const double h = spacing + q * q;
    const double dh = 2.0 * t[i] / std::pow(1.0 - t[i], 3);
    const double k = 2.0 / std::sqrt(4.0 + h * h);
    const double kc = h / std::sqrt(4.0 + h * h);  // complementary modulus k'
    double g;
    if (k < 0.01) {
      // Far: the bracket cancels to O(k³); series of K and E (Abramowitz &
      // Stegun 17.3.11–12): g = π (k³/16 + 3k⁵/64) + O(k⁷).
      g = kPi * (k * k * k / 16.0 + 3.0 * std::pow(k, 5) / 64.0);
    } else if (kc < 1e-6) {
      // Near the ring (k → 1): K ≈ ln(4/k'), E ≈ 1 + (k'²/2)(ln(4/k') − 1/2).
      const double l = std::log(4.0 / kc);
      g = (2.0 / k - k) * (l + 0.25 * kc * kc * (l - 1.0)) -
          (2.0 / k) * (1.0 + 0.5 * kc * kc * (l - 0.5));
    } else {
      g = (2.0 / k - k) * std::comp_ellint_1(k) - (2.0 / k) * std::comp_ellint_2(k);
    }
    sum += wt[i] * g * dh;
  }
  return 2.0 / kPi * sum;
}

double CoaxialCoefficient(const CoaxialConfig& c) {
  if (c.coefficient >= 0.0) return c.coefficient;
  return c.upper ? UpstreamFluxFraction(c.spacing) : 1.0;
}

std::vector<StateSpec> StateSpecs(const std::string& rotor, const InflowConfig& c,
                                  double tip_speed) {
  std::vector<StateSpec> out;
  auto add = [&](const std::string& s, const std::string& unit, StateKind kind, double init,
                 double scale, double rscale, const std::string& d) {
    StateSpec spec;
    spec.name = rotor + "." + s;
    spec.unit = unit;
    spec.kind = kind;
    spec.initial = init;
    spec.scale = scale;
    spec.residual_scale = rscale;
    spec.description = d;
    out.push_back(spec);
  };
  const double v_ref = 0.05 * tip_speed;
  if (c.model == InflowModel::kUniform) {
    add("lambda_i", "-", StateKind::kAlgebraic, 0.05, 0.05, 0.01,
        "induced inflow ratio v_i / (Omega R)");
    if (c.is_coaxial())
      add("v0", "m/s", StateKind::kAlgebraic, v_ref, v_ref, 0.05,
          "own uniform induced velocity lambda_i Omega R (read by the coaxial partner)");
  } else {
    add("v0", "m/s", StateKind::kDifferential, v_ref, v_ref, 0.01,
        "Pitt-Peters uniform induced velocity (own)");
    add("v1c", "m/s", StateKind::kDifferential, 0.0, v_ref, 0.01,
        "Pitt-Peters induced velocity gradient r cos(psi), hub axes");
    add("v1s", "m/s", StateKind::kDifferential, 0.0, v_ref, 0.01,
        "Pitt-Peters induced velocity gradient r sin(psi), hub axes");
  }
  return out;
}

void Validate(const std::string& rotor, const InflowConfig& c) {
  if (!c.is_coaxial()) return;
  const CoaxialConfig& x = c.coaxial;
  if (x.partner == rotor)
    throw ConfigError(rotor + ": a rotor cannot be its own coaxial partner");
  if (!std::isfinite(x.coefficient) || !std::isfinite(x.spacing))
    throw ConfigError(rotor + ": coaxial spacing and coefficient must be finite");
  if (x.coefficient < 0.0 && !(x.spacing > 0.0))
    throw ConfigError(rotor + ": coaxial partner '" + x.partner +
                      "' needs a spacing > 0 (hub distance / R) or an explicit coefficient");
  if (x.coefficient > 1.0)
    throw ConfigError(rotor + ": coaxial interference coefficient must be in [0, 1]");
}

}  // namespace inflow
}  // namespace colibri
