#pragma once
// BatteryPack: a battery that feeds the motors' ESCs, with its state of charge
// (an out-of-tree component kind: docs/plugins.md, "Component kinds").
//
// The pack is an open-circuit voltage source behind an internal resistance, an
// equivalent circuit of the simplest kind (Tremblay, Dessaint and Dekkiche, "A
// Generic Battery Model for the Dynamic Simulation of Hybrid Electric
// Vehicles", IEEE VPPC 2007, without their exponential and polarisation
// terms), with an open-circuit voltage linear in the state of charge:
//
//     V_oc(soc) = V_empty + (V_full − V_empty) soc                          (1)
//     V         = V_oc(soc) − R_int I_bus                                   (2)
//     Q d(soc)/dt = −I_bus                                                  (3)
//
// soc ∈ (0, 1] is the state of charge, Q the capacity [C] (1 A h = 3600 C),
// V the terminal (bus) voltage, R_int the internal resistance. The bus
// current is what the loads draw. Each load k is a motor behind an ideal ESC
// with throttle δ_k ∈ [0, 1] (esc_dc_motor.hpp): the ESC applies δ_k V to the
// motor, whose armature current is i_k, and loses nothing, so V I_bus =
// Σ_k (δ_k V) i_k, that is
//
//     I_bus = Σ_k δ_k i_k.                                                  (4)
//
// In a steady state (a trim) soc cannot be steady while current flows: trim
// with `--free-derivative <name>.soc`, which holds soc at its initial value and
// solves (3) for the discharge rate d(soc)/dt = −I_bus/Q.
//
// Element (the kind's ElementSpec, battery_pack.cpp; `colibri plugins` lists it):
//
//     <colibri:battery name="pack" loads="motor1 motor2">
//       <colibri:param name="capacity" value="5" unit="A*h"/>            Q, required, > 0
//       <colibri:param name="voltage_full" value="16.8" unit="V"/>       V_oc at soc = 1, required
//       <colibri:param name="voltage_empty" value="13.2" unit="V"/>      V_oc at soc = 0, required,
//                                                                        0 <= V_empty < V_full
//       <colibri:param name="internal_resistance" value="20" unit="mohm"/>  R_int >= 0, default 0
//       <colibri:param name="state_of_charge" value="0.9"/>             initial soc in (0, 1], default 1
//     </colibri:battery>
//
// `loads` names the propulsion blocks the pack feeds (white-space separated):
// each must be a motor that declares itself a battery load (BatteryLoad below;
// esc_dc_motor does), and each reads its supply voltage from the signal
// `<motor>.supply_voltage`.
//
// Why per-motor supply states: a propulsion model is configured by numbers
// only (the <colibri:param>s of its <colibri:propulsion> element), so a motor
// cannot be told the battery's name. It reads `<motor>.supply_voltage`, a
// command (an aircraft input, a fixed supply, when no battery feeds it), and
// the battery that lists it among its loads owns that signal — as a mixer owns
// the effector states named after the signals it drives — as an algebraic
// state equal to the bus voltage (ideal wiring: a lead resistance would go in
// its row).
//
// States, in this order (residual rows alike):
//
//     <name>.soc                 [-]  differential   r = Q d(soc)/dt + I_bus        (3)
//     <name>.voltage             [V]  algebraic      r = V − (V_oc(soc) − R_int I_bus) (1, 2)
//     <load_k>.supply_voltage    [V]  algebraic      r = v_k − V   (one per load, in `loads` order)
//
// Parameters (tunable: a trim may free one): <name>.capacity [C],
// <name>.voltage_full [V], <name>.voltage_empty [V], <name>.internal_resistance [ohm].
// References: per load, its throttle δ_k and its armature current i_k (the
// motor's algebraic state <load_k>.current).
// Outputs: <name>.current I_bus [A], <name>.power V I_bus [W] (delivered at the
// terminals), <name>.open_circuit_voltage V_oc [V], <name>.heat R_int I_bus² [W].

#include <string>
#include <vector>

#include <colibri/core/block.hpp>
#include <colibri/registry/component.hpp>

namespace battery_example {

/// What a battery needs to know of a motor it feeds: implemented by the
/// motors of this plugin (esc_dc_motor).
class BatteryLoad {
 public:
  virtual ~BatteryLoad() = default;
  /// The signal the motor reads as its throttle δ [-].
  virtual std::string ThrottleSignal() const = 0;
  /// Its armature current state i [A] (algebraic).
  virtual std::string CurrentState() const = 0;
  /// The signal it reads as its ESC's supply voltage [V].
  virtual std::string SupplySignal() const = 0;
};

struct BatteryConfig {
  std::string name;
  struct Load {
    std::string block;     ///< the motor's block name
    std::string throttle;  ///< δ_k
    std::string current;   ///< i_k
    std::string supply;    ///< the state this battery owns for it
  };
  std::vector<Load> loads;
  double capacity = 0.0;             ///< Q [C]
  double voltage_full = 0.0;         ///< V_oc(1) [V]
  double voltage_empty = 0.0;        ///< V_oc(0) [V]
  double internal_resistance = 0.0;  ///< R_int [ohm]
  double state_of_charge = 1.0;      ///< initial soc [-]
};

class BatteryPack final : public colibri::Block {
 public:
  /// Throws colibri::ConfigError naming the battery for a configuration out of range.
  explicit BatteryPack(const BatteryConfig& config);
  std::string type_name() const override { return "battery"; }
  const BatteryConfig& config() const { return config_; }

  template <typename T>
  void Residual(const colibri::EvalContext& ctx, const colibri::LocalView<T>& in, T* r) const;
  template <typename T>
  void Outputs(const colibri::EvalContext& ctx, const colibri::LocalView<T>& in, T* y) const;

  COLIBRI_AUTODIFF_BLOCK()

  BatteryConfig config_;
  int soc_ = 0, voltage_ = 1, first_supply_ = 2;                    // states
  int capacity_ = 0, v_full_ = 1, v_empty_ = 2, resistance_ = 3;  // parameters
  int first_ref_ = 0;  // throttle_k at first_ref_ + 2k, current_k at first_ref_ + 2k + 1
};

/// The kind of <colibri:battery>: a static object (COLIBRI_PLUGIN_KIND).
const colibri::ComponentKind* BatteryKind();

}  // namespace battery_example
