#pragma once
/// @file
/// `Rotor`: what every rotor model shares (DiskRotor, BladeElementRotor).
///
/// The configuration fields both models spell alike — pose and sense, the
/// speed source (SPEC §3), fixed or mixed swashplate pitch, the body read,
/// the drive's angular momentum in speed mode `state`, the coaxial partner — are checked,
/// declared and read here once: the constant-speed and pitch parameters, the
/// references to the body (u v w p q r φ θ ψ z and, for flapping blades, the
/// derivatives of p q r), to the speed signal (and its derivative in mode
/// `state`), to mixed pitch effectors, to the drive's angular momentum and to the
/// partner's v0, and the outputs omega, rpm, power, ct, cp, ct_over_sigma and
/// lambda_i; in speed mode `control` the speed-loop state `<rotor>.speed` and
/// its row τ_Ω Ω̇ + Ω − Ω_c = 0 (rotor_common.hpp). Hub motion relative to the air is expressed in the hub frame H of
/// rotor_common.hpp (G = R_BL diag(−1, ±1, −1); vectors v_H = Gᵀ v_B,
/// pseudovectors ω_H = det G · Gᵀ ω_B).

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "colibri/components/inflow.hpp"
#include "colibri/components/rotor_common.hpp"
#include "colibri/core/block.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/core/rotation.hpp"

namespace colibri {

enum class FlapModel { kRigid, kHinged };

/// The description every rotor model shares, whatever its aerodynamics: pose
/// and sense, the speed source (SPEC §3), fixed or mixed swashplate pitch, the
/// body it reads and loads, the spinning inertia, the drive's angular
/// momentum (speed mode `state`), the inflow model and the coaxial partner.
/// Each model's configuration derives from it and adds its own fields
/// (DiskRotorConfig, BladeElementRotorConfig); the description reads these
/// shared fields once for every model (description/rotor_element.hpp).
struct RotorConfig {
  std::string name;
  std::string body = "body";  ///< name of the rigid body block
  Eigen::Vector3d position = Eigen::Vector3d::Zero();         ///< hub from CG, body FRD [m]
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();  ///< R_BL
  RotationSense sense = RotationSense::kCcw;
  SpeedSource speed;
  double omega_min = 0.0;  ///< rad/s; below it the model refuses (default 5 % of nominal)

  int num_blades = 2;
  double radius = 0.0;       ///< m
  double root_cutout = 0.0;  ///< fraction of R
  /// kg m², polar, of everything spinning with Ω (the models say whether 0
  /// means "none" or "the blades' own").
  double rotor_inertia = 0.0;
  /// Speed mode `state`: a parameter holding the angular momentum per unit
  /// rotor speed of the drive's own spinning parts, s J r (a propulsion
  /// model's `<name>.drive_momentum`); the rotor adds it to `rotor_inertia` in
  /// h and in the drive reaction (Rotor::SpinMomentum).
  std::string drive_momentum_param;

  double theta0 = 0.0, theta1c = 0.0, theta1s = 0.0;  ///< rad, fixed pitch values
  /// Effector names when pitch is mixed (empty: the fixed value, a parameter).
  std::string theta0_effector, theta1c_effector, theta1s_effector;

  /// A flapping rotor reads the body's angular accelerations (d/dt of p, q,
  /// r). On a clamped body (test stand) those states are algebraic and fixed,
  /// with no derivative: set false there (ω̇ = 0).
  bool body_accelerations = true;

