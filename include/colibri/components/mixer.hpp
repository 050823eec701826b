#pragma once
/// @file
/// `Mixer`: pilot inputs δ to effector commands through the extended mixer
/// matrix and bias of the report's Fig. 5 (SPEC §4):
///
///     e = K δ + b          (time marching: e = sat(K δ + b, e_min, e_max))
///
/// Each effector is an algebraic state named after the block it drives
/// (`rotor3.omega`, `rotor3.omega_squared`, `motor3.voltage`, `rotor3.theta0`,
/// `rotor3.theta1c`, `rotor3.theta1s`, ...), so the driven block reads it by
/// name. Effector limits bound the trim unknowns (an effector at its limit is a
/// failed trim) and saturate only in time marching. The states are declared
/// effectors (StateSpec::effector): a linearization with effector inputs
/// promotes them to inputs, trim.json lists them.
///
/// | owns (algebraic) | one state per effector                                  |
/// | reads            | the pilot signals (inputs `lat lon col ped`, or SAS outputs) |

#include <string>
#include <vector>

#include "colibri/core/block.hpp"

namespace colibri {

struct EffectorSpec {
  std::string name;  ///< e.g. "rotor1.omega"
  std::string unit;  ///< e.g. "rad/s"
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

struct MixerConfig {
  std::string name = "mixer";
  std::vector<std::string> signals;     ///< pilot signals read, in the column order of K
  std::vector<EffectorSpec> effectors;  ///< rows of K
  Eigen::MatrixXd k;                    ///< effectors × signals
  Eigen::VectorXd bias;                 ///< effectors
};

class Mixer final : public Block {
 public:
  explicit Mixer(MixerConfig config);
  std::string type_name() const override { return "Mixer"; }
  const MixerConfig& config() const { return config_; }

  template <typename T>
  void Residual(const EvalContext& ctx, const LocalView<T>& in, T* r) const;
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}

  COLIBRI_AUTODIFF_BLOCK()

  MixerConfig config_;
};

template <typename T>
void Mixer::Residual(const EvalContext& ctx, const LocalView<T>& in, T* r) const {
  const int ne = static_cast<int>(config_.effectors.size());
  const int ni = static_cast<int>(config_.signals.size());
  for (int i = 0; i < ne; ++i) {
    T cmd = T(config_.bias[i]);
    for (int j = 0; j < ni; ++j)
      if (config_.k(i, j) != 0.0) cmd += config_.k(i, j) * in.ref(j);
    if (ctx.saturate_effectors) {
      const EffectorSpec& e = config_.effectors[i];
      if (ValueOf(cmd) > e.upper) cmd = T(e.upper);
      if (ValueOf(cmd) < e.lower) cmd = T(e.lower);
    }
    r[i] = in.x(i) - cmd;
  }
}

}  // namespace colibri

#include "colibri/registry/component.hpp"

namespace colibri {

/// A parsed `<colibri:mixer>` (src/components/mixer_element.cpp):
///
///     <colibri:mixer [name="mixer"] inputs="lat lon col ped">
///       <colibri:effector name="rotor1.omega" [unit] bias="..." [min] [max] gains="..."/>  one per row
///     </colibri:mixer>
///
/// Its pilot inputs are aircraft inputs (declared first); it is built after
/// the blocks it commands, whose declared commands (CommandSpec) give each
/// effector's dimension — the unit of its gains, bias and limits — and range,
/// and after a controller that routes its inputs (BuildContext::Routed).
struct MixerElement final : Component {
  struct Row {
    std::string name, unit;
    double bias = 0.0;
    bool has_min = false, has_max = false;
    double min = 0.0, max = 0.0;  // as written, in `unit`
    std::vector<double> gains;    // as written, in `unit`
    SourceLocation where;
  };
  std::string name = "mixer";
  std::vector<std::string> inputs;
  std::vector<Row> rows;
  int build_stage() const override { return build_order::kMixer; }
  int block_rank() const override { return block_rank::kMixer; }
  void Declare(BuildContext& ctx) const override;
  void Build(BuildContext& ctx) const override;
};

}  // namespace colibri
