#pragma once
// EscDcMotor ("esc_dc_motor"): a DC motor behind an ideal ESC fed by a supply
// voltage, driving a rotor through a gear ratio r (an out-of-tree propulsion
// model: docs/plugins.md). SI units:
//
//     R_m i = δ v_s − K_e r Ω                                              (1)
//     (I_r + J r²) Ω̇ = K_e r i − Q_A                                       (2)
//
// δ ∈ [0, 1] the throttle (the model's input, a dimensionless command: a mixer
// effector or an aircraft input, `<name>.throttle` by default), v_s the ESC's
// supply voltage (the signal `<name>.supply_voltage`: the bus voltage of the
// <colibri:battery> that lists this motor in its `loads`, battery_pack.hpp, or
// an aircraft input when no battery feeds it), i the armature current (an
// algebraic state: the armature inductance is neglected, its time constant
// L/R_m being far shorter than the rotor's), K_e the back-EMF (= torque)
// constant [V s/rad], R_m the winding resistance, J the inertia of the motor's
// rotor, Q_A the torque the rotor requires. The motor turns at r Ω (r = motor
// speed / rotor speed), in the sense s = `motor_sense` (±1) relative to the
// rotor (propulsion_model.hpp: J r² in (2), s J r in the rotor's angular
// momentum).
//
// The ESC is ideal: it applies δ v_s to the motor and draws δ i from the
// supply (power balance v_s (δ i) = (δ v_s) i), which is the share of the bus
// current the battery sums.
//
// Steady state: i = Q_A/(K_e r), δ = (K_e r Ω + R_m i)/v_s.
//
// States: <name>.omega [rad/s] (differential, row (2)), <name>.current [A]
// (algebraic, row (1)). Outputs: <name>.electrical_power δ v_s i [W] (drawn
// from the supply), <name>.motor_voltage δ v_s [V].

#include <string>
#include <vector>

#include <colibri/components/propulsion_model.hpp>

#include "battery_pack.hpp"

namespace battery_example {

class EscDcMotor final : public colibri::PropulsionModel, public BatteryLoad {
 public:
  static const std::vector<colibri::PropulsionParamSpec>& Parameters();
  static colibri::PropulsionInputSpec Input() {
    return colibri::ThrottleInput("ESC throttle: the motor sees throttle x supply voltage");
  }
  explicit EscDcMotor(const colibri::PropulsionConfig& config);

  std::string ThrottleSignal() const override { return InputName(); }
  std::string CurrentState() const override { return name() + ".current"; }
  std::string SupplySignal() const override { return name() + ".supply_voltage"; }

  template <typename T>
  void Residual(const colibri::EvalContext& ctx, const colibri::LocalView<T>& in, T* r) const;
  template <typename T>
  void Outputs(const colibri::EvalContext& ctx, const colibri::LocalView<T>& in, T* y) const;

  COLIBRI_AUTODIFF_BLOCK()

  int ke_slot_, rm_slot_, gear_slot_;
  int current_ = 1;     // state
  int supply_ref_ = 0;  // reference to v_s
};

}  // namespace battery_example
