#include "colibri/components/mixer.hpp"
#include "colibri/components/sas.hpp"

#include "colibri/core/errors.hpp"

namespace colibri {

Mixer::Mixer(MixerConfig config) : Block(config.name), config_(std::move(config)) {
  const auto& c = config_;
  const long ne = static_cast<long>(c.effectors.size());
  const long ni = static_cast<long>(c.signals.size());
  if (ne == 0) throw ConfigError(name() + ": a mixer needs at least one effector");
  if (c.k.rows() != ne || c.k.cols() != ni)
    throw ConfigError(name() + ": mixer matrix K is " + std::to_string(c.k.rows()) + " x " +
                      std::to_string(c.k.cols()) + " but there are " + std::to_string(ne) +
                      " effectors and " + std::to_string(ni) + " inputs (K must be " +
                      std::to_string(ne) + " x " + std::to_string(ni) + ")");
  if (c.bias.size() != ne)
    throw ConfigError(name() + ": bias has " + std::to_string(c.bias.size()) +
                      " entries, one per effector (" + std::to_string(ne) + ") is required");
  if (!c.k.allFinite() || !c.bias.allFinite())
    throw ConfigError(name() + ": K and b must be finite");
  for (long i = 0; i < ne; ++i) {
    const EffectorSpec& e = c.effectors[i];
    if (!(e.lower < e.upper))
      throw ConfigError(name() + ": effector '" + e.name + "' has lower limit >= upper limit");
    StateSpec s;
    s.name = e.name;
    s.unit = e.unit;
    s.kind = StateKind::kAlgebraic;
    s.initial = std::min(std::max(c.bias[i], e.lower), e.upper);
    s.scale = std::max(1e-3, std::abs(c.bias[i]));
    s.residual_scale = s.scale;
    s.lower = e.lower;
    s.upper = e.upper;
    s.description = "effector command";
    s.effector = true;  // promoted to an input by a linearization with effector inputs
    DeclareState(s);
  }
  for (const auto& sig : c.signals) DeclareRef(sig);
}

COLIBRI_DEFINE_AUTODIFF_BLOCK(Mixer)

Sas::Sas(SasConfig config) : Block(config.name), config_(std::move(config)) {
  const auto& c = config_;
  const long ni = static_cast<long>(c.inputs.size());
  const long ny = static_cast<long>(c.feedback.size());
  if (ni == 0) throw ConfigError(name() + ": the SAS needs at least one pilot input");
  if (c.gains.rows() != ni || c.gains.cols() != ny)
    throw ConfigError(name() + ": SAS gain matrix is " + std::to_string(c.gains.rows()) + " x " +
                      std::to_string(c.gains.cols()) + " but must be inputs x feedback = " +
                      std::to_string(ni) + " x " + std::to_string(ny));
  if (!c.gains.allFinite()) throw ConfigError(name() + ": SAS gains must be finite");
  DeclareParam({EngageParam(), "-", c.engaged ? 1.0 : 0.0, "SAS engagement (1 on, 0 off)"});
  for (const auto& y : c.feedback)
    DeclareParam({ReferenceParam(y), "", 0.0, "SAS reference value (stored from trim)"});
  for (const auto& in : c.inputs) {
    StateSpec s;
    s.name = SignalName(in);
    s.unit = "-";
    s.kind = StateKind::kAlgebraic;
    s.description = "augmented pilot signal";
    DeclareState(s);
  }
  for (const auto& in : c.inputs) DeclareRef(in);
  for (const auto& y : c.feedback) DeclareRef(y);
  // The trim solves with the feedback off and stores the references from its
  // solution; a bare-airframe linear model switches the feedback off.
  BlockFacts& facts = mutable_facts();
  facts.engage_param = EngageParam();
  for (const auto& y : c.feedback) facts.trim_references.emplace_back(y, ReferenceParam(y));
}

COLIBRI_DEFINE_AUTODIFF_BLOCK(Sas)

}  // namespace colibri