  InflowConfig inflow;  ///< uniform (default) or Pitt–Peters; coaxial partner (inflow.hpp)
};

/// The interface of every rotor model (DiskRotor, BladeElementRotor, a
/// plugin's): a block that reads a body's motion, a speed source and pitch,
/// and owns the hub loads `<rotor>.Fx Fy Fz Mx My Mz` (body axes, about the
/// CG; the body's load sources), its thrust and aerodynamic torque
/// `<rotor>.thrust`, `<rotor>.torque`, the outputs of DeclareRotorOutputs, and
/// declares its RotorFacts (Block::facts) — which is all that solvers, result
/// writers, drives and coaxial partners use of it.
class Rotor : public Block {
 public:
  /// δ of the coaxial interference (0 when not in a pair).
  double coaxial_coefficient() const { return delta_; }
  /// The shared description (pose, speed source, pitch, coaxial partner).
  virtual const RotorConfig& rotor_config() const = 0;
  const SpeedSource& speed_source() const { return rotor_config().speed; }
  const CoaxialConfig& coaxial() const { return rotor_config().inflow.coaxial; }

 protected:
  using Block::Block;

  /// Declares the rotor's facts (BlockFacts::rotor, loads_body): call at the
  /// end of a model's constructor, when the load states exist. `load_torque`:
  /// the state a drive reads (empty: the torque state); `rotor_inertia`: the
  /// polar inertia a drive's speed equation carries; `carried_mass`: mass the
  /// rotor owns that is not in the URDF links (blades).
  void DeclareRotorFacts(const RotorConfig& c, double solidity, double rotor_inertia,
                         const std::string& load_torque = "", double carried_mass = 0.0) {
    RotorFacts f;
    f.radius = c.radius;
    f.num_blades = c.num_blades;
    f.solidity = solidity;
    f.body = c.body;
    f.thrust_state = name() + ".thrust";
    f.torque_state = name() + ".torque";
    f.load_torque_state = load_torque.empty() ? f.torque_state : load_torque;
    f.speed_mode = c.speed.mode == SpeedMode::kConstant  ? "constant"
                   : c.speed.mode == SpeedMode::kControl ? "control"
                                                         : "state";
    f.speed_signal = c.speed.signal;
    f.omega_nominal = c.speed.omega;
    f.rotor_inertia = rotor_inertia;
    f.coaxial_partner = c.inflow.coaxial.partner;
    f.coaxial_upper = c.inflow.coaxial.upper;
    BlockFacts& facts = mutable_facts();
    facts.rotor = f;
    facts.loads_body = c.body;
    facts.carried_mass = carried_mass;
    if (carried_mass > 0.0) facts.carried_mass_note = "blades";
  }

  /// The hub's motion and the rotor's inputs at one evaluation.
  template <typename T>
  struct Motion {
    T omega, omega_dot, rho;
    T theta[3];                 ///< θ0, θ1c, θ1s [rad]
    Vector3<T> v_h, w_h, wdot_h;  ///< hub velocity relative to the air, body rate and its derivative, in H
  };

  /// Checks the shared fields (ConfigError naming the rotor) and sets the
  /// default minimum speed (5 % of nominal) and the hub frame.
  template <class Config>
  void SetUpRotor(Config& c) {
    const std::string& n = name();
    auto require = [&](bool ok, const std::string& what) {
      if (!ok) throw ConfigError(n + ": " + what);
    };
    require(c.radius > 0.0 && std::isfinite(c.radius), "radius must be > 0 m");
    require(c.rotor_inertia >= 0.0, "rotor_inertia must be >= 0 kg m^2");
    require(c.radial_points >= 1 && c.radial_points <= 64, "radial_points must be in [1, 64]");
    require(c.speed.omega > 0.0 && std::isfinite(c.speed.omega),
            "the rotor speed (constant value or nominal) must be > 0 rad/s");
    require(c.speed.mode == SpeedMode::kConstant || !c.speed.signal.empty(),
            "speed modes 'control' and 'state' need the name of the signal that sets Omega");
    require(!(c.speed.squared && c.speed.mode != SpeedMode::kControl),
            "only speed mode 'control' can read an omega_squared effector");
    require(c.speed.mode != SpeedMode::kControl ||
                (c.speed.time_constant > 0.0 && std::isfinite(c.speed.time_constant)),
            "the speed-loop time_constant of speed mode 'control' must be > 0 s (the rotor's "
            "angular momentum is exchanged with the airframe through it)");
    require(c.position.allFinite() && c.orientation.allFinite(), "pose must be finite");
    require((c.orientation.transpose() * c.orientation - Eigen::Matrix3d::Identity()).norm() <
                    1e-9 &&
                c.orientation.determinant() > 0.0,
            "orientation must be a rotation matrix");
    if (c.omega_min <= 0.0) c.omega_min = 0.05 * c.speed.omega;
    speed_ = c.speed;
    omega_min_ = c.omega_min;
    position_ = c.position;
    g_ = HubFrame(c.orientation, c.sense);
    det_g_ = c.sense == RotationSense::kCcw ? 1.0 : -1.0;
  }

