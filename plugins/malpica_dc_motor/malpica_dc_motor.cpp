// The Malpica DC motor: the electric motor of report eq. (1) (Malpica and
// Withrow-Maser, VFS 2020; Celi, HeliUM final report, 2024, §3) driving a rotor
// through a gear ratio r, in its physical form (SPEC §5.6), SI units:
//
//     (I_r + J r²) Ω̇ = (K_e r / R_a)(V_a − K_e r Ω) − B r² Ω − Q_A
//
// K_e back-EMF (= torque) constant [V s/rad], R_a armature resistance [ohm],
// B viscous friction [N m s/rad], J inertia of the high-speed drive parts
// [kg m²], r gear ratio (motor speed / rotor speed), I_r the rotor's inertia
// (from the rotor), V_a the armature voltage (the input), Q_A ≥ 0 the torque
// the rotor requires.
//
// The signs printed in the report's eq. (1) differ: read literally, the
// back-EMF and friction terms feed the speed back positively (they add energy)
// and a higher voltage lowers the speed; with the electrical damping
// K_e² r²/R_a larger than the aerodynamic ∂Q_A/∂Ω the speed diverges at a
// constant voltage. This plugin implements the physical form above; the report's
// factor c (lb ft per N m) does not appear because colibri is SI.
//
// Outputs: armature current i = (V_a − K_e r Ω)/R_a [A], electrical power V_a i
// [W], the voltage [V]. Energy: V_a i = Q_A Ω + i² R_a + B r² Ω² + d/dt(½ (I_r + J r²) Ω²).
//
// The motor turns at r Ω in the sense s = `motor_sense` relative to the rotor
// (+1 direct drive, a belt, a planetary stage with a fixed ring; −1 one external
// spur mesh). J r² (`<name>.drive_inertia`) is the reflected inertia of the
// speed equation above; the angular momentum of the motor's rotor along the
// rotor shaft is J (s r Ω), so the rotor block reads s J r
// (`<name>.drive_momentum`) for h = (I_r + s J r) Ω, its gyroscopic moment and
// the drive reaction −(Q_A + (I_r + s J r) Ω̇) (propulsion_model.hpp).

#include <colibri/plugin/register_plugin.hpp>

#include <limits>

namespace {

using colibri::Dimension;

class MalpicaDcMotor final : public colibri::PropulsionModel {
 public:
  static const std::vector<colibri::PropulsionParamSpec>& Parameters() {
    static const std::vector<colibri::PropulsionParamSpec> p = {
        {"Ke", Dimension::kBackEmf, true, 0.0, "back-EMF (= torque) constant K_e"},
        {"Ra", Dimension::kResistance, true, 0.0, "armature resistance R_a"},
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

  explicit MalpicaDcMotor(const colibri::PropulsionConfig& c)
      : PropulsionModel(c, "malpica_dc_motor", Parameters(),
                        colibri::DriveInertia::Geared(c.Get("J", 0.0), c.Get("gear_ratio", 1.0),
                                                      c.Get("motor_sense", 1.0))),
        ke_(Param("Ke")), ra_(Param("Ra")), b_(Param("B")), gear_(Param("gear_ratio")),
        ke_slot_(ParamSlot("Ke")), ra_slot_(ParamSlot("Ra")), b_slot_(ParamSlot("B")),
        gear_slot_(ParamSlot("gear_ratio")) {
    if (!(ke_ > 0.0)) Fail("Ke must be > 0 V*s/rad");
    if (!(ra_ > 0.0)) Fail("Ra must be > 0 ohm");
    if (!(b_ >= 0.0)) Fail("B must be >= 0 N*m*s/rad");
    if (!(Param("J") >= 0.0)) Fail("J must be >= 0 kg*m^2");
    if (!(gear_ > 0.0)) Fail("gear_ratio must be > 0");
    Sense("motor_sense");  // +1 or -1, else an error naming the parameter
    // Row scale: the electrical torque at the nominal speed.
    mutable_state(omega_).residual_scale = ke_ * ke_ * gear_ * gear_ / ra_ * config().omega_nominal;
    DeclareOutput({name() + ".current", "A", "armature current"});
    DeclareOutput({name() + ".electrical_power", "W", "electrical power V_a i"});
    DeclareOutput({name() + ".voltage", "V", "armature voltage"});
  }

  // The parameters are read from the block's tunable slots (so that a trim may
  // free one); the constructor validated their configured values.
  template <typename T>
  void Residual(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* r) const {
    const T& omega = in.x(omega_);
    const T& v = in.ref(input_ref_);
    const T& q_a = in.ref(torque_ref_);
    const T& ke = in.p(ke_slot_);
    const T& ra = in.p(ra_slot_);
    const T& b = in.p(b_slot_);
    const T& gear = in.p(gear_slot_);
    const T inertia = config().rotor_inertia + in.p(drive_inertia_param_);
    const T kr = ke * gear;
    r[0] = inertia * in.xdot(omega_) - ((kr / ra) * (v - kr * omega) - b * gear * gear * omega - q_a);
  }
  template <typename T>
  void Outputs(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* y) const {
    const T& v = in.ref(input_ref_);
    const T i = (v - in.p(ke_slot_) * in.p(gear_slot_) * in.x(omega_)) / in.p(ra_slot_);
    y[0] = i;
    y[1] = v * i;
    y[2] = v;
  }

  COLIBRI_AUTODIFF_BLOCK()

  double ke_, ra_, b_, gear_;  // configured values (validation, scales)
  int ke_slot_, ra_slot_, b_slot_, gear_slot_;
};

COLIBRI_DEFINE_AUTODIFF_BLOCK(MalpicaDcMotor)

}  // namespace

COLIBRI_PLUGIN("malpica_dc_motor", "1.1.0",
               COLIBRI_PLUGIN_MODEL(MalpicaDcMotor, "malpica_dc_motor",
                                    "DC motor of the HeliUM report eq. (1), physical signs"))
