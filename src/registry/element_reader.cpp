// ElementReader: one description element validated against its kind's
// ElementSpec, with its component file merged in; every error names the file,
// the line, the element and what is accepted.

#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "colibri/core/errors.hpp"
#include "colibri/core/names.hpp"
#include "colibri/registry/component.hpp"

namespace colibri {

using tinyxml2::XMLElement;

std::string SourceLocation::ToString() const {
  return file + ":" + std::to_string(line) + ": <" + element + ">";
}

const ElementSpec* ElementSpec::Child(const std::string& name) const {
  for (const auto& c : children)
    if (c.element == name) return &c;
  return nullptr;
}
const AttributeSpec* ElementSpec::Attribute(const std::string& name) const {
  for (const auto& a : attributes)
    if (a.name == name) return &a;
  return nullptr;
}
const ParamRule* ElementSpec::Param(const std::string& name) const {
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

// One XML element and the file it is in (a component file keeps its document alive).
struct ElementReader::Source {
  const XMLElement* e = nullptr;
  std::string file, dir;
  std::shared_ptr<tinyxml2::XMLDocument> doc;
};

namespace {

std::string Label(const XMLElement* e) {
  std::string s = e->Name();
  if (const char* n = e->Attribute("name")) s += std::string(" name='") + n + "'";
  return s;
}

[[noreturn]] void FailAt(const std::string& file, const XMLElement* e, const std::string& what) {
  throw ConfigError(file + ":" + std::to_string(e->GetLineNum()) + ": <" + Label(e) + ">: " + what);
}

double ParseNumber(const std::string& file, const XMLElement* e, const std::string& text,
                   const std::string& what) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    FailAt(file, e, what + " '" + text + "' is not a finite number");
  }
}

// Attributes outside `allowed` (namespace declarations are XML's own).
void CheckAttributes(const std::string& file, const XMLElement* e,
                     const std::vector<std::string>& allowed) {
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    if (std::string(a->Name()).rfind("xmlns", 0) == 0) continue;
    bool ok = false;
    for (const auto& n : allowed) ok |= (n == a->Name());
    if (!ok)
      FailAt(file, e, std::string("unknown attribute '") + a->Name() +
                          "' (accepted: " + (allowed.empty() ? "none" : JoinNames(allowed)) + ")");
  }
}

// Children outside the spec's, and a second one of a unique child.
void CheckChildren(const std::string& file, const XMLElement* e, const ElementSpec& spec) {
  std::vector<std::string> allowed;
  if (!spec.params.empty()) allowed.push_back("colibri:param");
  for (const auto& c : spec.children) allowed.push_back(c.element);
  for (const XMLElement* ch = e->FirstChildElement(); ch; ch = ch->NextSiblingElement()) {
    bool ok = false;
    for (const auto& n : allowed) ok |= (n == ch->Name());
    if (!ok)
      FailAt(file, ch, std::string("unknown element <") + ch->Name() + "> inside <" + e->Name() +
                           "> (accepted: " + (allowed.empty() ? "none" : JoinNames(allowed)) + ")");
  }
  for (const auto& c : spec.children) {
    if (!c.unique) continue;
    if (const XMLElement* first = e->FirstChildElement(c.element.c_str()))
      if (const XMLElement* second = first->NextSiblingElement(c.element.c_str()))
        FailAt(file, second, "only one <" + c.element + "> is allowed inside <" + e->Name() +
                                 "> (the first is at line " + std::to_string(first->GetLineNum()) +
                                 ")");
  }
}

}  // namespace

ElementReader::ElementReader(const XMLElement* element, const ElementSpec& spec, std::string file,
                             std::string dir)
    : spec_(&spec) {
  auto src = std::make_shared<Source>();
  src->e = element;
  src->file = std::move(file);
  src->dir = std::move(dir);
  instance_ = std::move(src);
  file_ = instance_->file;
  if (spec.component_file && element->Attribute("file")) {
    auto comp = std::make_shared<Source>();
    const std::filesystem::path path = std::filesystem::path(instance_->dir) / element->Attribute("file");
    comp->file = path.string();
    comp->dir = path.parent_path().string();
    comp->doc = std::make_shared<tinyxml2::XMLDocument>();
    if (comp->doc->LoadFile(comp->file.c_str()) != tinyxml2::XML_SUCCESS)
      Fail("cannot read component file '" + comp->file + "': " + comp->doc->ErrorStr());
    comp->e = comp->doc->RootElement();
    if (!comp->e || spec.element != comp->e->Name())
      Fail("component file '" + comp->file + "' must hold one <" + spec.element + "> element");
    component_ = std::move(comp);
  }
  Validate();
}