  /// Speed mode `control`: declares the speed-loop state `<rotor>.speed`
  /// (call among the states, before DeclareRotorInputs); nothing otherwise.
  template <class Config>
  void DeclareSpeedState(const Config& c) {
    if (c.speed.mode != SpeedMode::kControl) return;
    StateSpec s;
    s.name = name() + ".speed";
    s.unit = "rad/s";
    s.kind = StateKind::kDifferential;
    s.initial = c.speed.omega;
    s.scale = c.speed.omega;
    s.residual_scale = c.speed.omega;
    s.description = "rotor speed, reaching the commanded speed through the speed loop";
    speed_state_ = DeclareState(s);
  }

  /// Declares the shared parameters and references (after the states).
  /// `body_rates`: read d/dt of the body rates (flapping blades, free body).
  template <class Config>
  void DeclareRotorInputs(const Config& c, bool body_rates) {
    const std::string& n = name();
    if (c.speed.mode == SpeedMode::kConstant)
      p_omega_ = DeclareParam({n + ".omega", "rad/s", c.speed.omega, "constant rotor speed"});
    if (c.speed.mode == SpeedMode::kControl)
      p_speed_tau_ = DeclareParam({n + ".speed_time_constant", "s", c.speed.time_constant,
                                   "time constant of the speed loop (speed mode control)"});
    const std::string* eff[3] = {&c.theta0_effector, &c.theta1c_effector, &c.theta1s_effector};
    const double val[3] = {c.theta0, c.theta1c, c.theta1s};
    const char* pname[3] = {"theta0", "theta1c", "theta1s"};
    for (int k = 0; k < 3; ++k)
      if (eff[k]->empty())
        p_theta_[k] = DeclareParam({n + "." + pname[k], "rad", val[k], "fixed blade pitch"});
    ref_body_ = num_refs();
    for (const char* s : {"u", "v", "w", "p", "q", "r", "phi", "theta", "psi", "z"})
      DeclareRef(c.body + "." + s);
    if (body_rates) {
      ref_body_dot_ = num_refs();
      for (const char* s : {"p", "q", "r"}) DeclareRef(c.body + "." + s, RefKind::kDerivative);
    }
    const std::string reader = "rotor '" + n + "'";
    if (c.speed.mode == SpeedMode::kControl) {
      CommandSpec cmd;
      cmd.signal = c.speed.signal;
      cmd.dimension = c.speed.squared ? Dimension::kSquaredAngularVelocity
                                      : Dimension::kAngularVelocity;
      cmd.reader = reader;
      cmd.declared = c.speed.squared ? "commanded rotor speed squared [rad^2/s^2]"
                                     : "commanded rotor speed [rad/s]";
      cmd.hint = "but the file has no <colibri:mixer> to drive it (add a <colibri:mixer> with an "
                 "<colibri:effector name=\"" + cmd.signal + "\">, or use <colibri:speed mode=\"constant\">)";
      ref_omega_ = DeclareCommand(cmd);
    } else if (c.speed.mode == SpeedMode::kState) {
      ref_omega_ = DeclareRef(c.speed.signal);
      ref_omega_dot_ = DeclareRef(c.speed.signal, RefKind::kDerivative);
    }
    for (int k = 0; k < 3; ++k)
      if (!eff[k]->empty()) {
        CommandSpec cmd;
        cmd.signal = *eff[k];
        cmd.dimension = Dimension::kAngle;
        cmd.reader = reader;
        cmd.declared = std::string(pname[k]) + " blade pitch [rad]";
        cmd.hint = "but the file has no <colibri:mixer> to drive it (add a <colibri:mixer> with an "
                   "<colibri:effector name=\"" + cmd.signal + "\">, or give the rotor a fixed pitch)";
        ref_theta_[k] = DeclareCommand(cmd);
      }
    if (!c.drive_momentum_param.empty()) ref_drive_momentum_ = DeclareRef(c.drive_momentum_param);
    if (c.inflow.is_coaxial()) {
      delta_ = inflow::CoaxialCoefficient(c.inflow.coaxial);
      spacing_ = c.inflow.coaxial.spacing;
      ref_partner_ = DeclareRef(c.inflow.coaxial.partner_state());
    }
  }

