// The description parser and builder. The parser reads the URDF (urdf_reader.cpp)
// and hands each colibri element to the kind the registry has for it; the
// builder builds the components' blocks stage by stage. Neither knows a block
// kind: what they need of one is in its Component and its blocks' BlockFacts.

#include <tinyxml2.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "colibri/core/errors.hpp"
#include "colibri/description/aircraft_description.hpp"
#include "internal.hpp"

namespace colibri {

namespace {

using tinyxml2::XMLElement;
constexpr const char* kPrefix = "colibri:";

std::string Label(const XMLElement* e) {
  std::string s = e->Name();
  if (const char* n = e->Attribute("name")) s += std::string(" name='") + n + "'";
  return s;
}

[[noreturn]] void Fail(const std::string& file, const XMLElement* e, const std::string& what) {
  throw ConfigError(internal::Where(file, e->GetLineNum(), Label(e)) + what);
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// The value of an element's `model` attribute, looking into its component
// file when the element itself has none (the kind is chosen before reading).
std::string ModelOf(const XMLElement* e, const std::filesystem::path& dir) {
  if (const char* m = e->Attribute("model")) return m;
  if (const char* f = e->Attribute("file")) {
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile((dir / f).string().c_str()) == tinyxml2::XML_SUCCESS && doc.RootElement())
      if (const char* m = doc.RootElement()->Attribute("model")) return m;
  }
  return "";
}

}  // namespace

AircraftDescription ParseAircraftFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the description file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw ConfigError(path + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " +
                      doc.ErrorStr());
  const XMLElement* robot = doc.RootElement();
  if (!robot) throw ConfigError(path + ":1: malformed XML: the file holds no element");
  if (std::string(robot->Name()) != "robot")
    Fail(path, robot, std::string("the root element is <") + robot->Name() +
                          "> but must be <robot> (a URDF file; accepted root: robot)");

  AircraftDescription d;
  d.file = path;
  d.robot_where = {path, robot->GetLineNum(), Label(robot)};
  d.name = robot->Attribute("name") ? robot->Attribute("name") : "";

  // Plugins: the search path for this file, found on first use.
  auto plugins = [&d, path]() -> PluginRegistry& {
    if (!d.plugins) d.plugins = std::make_shared<PluginRegistry>(DescriptionPluginSearchPath(path));
    return *d.plugins;
  };
  const ComponentRegistry& registry = ComponentRegistry::BuiltIn();

  // The kind of each colibri element (unknown elements and models are errors).
  struct Item {
    const XMLElement* e;
    std::shared_ptr<const ComponentKind> kind;  // a plugin's (kept alive), or null
    const ComponentKind* k;
  };
  std::vector<Item> items;
  for (const XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string n = e->Name();
    if (n.rfind(kPrefix, 0) != 0) continue;
    const std::string model = ModelOf(e, dir);
    Item it{e, nullptr, registry.Find(n, model)};
    if (!it.k && registry.KnowsElement(n) && !model.empty()) {
      // A model of a built-in element that no built-in kind has: a plugin's?
      try {
        it.kind = plugins().FindKind(n, model);
      } catch (const ConfigError& err) {
        Fail(path, e, err.what());
      }
      if (!it.kind) {
        std::vector<std::string> models = registry.Models(n);
        Fail(path, e, n.substr(8) + " model '" + model + "' is not known (accepted: " +
                          Join(models) + ")");
      }
    } else if (!it.k) {
      try {
        it.kind = plugins().FindKind(n, model);
      } catch (const ConfigError& err) {
        Fail(path, e, err.what());
      }
      if (!it.kind) {
        std::vector<std::string> top = registry.Elements();
        for (const auto& p : plugins().Elements())
          if (std::find(top.begin(), top.end(), p) == top.end()) top.push_back(p);
        Fail(path, e, "unknown colibri element (accepted under <robot>: " + Join(top) + ")");
      }
    }
    if (it.kind) it.k = it.kind.get();
    items.push_back(it);
  }
  // Unique elements (at most one under <robot>), the required one first.
  std::map<std::string, const XMLElement*> first;
  for (const Item& it : items) {
    if (!it.k->spec().unique) continue;
    auto [at, fresh] = first.emplace(it.e->Name(), it.e);
    if (!fresh)
      Fail(path, it.e, std::string("only one <") + it.e->Name() +
                           "> is allowed inside <robot> (the first is at line " +
                           std::to_string(at->second->GetLineNum()) + ")");
  }
  const XMLElement* ac = robot->FirstChildElement("colibri:aircraft");
  if (!ac)
    Fail(path, robot, "missing required element <colibri:aircraft frame=\"FRD|FLU\"> (the element "
                      "that makes this URDF a colibri aircraft; accepted frames: FRD, FLU)");

