#include "colibri/components/disk_rotor.hpp"

#include <cmath>

#include "colibri/core/environment.hpp"
#include "colibri/core/errors.hpp"

namespace colibri {

void GaussLegendre(int n, double a, double b, Eigen::VectorXd* nodes, Eigen::VectorXd* weights) {
  nodes->resize(n);
  weights->resize(n);
  for (int i = 0; i < n; ++i) {
    // Newton iteration on P_n from the Chebyshev-like first guess.
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double pk = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = pk;
      }
      if (n == 1) p0 = 1.0, p1 = x;
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    (*nodes)[i] = 0.5 * (a + b) + 0.5 * (b - a) * x;
    (*weights)[i] = (b - a) / ((1.0 - x * x) * dp * dp);
  }
}

namespace {
void Require(bool ok, const std::string& rotor, const std::string& what) {
  if (!ok) throw ConfigError(rotor + ": " + what);
}
}  // namespace

DiskRotor::DiskRotor(DiskRotorConfig config) : Rotor(config.name), config_(std::move(config)) {
  DiskRotorConfig& c = config_;
  const std::string& n = name();
  SetUpRotor(c);
  Require(c.chord > 0.0 && c.chord < c.radius, n, "chord must be > 0 and smaller than the radius");
  Require(c.num_blades >= 1, n, "num_blades must be >= 1");
  Require(c.root_cutout >= 0.0 && c.root_cutout < 1.0, n, "root_cutout must be in [0, 1)");
  Require(c.lift_slope > 0.0, n, "lift_slope must be > 0 /rad");
  Require(c.drag0 >= 0.0 && c.drag2 >= 0.0, n, "drag coefficients must be >= 0");
  Require(c.azimuth_points >= 4 && c.azimuth_points <= 720, n,
          "azimuth_points must be in [4, 720]");
  if (c.flap == FlapModel::kHinged) {
    Require(c.flap_inertia > 0.0, n, "a hinged rotor needs flap_inertia > 0 kg m^2");
    Require(c.flap_stiffness >= 0.0, n, "flap_stiffness must be >= 0 N m/rad");
    Require(c.rotor_inertia >= c.num_blades * c.flap_inertia * (1.0 - 1e-12), n,
            "rotor_inertia (" + std::to_string(c.rotor_inertia) +
                " kg m^2, everything spinning with the rotor) must include the blades' polar "
                "inertia num_blades x flap_inertia = " +
                std::to_string(c.num_blades * c.flap_inertia) + " kg m^2");
  }
  sigma_ = c.num_blades * c.chord / (M_PI * c.radius);
  GaussLegendre(c.radial_points, c.root_cutout, 1.0, &r_nodes_, &r_weights_);
  cos_psi_.resize(c.azimuth_points);
  sin_psi_.resize(c.azimuth_points);
  for (int k = 0; k < c.azimuth_points; ++k) {
    const double psi = 2.0 * M_PI * k / c.azimuth_points;
    cos_psi_[k] = std::cos(psi);
    sin_psi_[k] = std::sin(psi);
  }
  const double tip = c.speed.omega * c.radius;
  force_ref_ = 1.225 * M_PI * c.radius * c.radius * tip * tip * 0.01;

  auto alg = [&](const std::string& s, const std::string& unit, double init, double scale,
                 double rscale, const std::string& d) {
    StateSpec spec;
    spec.name = n + "." + s;
    spec.unit = unit;
    spec.kind = StateKind::kAlgebraic;
    spec.initial = init;
    spec.scale = scale;
    spec.residual_scale = rscale;
    spec.description = d;
    return DeclareState(spec);
  };
  inflow::Validate(n, c.inflow);
  const std::vector<StateSpec> inflow_states = inflow::StateSpecs(n, c.inflow, tip);
  num_inflow_ = static_cast<int>(inflow_states.size());
  for (const StateSpec& s : inflow_states) DeclareState(s);
  if (c.flap == FlapModel::kHinged) {
    beta_ = alg("beta0", "rad", 0.05, 0.05, 0.01, "coning");
    alg("beta1c", "rad", 0.0, 0.05, 0.01, "longitudinal flapping (cos psi)");
    alg("beta1s", "rad", 0.0, 0.05, 0.01, "lateral flapping (sin psi)");
  }
  thrust_ = alg("thrust", "N", force_ref_, force_ref_, force_ref_, "thrust along the shaft");
  torque_ = alg("torque", "N m", 0.1 * force_ref_ * c.radius, 0.1 * force_ref_ * c.radius,
                0.1 * force_ref_ * c.radius, "aerodynamic torque required, Q_A");
  const Eigen::Vector3d f0 = g_ * Eigen::Vector3d(0, 0, force_ref_);
  const Eigen::Vector3d m0 = c.position.cross(f0);
  const char* axes[3] = {"x", "y", "z"};
  force_ = num_states();
  for (int i = 0; i < 3; ++i)
    alg(std::string("F") + axes[i], "N", f0[i], force_ref_, force_ref_, "hub force, body axes");
  moment_ = num_states();
  const double mref = force_ref_ * std::max(c.radius, c.position.norm());
  for (int i = 0; i < 3; ++i)
    alg(std::string("M") + axes[i], "N m", m0[i], mref, mref,
        "moment about the CG, body axes (includes drive reaction and gyroscopic moment)");

  DeclareSpeedState(c);
  DeclareRotorInputs(c, c.flap == FlapModel::kHinged && c.body_accelerations);
  DeclareRotorOutputs("");
  DeclareRotorFacts(c, sigma_, c.rotor_inertia);
}

COLIBRI_DEFINE_AUTODIFF_BLOCK(DiskRotor)

}  // namespace colibri
