// <colibri:propulsion model="..."> (propulsion_model.hpp): the element of every
// propulsion model a plugin provides (PluginRegistry::FindKind makes the kind).

#include <cmath>
#include <cstdio>

#include "colibri/components/propulsion_model.hpp"
#include "colibri/core/errors.hpp"

namespace colibri {

namespace {

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

class PropulsionKind final : public ComponentKind {
 public:
  PropulsionKind(PropulsionModelDeclaration d, std::function<BlockPtr(const PropulsionConfig&)> create)
      : decl_(std::move(d)), create_(std::move(create)) {
    spec_ = PropulsionElementSpec(decl_);
  }
  const ElementSpec& spec() const override { return spec_; }
  std::unique_ptr<Component> Parse(const ElementReader& e, DescriptionContext& ctx) const override {
    auto c = std::make_unique<PropulsionElement>();
    c->model = decl_;
    c->create = create_;
    PropulsionConfig& pc = c->config;
    pc.name = e.Require("name");
    c->block_names = {pc.name};
    ctx.ClaimName(e, pc.name);
    pc.params = e.GivenParams();
    pc.rotor = e.Require("rotor");
    pc.input = e.Attr("input", pc.name + "." + decl_.input_name);
    pc.where = e.Where().ToString();
    pc.input_dimension = decl_.input_dimension;
    pc.input_min = decl_.input_min;
    pc.input_max = decl_.input_max;
    pc.input_declared = decl_.DescribeInput();
    return c;
  }

 private:
  PropulsionModelDeclaration decl_;
  std::function<BlockPtr(const PropulsionConfig&)> create_;
  ElementSpec spec_;
};

}  // namespace

ElementSpec PropulsionElementSpec(const PropulsionModelDeclaration& d) {
  ElementSpec s;
  s.element = "colibri:propulsion";
  s.model = d.name;
  s.doc = d.description + (d.library.empty() ? "" : " (" + d.library + ")") + "; reads " +
          d.DescribeInput() + ".";
  s.attributes = {
      {"name", true, "a name not used by another block", "the drive's block name"},
      {"rotor", true, "a <colibri:rotor> with <colibri:speed mode=\"state\" propulsion=\"<name>\">", "the rotor it drives"},
      {"model", true, "a propulsion model a plugin provides (colibri plugins)", "the model"},
      {"input", false, "a signal name (default <name>." + d.input_name + ")", "the signal the model reads"}};
  for (const PropulsionParamSpec& p : d.params)
    s.params.push_back({p.name, p.dimension, p.required, p.default_value, false,
                        p.description ? p.description : ""});
  return s;
}

std::string PropulsionModelDeclaration::DescribeInput() const {
  std::string s = input_name + " [" + SiUnit(input_dimension) + "]";
  const bool lo = std::isfinite(input_min), hi = std::isfinite(input_max);
  if (lo && hi) s += " in [" + Number(input_min) + ", " + Number(input_max) + "]";
  else if (lo) s += " >= " + Number(input_min);
  else if (hi) s += " <= " + Number(input_max);
  else s += ", any value";
  return s;
}

std::shared_ptr<const ComponentKind> MakePropulsionKind(
    PropulsionModelDeclaration declaration, std::function<BlockPtr(const PropulsionConfig&)> create) {
  return std::make_shared<PropulsionKind>(std::move(declaration), std::move(create));
}

void PropulsionElement::Build(BuildContext& ctx) const {
  PropulsionConfig pc = config;
  const Block* rotor = ctx.FindBlock(pc.rotor);
  if (!rotor || !rotor->facts().rotor)
    throw ConfigError("rotor '" + pc.rotor + "' is not a <colibri:rotor> of this file");
  const RotorFacts& r = *rotor->facts().rotor;
  if (r.speed_mode != "state" || r.speed_signal != pc.name + ".omega")
    throw ConfigError("rotor '" + pc.rotor + "' must declare <colibri:speed mode=\"state\" propulsion=\"" +
                      pc.name + "\"> to be driven by it");
  // The rotor's polar inertia as its block takes it (an individual-blade
  // rotor's 0 is its blades' own), the shaft load it declares (Q_A, or Q_A
  // plus the blades' inertial torque) and its nominal speed.
  pc.rotor_inertia = r.rotor_inertia;
  pc.load_torque = r.load_torque_state == r.torque_state ? "" : r.load_torque_state;
  pc.omega_nominal = r.omega_nominal;
  if (!create) throw ConfigError("internal: propulsion model '" + model.name + "' has no factory");
  ctx.Add(create(pc), block_rank());
}

}  // namespace colibri