  // The URDF pass, with the line numbers of links, joints and inertials.
  std::map<std::string, int> lines;
  lines["robot"] = robot->GetLineNum();
  for (const XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const std::string n = l->Attribute("name") ? l->Attribute("name") : "";
    lines["link:" + n] = l->GetLineNum();
    if (const XMLElement* i = l->FirstChildElement("inertial")) lines["inertial:" + n] = i->GetLineNum();
  }
  for (const XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    lines["joint:" + std::string(j->Attribute("name") ? j->Attribute("name") : "")] = j->GetLineNum();
  lines["colibri:aircraft"] = ac->GetLineNum();

  DescriptionContext ctx;
  ctx.file = path;
  ctx.dir = dir.string();
  ctx.plugins = plugins;
  const char* frame = ac->Attribute("frame");
  if (!frame || !*frame)
    Fail(path, ac, "missing required attribute 'frame' (accepted: FRD, FLU)");
  ctx.frame = frame;
  if (ctx.frame != "FRD" && ctx.frame != "FLU")
    Fail(path, ac, "attribute 'frame' must be FRD (x forward, y right, z down) or FLU (URDF's usual x forward, y left, z up), got '" + ctx.frame + "'");
  const internal::UrdfData urdf = internal::ReadUrdf(
      xml, path, ac->Attribute("base_link") ? ac->Attribute("base_link") : "", lines);
  ctx.base_link = urdf.root_link;
  // Everything in FRD: an FLU file's y and z flip (the xy and xz inertia terms too).
  const Eigen::Matrix3d m = ctx.frame == "FLU" ? Eigen::Matrix3d(Eigen::Vector3d(1, -1, -1).asDiagonal())
                                               : Eigen::Matrix3d::Identity();
  for (const auto& [n, f] : urdf.frames) ctx.links[n] = {m * f.p, m * f.r * m};
  ctx.cg = m * urdf.cg;
  ctx.mass = urdf.mass;
  ctx.inertia = m * urdf.inertia * m;

  // Each element by its kind, <colibri:aircraft> first (its kind sets the
  // environment, the flight condition and the test stand the others read).
  std::stable_partition(items.begin(), items.end(), [ac](const Item& it) { return it.e == ac; });
  std::vector<std::pair<int, std::shared_ptr<Component>>> parsed;
  for (const Item& it : items) {
    ElementReader reader(it.e, it.k->spec(), path, ctx.dir);
    std::unique_ptr<Component> c = it.k->Parse(reader, ctx);
    if (!c) Fail(path, it.e, "internal: the kind of this element made no component");
    c->where = reader.Where();
    c->kind = it.k->spec().element +
              (it.k->spec().model.empty() ? "" : " model='" + it.k->spec().model + "'");
    std::shared_ptr<Component> owned;
    if (it.kind) {
      // A plugin's component keeps its kind (and the plugin) alive.
      auto keep = it.kind;
      owned = std::shared_ptr<Component>(c.release(), [keep](Component* p) { delete p; });
    } else {
      owned = std::move(c);
    }
    parsed.emplace_back(it.e->GetLineNum(), std::move(owned));
  }
  // Document order again.
  std::stable_sort(parsed.begin(), parsed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [line, c] : parsed) d.components.push_back(std::move(c)), (void)line;
  std::vector<Component*> all;
  for (const auto& c : d.components) all.push_back(c.get());
  for (Component* c : all) c->Resolve(all);

  d.frame = ctx.frame;
  d.base_link = ctx.base_link;
  d.cg = ctx.cg;
  d.environment = ctx.environment;
  d.flight_condition = ctx.flight_condition;
  return d;
}

namespace {

// The BuildContext of BuildAircraft.
class Builder final : public BuildContext {
 public:
  Builder(const AircraftDescription& d, const DescriptionContext& dc) : d_(d), dc_(dc) {}

  const DescriptionContext& description() const override { return dc_; }
  void Add(BlockPtr block, int rank) override {
    if (!block) throw ConfigError("internal: a null block");
    if (FindBlock(block->name()))
      throw ConfigError("two blocks are named '" + block->name() + "'");
    for (const CommandSpec& c : block->facts().commands) AddCommand(c);
    built_.push_back(block.get());
    blocks_.push_back({rank, static_cast<int>(blocks_.size()), std::move(block), current_});
  }
  std::vector<const Block*> blocks() const override { return built_; }
  const Block* FindBlock(const std::string& name) const override {
    for (const Block* b : built_)
      if (b->name() == name) return b;
    return nullptr;
  }
  void AddInput(const InputSpec& input) override {
    for (const auto& i : inputs_)
      if (i.name == input.name) throw ConfigError("the input '" + input.name + "' is declared twice");
    inputs_.push_back(input);
  }
  const std::vector<InputSpec>& inputs() const override { return inputs_; }
  void Route(const std::string& signal, const std::string& replacement) override {
    routes_[signal] = replacement;
  }
  std::string Routed(const std::string& signal) const override {
    auto it = routes_.find(signal);
    return it == routes_.end() ? signal : it->second;
  }
  void Drive(const std::string& command) override { driven_.insert(command); }
  std::vector<CommandRead> Commands() const override { return commands_; }

  // ---- for BuildAircraft ----
  const Component* current_ = nullptr;
  struct Placed {
    int rank, seq;
    BlockPtr block;
    const Component* from;
  };
  std::vector<Placed> blocks_;
  std::vector<InputSpec> inputs_;
  std::set<std::string> driven_;
  std::vector<CommandRead> commands_;