  /// Declares the outputs every rotor has, in this order: omega, rpm, power,
  /// ct, cp, ct_over_sigma, lambda_i.
  void DeclareRotorOutputs(const std::string& sigma_note) {
    const std::string& n = name();
    DeclareOutput({n + ".omega", "rad/s", "rotor speed"});
    DeclareOutput({n + ".rpm", "rpm", "rotor speed"});
    DeclareOutput({n + ".power", "W", "aerodynamic power Q_A Omega"});
    DeclareOutput({n + ".ct", "-", "thrust coefficient T / (rho pi R^2 (Omega R)^2)"});
    DeclareOutput({n + ".cp", "-", "power (= torque) coefficient"});
    DeclareOutput({n + ".ct_over_sigma", "-", "blade loading C_T / sigma" + sigma_note});
    DeclareOutput({n + ".lambda_i", "-", "induced inflow ratio"});
  }

  /// Rotor speed from its source (SPEC §3), refusing speeds below the minimum:
  /// the parameter (constant), the speed-loop state (control) or the
  /// propulsion state (state).
  template <typename T>
  T Speed(const LocalView<T>& in) const {
    T omega;
    if (speed_.mode == SpeedMode::kConstant) {
      omega = in.p(p_omega_);
    } else if (speed_.mode == SpeedMode::kControl) {
      omega = in.x(speed_state_);
    } else {
      omega = in.ref(ref_omega_);
    }
    RequireAboveMinimum(ValueOf(omega), "rotor speed");
    return omega;
  }

  /// Speed mode `control`: the commanded speed Ω_c from the effector (Ω or Ω²).
  template <typename T>
  T CommandedSpeed(const LocalView<T>& in) const {
    using std::sqrt;
    T omega;
    if (speed_.squared) {
      const T& om2 = in.ref(ref_omega_);
      if (!(ValueOf(om2) >= omega_min_ * omega_min_))
        throw ModelError(name() + ": commanded Omega^2 = " + std::to_string(ValueOf(om2)) +
                         " rad^2/s^2 is below the minimum speed " + std::to_string(omega_min_) +
                         " rad/s");
      omega = sqrt(om2);
    } else {
      omega = in.ref(ref_omega_);
    }
    RequireAboveMinimum(ValueOf(omega), "commanded rotor speed");
    return omega;
  }

  /// ModelError "<rotor>: <what> X rad/s is below the minimum Y rad/s" (NaN too).
  void RequireAboveMinimum(double omega, const char* what) const {
    if (!(omega >= omega_min_))
      throw ModelError(name() + ": " + what + " " + std::to_string(omega) +
                       " rad/s is below the minimum " + std::to_string(omega_min_) + " rad/s");
  }

