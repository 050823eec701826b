// EscDcMotor's equations (esc_dc_motor.hpp).

#include "esc_dc_motor.hpp"

#include <limits>

namespace battery_example {

using colibri::Dimension;

const std::vector<colibri::PropulsionParamSpec>& EscDcMotor::Parameters() {
  static const std::vector<colibri::PropulsionParamSpec> p = {
      {"Ke", Dimension::kBackEmf, true, 0.0, "back-EMF (= torque) constant K_e"},
      {"Rm", Dimension::kResistance, true, 0.0, "winding resistance R_m"},
      {"J", Dimension::kInertia, false, 0.0, "inertia J of the motor's rotor"},
      {"gear_ratio", Dimension::kNone, false, 1.0, "gear ratio r = motor speed / rotor speed"},
      {"motor_sense", Dimension::kNone, false, 1.0,
       "sense s of the motor's rotation relative to the rotor's: +1 or -1"},
  };
  return p;
}

EscDcMotor::EscDcMotor(const colibri::PropulsionConfig& c)
    : PropulsionModel(c, "esc_dc_motor", Parameters(),
                      colibri::DriveInertia::Geared(c.Get("J", 0.0), c.Get("gear_ratio", 1.0),
                                                    c.Get("motor_sense", 1.0))),
      ke_slot_(ParamSlot("Ke")), rm_slot_(ParamSlot("Rm")), gear_slot_(ParamSlot("gear_ratio")) {
  const double ke = Param("Ke"), rm = Param("Rm"), gear = Param("gear_ratio");
  if (!(ke > 0.0)) Fail("Ke must be > 0 V*s/rad");
  if (!(rm > 0.0)) Fail("Rm must be > 0 ohm");
  if (!(Param("J") >= 0.0)) Fail("J must be >= 0 kg*m^2");
  if (!(gear > 0.0)) Fail("gear_ratio must be > 0");
  Sense("motor_sense");
  // Row scales: the electrical torque at the nominal speed, the back-EMF.
  mutable_state(omega_).residual_scale = ke * ke * gear * gear / rm * config().omega_nominal;
  colibri::StateSpec i;
  i.name = CurrentState();
  i.unit = "A";
  i.kind = colibri::StateKind::kAlgebraic;
  i.scale = 1.0;
  i.residual_scale = ke * gear * config().omega_nominal;  // a voltage
  i.description = "armature current";
  current_ = DeclareState(i);
  colibri::CommandSpec supply;
  supply.signal = SupplySignal();
  supply.dimension = Dimension::kVoltage;
  supply.min = 0.0;
  supply.max = std::numeric_limits<double>::infinity();
  supply.input_if_unmixed = true;  // a fixed supply when no battery feeds it
  supply.reader = "the propulsion model 'esc_dc_motor' of '" + name() + "'";
  supply.declared = "supply voltage [V] >= 0";
  supply.hint = "list '" + name() + "' in the loads of a <colibri:battery>";
  supply_ref_ = DeclareCommand(supply);
  DeclareOutput({name() + ".electrical_power", "W", "power drawn from the supply, throttle v_s i"});
  DeclareOutput({name() + ".motor_voltage", "V", "voltage applied to the motor, throttle v_s"});
}

template <typename T>
void EscDcMotor::Residual(const colibri::EvalContext&, const colibri::LocalView<T>& in,
                          T* r) const {
  const T& omega = in.x(omega_);
  const T& i = in.x(current_);
  const T kr = in.p(ke_slot_) * in.p(gear_slot_);
  const T inertia = config().rotor_inertia + in.p(drive_inertia_param_);
  r[omega_] = inertia * in.xdot(omega_) - (kr * i - in.ref(torque_ref_));                // (2)
  r[current_] = in.p(rm_slot_) * i - (in.ref(input_ref_) * in.ref(supply_ref_) - kr * omega);  // (1)
}

template <typename T>
void EscDcMotor::Outputs(const colibri::EvalContext&, const colibri::LocalView<T>& in,
                         T* y) const {
  const T v = in.ref(input_ref_) * in.ref(supply_ref_);
  y[0] = v * in.x(current_);
  y[1] = v;
}

COLIBRI_DEFINE_AUTODIFF_BLOCK(EscDcMotor)

}  // namespace battery_example
