#pragma once
/// @file
/// `PropulsionModel`: a block that turns an input (a voltage, a current, a
/// throttle) and the aerodynamic torque its rotor requires, Q_A, into the rotor
/// speed Ω as a differential state (SPEC §2.2, §3 speed mode `state`, §8).
///
/// Every propulsion model owns `<name>.omega` [rad/s] first (more states may
/// follow, e.g. an armature current), reads its input signal (by default
/// `<name>.voltage`: a mixer effector, a pilot input or a parameter) and
/// `<rotor>.torque` (Q_A ≥ 0, the rotor's algebraic state), and owns the
/// parameter `<name>.drive_inertia` [kg m²]: the inertia of its own spinning
/// parts referred to the rotor shaft (J r² for a geared motor). The rotor reads
/// it, so that the rotor block alone owns the angular momentum of everything
/// spinning with Ω, (I_r + J r²) Ω, and its drive reaction on the airframe.
///
/// Every declared model parameter is also a tunable parameter of the block,
/// `<name>.<parameter>` (SI), so that a trim may solve for one — the report
/// chose its notional motor parameters so that the stand trimmed at exactly
/// 2500 RPM (`colibri trim ... --target rotor1.rpm=2500 --free motor1.Ke`).
/// Read them in the residual with `in.p(ParamSlot("Ke"))`.
///
/// Models are written against this class and loaded from shared-library
/// plugins (colibri/plugin/register_plugin.hpp, docs/plugins.md) or linked in.

#include <map>
#include <string>
#include <vector>

#include "colibri/core/block.hpp"
#include "colibri/description/units.hpp"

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

/// Everything a propulsion model is built from.
struct PropulsionConfig {
  std::string name;           ///< block name, e.g. "motor1"
  std::string rotor;          ///< the rotor it drives (reads "<rotor>.torque")
  double rotor_inertia = 0.0; ///< I_r of that rotor [kg m²]
  double omega_nominal = 0.0; ///< rad/s: initial value and scale of Ω
  std::string input;          ///< input signal; empty means "<name>.voltage"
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
  /// declares Ω, the input and torque references, and `<name>.drive_inertia`.
  /// `model` is the registered model name (also the block's type name).
  PropulsionModel(const PropulsionConfig& config, std::string model,
                  const std::vector<PropulsionParamSpec>& specs, double drive_inertia);
  std::string type_name() const override { return model_; }
  const PropulsionConfig& config() const { return config_; }
  /// Name of the speed state, "<name>.omega".
  std::string OmegaName() const { return name() + ".omega"; }
  std::string InputName() const { return input_; }
  std::string DriveInertiaName() const { return name() + ".drive_inertia"; }

 protected:
  /// SI value of a parameter (its default if optional and absent).
  double Param(const char* name) const;
  /// Local index (for `in.p(...)`) of a declared model parameter.
  int ParamSlot(const char* name) const;
  /// Throws ConfigError "<where>: <model> '<name>': <what>".
  [[noreturn]] void Fail(const std::string& what) const;

  /// Local indices: state Ω, references to the input and to Q_A, parameter J r².
  int omega_ = 0;
  int input_ref_ = 0;
  int torque_ref_ = 0;
  int drive_inertia_param_ = 0;

 private:
  PropulsionConfig config_;
  std::string model_;
  std::vector<PropulsionParamSpec> specs_;
  std::string input_;
};

}  // namespace colibri