  /// The speed-loop row τ_Ω Ω̇ + Ω − Ω_c = 0 into r[speed state] (control only).
  template <typename T>
  void SpeedLoopRow(const LocalView<T>& in, T* r) const {
    if (speed_state_ < 0) return;
    r[speed_state_] =
        in.p(p_speed_tau_) * in.xdot(speed_state_) + in.x(speed_state_) - CommandedSpeed(in);
  }

  /// Angular momentum per unit rotor speed of everything spinning with Ω
  /// [kg m²]: I_r + s J r, the rotor's `rotor_inertia` plus, in speed mode
  /// `state`, the drive's `<motor>.drive_momentum` (s J r for a motor of inertia
  /// J geared r : 1 turning in the sense s = ±1 relative to the rotor;
  /// propulsion_model.hpp). It is the factor of Ω in h = (I_r + s J r) Ω ẑ_H and
  /// of Ω̇ in the drive reaction −(Q_A + (I_r + s J r) Ω̇) ẑ_H — not the
  /// reflected inertia I_r + J r² of the speed equation, which the motor owns.
  template <typename T>
  T SpinMomentum(const LocalView<T>& in, double rotor_inertia) const {
    return ref_drive_momentum_ >= 0 ? rotor_inertia + in.ref(ref_drive_momentum_)
                                    : T(rotor_inertia);
  }

  /// Speed, pitch, density and the hub's motion relative to the air (wind
  /// included) in the hub frame.
  template <typename T>
  Motion<T> HubMotion(const EvalContext& ctx, const LocalView<T>& in) const {
    Motion<T> m;
    m.omega = Speed(in);
    m.omega_dot = speed_state_ >= 0    ? in.xdot(speed_state_)
                  : ref_omega_dot_ >= 0 ? in.ref(ref_omega_dot_)
                                        : T(0);
    for (int k = 0; k < 3; ++k)
      m.theta[k] = p_theta_[k] >= 0 ? in.p(p_theta_[k]) : in.ref(ref_theta_[k]);
    const int b = ref_body_;
    const Vector3<T> vel(in.ref(b + 0), in.ref(b + 1), in.ref(b + 2));
    const Vector3<T> w_b(in.ref(b + 3), in.ref(b + 4), in.ref(b + 5));
    const Matrix3<T> r_eb = RotationEarthFromBody(in.ref(b + 6), in.ref(b + 7), in.ref(b + 8));
    const Eigen::Vector3d wind_e = ctx.env->Wind(ctx.t);
    const Vector3<T> air_b = vel - r_eb.transpose() * wind_e.cast<T>();
    const Matrix3<T> g = g_.cast<T>();
    m.v_h = g.transpose() * Vector3<T>(air_b + Cross(w_b, Vector3<T>(position_.cast<T>())));
    m.w_h = det_g_ * (g.transpose() * w_b);
    m.wdot_h = Vector3<T>::Zero();
    if (ref_body_dot_ >= 0) {
      const Vector3<T> wdot_b(in.ref(ref_body_dot_), in.ref(ref_body_dot_ + 1),
                              in.ref(ref_body_dot_ + 2));
      m.wdot_h = det_g_ * (g.transpose() * wdot_b);
    }
    m.rho = ctx.env->Density(in.ref(b + 9));
    return m;
  }

  /// The rotor's own induced velocity v0, v1c, v1s [m/s] from its inflow
  /// states starting at local index `first`: the Pitt–Peters states as they
  /// are, or the uniform λ_i as v0 = λ_i ΩR without harmonics.
  template <typename T>
  static void OwnInflow(const LocalView<T>& in, int first, bool pitt_peters, const T& tip_speed,
                        T v[3]) {
    if (pitt_peters) {
      for (int k = 0; k < 3; ++k) v[k] = in.x(first + k);
    } else {
      v[0] = in.x(first) * tip_speed;
      v[1] = v[2] = T(0);
    }
  }