ElementReader::ElementReader(std::shared_ptr<Source> instance, std::shared_ptr<Source> component,
                             const ElementSpec& spec)
    : instance_(std::move(instance)), component_(std::move(component)), spec_(&spec) {
  file_ = instance_->file;
  Validate();
}

ElementReader::~ElementReader() = default;
ElementReader::ElementReader(ElementReader&&) noexcept = default;

void ElementReader::Validate() {
  const ElementSpec& spec = *spec_;
  std::vector<std::string> attrs, comp_attrs;
  for (const auto& a : spec.attributes) {
    attrs.push_back(a.name);
    // A component file gives what instances share: not the instance's name,
    // its link or another file.
    if (a.name != "name" && a.name != "file" && a.name != "link") comp_attrs.push_back(a.name);
  }
  CheckAttributes(instance_->file, instance_->e, attrs);
  CheckChildren(instance_->file, instance_->e, spec);
  if (component_) {
    CheckAttributes(component_->file, component_->e, comp_attrs);
    CheckChildren(component_->file, component_->e, spec);
  }
  std::vector<std::string> names;
  for (const auto& t : spec.params) names.push_back(t.name);
  // Parameters: the component file's, then the instance's (which override).
  for (const Source* s : {component_.get(), instance_.get()}) {
    if (!s) continue;
    for (const XMLElement* p = s->e->FirstChildElement("colibri:param"); p;
         p = p->NextSiblingElement("colibri:param")) {
      CheckAttributes(s->file, p, {"name", "value", "unit"});
      if (p->FirstChildElement())
        FailAt(s->file, p->FirstChildElement(),
               std::string("unknown element <") + p->FirstChildElement()->Name() +
                   "> inside <colibri:param> (accepted: none)");
      const char* nv = p->Attribute("name");
      if (!nv || !*nv) FailAt(s->file, p, "missing required attribute 'name'");
      const std::string n = nv;
      const ParamRule* rule = spec.Param(n);
      if (!rule)
        FailAt(s->file, p, "unknown parameter '" + n + "' in <" + Label(s->e) +
                               "> (accepted: " + (names.empty() ? "none" : JoinNames(names)) + ")");
      const char* vv = p->Attribute("value");
      if (!vv || !*vv) FailAt(s->file, p, "missing required attribute 'value'");
      const double v = ParseNumber(s->file, p, vv, "value of '" + n + "'");
      const char* uv = p->Attribute("unit");
      const std::string unit = uv ? uv : "";
      double si = 0.0;
      if (!ConvertToSi(v, unit, rule->dimension, &si))
        FailAt(s->file, p,
               "parameter '" + n + "': unit '" + unit + "' is not a unit of this quantity (accepted: " +
                   (AcceptedUnits(rule->dimension).empty() ? "none (dimensionless)"
                                                           : AcceptedUnits(rule->dimension)) +
                   ")");
      if (rule->integer && si != std::floor(si))
        FailAt(s->file, p, "parameter '" + n + "' must be a whole number, got " + std::to_string(v));
      params_[n] = {si, p->GetLineNum()};
      param_where_[n] = {s == component_.get(), p};
    }
  }
  for (const auto& t : spec.params)
    if (t.required && !params_.count(t.name))
      Fail("missing required parameter '" + t.name + "' [" + SiUnit(t.dimension) +
           "] (write <colibri:param name=\"" + t.name + "\" value=\"...\" unit=\"...\"/>)");
}

std::string ElementReader::Dir(const std::string& attribute) const {
  if (!attribute.empty() && component_ && !instance_->e->Attribute(attribute.c_str()) &&
      component_->e->Attribute(attribute.c_str()))
    return component_->dir;
  return instance_->dir;
}

SourceLocation ElementReader::Where() const {
  return {instance_->file, instance_->e->GetLineNum(), Label(instance_->e)};
}
int ElementReader::line() const { return instance_->e->GetLineNum(); }

bool ElementReader::Has(const std::string& a) const {
  return instance_->e->Attribute(a.c_str()) || (component_ && component_->e->Attribute(a.c_str()));
}

std::string ElementReader::Attr(const std::string& a, const std::string& def) const {
  if (const char* v = instance_->e->Attribute(a.c_str())) return v;
  if (component_)
    if (const char* v = component_->e->Attribute(a.c_str())) return v;
  return def;
}

