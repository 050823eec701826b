#pragma once
/// @file
/// `Sas`: stability augmentation by feedback of body states to the pilot
/// signals (SPEC §4):
///
///     δ = δ_pilot − k_engage · K_sas (y − y_ref)
///
/// The augmented signals are algebraic states `<sas>.<input>` that the mixer
/// reads. y_ref are parameters `<sas>.ref.<state>`, stored from the trim (the
/// trim itself is solved with the SAS term zero). `<sas>.engage` (1 on, 0 off)
/// is a parameter: a bare-airframe linear model sets it to zero. Because a δ may
/// drive rotor speed, the SAS closes a loop through Ω (report §3.2). The
/// trim and the linearization find these by what the SAS declares
/// (BlockFacts::engage_param, trim_references), not by its type.
///
/// | owns (algebraic) | sas.<input> for each pilot input             |
/// | params           | sas.engage, sas.ref.<state> for each fed-back state |
/// | reads            | the pilot inputs and the fed-back states     |

#include <string>
#include <vector>

#include "colibri/core/block.hpp"

namespace colibri {

struct SasConfig {
  std::string name = "sas";
  std::vector<std::string> inputs;    ///< pilot inputs, e.g. lat lon col ped
  std::vector<std::string> feedback;  ///< fed-back states, e.g. body.p body.q body.r
  Eigen::MatrixXd gains;              ///< inputs × feedback
  bool engaged = true;
};

class Sas final : public Block {
 public:
  explicit Sas(SasConfig config);
  std::string type_name() const override { return "Sas"; }
  const SasConfig& config() const { return config_; }
  /// Name of the augmented signal that replaces pilot input `input`.
  std::string SignalName(const std::string& input) const { return name() + "." + input; }
  std::string EngageParam() const { return name() + ".engage"; }
  std::string ReferenceParam(const std::string& state) const { return name() + ".ref." + state; }

  template <typename T>
  void Residual(const EvalContext& ctx, const LocalView<T>& in, T* r) const;
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}

  COLIBRI_AUTODIFF_BLOCK()

  SasConfig config_;
};

template <typename T>
void Sas::Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
  const int ni = static_cast<int>(config_.inputs.size());
  const int ny = static_cast<int>(config_.feedback.size());
  const T& engage = in.p(0);
  for (int i = 0; i < ni; ++i) {
    T fb = T(0);
    for (int j = 0; j < ny; ++j)
      if (config_.gains(i, j) != 0.0) fb += config_.gains(i, j) * (in.ref(ni + j) - in.p(1 + j));
    r[i] = in.x(i) - (in.ref(i) - engage * fb);
  }
}

}  // namespace colibri

#include "colibri/registry/component.hpp"

namespace colibri {

/// A parsed `<colibri:sas>` (src/components/sas_element.cpp):
///
///     <colibri:sas [name="sas"] feedback="body.p body.q body.r" [engaged="true"]>
///       <colibri:gains input="lat" values="..."/>   one per pilot input fed back to
///     </colibri:sas>
///
/// It sits between the pilot inputs and their readers: built after the pilot
/// inputs are declared and before the mixer, it routes each input `in` to its
/// own signal `<sas>.in`.
struct SasElement final : Component {
  SasConfig config;  ///< inputs and gains' rows filled at the build
  std::vector<std::pair<std::string, std::vector<double>>> gains;  ///< input -> row
  std::vector<SourceLocation> gains_where;
  int build_stage() const override { return build_order::kController; }
  int block_rank() const override { return block_rank::kController; }
  void Build(BuildContext& ctx) const override;
};

}  // namespace colibri
