// Test plugin (tests/plugin/throttle_input_test.cpp): two small propulsion
// models that read something other than a voltage, so that the input each
// model declares (PropulsionInputSpec, register_plugin.hpp) can be tested
// through the description parser.
//
// test_throttle_motor: a DC motor (back-EMF constant K_e, resistance R_m,
// direct drive, no inertia of its own) behind an ideal ESC fed by a battery of
// voltage V_b. The input is the throttle δ, dimensionless in [0, 1]: the ESC
// applies δ V_b to the motor, so
//
//     I_r Ω̇ = K_e (δ V_b − K_e Ω)/R_m − Q_A                            (1)
//
// and in a steady state δ = (K_e Ω + R_m Q_A/K_e)/V_b.
//
// test_current_motor: a current-controlled motor (torque constant K_t): the
// input is the commanded current i in A, the torque K_t i, so
//
//     I_r Ω̇ = K_t i − Q_A.                                             (2)
//
// Not shipped: built into a folder of its own (tests/CMakeLists.txt), never
// into the build's plugin folder.

#include <colibri/plugin/register_plugin.hpp>

namespace {

using colibri::Dimension;

class ThrottleMotor final : public colibri::PropulsionModel {
 public:
  static const std::vector<colibri::PropulsionParamSpec>& Parameters() {
    static const std::vector<colibri::PropulsionParamSpec> p = {
        {"Vb", Dimension::kVoltage, true, 0.0, "battery voltage V_b"},
        {"Ke", Dimension::kBackEmf, true, 0.0, "back-EMF (= torque) constant K_e"},
        {"Rm", Dimension::kResistance, true, 0.0, "winding resistance R_m"},
    };
    return p;
  }
  static colibri::PropulsionInputSpec Input() {
    return colibri::ThrottleInput("ESC throttle: the motor sees throttle x Vb");
  }

  explicit ThrottleMotor(const colibri::PropulsionConfig& c)
      : PropulsionModel(c, "test_throttle_motor", Parameters(), colibri::DriveInertia{}),
        vb_(ParamSlot("Vb")),
        ke_(ParamSlot("Ke")),
        rm_(ParamSlot("Rm")) {
    if (!(Param("Vb") > 0.0)) Fail("Vb must be > 0 V");
    if (!(Param("Ke") > 0.0)) Fail("Ke must be > 0 V*s/rad");
    if (!(Param("Rm") > 0.0)) Fail("Rm must be > 0 ohm");
    mutable_state(omega_).residual_scale =
        Param("Ke") * Param("Ke") / Param("Rm") * config().omega_nominal;
    DeclareOutput({name() + ".current", "A", "motor current (throttle Vb - Ke omega)/Rm"});
  }

  template <typename T>
  void Residual(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* r) const {
    const T& ke = in.p(ke_);
    const T current = (in.ref(input_ref_) * in.p(vb_) - ke * in.x(omega_)) / in.p(rm_);
    r[omega_] =
        config().rotor_inertia * in.xdot(omega_) - (ke * current - in.ref(torque_ref_));  // (1)
  }
  template <typename T>
  void Outputs(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* y) const {
    y[0] = (in.ref(input_ref_) * in.p(vb_) - in.p(ke_) * in.x(omega_)) / in.p(rm_);
  }

  COLIBRI_AUTODIFF_BLOCK()

 private:
  int vb_, ke_, rm_;
};

COLIBRI_DEFINE_AUTODIFF_BLOCK(ThrottleMotor)

class CurrentMotor final : public colibri::PropulsionModel {
 public:
  static const std::vector<colibri::PropulsionParamSpec>& Parameters() {
    static const std::vector<colibri::PropulsionParamSpec> p = {
        {"Kt", Dimension::kBackEmf, true, 0.0, "torque constant K_t"}};
    return p;
  }
  static colibri::PropulsionInputSpec Input() {
    return colibri::CurrentInput(0.0, 60.0, "commanded phase current, 0 to 60 A");
  }

  explicit CurrentMotor(const colibri::PropulsionConfig& c)
      : PropulsionModel(c, "test_current_motor", Parameters(), colibri::DriveInertia{}),
        kt_(ParamSlot("Kt")) {
    if (!(Param("Kt") > 0.0)) Fail("Kt must be > 0 N*m/A");
  }

  template <typename T>
  void Residual(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* r) const {
    r[omega_] = config().rotor_inertia * in.xdot(omega_) -
                (in.p(kt_) * in.ref(input_ref_) - in.ref(torque_ref_));  // (2)
  }
  template <typename T>
  void Outputs(const colibri::EvalContext&, const colibri::LocalView<T>&, T*) const {}

  COLIBRI_AUTODIFF_BLOCK()

 private:
  int kt_;
};

COLIBRI_DEFINE_AUTODIFF_BLOCK(CurrentMotor)

}  // namespace

COLIBRI_PLUGIN("test_input_motors", "1.0.0",
               COLIBRI_PLUGIN_MODEL(ThrottleMotor, "test_throttle_motor",
                                    "DC motor behind an ESC on a battery; input: throttle"),
               COLIBRI_PLUGIN_MODEL(CurrentMotor, "test_current_motor",
                                    "current-controlled motor; input: current"))