std::string ElementReader::Require(const std::string& a) const {
  const std::string v = Attr(a);
  if (v.empty()) {
    const AttributeSpec* s = spec_->Attribute(a);
    Fail("missing required attribute '" + a + "'" +
         (s && !s->accepted.empty() ? " (accepted: " + s->accepted + ")" : std::string()));
  }
  return v;
}

bool ElementReader::Bool(const std::string& a, bool def) const {
  if (!Has(a)) return def;
  const std::string s = Attr(a);
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  FailAttribute(a, "attribute '" + a + "' must be true or false, got '" + s + "'");
}

double ElementReader::Number(const std::string& a, double def) const {
  if (!Has(a)) return def;
  const bool from_component = component_ && !instance_->e->Attribute(a.c_str());
  const Source& s = from_component ? *component_ : *instance_;
  return ParseNumber(s.file, s.e, Attr(a), "attribute '" + a + "'");
}

double ElementReader::RequireNumber(const std::string& a) const {
  Require(a);
  return Number(a, 0.0);
}

std::vector<double> ElementReader::Numbers(const std::string& a) const {
  const std::string text = Require(a);
  std::vector<double> out;
  std::istringstream is(text);
  std::string tok;
  while (is >> tok) out.push_back(ParseNumber(instance_->file, instance_->e, tok, "value"));
  return out;
}

std::vector<std::string> ElementReader::Words(const std::string& a) const {
  std::vector<std::string> out;
  std::istringstream is(Attr(a));
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
}

std::string ElementReader::Choice(const std::string& a, const std::vector<std::string>& accepted,
                                  const std::string& def) const {
  const std::string v = Attr(a, def);
  for (const auto& x : accepted)
    if (x == v) return v;
  std::string list;
  for (size_t k = 0; k < accepted.size(); ++k)
    list += (k == 0 ? "" : k + 1 == accepted.size() ? " or " : ", ") + ("'" + accepted[k] + "'");
  FailAttribute(a, "attribute '" + a + "' must be " + list + ", got '" + v + "'");
}

double ElementReader::Param(const std::string& name) const {
  auto it = params_.find(name);
  if (it != params_.end()) return it->second.first;
  const ParamRule* rule = spec_->Param(name);
  if (!rule) throw Error("internal: <" + spec_->element + "> has no parameter '" + name + "'");
  return rule->default_value;
}

bool ElementReader::Given(const std::string& name) const { return params_.count(name) != 0; }

std::map<std::string, double> ElementReader::GivenParams() const {
  std::map<std::string, double> out;
  for (const auto& [k, v] : params_) out[k] = v.first;
  return out;
}

void ElementReader::Check(const std::string& param, bool ok, const std::string& rule) const {
  if (ok) return;
  auto it = param_where_.find(param);
  if (it == param_where_.end()) Fail("parameter '" + param + "' " + rule);
  const Source& s = it->second.first ? *component_ : *instance_;
  FailAt(s.file, it->second.second, "parameter '" + param + "' " + rule);
}

std::vector<ElementReader> ElementReader::Children(const std::string& element) const {
  const ElementSpec* child = spec_->Child(element);
  if (!child) throw Error("internal: <" + spec_->element + "> has no child <" + element + ">");
  std::vector<ElementReader> out;
  const Source* from = instance_.get();
  if (!from->e->FirstChildElement(element.c_str()) && component_) from = component_.get();
  for (const XMLElement* c = from->e->FirstChildElement(element.c_str()); c;
       c = c->NextSiblingElement(element.c_str())) {
    auto src = std::make_shared<Source>();
    src->e = c;
    src->file = from->file;
    src->dir = from->dir;
    src->doc = from->doc;
    out.push_back(ElementReader(std::move(src), nullptr, *child));
  }
  return out;
}

std::unique_ptr<ElementReader> ElementReader::Child(const std::string& element) const {
  std::vector<ElementReader> all = Children(element);
  if (all.empty()) return nullptr;
  return std::make_unique<ElementReader>(std::move(all.front()));
}

void ElementReader::Fail(const std::string& what) const { FailAt(instance_->file, instance_->e, what); }

void ElementReader::FailAttribute(const std::string& a, const std::string& what) const {
  if (component_ && !instance_->e->Attribute(a.c_str()) && component_->e->Attribute(a.c_str()))
    FailAt(component_->file, component_->e, what);
  Fail(what);
}

}  // namespace colibri