  /// Coaxial interference v_int = δ f v0_partner [m/s] (inflow.hpp), 0 alone;
  /// `lambda_own` is the rotor's own λ_c + v0/(ΩR).
  template <typename T>
  T Interference(const inflow::DiskFlow<T>& flow, const T& lambda_own,
                 const LocalView<T>& in) const {
    if (ref_partner_ < 0) return T(0);
    return (delta_ * inflow::WakeOverlap(spacing_, flow, lambda_own)) * in.ref(ref_partner_);
  }

  Eigen::Matrix3d g_ = Eigen::Matrix3d::Identity();  // hub frame in body components
  double det_g_ = 1.0;
  // local indices of the shared parameters and references
  int p_omega_ = -1, p_theta_[3] = {-1, -1, -1};
  int ref_body_ = -1, ref_body_dot_ = -1, ref_omega_ = -1, ref_omega_dot_ = -1;
  int ref_theta_[3] = {-1, -1, -1};
  int ref_drive_momentum_ = -1, ref_partner_ = -1;
  int speed_state_ = -1, p_speed_tau_ = -1;  // speed mode control
  double delta_ = 0.0;

 private:
  SpeedSource speed_;
  double omega_min_ = 0.0, spacing_ = 0.0;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
};

}  // namespace colibri

#include <memory>
#include <vector>

#include "colibri/registry/component.hpp"

namespace colibri {

/// A parsed `<colibri:rotor>` of any model (src/components/rotor_element.cpp
/// reads what every model shares; each model's element file the rest):
///
///     <colibri:rotor name link sense="ccw|cw" model="disk|blades|..." [inflow] [file]>
///       <colibri:param .../>                 radius, blades, root_cutout, rotor_inertia,
///                                            theta0 theta1c theta1s, omega_min, the model's own
///       <colibri:speed mode="constant|control|state" [effector] [squared] [propulsion]>
///         <colibri:param name="omega" .../> [time_constant]
///       <colibri:controls [theta0] [theta1c] [theta1s]/>   effectors of mixed pitch
///     </colibri:rotor>
///     <colibri:coaxial upper lower [spacing] [upper_coefficient] [lower_coefficient]/>
///
/// A new rotor model is a RotorElement of its own (its config deriving from
/// RotorConfig) registered with RegisterRotorModel in its own file.
struct RotorElement : Component {
  std::string model;  ///< the `model` attribute ("disk", "blades", ...)
  std::string link;   ///< the URDF link the hub hangs from
  /// The shared part of the model's configuration.
  virtual RotorConfig& shared() = 0;
  const RotorConfig& shared() const { return const_cast<RotorElement*>(this)->shared(); }
  int build_stage() const override { return build_order::kRotor; }
  int block_rank() const override { return block_rank::kRotor; }
  /// The speed source names a drive: checks that the description declares it.
  void Resolve(const std::vector<Component*>& all) override;
};

/// The attributes, parameters and children every rotor model reads, for a
/// model's ElementSpec: `model` its name, `radial_points` its default.
ElementSpec RotorElementSpec(const std::string& model, const std::string& doc, double radial_points);

/// Reads the shared part of a rotor element into `c` (and `out->link`):
/// name, pose from the link (relative to the CG, FRD), sense, speed source,
/// pitch, inflow model, radius, blades, root cutout, rotor_inertia, omega_min,
/// radial_points; the test stand's body_accelerations.
void ReadRotorElement(const ElementReader& e, DescriptionContext& ctx, RotorConfig& c,
                      RotorElement* out);

/// Registers a rotor model: `<colibri:rotor model="<spec.model>">` (call from
/// a static object in the model's own file).
struct RegisterRotorModel {
  RegisterRotorModel(ElementSpec spec,
                     std::function<std::unique_ptr<RotorElement>(const ElementReader&,
                                                                 DescriptionContext&)> parse);
};

}  // namespace colibri
