#pragma once
/// @file
/// `PropulsionModel`: a block that turns an input (a voltage, a current, a
/// throttle) and the aerodynamic torque its rotor requires, Q_A, into the rotor
/// speed Ω as a differential state (SPEC §2.2, §3 speed mode `state`, §8).
///
/// Every propulsion model owns `<name>.omega` [rad/s] first (more states may
/// follow, e.g. an armature current), reads its input signal (by default
/// `<name>.<input>`, `<name>.voltage` for a model that declares no
/// PropulsionInputSpec: a mixer effector, a pilot input or a parameter) and
/// `<rotor>.torque` (Q_A ≥ 0, the rotor's algebraic state), and owns two
/// parameters that describe its own spinning parts (a motor of inertia J
/// turning at r Ω, r the gear ratio, in the sense s = ±1 relative to the rotor:
/// +1 direct drive, a belt or a gear train that keeps the sense, −1 a single
/// external spur mesh):
///
///   - `<name>.drive_inertia` [kg m²] = J r², the reflected inertia: the
///     kinetic energy ½ J (rΩ)² = ½ (J r²) Ω², so the speed equation reads
///     (I_r + J r²) Ω̇ = r Q_m − Q_A. The model uses it in its own Ω row.
///   - `<name>.drive_momentum` [kg m²] = s J r, the angular momentum of those
///     parts per unit rotor speed along the rotor's shaft: J (s r Ω). The rotor
///     reads it, so that the rotor block alone owns the angular momentum of
///     everything spinning with Ω, h = (I_r + s J r) Ω, its gyroscopic moment
///     −ω × h and the drive reaction −(Q_A + (I_r + s J r) Ω̇) on the airframe
///     (the stator, gear-housing and bearing reactions summed). The motor's
///     shaft is taken parallel to the rotor's.
///
/// The two differ for any geared drive (r ≠ 1 or s = −1): taking J r² for the
/// angular momentum gets the drive's share of the gyroscopic moment and of the
/// reaction wrong by the factor s r.
///
/// Every declared model parameter is also a tunable parameter of the block,
/// `<name>.<parameter>` (SI), so that a trim may solve for one — the report
/// chose its notional motor parameters so that the stand trimmed at exactly
/// 2500 RPM (`colibri trim ... --target rotor1.rpm=2500 --free motor1.Ke`).
/// Read them in the residual with `in.p(ParamSlot("Ke"))`.
///
/// The base class declares the block's DriveFacts (the rotor, `<name>.omega`:
/// trim.json lists it among the motors) and its input as a command
/// (CommandSpec from PropulsionConfig's input fields, input_if_unmixed).
///
/// Models are written against this class and loaded from shared-library
/// plugins (colibri/plugin/register_plugin.hpp, docs/plugins.md) or linked in.

#include <limits>
#include <map>
#include <string>
#include <vector>

#include <functional>
#include <memory>

#include "colibri/core/aircraft.hpp"
#include "colibri/core/block.hpp"
#include "colibri/core/units.hpp"
#include "colibri/registry/component.hpp"

