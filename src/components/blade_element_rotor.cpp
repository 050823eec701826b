#include "colibri/components/blade_element_rotor.hpp"

#include <algorithm>
#include <cmath>

#include "colibri/core/environment.hpp"
#include "colibri/core/errors.hpp"

namespace colibri {

namespace {
void Require(bool ok, const std::string& rotor, const std::string& what) {
  if (!ok) throw ConfigError(rotor + ": " + what);
}
}  // namespace

BladeElementRotor::BladeElementRotor(BladeElementRotorConfig config)
    : Rotor(config.name), config_(std::move(config)) {
  BladeElementRotorConfig& c = config_;
  const std::string& n = name();
  SetUpRotor(c);
  Require(c.num_blades >= 1 && c.num_blades <= 64, n, "num_blades must be in [1, 64]");
  Require(c.hinge_offset >= 0.0 && c.hinge_offset < 0.5, n,
          "hinge_offset must be in [0, 0.5) (a fraction of the radius)");
  Require(c.root_cutout >= c.hinge_offset && c.root_cutout < 1.0, n,
          "root_cutout must be in [hinge_offset, 1) (a fraction of the radius)");
  Require(std::isfinite(c.initial_azimuth), n, "initial_azimuth must be finite");
  Require(std::abs(c.precone) < 0.5, n, "precone must be within +-0.5 rad");
  if (c.sections.empty()) {
    Require(c.chord > 0.0 && c.chord < c.radius, n, "chord must be > 0 and smaller than the radius");
    Require(c.tip_chord >= 0.0 && c.tip_chord < c.radius, n,
            "tip_chord must be >= 0 (0: constant chord) and smaller than the radius");
    Require(c.thickness > 0.0 && c.thickness < 1.0, n, "thickness must be in (0, 1) (t/c)");
    Require(c.tip_thickness >= 0.0 && c.tip_thickness < 1.0, n,
            "tip_thickness must be in [0, 1) (0: constant thickness)");
  } else {
    Require(c.sections.size() >= 2, n, "a sectioned blade needs at least two sections");
    for (size_t i = 0; i < c.sections.size(); ++i) {
      const BladeSection& s = c.sections[i];
      const std::string at = "section " + std::to_string(i + 1) + ": ";
      Require(i == 0 || s.r > c.sections[i - 1].r, n, at + "r must increase from section to section");
      Require(s.chord > 0.0 && s.chord < c.radius, n, at + "chord must be > 0 and smaller than the radius");
      Require(s.thickness > 0.0 && s.thickness < 1.0, n, at + "thickness must be in (0, 1) (t/c)");
      Require(std::isfinite(s.twist), n, at + "twist must be finite");
    }
    Require(c.sections.front().r <= c.root_cutout + 1e-12 && c.sections.back().r >= 1.0 - 1e-12, n,
            "the sections must cover [root_cutout, 1] (r is a fraction of the radius)");
  }
  if (c.airfoil == AirfoilModel::kLinear) {
    Require(c.lift_slope > 0.0, n, "lift_slope must be > 0 /rad");
    Require(c.drag0 >= 0.0 && c.drag2 >= 0.0, n, "drag0 and drag2 must be >= 0");
  } else {
    Require(c.table != nullptr, n, "airfoil 'table' needs an airfoil table");
    Require(!c.small_angle, n, "small_angle applies to the linear airfoil only");
  }
  if (c.tip_loss == TipLossModel::kFactor)
    Require(c.tip_loss_factor > c.root_cutout && c.tip_loss_factor < 1.0, n,
            "tip_loss_factor B must be in (root_cutout, 1)");
  Require(c.induced_power_factor >= 1.0 && c.induced_power_factor <= 3.0, n,
          "induced_power_factor must be in [1, 3] (1: ideal momentum inflow)");
  Require(c.blade_mass >= 0.0 && c.flap_inertia >= 0.0 && c.flap_moment >= 0.0, n,
          "blade_mass, flap_inertia and flap_moment must be >= 0");
  Require(c.flap_stiffness >= 0.0 && c.flap_damping >= 0.0, n,
          "flap_stiffness and flap_damping must be >= 0");
  const double len = (1.0 - c.hinge_offset) * c.radius;
  m_blade_ = c.blade_mass;
  i_beta_ = c.flap_inertia > 0.0 ? c.flap_inertia : c.blade_mass * len * len / 3.0;
  s_beta_ = c.flap_moment > 0.0 ? c.flap_moment : c.blade_mass * len / 2.0;
  // The blades' polar inertia at the precone angle, N_b (M (eR)² + 2 eR S_β cos β_p
  // + I_β cos² β_p): rotor_inertia (everything spinning) must include it; the
  // rest is the hub's, whose angular momentum the rotor adds as a whole (the
  // blades' is in their own inertial loads, blade by blade).
  {
    const double blades = c.num_blades * BladePolarInertia(c.precone);
    // 0 (not given): nothing but the blades spins.
    if (c.rotor_inertia == 0.0) c.rotor_inertia = blades;
    Require(c.rotor_inertia >= blades * (1.0 - 1e-9), n,
            "rotor_inertia (" + std::to_string(c.rotor_inertia) +
                " kg m^2, everything spinning with the rotor) must include the blades' polar "
                "inertia, " + std::to_string(blades) + " kg m^2 from blade_mass, flap_moment and "
                "flap_inertia");
    hub_inertia_ = std::max(0.0, c.rotor_inertia - blades);
  }
  if (c.flap == FlapModel::kHinged) {
    Require(i_beta_ > 0.0, n, "a hinged rotor needs blade_mass > 0 kg or flap_inertia > 0 kg m^2");
    Require(c.hinge_offset == 0.0 || s_beta_ > 0.0, n,
            "a hinge offset needs blade_mass > 0 kg or flap_moment > 0 kg m");
  }

  // Blade geometry at a radius (fraction of R).
  auto geometry = [&](double r, double* chord, double* twist, double* thick) {
    if (c.sections.empty()) {
      const double x = (r - c.root_cutout) / (1.0 - c.root_cutout);
      const double tip_c = c.tip_chord > 0.0 ? c.tip_chord : c.chord;
      const double tip_t = c.tip_thickness > 0.0 ? c.tip_thickness : c.thickness;
      *chord = c.chord + (tip_c - c.chord) * x;
      *twist = c.twist * r;
      *thick = c.thickness + (tip_t - c.thickness) * std::clamp(x, 0.0, 1.0);
      return;
    }
    const auto& s = c.sections;
    size_t k = 0;
    while (k + 2 < s.size() && s[k + 1].r < r) ++k;
    // Linear within a segment; inboard of the first section the first segment
    // is extended (used by the solidity only: stations lie within the table).
    const double x = (r - s[k].r) / (s[k + 1].r - s[k].r);
    *chord = s[k].chord + (s[k + 1].chord - s[k].chord) * x;
    *twist = s[k].twist + (s[k + 1].twist - s[k].twist) * x;
    *thick = s[k].thickness + (s[k + 1].thickness - s[k].thickness) * x;
  };
  // Thrust-weighted solidity, piece by piece (Gauss exact for piecewise-linear c r²).
  {
    std::vector<double> brk = {0.0};
    if (c.sections.empty()) {
      brk.push_back(1.0);
    } else {
      for (const auto& s : c.sections)
        if (s.r > 0.0 && s.r < 1.0) brk.push_back(s.r);
      brk.push_back(1.0);
    }
    double ce = 0.0;
    Eigen::VectorXd x, w;
    for (size_t i = 0; i + 1 < brk.size(); ++i) {
      GaussLegendre(4, brk[i], brk[i + 1], &x, &w);
      for (int j = 0; j < x.size(); ++j) {
        double ch, tw, th;
        geometry(x[j], &ch, &tw, &th);
        ce += 3.0 * w[j] * ch * x[j] * x[j];
      }
    }
    Require(ce > 0.0, n, "the chord law extended to the centre must give a positive solidity");
    sigma_ = c.num_blades * ce / (M_PI * c.radius);
  }
  // Stations.
  auto add = [&](int count, double a, double b, bool lift) {
    Eigen::VectorXd x, w;
    GaussLegendre(count, a, b, &x, &w);
    for (int j = 0; j < count; ++j) {
      Station st;
      st.r = x[j];
      st.weight = w[j] * c.radius;
      double th = 0.0;
      geometry(x[j], &st.chord, &st.twist, &th);
      Require(st.chord > 0.0, n, "the chord must stay > 0 along the blade");
      st.polar = 0;
      st.blend = 0.0;
      if (c.table) c.table->Blend(th, &st.polar, &st.blend);
      st.lift = lift;
      stations_.push_back(st);
    }
  };
  if (c.tip_loss == TipLossModel::kFactor) {
    add(c.radial_points, c.root_cutout, c.tip_loss_factor, true);
    add(std::max(2, c.radial_points / 4), c.tip_loss_factor, 1.0, false);
  } else {
    add(c.radial_points, c.root_cutout, 1.0, true);
  }

  const double om = c.speed.omega;
  const double tip = om * c.radius;
  const double force_ref = 1.225 * M_PI * c.radius * c.radius * tip * tip * 0.01;

  StateSpec psi;
  psi.name = n + ".psi";
  psi.unit = "rad";
  psi.kind = StateKind::kDifferential;
  psi.initial = c.initial_azimuth;
  psi.scale = 1.0;
  psi.residual_scale = om;
  psi.absolute_tolerance_only = true;
  psi.azimuth_clock = true;
  psi.description = "rotor azimuth (clock): blade k at psi + 2 pi (k - 1) / Nb";
  psi_ = DeclareState(psi);
  if (c.flap == FlapModel::kHinged) {
    beta_ = num_states();
    for (int k = 0; k < c.num_blades; ++k) {
      StateSpec s;
      s.kind = StateKind::kDifferential;
      s.clock = psi.name;
      s.blade = k;
      s.num_blades = c.num_blades;
      s.name = n + ".beta_" + std::to_string(k + 1);
      s.unit = "rad";
      s.initial = c.precone;
      s.scale = 0.05;
      s.residual_scale = 0.05 * om;
      s.description = "flap angle of blade " + std::to_string(k + 1);
      DeclareState(s);
      s.name = n + ".beta_dot_" + std::to_string(k + 1);
      s.unit = "rad/s";
      s.initial = 0.0;
      s.scale = 0.05 * om;
      s.residual_scale = 0.05 * om * om;
      s.description = "flap rate of blade " + std::to_string(k + 1);
      DeclareState(s);
    }
  }
  auto alg = [&](const std::string& s, const std::string& unit, double init, double scale,
                 const std::string& d) {
    StateSpec spec;
    spec.name = n + "." + s;
    spec.unit = unit;
    spec.kind = StateKind::kAlgebraic;
    spec.initial = init;
    spec.scale = scale;
    spec.residual_scale = scale;
    spec.description = d;
    // Not periodic states (StateSpec::clock), though their rows are periodic
    // in psi: every reader (the body's sums, the motor's torque, the outputs,
    // scaled by Omega) is linear in them, so the averaged row gives the
    // revolution mean exactly and their harmonics would be decoupled unknowns
    // (on the TRV-80 they made the periodic trim 12 times slower).
    return DeclareState(spec);
  };
  // Inflow states (inflow.hpp): lambda_i (+ v0 in a coaxial pair) or the
  // Pitt–Peters v0 v1c v1s, the same names and scales as DiskRotor's.
  inflow::Validate(n, c.inflow);
  const std::vector<StateSpec> inflow_states = inflow::StateSpecs(n, c.inflow, tip);
  num_inflow_ = static_cast<int>(inflow_states.size());
  lambda_ = num_states();
  // The inflow rows are driven by the blades' loads at psi: rotor states of
  // the clock (StateSpec::blade = -1), expanded in harmonics of psi by the
  // periodic trim and linearization, not averaged.
  for (StateSpec s : inflow_states) {
    s.clock = psi.name;
    s.blade = -1;
    DeclareState(s);
  }
  thrust_ = alg("thrust", "N", force_ref, force_ref, "aerodynamic thrust along the shaft");
  torque_ = alg("torque", "N m", 0.1 * force_ref * c.radius, 0.1 * force_ref * c.radius,
                "aerodynamic torque required, Q_A");
  const Eigen::Vector3d f0 = g_ * Eigen::Vector3d(0, 0, force_ref);
  const Eigen::Vector3d m0 = c.position.cross(f0);
  const char* axes[3] = {"x", "y", "z"};
  force_ = num_states();
  for (int i = 0; i < 3; ++i)
    alg(std::string("F") + axes[i], "N", f0[i], force_ref, "hub force, body axes");
  moment_ = num_states();
  const double mref = force_ref * std::max(c.radius, c.position.norm());
  for (int i = 0; i < 3; ++i) {
    const int k = alg(std::string("M") + axes[i], "N m", m0[i], mref,
                      "moment about the CG, body axes (drive reaction and gyroscopic included)");
    (void)k;
  }

  load_torque_ = alg("load_torque", "N m", 0.1 * force_ref * c.radius, 0.1 * force_ref * c.radius,
                     "torque on the drive: Q_A plus the blades' inertial torque beyond their "
                     "nominal polar inertia (flap Coriolis)");
  DeclareSpeedState(c);
  // The blades' inertial loads read the body's angular accelerations (and,
  // with blade mass, its translational ones) on a free body.
  const bool inertial = m_blade_ > 0.0 || i_beta_ > 0.0 || s_beta_ > 0.0;
  DeclareRotorInputs(c, c.body_accelerations && (c.flap == FlapModel::kHinged || inertial));
  if (c.body_accelerations && m_blade_ > 0.0) {
    ref_vdot_ = num_refs();
    for (const char* s : {"u", "v", "w"}) DeclareRef(c.body + "." + s, RefKind::kDerivative);
  }
  DeclareRotorOutputs(" (thrust-weighted)");
  DeclareOutput({n + ".beta0", "rad", "coning, multiblade (1/Nb) sum beta_k"});
  DeclareOutput({n + ".beta1c", "rad", "multiblade (2/Nb) sum beta_k cos psi_k"});
  DeclareOutput({n + ".beta1s", "rad", "multiblade (2/Nb) sum beta_k sin psi_k"});
  // The drive's load is load_torque; the rotor owns its blades' mass.
  DeclareRotorFacts(c, sigma_, c.rotor_inertia, n + ".load_torque", c.num_blades * c.blade_mass);
}

COLIBRI_DEFINE_AUTODIFF_BLOCK(BladeElementRotor)

}  // namespace colibri
