// <colibri:mixer> (mixer.hpp): the mixer's element. Effector units and ranges
// come from the commands the blocks it drives declare.

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "colibri/components/mixer.hpp"
#include "colibri/core/errors.hpp"

namespace colibri {

namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

ElementSpec MixerSpec() {
  ElementSpec s;
  s.element = "colibri:mixer";
  s.doc = "Maps the pilot inputs to the effectors the blocks read: e = K delta + b, with "
          "effector limits (Mixer).";
  s.unique = true;
  s.attributes = {{"name", false, "a name (default mixer)", "the mixer's block name"},
                  {"inputs", true, "white-space separated names", "the pilot inputs, the columns of K"}};
  ElementSpec ef;
  ef.element = "colibri:effector";
  ef.doc = "One row of K: an effector some block reads (a rotor's speed or pitch, a propulsion "
           "input), in a unit of the dimension that block declares.";
  ef.attributes = {{"name", true, "a command some block reads", "the effector"},
                   {"unit", false, "a unit of the effector's dimension (default SI)", "unit of bias, gains, min, max"},
                   {"bias", true, "a number", "b, the effector at zero inputs"},
                   {"min", false, "a number (default: the declared range)", "lower limit"},
                   {"max", false, "a number (default: the declared range)", "upper limit"},
                   {"gains", true, "one number per input", "the row of K"}};
  s.children = {ef};
  return s;
}

std::unique_ptr<Component> ParseMixer(const ElementReader& e, DescriptionContext& ctx) {
  auto c = std::make_unique<MixerElement>();
  c->name = e.Attr("name", "mixer");
  c->block_names = {c->name};
  c->inputs = e.Words("inputs");
  if (!e.Has("inputs")) e.Require("inputs");
  if (c->inputs.empty()) e.Fail("attribute 'inputs' names no pilot input");
  std::set<std::string> seen_inputs;
  for (const auto& in : c->inputs) {
    if (!seen_inputs.insert(in).second || ctx.NameTaken(in))
      e.Fail("pilot input '" + in + "' is named twice");
    ctx.ClaimName(e, in);
  }
  const std::vector<ElementReader> rows = e.Children("colibri:effector");
  if (rows.empty()) e.Fail("a mixer needs at least one <colibri:effector>");
  std::set<std::string> seen;
  for (const ElementReader& ef : rows) {
    MixerElement::Row r;
    r.name = ef.Require("name");
    if (!seen.insert(r.name).second) ef.Fail("effector '" + r.name + "' appears twice");
    r.unit = ef.Attr("unit");
    r.gains = ef.Numbers("gains");
    if (r.gains.size() != c->inputs.size())
      ef.Fail("mixer row '" + r.name + "' has " + std::to_string(r.gains.size()) +
              " gains but the mixer has " + std::to_string(c->inputs.size()) + " inputs (" +
              Join(c->inputs) + "): K must be " + std::to_string(rows.size()) + " x " +
              std::to_string(c->inputs.size()));
    r.bias = ef.RequireNumber("bias");
    r.has_min = ef.Has("min");
    r.has_max = ef.Has("max");
    r.min = ef.Number("min", 0.0);
    r.max = ef.Number("max", 0.0);
    r.where = ef.Where();
    c->rows.push_back(r);
  }
  return c;
}

const RegisterComponent kMixer(MakeComponentKind(MixerSpec(), ParseMixer));

}  // namespace

void MixerElement::Declare(BuildContext& ctx) const {
  for (const auto& in : inputs) ctx.AddInput({in, "-", 0.0, "pilot input"});
}

void MixerElement::Build(BuildContext& ctx) const {
  std::map<std::string, CommandRead> commands;
  for (const CommandRead& c : ctx.Commands()) commands[c.signal] = c;
  MixerConfig m;
  m.name = name;
  const long ne = static_cast<long>(rows.size()), ni = static_cast<long>(inputs.size());
  m.k = Eigen::MatrixXd::Zero(ne, ni);
  m.bias = Eigen::VectorXd::Zero(ne);
  for (long i = 0; i < ne; ++i) {
    const Row& row = rows[static_cast<size_t>(i)];
    auto fail = [&row](const std::string& what) {
      throw ConfigError(row.where.ToString() + ": " + what);
    };
    auto cmd = commands.find(row.name);
    if (cmd == commands.end()) {
      std::vector<std::string> known;
      for (const auto& [k, v] : commands) known.push_back(k), (void)v;
      fail("effector '" + row.name + "' drives no block (effectors the blocks read: " +
           (known.empty() ? "none" : Join(known)) + ")");
    }
    const CommandRead& c = cmd->second;
    auto si = [&](double v) {
      double out = 0.0;
      if (!ConvertToSi(v, row.unit, c.dimension, &out)) {
        std::string why;
        if (c.input_if_unmixed)
          why = ": it drives the input of " + c.readers + ", declared " +
                (c.dimension == Dimension::kNone ? std::string("dimensionless")
                                                 : "in " + SiUnit(c.dimension)) +
                " (" + c.declared + ")";
        fail("unit '" + row.unit + "' is not a unit of this effector" + why + " (accepted: " +
             AcceptedUnits(c.dimension) + ")");
      }
      return out;
    };
    for (long j = 0; j < ni; ++j) m.k(i, j) = si(row.gains[static_cast<size_t>(j)]);
    m.bias[i] = si(row.bias);
    EffectorSpec spec;
    spec.name = row.name;
    spec.unit = SiUnit(c.dimension);
    if (row.has_min) spec.lower = si(row.min);
    if (row.has_max) spec.upper = si(row.max);
    if (std::isfinite(c.min) || std::isfinite(c.max)) {
      // A command with a declared range: limits left out are that range,
      // limits given lie in it.
      if (!row.has_min) spec.lower = c.min;
      if (!row.has_max) spec.upper = c.max;
      const bool low = spec.lower < c.min, high = spec.upper > c.max;
      if (low || high) {
        std::ostringstream os;
        os << "effector '" << row.name << "' can command " << (low ? spec.lower : spec.upper)
           << (c.dimension == Dimension::kNone ? "" : " " + spec.unit) << " (its "
           << (low ? "min" : "max") << "), outside the range of the input of " << c.readers
           << ": " << c.declared << " (give min and max within it, or leave them out to take it)";
        fail(os.str());
      }
    }
    if (!(spec.lower < spec.upper)) fail("min must be smaller than max");
    m.effectors.push_back(spec);
    ctx.Drive(row.name);
  }
  for (const auto& [k, c] : commands)
    if (!c.input_if_unmixed) {
      bool driven = false;
      for (const Row& r : rows) driven |= r.name == k;
      if (!driven)
        throw ConfigError("no <colibri:effector> drives '" + k + "', which " + c.readers + " reads");
    }
  for (const auto& in : inputs) m.signals.push_back(ctx.Routed(in));
  ctx.Add(BlockPtr(new Mixer(m)), block_rank());
}

}  // namespace colibri