namespace colibri {

/// A parameter a propulsion model accepts. Descriptions give it with a unit of
/// its dimension; the model receives the SI value.
struct PropulsionParamSpec {
  const char* name;
  Dimension dimension;
  bool required;
  double default_value;
  const char* description;
};

/// The input a propulsion model reads: its name, dimension and physical range.
/// A model declares it with a static member `static PropulsionInputSpec Input();`
/// (register_plugin.hpp puts it in the plugin's manifest); a model that declares
/// none reads a voltage of any value (`VoltageInput()`), as every model did
/// before the declaration existed. The description parser uses it for the unit
/// of the mixer effector that drives the input (docs/plugins.md), the limits of
/// that effector (which must lie within [min, max] and default to it), and the
/// unit of the aircraft input when no effector drives it.
///
/// A plain aggregate of C types: it crosses the plugin boundary as it is.
struct PropulsionInputSpec {
  /// The default input signal is "<block>.<name>" (a description's `input=`
  /// names another), e.g. "voltage", "throttle", "current_command".
  const char* name;
  Dimension dimension;  ///< kVoltage, kCurrent, kNone (dimensionless: a throttle), ...
  double min;           ///< lower end of the physical range [SI], -infinity if none
  double max;           ///< upper end [SI], +infinity if none
  const char* description;  ///< one line, e.g. "ESC throttle command"
};

/// A voltage input "<block>.voltage" in [min, max] V (unbounded by default):
/// what a model that declares no input reads.
inline PropulsionInputSpec VoltageInput(double min = -std::numeric_limits<double>::infinity(),
                                        double max = std::numeric_limits<double>::infinity(),
                                        const char* description = "input voltage") {
  return {"voltage", Dimension::kVoltage, min, max, description};
}
/// A dimensionless throttle "<block>.throttle" in [0, 1] (0 off, 1 full).
inline PropulsionInputSpec ThrottleInput(
    const char* description = "throttle command, 0 (off) to 1 (full)") {
  return {"throttle", Dimension::kNone, 0.0, 1.0, description};
}
/// A current command "<block>.current_command" in [min, max] A.
inline PropulsionInputSpec CurrentInput(double min = -std::numeric_limits<double>::infinity(),
                                        double max = std::numeric_limits<double>::infinity(),
                                        const char* description = "commanded current") {
  return {"current_command", Dimension::kCurrent, min, max, description};
}

/// The drive's own spinning parts as the speed equation and the rotor see them
/// (see above). Both are configured values: a trim that frees J, r or the
/// sense does not change them.
struct DriveInertia {
  double reflected = 0.0;  ///< J r² [kg m²], in the speed equation
  double momentum = 0.0;   ///< s J r [kg m²], angular momentum per unit rotor speed

  /// A motor of inertia J [kg m²] geared r : 1 (motor speed / rotor speed),
  /// turning in the sense s (+1 or −1) relative to the rotor.
  static DriveInertia Geared(double j, double gear_ratio, double sense) {
    return {j * gear_ratio * gear_ratio, sense * j * gear_ratio};
  }
  /// A motor of inertia J on the rotor's shaft (r = 1, s = +1).
  static DriveInertia Direct(double j) { return {j, j}; }
};

/// Everything a propulsion model is built from.
struct PropulsionConfig {
  std::string name;           ///< block name, e.g. "motor1"
  std::string rotor;          ///< the rotor it drives (reads "<rotor>.torque")
  /// The state read as the load torque on the shaft; empty: "<rotor>.torque"
  /// (Q_A). An individual-blade rotor's is "<rotor>.load_torque": Q_A plus the
  /// blades' inertial torque beyond their nominal polar inertia (flap Coriolis),
  /// blade_element_rotor.hpp.
  std::string load_torque;
  double rotor_inertia = 0.0; ///< I_r of that rotor [kg m²]
  double omega_nominal = 0.0; ///< rad/s: initial value and scale of Ω
  /// Input signal. Empty: "<name>.<input name>" of the model's declared
  /// PropulsionInputSpec when created through a PluginRegistry (which fills it
  /// in), "<name>.voltage" when the model is constructed directly.
  std::string input;
  /// The input's declaration (dimension, physical range, e.g. "throttle [-]
  /// in [0, 1]"), which the model declares as a command it reads
  /// (CommandSpec, input_if_unmixed): filled in by the PluginRegistry from the
  /// model's manifest; a model constructed directly reads a voltage of any value.
  Dimension input_dimension = Dimension::kVoltage;
  double input_min = -std::numeric_limits<double>::infinity();
  double input_max = std::numeric_limits<double>::infinity();
  std::string input_declared = "voltage [V], any value";
  std::map<std::string, double> params;  ///< SI values by parameter name
  std::string where;          ///< "file:line: <element>" of the declaration, if any

