// A DC motor with armature inductance: the armature current is a second state,
//
//     L di/dt = V_a − R_a i − K_e r Ω
//     (I_r + J r²) Ω̇ = K_e r i − B r² Ω − Q_A
//
// (symbols as in the Malpica motor, `motor_sense` s too: the rotor's angular
// momentum is (I_r + s J r) Ω; L the armature inductance [H]). With L → 0
// it reduces to that model; it exists to show that a propulsion model may own
// more states than Ω (the interface is general, SPEC §5.6).

#include <colibri/plugin/register_plugin.hpp>

#include <limits>

namespace {

using colibri::Dimension;

class DcMotorInductance final : public colibri::PropulsionModel {
 public:
  static const std::vector<colibri::PropulsionParamSpec>& Parameters() {
    static const std::vector<colibri::PropulsionParamSpec> p = {
        {"Ke", Dimension::kBackEmf, true, 0.0, "back-EMF (= torque) constant K_e"},
        {"Ra", Dimension::kResistance, true, 0.0, "armature resistance R_a"},
        {"La", Dimension::kInductance, true, 0.0, "armature inductance L"},
        {"B", Dimension::kViscousFriction, false, 0.0, "viscous friction B (motor side)"},
        {"J", Dimension::kInertia, false, 0.0, "inertia J of the high-speed drive parts"},
        {"gear_ratio", Dimension::kNone, false, 1.0, "gear ratio r = motor speed / rotor speed"},
        {"motor_sense", Dimension::kNone, false, 1.0,
         "sense s of the motor's rotation relative to the rotor's: +1 (direct, belt) or -1 "
         "(one external spur mesh)"},
    };
    return p;
  }
  // The input: the armature voltage, of any value.
  static colibri::PropulsionInputSpec Input() {
    return colibri::VoltageInput(-std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::infinity(),
                                 "armature voltage V_a (either sign: the motor runs both ways)");
  }

  explicit DcMotorInductance(const colibri::PropulsionConfig& c)
      : PropulsionModel(c, "dc_motor_inductance", Parameters(),
                        colibri::DriveInertia::Geared(c.Get("J", 0.0), c.Get("gear_ratio", 1.0),
                                                      c.Get("motor_sense", 1.0))),
        ke_(Param("Ke")), ra_(Param("Ra")), la_(Param("La")), b_(Param("B")),
        gear_(Param("gear_ratio")), ke_slot_(ParamSlot("Ke")), ra_slot_(ParamSlot("Ra")),
        la_slot_(ParamSlot("La")), b_slot_(ParamSlot("B")), gear_slot_(ParamSlot("gear_ratio")) {
    if (!(ke_ > 0.0)) Fail("Ke must be > 0 V*s/rad");
    if (!(ra_ > 0.0)) Fail("Ra must be > 0 ohm");
    if (!(la_ > 0.0)) Fail("La must be > 0 H (use malpica_dc_motor for L = 0)");
    if (!(b_ >= 0.0) || !(Param("J") >= 0.0)) Fail("B and J must be >= 0");
    if (!(gear_ > 0.0)) Fail("gear_ratio must be > 0");
    Sense("motor_sense");  // +1 or -1, else an error naming the parameter
    mutable_state(omega_).residual_scale = ke_ * ke_ * gear_ * gear_ / ra_ * config().omega_nominal;
    colibri::StateSpec i;
    i.name = name() + ".current";
    i.unit = "A";
    i.kind = colibri::StateKind::kDifferential;
    i.scale = 1.0;
    i.residual_scale = ke_ * gear_ * config().omega_nominal;  // a voltage
    i.description = "armature current";
    current_ = DeclareState(i);
    DeclareOutput({name() + ".electrical_power", "W", "electrical power V_a i"});
    DeclareOutput({name() + ".voltage", "V", "armature voltage"});
  }

  template <typename T>
  void Residual(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* r) const {
    const T& omega = in.x(omega_);
    const T& i = in.x(current_);
    const T& v = in.ref(input_ref_);
    const T& q_a = in.ref(torque_ref_);
    // Parameters from the tunable slots (a trim may free one).
    const T& gear = in.p(gear_slot_);
    const T inertia = config().rotor_inertia + in.p(drive_inertia_param_);
    const T kr = in.p(ke_slot_) * gear;
    r[omega_] = inertia * in.xdot(omega_) - (kr * i - in.p(b_slot_) * gear * gear * omega - q_a);
    r[current_] = in.p(la_slot_) * in.xdot(current_) - (v - in.p(ra_slot_) * i - kr * omega);
  }
  template <typename T>
  void Outputs(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* y) const {
    y[0] = in.ref(input_ref_) * in.x(current_);
    y[1] = in.ref(input_ref_);
  }

  COLIBRI_AUTODIFF_BLOCK()

  double ke_, ra_, la_, b_, gear_;  // configured values (validation, scales)
  int ke_slot_, ra_slot_, la_slot_, b_slot_, gear_slot_;
  int current_ = 1;
};

COLIBRI_DEFINE_AUTODIFF_BLOCK(DcMotorInductance)

}  // namespace

COLIBRI_PLUGIN("dc_motor_inductance", "1.1.0",
               COLIBRI_PLUGIN_MODEL(DcMotorInductance, "dc_motor_inductance",
                                    "DC motor with armature inductance (current as a state)"))
