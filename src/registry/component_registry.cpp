// The registry of component kinds, the description context's helpers, and the
// Markdown listing of every element (colibri elements, docs check).

#include <sstream>

#include "colibri/core/errors.hpp"
#include "colibri/registry/component.hpp"

namespace colibri {

namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

class FunctionKind final : public ComponentKind {
 public:
  FunctionKind(ElementSpec spec,
               std::function<std::unique_ptr<Component>(const ElementReader&, DescriptionContext&)> parse)
      : spec_(std::move(spec)), parse_(std::move(parse)) {}
  const ElementSpec& spec() const override { return spec_; }
  std::unique_ptr<Component> Parse(const ElementReader& e, DescriptionContext& ctx) const override {
    return parse_(e, ctx);
  }

 private:
  ElementSpec spec_;
  std::function<std::unique_ptr<Component>(const ElementReader&, DescriptionContext&)> parse_;
};

}  // namespace

ComponentRegistry& ComponentRegistry::BuiltIn() {
  static ComponentRegistry registry;
  return registry;
}

void ComponentRegistry::Register(std::shared_ptr<const ComponentKind> kind, const std::string& origin) {
  if (!kind) throw ConfigError("component registry: a null kind (from " + origin + ")");
  const ElementSpec& s = kind->spec();
  if (s.element.rfind("colibri:", 0) != 0)
    throw ConfigError("component registry: element '" + s.element + "' (from " + origin +
                      ") must be in the colibri: namespace");
  for (const Entry& e : entries_) {
    const ElementSpec& o = e.kind->spec();
    if (o.element == s.element && o.model == s.model)
      throw ConfigError("component registry: <" + s.element +
                        (s.model.empty() ? "" : " model='" + s.model + "'") +
                        "> is registered twice, by " + e.origin + " and by " + origin);
    if (o.element == s.element && o.default_model && s.default_model)
      throw ConfigError("component registry: <" + s.element + "> has two default models, '" +
                        o.model + "' (" + e.origin + ") and '" + s.model + "' (" + origin + ")");
  }
  entries_.push_back({std::move(kind), origin});
}

const ComponentKind* ComponentRegistry::Find(const std::string& element,
                                             const std::string& model) const {
  for (const Entry& e : entries_) {
    const ElementSpec& s = e.kind->spec();
    if (s.element != element) continue;
    if (model.empty() ? (s.model.empty() || s.default_model) : s.model == model) return e.kind.get();
  }
  return nullptr;
}

bool ComponentRegistry::KnowsElement(const std::string& element) const {
  for (const Entry& e : entries_)
    if (e.kind->spec().element == element) return true;
  return false;
}

std::vector<std::string> ComponentRegistry::Models(const std::string& element) const {
  std::vector<std::string> out;
  for (const Entry& e : entries_)
    if (e.kind->spec().element == element && !e.kind->spec().model.empty())
      out.push_back(e.kind->spec().model);
  return out;
}

std::vector<std::string> ComponentRegistry::Elements() const {
  std::vector<std::string> out;
  for (const Entry& e : entries_) {
    bool seen = false;
    for (const auto& x : out) seen |= x == e.kind->spec().element;
    if (!seen) out.push_back(e.kind->spec().element);
  }
  return out;
}

std::vector<const ComponentKind*> ComponentRegistry::Kinds() const {
  std::vector<const ComponentKind*> out;
  for (const Entry& e : entries_) out.push_back(e.kind.get());
  return out;
}

RegisterComponent::RegisterComponent(std::shared_ptr<const ComponentKind> kind) {
  ComponentRegistry::BuiltIn().Register(std::move(kind));
}

std::shared_ptr<const ComponentKind> MakeComponentKind(
    ElementSpec spec,
    std::function<std::unique_ptr<Component>(const ElementReader&, DescriptionContext&)> parse) {
  return std::make_shared<FunctionKind>(std::move(spec), std::move(parse));
}

const LinkFrame& DescriptionContext::Link(const ElementReader& at, const std::string& attribute) const {
  std::vector<std::string> names;
  for (const auto& [n, f] : links) names.push_back(n), (void)f;
  if (at.Attr(attribute).empty())
    at.Fail("missing required attribute '" + attribute + "' (accepted: a link of the URDF: " +
            Join(names) + ")");
  const std::string link = at.Attr(attribute);
  auto it = links.find(link);
  if (it == links.end())
    at.Fail("link '" + link + "' is not a link of the URDF (links: " + Join(names) + ")");
  return it->second;
}

void DescriptionContext::ClaimName(const ElementReader& at, const std::string& name) {
  if (!names_.emplace(name, at.line()).second) at.Fail("the name '" + name + "' is used twice");
}

namespace {

void DescribeSpec(const ElementSpec& s, int depth, std::ostringstream& os) {
  const std::string h(static_cast<size_t>(3 + std::min(depth, 3)), '#');
  os << h << " `<" << s.element << (s.model.empty() ? "" : " model=\"" + s.model + "\"") << ">`"
     << (s.default_model ? " (the default model)" : "") << "\n\n"
     << s.doc << (s.unique ? " At most one." : "") << (s.required ? " Required." : "") << "\n\n";
  if (!s.attributes.empty()) {
    os << "| attribute | required | accepted | meaning |\n|---|---|---|---|\n";
    for (const auto& a : s.attributes)
      os << "| `" << a.name << "` | " << (a.required ? "yes" : "no") << " | " << a.accepted
         << " | " << a.doc << " |\n";
    os << "\n";
  }
  if (!s.params.empty()) {
    os << "| parameter | unit (SI) | required | default | meaning |\n|---|---|---|---|---|\n";
    for (const auto& p : s.params) {
      std::ostringstream def;
      def << p.default_value;
      os << "| `" << p.name << "` | " << SiUnit(p.dimension) << " | " << (p.required ? "yes" : "no")
         << " | " << (p.required ? "" : def.str()) << " | " << p.doc << " |\n";
    }
    os << "\n";
  }
  for (const auto& c : s.children) DescribeSpec(c, depth + 1, os);
}

}  // namespace

std::string DescribeElements(const ComponentRegistry& registry) {
  std::ostringstream os;
  for (const ComponentKind* k : registry.Kinds()) DescribeSpec(k->spec(), 0, os);
  return os.str();
}

}  // namespace colibri