  /// A parameter's given SI value, or `otherwise` (for the arguments of the
  /// PropulsionModel constructor, which runs before Param() is available).
  double Get(const std::string& key, double otherwise) const {
    auto it = params.find(key);
    return it == params.end() ? otherwise : it->second;
  }
};

class PropulsionModel : public Block {
 public:
  /// Validates `config.params` against `specs` (unknown or missing parameters
  /// are errors naming the model, the parameter and the accepted ones) and
  /// declares Ω, the input and torque references, `<name>.drive_inertia`
  /// (= drive.reflected) and `<name>.drive_momentum` (= drive.momentum).
  /// `model` is the registered model name (also the block's type name).
  PropulsionModel(const PropulsionConfig& config, std::string model,
                  const std::vector<PropulsionParamSpec>& specs, DriveInertia drive);
  std::string type_name() const override { return model_; }
  const PropulsionConfig& config() const { return config_; }
  /// Name of the speed state, "<name>.omega".
  std::string OmegaName() const { return name() + ".omega"; }
  std::string InputName() const { return input_; }
  std::string DriveInertiaName() const { return name() + ".drive_inertia"; }
  std::string DriveMomentumName() const { return name() + ".drive_momentum"; }

 protected:
  /// SI value of a parameter (its default if optional and absent).
  double Param(const char* name) const;
  /// Local index (for `in.p(...)`) of a declared model parameter.
  int ParamSlot(const char* name) const;
  /// Throws ConfigError "<where>: <model> '<name>': <what>".
  [[noreturn]] void Fail(const std::string& what) const;
  /// The configured value of a sense parameter (e.g. "motor_sense"): +1 or −1
  /// exactly, anything else a ConfigError naming the model and the parameter.
  double Sense(const char* param) const;

  /// Local indices: state Ω, references to the input and to Q_A, parameters
  /// J r² (reflected inertia) and s J r (angular momentum per unit Ω).
  int omega_ = 0;
  int input_ref_ = 0;
  int torque_ref_ = 0;
  int drive_inertia_param_ = 0;
  int drive_momentum_param_ = 0;

 private:
  PropulsionConfig config_;
  std::string model_;
  std::vector<PropulsionParamSpec> specs_;
  std::string input_;
};

class ComponentKind;

/// A propulsion model as a description sees it: what its plugin's manifest
/// declares (PluginRegistry fills it in).
struct PropulsionModelDeclaration {
  std::string name, description;
  std::string library;  ///< "path (plugin name version)", for messages
  /// The parameters (their strings point into the plugin, which stays loaded
  /// while the kind made from this declaration lives).
  std::vector<PropulsionParamSpec> params;
  std::string input_name = "voltage";
  Dimension input_dimension = Dimension::kVoltage;
  double input_min = -std::numeric_limits<double>::infinity();
  double input_max = std::numeric_limits<double>::infinity();
  std::string input_description;
  /// e.g. "throttle [-] in [0, 1]", "voltage [V], any value", "voltage [V] >= 0".
  std::string DescribeInput() const;
};

/// The component kind of `<colibri:propulsion model="<declaration.name>">`
/// (the element's syntax: docs/aircraft-format.md): reads the element against
/// the model's parameters, and builds the block with `create` after the rotor
/// it drives, taking that rotor's inertia, load-torque state and nominal speed
/// from its RotorFacts.
/// The ElementSpec of `<colibri:propulsion model="<declaration.name>">`: the
/// attributes every propulsion model shares and the model's parameters.
ElementSpec PropulsionElementSpec(const PropulsionModelDeclaration& declaration);

std::shared_ptr<const ComponentKind> MakePropulsionKind(
    PropulsionModelDeclaration declaration,
    std::function<BlockPtr(const PropulsionConfig&)> create);

}  // namespace colibri

#include "colibri/registry/component.hpp"

namespace colibri {

/// A parsed `<colibri:propulsion name rotor model [input]>` with the model's
/// `<colibri:param>`s (src/components/propulsion_element.cpp). Built after
/// the rotor it drives: the rotor's RotorFacts give the inertia, the load
/// torque state and the nominal speed.
struct PropulsionElement final : Component {
  PropulsionModelDeclaration model;
  PropulsionConfig config;  ///< rotor_inertia, load_torque, omega_nominal set at the build
  std::function<BlockPtr(const PropulsionConfig&)> create;
  int build_stage() const override { return build_order::kDrive; }
  int block_rank() const override { return block_rank::kDrive; }
  void Build(BuildContext& ctx) const override;
};

}  // namespace colibri
