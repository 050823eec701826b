#pragma once
// A small aircraft for the result-file tests, built by hand from the public
// block API (no description file, no plugin): a clamped test stand at 1000 m
// (ISA) carrying a coaxial pair of disk rotors, each driven by a propulsion
// model written here —
//
//   - m_up, a DC motor with an electrical model (outputs current and
//     electrical_power): (I_r + J) Ω̇ = K_e i − Q_A, i = (V − K_e Ω)/R_a,
//     P_e = V i; its input is the pilot input "m_up.voltage" [V];
//   - m_lo, an ideal speed-controlled drive with no electrical model (so
//     trim.json must list it among the motors without electrical power):
//     τ Ω̇ = Ω_c − Ω, its input the pilot input "m_lo.speed_command" [rad/s].
//
// The trim holds both inputs (TrimSpec::fixed) and solves the rotor and motor
// states; `Trimmed()` returns it.

#include <memory>
#include <string>
#include <vector>

#include "colibri/components/disk_rotor.hpp"
#include "colibri/components/rigid_body.hpp"
#include "colibri/core/aircraft.hpp"
#include "colibri/components/propulsion_model.hpp"
#include "colibri/solvers/trim.hpp"

namespace colibri::testing {

class TestDcMotor final : public PropulsionModel {
 public:
  static const std::vector<PropulsionParamSpec>& Specs() {
    static const std::vector<PropulsionParamSpec> s = {
        {"Ke", Dimension::kBackEmf, true, 0.0, "back-EMF constant"},
        {"Ra", Dimension::kResistance, true, 0.0, "armature resistance"},
    };
    return s;
  }
  explicit TestDcMotor(const PropulsionConfig& c)
      : PropulsionModel(c, "test_dc_motor", Specs(), DriveInertia{}),
        ke_(ParamSlot("Ke")), ra_(ParamSlot("Ra")) {
    mutable_state(omega_).residual_scale = 10.0;  // N m: the electrical torque's order
    DeclareOutput({name() + ".current", "A", "armature current"});
    DeclareOutput({name() + ".electrical_power", "W", "V i"});
  }
  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    const T i = (in.ref(input_ref_) - in.p(ke_) * in.x(omega_)) / in.p(ra_);
    r[0] = (config().rotor_inertia + in.p(drive_inertia_param_)) * in.xdot(omega_) -
           (in.p(ke_) * i - in.ref(torque_ref_));
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>& in, T* y) const {
    const T i = (in.ref(input_ref_) - in.p(ke_) * in.x(omega_)) / in.p(ra_);
    y[0] = i;
    y[1] = in.ref(input_ref_) * i;
  }
  COLIBRI_AUTODIFF_BLOCK()

 private:
  int ke_, ra_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(TestDcMotor)

class TestSpeedDrive final : public PropulsionModel {
 public:
  static const std::vector<PropulsionParamSpec>& Specs() {
    static const std::vector<PropulsionParamSpec> s = {
        {"tau", Dimension::kTime, false, 0.05, "speed-loop time constant"}};
    return s;
  }
  explicit TestSpeedDrive(const PropulsionConfig& c)
      : PropulsionModel(c, "test_speed_drive", Specs(), DriveInertia{}), tau_(ParamSlot("tau")) {
    mutable_state(omega_).residual_scale = c.omega_nominal;
  }
  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = in.p(tau_) * in.xdot(omega_) - (in.ref(input_ref_) - in.x(omega_));
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}
  COLIBRI_AUTODIFF_BLOCK()

 private:
  int tau_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(TestSpeedDrive)

constexpr double kStandRadius = 0.5;       // m, both rotors
constexpr double kStandAltitude = 1000.0;  // m: datum altitude, the stand at z = 0
constexpr double kStandKe = 0.05;          // V s/rad
constexpr double kStandRa = 0.05;          // ohm

inline std::unique_ptr<Aircraft> BuildCoaxialStand() {
  auto ac = std::make_unique<Aircraft>();
  ac->environment().datum_altitude = kStandAltitude;
  RigidBodyConfig body;
  body.mass = 5.0;
  body.inertia = Eigen::Vector3d(0.2, 0.2, 0.3).asDiagonal();
  body.load_sources = {"upper", "lower"};
  body.clamped = true;
  ac->Add(std::make_unique<RigidBody>(body));
  for (int k = 0; k < 2; ++k) {
    const bool upper = k == 0;
    DiskRotorConfig r;
    r.name = upper ? "upper" : "lower";
    r.position = Eigen::Vector3d(0.0, 0.0, upper ? -0.45 : -0.3);  // hubs 0.3 R apart
    r.sense = upper ? RotationSense::kCcw : RotationSense::kCw;
    r.speed = SpeedSource::State(upper ? "m_up.omega" : "m_lo.omega", 157.0);
    r.radius = kStandRadius;
    r.chord = 0.05;
    r.theta0 = 10.0 * 3.14159265358979323846 / 180.0;
    r.rotor_inertia = 0.01;
    r.inflow.coaxial.partner = upper ? "lower" : "upper";
    r.inflow.coaxial.upper = upper;
    r.inflow.coaxial.spacing = 0.3;
    ac->Add(std::make_unique<DiskRotor>(r));
  }
  PropulsionConfig up;
  up.name = "m_up";
  up.rotor = "upper";
  up.rotor_inertia = 0.01;
  up.omega_nominal = 157.0;
  up.params = {{"Ke", kStandKe}, {"Ra", kStandRa}};
  ac->Add(std::make_unique<TestDcMotor>(up));
  PropulsionConfig lo;
  lo.name = "m_lo";
  lo.rotor = "lower";
  lo.rotor_inertia = 0.01;
  lo.omega_nominal = 157.0;
  lo.input = "m_lo.speed_command";
  ac->Add(std::make_unique<TestSpeedDrive>(lo));
  ac->AddInput({"m_up.voltage", "V", 9.5, "armature voltage of m_up"});
  ac->AddInput({"m_lo.speed_command", "rad/s", 150.0, "speed command of m_lo"});
  ac->Finalize();
  return ac;
}

inline TrimSpec CoaxialStandTrim() {
  TrimSpec spec;
  spec.fixed = {"m_up.voltage", "m_lo.speed_command"};
  return spec;
}

}  // namespace colibri::testing
