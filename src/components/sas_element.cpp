// <colibri:sas> (sas.hpp): the stability augmentation system's element.

#include "colibri/components/sas.hpp"
#include "colibri/core/errors.hpp"

namespace colibri {

namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

ElementSpec SasSpec() {
  ElementSpec s;
  s.element = "colibri:sas";
  s.doc = "Stability augmentation between the pilot inputs and the mixer: delta = delta_pilot - "
          "engage K (y - y_ref), references stored from the trim (Sas). Needs a <colibri:mixer>.";
  s.unique = true;
  s.attributes = {{"name", false, "a name (default sas)", "the SAS's block name"},
                  {"feedback", true, "white-space separated state names", "the fed-back states y"},
                  {"engaged", false, "true (default), false", "the engage parameter's value"}};
  ElementSpec g;
  g.element = "colibri:gains";
  g.doc = "One row of K_sas: the gains from the fed-back states to one pilot input.";
  g.attributes = {{"input", true, "a pilot input of the mixer", "the row"},
                  {"values", true, "one number per fed-back state", "the gains"}};
  s.children = {g};
  return s;
}

std::unique_ptr<Component> ParseSas(const ElementReader& e, DescriptionContext& ctx) {
  auto c = std::make_unique<SasElement>();
  c->config.name = e.Attr("name", "sas");
  c->block_names = {c->config.name};
  c->config.engaged = e.Bool("engaged", true);
  e.Require("feedback");
  c->config.feedback = e.Words("feedback");
  for (const ElementReader& g : e.Children("colibri:gains")) {
    const std::string in = g.Require("input");
    const std::vector<double> v = g.Numbers("values");
    if (v.size() != c->config.feedback.size())
      g.Fail("has " + std::to_string(v.size()) + " gains but the SAS feeds back " +
             std::to_string(c->config.feedback.size()) + " states (" + Join(c->config.feedback) + ")");
    c->gains.emplace_back(in, v);
    c->gains_where.push_back(g.Where());
  }
  ctx.ClaimName(e, c->config.name);
  return c;
}

const RegisterComponent kSas(MakeComponentKind(SasSpec(), ParseSas));

}  // namespace

void SasElement::Build(BuildContext& ctx) const {
  // The pilot inputs declared so far (a mixer's): the SAS feeds back to them.
  SasConfig s = config;
  for (const InputSpec& in : ctx.inputs()) s.inputs.push_back(in.name);
  if (s.inputs.empty())
    throw ConfigError("a SAS needs a <colibri:mixer> (it feeds back to its inputs)");
  s.gains = Eigen::MatrixXd::Zero(static_cast<long>(s.inputs.size()),
                                  static_cast<long>(s.feedback.size()));
  for (size_t k = 0; k < gains.size(); ++k) {
    long row = -1;
    for (size_t i = 0; i < s.inputs.size(); ++i)
      if (s.inputs[i] == gains[k].first) row = static_cast<long>(i);
    if (row < 0)
      throw ConfigError(gains_where[k].ToString() + ": input '" + gains[k].first +
                        "' is not a mixer input (" + Join(s.inputs) + ")");
    for (size_t j = 0; j < gains[k].second.size(); ++j)
      s.gains(row, static_cast<long>(j)) = gains[k].second[j];
  }
  for (const auto& in : s.inputs) ctx.Route(in, s.name + "." + in);
  ctx.Add(BlockPtr(new Sas(s)), block_rank());
}

}  // namespace colibri