 private:
  void AddCommand(const CommandSpec& c) {
    for (CommandRead& r : commands_) {
      if (r.signal != c.signal) continue;
      if (r.dimension != c.dimension)
        throw ConfigError("input '" + c.signal + "' is read by " + r.readers + " as " + r.declared +
                          " and by " + c.reader + " as " + c.declared +
                          ": one signal cannot have two dimensions");
      r.min = std::max(r.min, c.min);
      r.max = std::min(r.max, c.max);
      r.readers += ", " + c.reader;
      r.declared += " and " + c.declared;
      r.input_if_unmixed = r.input_if_unmixed && c.input_if_unmixed;
      if (!(r.min < r.max))
        throw ConfigError("input '" + c.signal + "' is read by " + r.readers +
                          ", whose declared ranges (" + r.declared + ") do not overlap");
      return;
    }
    CommandRead r;
    r.signal = c.signal;
    r.dimension = c.dimension;
    r.min = c.min;
    r.max = c.max;
    r.input_if_unmixed = c.input_if_unmixed;
    r.readers = c.reader;
    r.declared = c.declared;
    r.hint = c.hint;
    if (current_) r.where = current_->where;
    commands_.push_back(r);
  }

  const AircraftDescription& d_;
  const DescriptionContext& dc_;
  std::vector<const Block*> built_;
  std::map<std::string, std::string> routes_;
};

}  // namespace

std::unique_ptr<Aircraft> BuildAircraft(const AircraftDescription& d) {
  DescriptionContext dc;
  dc.file = d.file;
  dc.frame = d.frame;
  dc.base_link = d.base_link;
  dc.cg = d.cg;
  dc.environment = d.environment;
  dc.flight_condition = d.flight_condition;
  Builder b(d, dc);
  auto located = [&b](const Component& c, auto&& step) {
    b.current_ = &c;
    try {
      step();
    } catch (const ConfigError& e) {
      const std::string msg = e.what();
      // An error already located (a file:line: prefix) keeps its place.
      if (msg.rfind(c.where.file + ":", 0) == 0) throw;
      throw ConfigError(c.where.ToString() + ": " + msg);
    }
    b.current_ = nullptr;
  };
  for (const auto& c : d.components) located(*c, [&] { c->Declare(b); });
  std::vector<const Component*> order;
  for (const auto& c : d.components) order.push_back(c.get());
  std::stable_sort(order.begin(), order.end(), [](const Component* x, const Component* y) {
    return x->build_stage() < y->build_stage();
  });
  for (const Component* c : order) located(*c, [&] { c->Build(b); });

  // Commands nothing drives: aircraft inputs where the readers allow it, in
  // the unit of their dimension, default 0 brought into the declared range.
  for (const CommandRead& r : b.commands_) {
    if (b.driven_.count(r.signal)) continue;
    if (!r.input_if_unmixed)
      throw ConfigError(r.where.ToString() + ": reads the effector '" + r.signal + "', " +
                        (r.hint.empty() ? std::string("but nothing drives it") : r.hint));
    bool exists = false;
    for (const auto& i : b.inputs_) exists |= i.name == r.signal;
    if (exists) continue;
    if (b.FindBlock(r.signal) || std::any_of(b.blocks_.begin(), b.blocks_.end(), [&](const auto& p) {
          for (const auto& s : p.block->states())
            if (s.name == r.signal) return true;
          return false;
        }))
      continue;  // a state of some block (a battery's bus voltage, say)
    b.inputs_.push_back({r.signal, SiUnit(r.dimension), std::min(std::max(0.0, r.min), r.max),
                         "input of " + r.readers + ": " + r.declared});
  }

  auto ac = std::make_unique<Aircraft>();
  ac->environment() = d.environment;
  std::stable_sort(b.blocks_.begin(), b.blocks_.end(), [](const auto& x, const auto& y) {
    return x.rank != y.rank ? x.rank < y.rank : x.seq < y.seq;
  });
  // Blocks in rank order; the inputs after the blocks that come before the
  // first mixer-like rank, as the layout of x, u, p has always been.
  std::map<const Block*, const Component*> from;
  for (auto& p : b.blocks_) {
    from[p.block.get()] = p.from;
    ac->AddBlock(std::move(p.block));
  }
  for (const auto& in : b.inputs_) ac->AddInput(in);
  // Finalize names the block at fault ("block 'sas' reads ..."): report the
  // element that declared that block, else the <robot> element.
  try {
    ac->Finalize();
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    SourceLocation where = d.robot_where;
    size_t best = std::string::npos;
    for (const auto& c : d.components)
      for (const auto& n : c->block_names) {
        const size_t at = msg.find("block '" + n + "'");
        if (at < best) best = at, where = c->where;
      }
    throw ConfigError(where.ToString() + ": " + msg);
  }
  return ac;
}

std::unique_ptr<Aircraft> LoadAircraft(const std::string& path) {
  return BuildAircraft(ParseAircraftFile(path));
}

}  // namespace colibri
