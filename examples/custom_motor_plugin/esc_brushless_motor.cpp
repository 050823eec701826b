// esc_brushless_motor: a brushless DC motor behind an electronic speed
// controller (ESC), direct drive, written as a colibri propulsion plugin. It is
// the example of docs/plugins.md and is built out of the colibri tree.
//
// Model (SI units). The input u is the voltage the flight controller asks the
// ESC for (throttle times battery voltage). The ESC does not apply it at once:
// its averaged output voltage v follows u with a time constant τ (PWM
// filtering and the ESC's own command smoothing), a first-order lag
//
//     τ v̇ = u − v                                                      (1)
//
// The motor, seen from its phase terminals as a DC machine with back-EMF
// constant K_e (K_e [V s/rad] = 60 / (2π K_v) with K_v in rpm/V) and winding
// resistance R_m, with the winding inductance neglected (its time constant
// L/R_m is far below τ and the mechanical one), draws
//
//     i = (v − K_e Ω) / R_m
//
// and produces the torque K_e i. Newton's second law about the shaft, with the
// rotor's inertia I_r, the motor's own rotating inertia J (direct drive: it
// spins at Ω in the rotor's sense, so both its reflected inertia and its
// angular momentum per unit speed are J, DriveInertia::Direct) and the torque the rotor
// requires Q_A (≥ 0 when the rotor absorbs power):
//
//     (I_r + J) Ω̇ = K_e (v − K_e Ω) / R_m − Q_A                         (2)
//
// The states are Ω (first, as every propulsion model) and v. In a steady state
// v = u and K_e i = Q_A: the command that holds a speed Ω against Q_A is
// u = K_e Ω + R_m Q_A / K_e. Energy: v i = Q_A Ω + i² R_m + d/dt(½ (I_r + J) Ω²).
// At a fixed u the Jacobian of (1)–(2) is triangular, with the eigenvalues
// −(K_e²/R_m + ∂Q_A/∂Ω)/(I_r + J) and −1/τ: stable whenever ∂Q_A/∂Ω ≥ 0.
//
// Residual rows are written once as templates on the scalar, so colibri
// differentiates them exactly with ceres::Jet (COLIBRI_AUTODIFF_BLOCK).

#include <colibri/plugin/register_plugin.hpp>

#include <limits>

namespace {

using colibri::Dimension;

class EscBrushlessMotor final : public colibri::PropulsionModel {
 public:
  static const std::vector<colibri::PropulsionParamSpec>& Parameters() {
    static const std::vector<colibri::PropulsionParamSpec> p = {
        {"Ke", Dimension::kBackEmf, true, 0.0,
         "back-EMF (= torque) constant K_e = 60/(2 pi K_v); 1000/K_v in V/krpm"},
        {"Rm", Dimension::kResistance, true, 0.0, "winding resistance R_m"},
        {"tau", Dimension::kTime, false, 0.02, "ESC output time constant"},
        {"J", Dimension::kInertia, false, 0.0, "inertia of the motor's rotating parts"},
    };
    return p;
  }
  // The input the model reads, declared for the description parser: the
  // voltage asked of the ESC, u >= 0 V (the ESC does not reverse). A mixer
  // effector driving it takes a voltage unit (V, mV) and limits within
  // [0, +inf) V; `colibri plugins` prints the declaration. (A throttle command
  // would be colibri::ThrottleInput(): dimensionless, in [0, 1].)
  static colibri::PropulsionInputSpec Input() {
    return colibri::VoltageInput(0.0, std::numeric_limits<double>::infinity(),
                                 "voltage asked of the ESC, u = throttle x battery voltage");
  }

  explicit EscBrushlessMotor(const colibri::PropulsionConfig& c)
      : PropulsionModel(c, "esc_brushless_motor", Parameters(),
                        colibri::DriveInertia::Direct(c.Get("J", 0.0))),
        ke_(Param("Ke")), rm_(Param("Rm")), tau_(Param("tau")), ke_slot_(ParamSlot("Ke")),
        rm_slot_(ParamSlot("Rm")), tau_slot_(ParamSlot("tau")) {
    if (!(ke_ > 0.0)) Fail("Ke must be > 0 V*s/rad");
    if (!(rm_ > 0.0)) Fail("Rm must be > 0 ohm");
    if (!(tau_ > 0.0)) Fail("tau must be > 0 s");
    if (!(Param("J") >= 0.0)) Fail("J must be >= 0 kg*m^2");
    const double emf = ke_ * config().omega_nominal;  // back-EMF at the nominal speed [V]
    // Row (2) is a torque: scale it by the electrical torque of one back-EMF.
    mutable_state(omega_).residual_scale = ke_ * emf / rm_;
    colibri::StateSpec v;
    v.name = name() + ".esc_voltage";
    v.unit = "V";
    v.kind = colibri::StateKind::kDifferential;
    v.initial = emf;  // a good first guess: the no-load voltage at the nominal speed
    v.scale = emf;
    v.residual_scale = emf;  // row (1) is a voltage
    v.description = "ESC output voltage (first-order lag of the command)";
    esc_voltage_ = DeclareState(v);
    DeclareOutput({name() + ".current", "A", "motor current (v - Ke omega)/Rm"});
    DeclareOutput({name() + ".electrical_power", "W", "power drawn from the ESC, v i"});
  }

  template <typename T>
  void Residual(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* r) const {
    const T& omega = in.x(omega_);
    const T& v = in.x(esc_voltage_);
    const T& u = in.ref(input_ref_);
    const T& q_a = in.ref(torque_ref_);
    // Parameters are read from the block's tunable slots, so that a trim may
    // solve for one (e.g. --free motor1.Ke with a target speed).
    const T& ke = in.p(ke_slot_);
    const T inertia = config().rotor_inertia + in.p(drive_inertia_param_);
    const T current = (v - ke * omega) / in.p(rm_slot_);
    r[omega_] = inertia * in.xdot(omega_) - (ke * current - q_a);          // (2)
    r[esc_voltage_] = in.p(tau_slot_) * in.xdot(esc_voltage_) - (u - v);  // (1)
  }
  template <typename T>
  void Outputs(const colibri::EvalContext&, const colibri::LocalView<T>& in, T* y) const {
    const T& v = in.x(esc_voltage_);
    const T current = (v - in.p(ke_slot_) * in.x(omega_)) / in.p(rm_slot_);
    y[0] = current;
    y[1] = v * current;
  }

  COLIBRI_AUTODIFF_BLOCK()

 private:
  double ke_, rm_, tau_;
  int ke_slot_, rm_slot_, tau_slot_;  // local indices of the tunable parameters
  int esc_voltage_ = 1;
};

COLIBRI_DEFINE_AUTODIFF_BLOCK(EscBrushlessMotor)

}  // namespace

COLIBRI_PLUGIN("esc_brushless_motor", "1.0.0",
               COLIBRI_PLUGIN_MODEL(EscBrushlessMotor, "esc_brushless_motor",
                                    "brushless motor (Ke, Rm) behind an ESC with a first-order lag"))
