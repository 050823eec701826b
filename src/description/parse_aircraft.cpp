// Second pass over a description: the colibri extension elements, read with
// tinyxml2 (which keeps line numbers), and the conversion to FRD body axes.

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "colibri/core/errors.hpp"
#include "colibri/core/rotation.hpp"
#include "colibri/description/aircraft_description.hpp"
#include "colibri/core/units.hpp"
#include "internal.hpp"

namespace colibri {


namespace {
BladeElementRotorConfig BladeRotorConfig(const DiskRotorConfig& r, BladeElementRotorConfig b);
}  // namespace

namespace {

using tinyxml2::XMLElement;
constexpr const char* kPrefix = "colibri:";

// One parsed file: its path (for messages) and folder (for component files).
struct Context {
  std::string file;
  std::filesystem::path dir;
};

std::string Label(const XMLElement* e) {
  std::string s = e->Name();
  if (const char* n = e->Attribute("name")) s += std::string(" name='") + n + "'";
  return s;
}

[[noreturn]] void Fail(const Context& c, const XMLElement* e, const std::string& what) {
  throw ConfigError(internal::Where(c.file, e->GetLineNum(), Label(e)) + what);
}

SourceLocation Locate(const Context& c, const XMLElement* e) {
  return {c.file, e->GetLineNum(), Label(e)};
}

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// Rejects attributes outside `allowed`.
void CheckAttributes(const Context& c, const XMLElement* e, const std::vector<std::string>& allowed) {
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    // Namespace declarations (xmlns:colibri in a component file) are XML's own.
    if (std::string(a->Name()).rfind("xmlns", 0) == 0) continue;
    bool ok = false;
    for (const auto& n : allowed) ok |= (n == a->Name());
    if (!ok)
      Fail(c, e, std::string("unknown attribute '") + a->Name() +
                     "' (accepted: " + (allowed.empty() ? "none" : Join(allowed)) + ")");
  }
}

// `accepted`, when given, lists the values the attribute takes (for the message).
std::string RequireAttribute(const Context& c, const XMLElement* e, const char* name,
                             const char* accepted = nullptr) {
  const char* v = e->Attribute(name);
  if (!v || !*v)
    Fail(c, e, std::string("missing required attribute '") + name + "'" +
                   (accepted ? std::string(" (accepted: ") + accepted + ")" : std::string()));
  return v;
}

// Rejects a second `name` child of `e` (one that would otherwise be ignored).
void OnlyOne(const Context& c, const XMLElement* e, const char* name) {
  if (const XMLElement* first = e->FirstChildElement(name))
    if (const XMLElement* second = first->NextSiblingElement(name))
      Fail(c, second, std::string("only one <") + name + "> is allowed inside <" + e->Name() +
                          "> (the first is at line " + std::to_string(first->GetLineNum()) + ")");
}

std::string OptionalAttribute(const XMLElement* e, const char* name, const std::string& def = "") {
  const char* v = e->Attribute(name);
  return v ? v : def;
}

bool BoolAttribute(const Context& c, const XMLElement* e, const char* name, bool def) {
  const char* v = e->Attribute(name);
  if (!v) return def;
  const std::string s = v;
  if (s == "true" || s == "1") return true;
  if (s == "false" || s == "0") return false;
  Fail(c, e, std::string("attribute '") + name + "' must be true or false, got '" + s + "'");
}

double ParseDouble(const Context& c, const XMLElement* e, const std::string& text,
                   const std::string& what) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument(text);
    return v;
  } catch (const std::exception&) {
    Fail(c, e, what + " '" + text + "' is not a finite number");
  }
}

std::vector<double> ParseList(const Context& c, const XMLElement* e, const std::string& text,
                              const std::string& what) {
  std::vector<double> out;
  std::istringstream is(text);
  std::string tok;
  while (is >> tok) out.push_back(ParseDouble(c, e, tok, what));
  return out;
}

std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream is(text);
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
}

// ---- <colibri:param name value unit> ----------------------------------------

void CheckChildren(const Context& c, const XMLElement* e, const std::vector<std::string>& allowed);

struct ParamSpecXml {
  const char* name;
  Dimension dim;
  bool required;
  double def;
  bool integer = false;
};

struct ParamValue {
  double si;
  const XMLElement* element;
};

// Reads the <colibri:param> children of `e` against `table`; values in
// `inherited` (a component file) are overridden by `e`'s own.
std::map<std::string, ParamValue> ReadParams(const Context& c, const XMLElement* e,
                                             const std::vector<ParamSpecXml>& table,
                                             std::map<std::string, ParamValue> inherited = {},
                                             bool check_required = true) {
  std::vector<std::string> names;
  for (const auto& t : table) names.push_back(t.name);
  for (const XMLElement* p = e->FirstChildElement("colibri:param"); p;
       p = p->NextSiblingElement("colibri:param")) {
    CheckAttributes(c, p, {"name", "value", "unit"});
    CheckChildren(c, p, {});
    const std::string n = RequireAttribute(c, p, "name");
    const ParamSpecXml* spec = nullptr;
    for (const auto& t : table)
      if (n == t.name) spec = &t;
    if (!spec)
      Fail(c, p, "unknown parameter '" + n + "' in <" + Label(e) + "> (accepted: " + Join(names) +
                     ")");
    const double v = ParseDouble(c, p, RequireAttribute(c, p, "value"), "value of '" + n + "'");
    const std::string unit = OptionalAttribute(p, "unit");
    double si = 0.0;
    if (!ConvertToSi(v, unit, spec->dim, &si))
      Fail(c, p, "parameter '" + n + "': unit '" + unit + "' is not a unit of this quantity (accepted: " +
                     (AcceptedUnits(spec->dim).empty() ? "none (dimensionless)" : AcceptedUnits(spec->dim)) +
                     ")");
    if (spec->integer && (si != std::floor(si)))
      Fail(c, p, "parameter '" + n + "' must be a whole number, got " + std::to_string(v));
    inherited[n] = {si, p};
  }
  for (const auto& t : table)
    if (check_required && t.required && !inherited.count(t.name))
      Fail(c, e, std::string("missing required parameter '") + t.name + "' [" + SiUnit(t.dim) +
                     "] (write <colibri:param name=\"" + t.name + "\" value=\"...\" unit=\"...\"/>)");
  return inherited;
}

double Get(const std::map<std::string, ParamValue>& m, const std::vector<ParamSpecXml>& table,
           const char* name) {
  auto it = m.find(name);
  if (it != m.end()) return it->second.si;
  for (const auto& t : table)
    if (std::string(t.name) == name) return t.def;
  throw Error(std::string("internal: no parameter table entry '") + name + "'");
}

// Rejects child elements outside `allowed`.
void CheckChildren(const Context& c, const XMLElement* e, const std::vector<std::string>& allowed) {
  for (const XMLElement* ch = e->FirstChildElement(); ch; ch = ch->NextSiblingElement()) {
    bool ok = false;
    for (const auto& n : allowed) ok |= (n == ch->Name());
    if (!ok)
      Fail(c, ch, std::string("unknown element <") + ch->Name() + "> inside <" + e->Name() +
                      "> (accepted: " + (allowed.empty() ? "none" : Join(allowed)) + ")");
  }
}

// Physical range check with the parameter's own line.
void RequireRange(const Context& c, const XMLElement* owner,
                  const std::map<std::string, ParamValue>& m, const char* name, bool ok,
                  const std::string& rule) {
  if (ok) return;
  auto it = m.find(name);
  const XMLElement* at = it != m.end() ? it->second.element : owner;
  Fail(c, at, std::string("parameter '") + name + "' " + rule);
}

// ---- the elements ---------------------------------------------------------------

const std::vector<ParamSpecXml>& RotorTable() {
  static const std::vector<ParamSpecXml> t = {
      {"blades", Dimension::kNone, true, 2, true},
      {"radius", Dimension::kLength, true, 0},
      {"chord", Dimension::kLength, true, 0},
      {"twist", Dimension::kAngle, false, 0},
      {"root_cutout", Dimension::kNone, false, 0},
      {"lift_slope", Dimension::kNone, false, 5.73},
      {"drag0", Dimension::kNone, false, 0.01},
      {"drag2", Dimension::kNone, false, 0},
      {"rotor_inertia", Dimension::kInertia, false, 0},
      {"theta0", Dimension::kAngle, false, 0},
      {"theta1c", Dimension::kAngle, false, 0},
      {"theta1s", Dimension::kAngle, false, 0},
      {"flap_inertia", Dimension::kInertia, false, 0},
      {"flap_stiffness", Dimension::kStiffness, false, 0},
      {"precone", Dimension::kAngle, false, 0},
      {"omega_min", Dimension::kAngularVelocity, false, 0},
      {"radial_points", Dimension::kNone, false, 8, true},
      {"azimuth_points", Dimension::kNone, false, 24, true},
  };
  return t;
}

// model="blades": the shared rotor parameters (not azimuth_points) and the
// blade-element ones.
const std::vector<ParamSpecXml>& BladeRotorTable() {
  static const std::vector<ParamSpecXml> t = [] {
    std::vector<ParamSpecXml> v;
    for (const auto& p : RotorTable())
      if (std::string(p.name) != "azimuth_points") v.push_back(p);
    for (auto& p : v)
      if (std::string(p.name) == "radial_points") p.def = 12;
    // A sectioned blade (<colibri:section>) has no `chord` parameter: required
    // only without sections (checked by ReadRotor).
    for (auto& p : v)
      if (std::string(p.name) == "chord") p.required = false;
    const std::vector<ParamSpecXml> extra = {
        {"hinge_offset", Dimension::kNone, false, 0},
        {"flap_damping", Dimension::kViscousFriction, false, 0},
        {"blade_mass", Dimension::kMass, false, 0},
        {"flap_moment", Dimension::kFirstMoment, false, 0},
        {"tip_chord", Dimension::kLength, false, 0},
        {"thickness", Dimension::kNone, false, 0.12},
        {"tip_thickness", Dimension::kNone, false, 0},
        {"drag1", Dimension::kNone, false, 0},
        {"tip_loss_factor", Dimension::kNone, false, 0.97},
        {"induced_power_factor", Dimension::kNone, false, 1},
        {"azimuth0", Dimension::kAngle, false, 0},
    };
    v.insert(v.end(), extra.begin(), extra.end());
    return v;
  }();
  return t;
}

const std::vector<ParamSpecXml>& SpeedTable() {
  // time_constant: the speed loop of mode "control" (rotor_common.hpp).
  static const std::vector<ParamSpecXml> t = {{"omega", Dimension::kAngularVelocity, true, 0},
                                              {"time_constant", Dimension::kTime, false, 0.02}};
  return t;
}

const std::vector<std::string> kRotorAttributes = {"name", "link",    "sense",   "model",
                                                   "flap", "small_angle", "airfoil", "tip_loss",
                                                   "inflow", "file"};
const std::vector<std::string> kRotorChildren = {"colibri:param", "colibri:speed",
                                                 "colibri:controls"};
// The children of a rotor element: kRotorChildren and the blade sections of
// model="blades" (refused for model="disk" by ReadRotor).
std::vector<std::string> RotorChildren() {
  std::vector<std::string> v = kRotorChildren;
  v.push_back("colibri:section");
  return v;
}

// The linear-blade parameters that a sectioned blade replaces.
const char* const kLinearBladeParams[] = {"chord", "tip_chord", "twist", "thickness",
                                          "tip_thickness"};

// <colibri:section r chord unit twist twist_unit thickness/> children of a
// model="blades" rotor: a piecewise-linear blade, stations in increasing r
// from at most the root cutout to the tip.
std::vector<BladeSection> ReadSections(const Context& c, const XMLElement* rotor,
                                       double radius, double root_cutout) {
  std::vector<BladeSection> out;
  const XMLElement* last = nullptr;
  for (const XMLElement* s = rotor->FirstChildElement("colibri:section"); s;
       s = s->NextSiblingElement("colibri:section")) {
    CheckAttributes(c, s, {"r", "chord", "unit", "twist", "twist_unit", "thickness"});
    CheckChildren(c, s, {});
    BladeSection b;
    b.r = ParseDouble(c, s, RequireAttribute(c, s, "r"), "r");
    const double chord = ParseDouble(c, s, RequireAttribute(c, s, "chord"), "chord");
    const std::string unit = OptionalAttribute(s, "unit");
    if (!ConvertToSi(chord, unit, Dimension::kLength, &b.chord))
      Fail(c, s, "chord: unit '" + unit + "' is not a length unit (accepted: " +
                     AcceptedUnits(Dimension::kLength) + ")");
    const double twist = ParseDouble(c, s, OptionalAttribute(s, "twist", "0"), "twist");
    const std::string tunit = OptionalAttribute(s, "twist_unit");
    if (!ConvertToSi(twist, tunit, Dimension::kAngle, &b.twist))
      Fail(c, s, "twist: unit '" + tunit + "' is not an angle unit (accepted: " +
                     AcceptedUnits(Dimension::kAngle) + ")");
    b.thickness = ParseDouble(c, s, OptionalAttribute(s, "thickness", "0.12"), "thickness");
    if (!(b.r >= 0.0 && b.r <= 1.0))
      Fail(c, s, "r must be in [0, 1] (a fraction of the radius), got " + std::to_string(b.r));
    if (!out.empty() && !(b.r > out.back().r))
      Fail(c, s, "r must increase from section to section (the previous section, line " +
                     std::to_string(last->GetLineNum()) + ", has r = " +
                     std::to_string(out.back().r) + ")");
    if (!(b.chord > 0.0 && b.chord < radius))
      Fail(c, s, "chord must be > 0 m and smaller than the radius");
    if (!(b.thickness > 0.0 && b.thickness < 1.0))
      Fail(c, s, "thickness must be in (0, 1) (thickness / chord)");
    out.push_back(b);
    last = s;
  }
  if (out.size() < 2)
    Fail(c, rotor, "a sectioned blade needs at least two <colibri:section> elements (found " +
                       std::to_string(out.size()) + ")");
  if (out.front().r > root_cutout + 1e-12)
    Fail(c, rotor->FirstChildElement("colibri:section"),
         "the first section must lie at or inboard of the root cutout (r = " +
             std::to_string(out.front().r) + " > root_cutout = " + std::to_string(root_cutout) +
             ")");
  if (out.back().r < 1.0 - 1e-12)
    Fail(c, last, "the last section must be at the tip, r = 1 (got r = " +
                      std::to_string(out.back().r) + ")");
  return out;
}

// The model="blades" part of a rotor: airfoil, tip loss and blade parameters
// (the shared ones are in rd->config, read by ReadRotor).
void ReadBladeModel(const Context& c, const XMLElement* e, const Context& airfoil_context,
                    const std::string& airfoil, const std::string& tip_loss,
                    const std::map<std::string, ParamValue>& params,
                    const std::vector<ParamSpecXml>& t, RotorDescription* rd) {
  BladeElementRotorConfig& b = rd->blades;
  const DiskRotorConfig& r = rd->config;
  if (airfoil == "linear") {
    b.airfoil = AirfoilModel::kLinear;
  } else {
    if (r.small_angle)
      Fail(c, e, "small_angle=\"true\" applies to airfoil=\"linear\" only, not to the table '" +
                     airfoil + "'");
    std::string path;
    if (airfoil == "generic") {
      try {
        path = GenericAirfoilPath();
      } catch (const ConfigError& err) {
        Fail(c, e, std::string("airfoil 'generic': ") + err.what());
      }
    } else {
      path = (airfoil_context.dir / airfoil).string();
    }
    try {
      b.table = std::make_shared<AirfoilTable>(AirfoilTable::Load(path));
    } catch (const ConfigError& err) {
      Fail(c, e, std::string("airfoil table (accepted: linear, generic or a CSV path relative "
                             "to the file): ") + err.what());
    }
    b.airfoil = AirfoilModel::kTable;
  }
  if (tip_loss == "none") b.tip_loss = TipLossModel::kNone;
  else if (tip_loss == "prandtl") b.tip_loss = TipLossModel::kPrandtl;
  else if (tip_loss == "factor") b.tip_loss = TipLossModel::kFactor;
  else Fail(c, e, "attribute 'tip_loss' must be 'none', 'prandtl' or 'factor', got '" + tip_loss + "'");
  b.hinge_offset = Get(params, t, "hinge_offset");
  b.flap_damping = Get(params, t, "flap_damping");
  b.blade_mass = Get(params, t, "blade_mass");
  b.flap_moment = Get(params, t, "flap_moment");
  b.tip_chord = Get(params, t, "tip_chord");
  b.thickness = Get(params, t, "thickness");
  b.tip_thickness = Get(params, t, "tip_thickness");
  b.drag1 = Get(params, t, "drag1");
  b.tip_loss_factor = Get(params, t, "tip_loss_factor");
  b.induced_power_factor = Get(params, t, "induced_power_factor");
  b.initial_azimuth = Get(params, t, "azimuth0");
  RequireRange(c, e, params, "hinge_offset", b.hinge_offset >= 0.0 && b.hinge_offset < 0.5,
               "must be in [0, 0.5) (a fraction of the radius)");
  RequireRange(c, e, params, "root_cutout", r.root_cutout >= b.hinge_offset,
               "must be >= hinge_offset (the lifting blade starts outboard of the hinge)");
  RequireRange(c, e, params, "blade_mass", b.blade_mass >= 0.0, "must be >= 0 kg");
  RequireRange(c, e, params, "flap_damping", b.flap_damping >= 0.0, "must be >= 0 N*m*s/rad");
  RequireRange(c, e, params, "tip_chord", b.tip_chord >= 0.0 && b.tip_chord < r.radius,
               "must be >= 0 m (0: constant chord) and smaller than the radius");
  RequireRange(c, e, params, "thickness", b.thickness > 0.0 && b.thickness < 1.0,
               "must be in (0, 1) (thickness / chord)");
  RequireRange(c, e, params, "tip_thickness", b.tip_thickness >= 0.0 && b.tip_thickness < 1.0,
               "must be in [0, 1) (0: constant thickness)");
  if (b.tip_loss == TipLossModel::kFactor)
    RequireRange(c, e, params, "tip_loss_factor",
                 b.tip_loss_factor > r.root_cutout && b.tip_loss_factor < 1.0,
                 "must be in (root_cutout, 1)");
  RequireRange(c, e, params, "induced_power_factor",
               b.induced_power_factor >= 1.0 && b.induced_power_factor <= 3.0,
               "must be in [1, 3] (1: ideal momentum inflow)");
  if (r.flap == FlapModel::kHinged && !(b.blade_mass > 0.0 || r.flap_inertia > 0.0))
    RequireRange(c, e, params, "blade_mass", false,
                 "must be > 0 kg (or give flap_inertia > 0) for a hinged rotor");
  // The blade's mass M, first moment S_beta and second moment I_beta about the
  // hinge, over its length L = (1 - e) R outboard of it, are moments of one
  // non-negative mass distribution m(r) on [0, L]: S = int m r dr <= M L,
  // I = int m r^2 dr <= M L^2, and S^2 <= M I (Cauchy-Schwarz). A uniform blade
  // (the defaults: S = M L / 2, I = M L^2 / 3) satisfies all three.
  RequireRange(c, e, params, "flap_moment", b.flap_moment >= 0.0, "must be >= 0 kg*m");
  if (b.flap_moment > 0.0 && !(b.blade_mass > 0.0))
    RequireRange(c, e, params, "flap_moment", false,
                 "needs blade_mass > 0 kg (a first moment of mass needs mass)");
  if (b.blade_mass > 0.0) {
    const double len = (1.0 - b.hinge_offset) * r.radius;
    const double m = b.blade_mass;
    const double s1 = b.flap_moment > 0.0 ? b.flap_moment : m * len / 2.0;
    const double i2 = r.flap_inertia > 0.0 ? r.flap_inertia : m * len * len / 3.0;
    auto num = [](double v) {
      std::ostringstream os;
      os << std::setprecision(6) << v;
      return os.str();
    };
    RequireRange(c, e, params, "flap_moment", s1 <= m * len * (1.0 + 1e-12),
                 "(" + num(s1) + " kg*m) must be <= blade_mass x blade length outboard of the "
                 "hinge (" + num(m * len) + " kg*m: all the mass at the tip)");
    RequireRange(c, e, params, "flap_inertia", i2 <= m * len * len * (1.0 + 1e-12),
                 "(" + num(i2) + " kg*m^2) must be <= blade_mass x (blade length outboard of the "
                 "hinge)^2 (" + num(m * len * len) + " kg*m^2: all the mass at the tip)");
    RequireRange(c, e, params, b.flap_moment > 0.0 ? "flap_moment" : "flap_inertia",
                 s1 * s1 <= m * i2 * (1.0 + 1e-12),
                 "breaks flap_moment^2 <= blade_mass x flap_inertia (" + num(s1 * s1) + " > " +
                     num(m * i2) + " kg^2*m^2), which holds for any distribution of mass along "
                     "the blade (a flap_moment not given is the uniform blade's, blade_mass x "
                     "length / 2; a flap_inertia not given, blade_mass x length^2 / 3)");
  }
}

// A rotor element, possibly completed by a component file (JSBSim style).
RotorDescription ReadRotor(const Context& c, const XMLElement* e,
                           const internal::UrdfData& urdf, bool flu) {
  CheckAttributes(c, e, kRotorAttributes);
  CheckChildren(c, e, RotorChildren());
  OnlyOne(c, e, "colibri:speed");
  OnlyOne(c, e, "colibri:controls");
  RotorDescription rd;
  rd.where = Locate(c, e);
  DiskRotorConfig& r = rd.config;
  r.name = RequireAttribute(c, e, "name");

  // Component file: the same element syntax; the instance overrides it.
  tinyxml2::XMLDocument comp_doc;
  const XMLElement* comp = nullptr;
  Context cc = c;
  std::map<std::string, ParamValue> inherited;
  // Which file an attribute came from (the instance's or the component's).
  auto attr_context = [&](const char* name) -> const Context& {
    if (!e->Attribute(name) && comp && comp->Attribute(name)) return cc;
    return c;
  };
  auto attr = [&](const char* name, const std::string& def) {
    if (const char* v = e->Attribute(name)) return std::string(v);
    if (comp)
      if (const char* v = comp->Attribute(name)) return std::string(v);
    return def;
  };
  if (const char* f = e->Attribute("file")) {
    const std::filesystem::path path = c.dir / f;
    cc.file = path.string();
    cc.dir = path.parent_path();
    if (comp_doc.LoadFile(cc.file.c_str()) != tinyxml2::XML_SUCCESS)
      Fail(c, e, "cannot read component file '" + cc.file + "': " + comp_doc.ErrorStr());
    comp = comp_doc.RootElement();
    if (!comp || std::string(comp->Name()) != "colibri:rotor")
      Fail(c, e, "component file '" + cc.file + "' must hold one <colibri:rotor> element");
    CheckAttributes(cc, comp,
                    {"sense", "model", "flap", "small_angle", "airfoil", "tip_loss", "inflow"});
    CheckChildren(cc, comp, RotorChildren());
    // Required parameters may be left to the instance: checked below, once.
    OnlyOne(cc, comp, "colibri:speed");
    OnlyOne(cc, comp, "colibri:controls");
  }
  const std::string model = attr("model", "disk");
  if (model != "disk" && model != "blades")
    Fail(attr_context("model"), attr_context("model").file == c.file ? e : comp,
         "rotor model '" + model + "' is not known (accepted: disk, blades)");
  const bool blades = model == "blades";
  rd.model = model;
  const std::vector<ParamSpecXml>& table = blades ? BladeRotorTable() : RotorTable();
  if (comp) inherited = ReadParams(cc, comp, table, {}, false);
  // Parameters: the component's, then the instance's. Required ones may come
  // from either, so the instance is checked with the component's as inherited.
  const auto params = ReadParams(c, e, table, inherited);

  std::vector<std::string> links;
  for (const auto& [n, f] : urdf.frames) links.push_back(n), (void)f;
  rd.link = RequireAttribute(c, e, "link", ("a link of the URDF: " + Join(links)).c_str());
  auto fr = urdf.frames.find(rd.link);
  if (fr == urdf.frames.end())
    Fail(c, e, "link '" + rd.link + "' is not a link of the URDF (links: " + Join(links) + ")");
  const std::string sense = attr("sense", "");
  if (sense.empty())
    Fail(c, e, "missing required attribute 'sense' (accepted: ccw, cw; on the instance or in its "
               "component file)");
  if (sense == "ccw") r.sense = RotationSense::kCcw;
  else if (sense == "cw") r.sense = RotationSense::kCw;
  else Fail(c, e, "attribute 'sense' must be 'ccw' or 'cw' (about the thrust axis, seen looking against the thrust), got '" + sense + "'");
  const std::string flap = attr("flap", "rigid");
  if (flap == "rigid") r.flap = FlapModel::kRigid;
  else if (flap == "hinged") r.flap = FlapModel::kHinged;
  else Fail(c, e, "attribute 'flap' must be 'rigid' or 'hinged', got '" + flap + "'");
  // Inflow model (both rotor models; inflow.hpp). The coaxial pairing is a
  // <colibri:coaxial> element of the robot.
  const std::string inflow = attr("inflow", "uniform");
  if (inflow == "uniform") r.inflow.model = InflowModel::kUniform;
  else if (inflow == "pitt_peters") r.inflow.model = InflowModel::kPittPeters;
  else Fail(attr_context("inflow"), attr_context("inflow").file == c.file ? e : comp,
            "attribute 'inflow' must be 'uniform' or 'pitt_peters', got '" + inflow + "'");
  const std::string sa = attr("small_angle", "false");
  if (sa != "true" && sa != "false") Fail(c, e, "attribute 'small_angle' must be true or false");
  r.small_angle = sa == "true";

  const auto& t = table;
  r.num_blades = static_cast<int>(Get(params, t, "blades"));
  r.radius = Get(params, t, "radius");
  r.chord = Get(params, t, "chord");
  r.twist = Get(params, t, "twist");
  r.root_cutout = Get(params, t, "root_cutout");
  r.lift_slope = Get(params, t, "lift_slope");
  r.drag0 = Get(params, t, "drag0");
  r.drag2 = Get(params, t, "drag2");
  r.rotor_inertia = Get(params, t, "rotor_inertia");
  r.theta0 = Get(params, t, "theta0");
  r.theta1c = Get(params, t, "theta1c");
  r.theta1s = Get(params, t, "theta1s");
  r.flap_inertia = Get(params, t, "flap_inertia");
  r.flap_stiffness = Get(params, t, "flap_stiffness");
  r.precone = Get(params, t, "precone");
  r.omega_min = Get(params, t, "omega_min");
  r.radial_points = static_cast<int>(Get(params, t, "radial_points"));
  if (!blades) r.azimuth_points = static_cast<int>(Get(params, t, "azimuth_points"));
  RequireRange(c, e, params, "radius", r.radius > 0.0, "must be > 0 m");
  // Blade sections (model="blades"): the instance's, else the component's
  // (like <colibri:speed>, the instance's replace the component's).
  const XMLElement* sec_owner = nullptr;
  if (e->FirstChildElement("colibri:section")) sec_owner = e;
  else if (comp && comp->FirstChildElement("colibri:section")) sec_owner = comp;
  const Context& sec_context = sec_owner == e ? c : cc;
  if (sec_owner && !blades)
    Fail(sec_context, sec_owner->FirstChildElement("colibri:section"),
         "<colibri:section> applies to model=\"blades\" only");
  if (sec_owner) {
    rd.blades.sections = ReadSections(sec_context, sec_owner, r.radius, r.root_cutout);
    for (const char* n : kLinearBladeParams)
      if (params.count(n))
        RequireRange(c, e, params, n, false,
                     "does not apply to a sectioned blade (its <colibri:section> elements give "
                     "chord, twist and thickness along the span)");
  } else {
    if (!params.count("chord"))
      Fail(c, e, "missing required parameter 'chord' [m] (write <colibri:param name=\"chord\" "
                 "value=\"...\" unit=\"...\"/>" +
                     std::string(blades ? ", or describe the blade by <colibri:section> elements)"
                                        : ")"));
    RequireRange(c, e, params, "chord", r.chord > 0.0 && r.chord < r.radius,
                 "must be > 0 m and smaller than the radius");
  }
  RequireRange(c, e, params, "blades", r.num_blades >= 1, "must be >= 1");
  RequireRange(c, e, params, "root_cutout", r.root_cutout >= 0.0 && r.root_cutout < 1.0,
               "must be in [0, 1) (a fraction of the radius)");
  RequireRange(c, e, params, "lift_slope", r.lift_slope > 0.0, "must be > 0 per radian");
  RequireRange(c, e, params, "rotor_inertia", r.rotor_inertia >= 0.0, "must be >= 0 kg*m^2");
  if (r.flap == FlapModel::kHinged && !blades)
    RequireRange(c, e, params, "flap_inertia", r.flap_inertia > 0.0,
                 "must be > 0 kg*m^2 for a hinged rotor");
  for (const char* a : {"airfoil", "tip_loss"})
    if (!blades && (e->Attribute(a) || (comp && comp->Attribute(a))))
      Fail(attr_context(a), attr_context(a).file == c.file ? e : comp,
           std::string("attribute '") + a + "' applies to model=\"blades\" only");
  if (blades) ReadBladeModel(c, e, attr_context("airfoil"), attr("airfoil", "linear"),
                             attr("tip_loss", "none"), params, t, &rd);

  // Speed: <colibri:speed mode="constant|control" effector squared> + omega.
  const XMLElement* sp = e->FirstChildElement("colibri:speed");
  const Context* spc = &c;
  if (!sp && comp) sp = comp->FirstChildElement("colibri:speed"), spc = &cc;
  if (!sp) Fail(c, e, "missing required element <colibri:speed mode=\"constant|control\">");
  CheckAttributes(*spc, sp, {"mode", "effector", "squared", "propulsion"});
  CheckChildren(*spc, sp, {"colibri:param"});
  const auto sparams = ReadParams(*spc, sp, SpeedTable());
  const double omega = Get(sparams, SpeedTable(), "omega");
  RequireRange(*spc, sp, sparams, "omega", omega > 0.0, "must be > 0 rad/s");
  const std::string mode = RequireAttribute(*spc, sp, "mode", "constant, control");
  const bool squared = BoolAttribute(*spc, sp, "squared", false);
  const auto tau = sparams.find("time_constant");
  if (tau != sparams.end() && mode != "control")
    Fail(*spc, tau->second.element,
         "parameter 'time_constant' (the speed loop) applies to speed mode 'control' only");
  if (mode == "control")
    RequireRange(*spc, sp, sparams, "time_constant", Get(sparams, SpeedTable(), "time_constant") > 0.0,
                 "must be > 0 s (the speed loop exchanges the rotor's angular momentum with the airframe)");
  if (mode == "constant") {
    if (sp->Attribute("effector") || squared)
      Fail(*spc, sp, "a constant-speed rotor takes no effector");
    r.speed = SpeedSource::Constant(omega);
  } else if (mode == "control") {
    const std::string eff = OptionalAttribute(sp, "effector",
                                              r.name + (squared ? ".omega_squared" : ".omega"));
    r.speed = SpeedSource::Control(eff, omega, squared);
    r.speed.time_constant = Get(sparams, SpeedTable(), "time_constant");
  } else if (mode == "state") {
    if (sp->Attribute("effector") || squared)
      Fail(*spc, sp, "a rotor whose speed is a propulsion state takes no effector (the mixer drives the propulsion input)");
    const std::string motor = RequireAttribute(*spc, sp, "propulsion");
    r.speed = SpeedSource::State(motor + ".omega", omega);
    // The rotor owns h = (I_r + s J r) Ω of everything spinning with Ω; the
    // motor's s J r is its parameter drive_momentum (propulsion_model.hpp).
    r.drive_momentum_param = motor + ".drive_momentum";
  } else {
    Fail(*spc, sp, "speed mode '" + mode + "' is not known (accepted: constant, control, state)");
  }
  // Mixed pitch: <colibri:controls theta0="effector" theta1c=... theta1s=.../>
  // Like <colibri:speed>, the instance's element replaces the component's.
  const XMLElement* ctl = e->FirstChildElement("colibri:controls");
  const Context* ctlc = &c;
  if (!ctl && comp) ctl = comp->FirstChildElement("colibri:controls"), ctlc = &cc;
  if (ctl) {
    CheckAttributes(*ctlc, ctl, {"theta0", "theta1c", "theta1s"});
    CheckChildren(*ctlc, ctl, {});
    r.theta0_effector = OptionalAttribute(ctl, "theta0");
    r.theta1c_effector = OptionalAttribute(ctl, "theta1c");
    r.theta1s_effector = OptionalAttribute(ctl, "theta1s");
  }

  // Hub pose from the link (converted to FRD if the file is FLU).
  internal::LinkFrame f = fr->second;
  if (flu) {
    const Eigen::Matrix3d m = Eigen::Vector3d(1, -1, -1).asDiagonal();
    f.p = m * f.p;
    f.r = m * f.r * m;
  }
  r.position = f.p;       // relative to the base origin; the builder subtracts the CG
  r.orientation = f.r;
  return rd;
}

// The coaxial pairs of a robot: both rotors exist, are distinct and in no
// other pair, have parallel shafts (same thrust direction) and their hubs on
// one axis, the same radius, and the upper hub is upstream (along the thrust).
void ReadCoaxialPairs(const Context& c, const XMLElement* robot, AircraftDescription* d) {
  // Tolerances: shaft directions within 0.01 rad, hubs within 0.01 R of one axis.
  constexpr double kAngleTol = 0.01, kAxisTol = 0.01;
  std::map<std::string, int> paired;  // rotor -> line of its pair
  std::vector<std::string> rotor_names;
  for (const auto& rd : d->rotors) rotor_names.push_back(rd.config.name);
  for (const XMLElement* e = robot->FirstChildElement("colibri:coaxial"); e;
       e = e->NextSiblingElement("colibri:coaxial")) {
    CheckAttributes(c, e, {"upper", "lower", "spacing", "upper_coefficient", "lower_coefficient"});
    CheckChildren(c, e, {});
    const std::string accepted = "a <colibri:rotor> of this file: " +
                                 (rotor_names.empty() ? std::string("none") : Join(rotor_names));
    const std::string names[2] = {RequireAttribute(c, e, "upper", accepted.c_str()),
                                  RequireAttribute(c, e, "lower", accepted.c_str())};
    RotorDescription* rd[2] = {nullptr, nullptr};
    for (int k = 0; k < 2; ++k) {
      for (auto& r : d->rotors)
        if (r.config.name == names[k]) rd[k] = &r;
      if (!rd[k])
        Fail(c, e, std::string("attribute '") + (k == 0 ? "upper" : "lower") + "': rotor '" +
                       names[k] + "' is not " + accepted);
    }
    if (names[0] == names[1])
      Fail(c, e, "the upper and lower rotors must be two different rotors, both are '" + names[0] +
                     "'");
    for (const std::string& n : names) {
      auto it = paired.find(n);
      if (it != paired.end())
        Fail(c, e, "rotor '" + n + "' is already in the coaxial pair at line " +
                       std::to_string(it->second) + " (a rotor has at most one partner)");
    }
    DiskRotorConfig& up = rd[0]->config;
    DiskRotorConfig& lo = rd[1]->config;
    // Thrust axes: −z_L in body axes (the rotor link's frame, FRD).
    const Eigen::Vector3d n_u = -up.orientation.col(2), n_l = -lo.orientation.col(2);
    const double angle = std::atan2(n_u.cross(n_l).norm(), n_u.dot(n_l));
    if (!(angle <= kAngleTol))
      Fail(c, e, "rotors '" + names[0] + "' and '" + names[1] +
                     "' are not coaxial: their thrust axes differ by " +
                     std::to_string(angle / M_PI * 180.0) +
                     " deg (accepted: parallel shafts thrusting the same way, within " +
                     std::to_string(kAngleTol) + " rad)");
    if (std::abs(up.radius - lo.radius) > 1e-9 * up.radius)
      Fail(c, e, "rotors '" + names[0] + "' and '" + names[1] +
                     "' must have the same radius for the coaxial interference model, got " +
                     std::to_string(up.radius) + " m and " + std::to_string(lo.radius) + " m");
    const Eigen::Vector3d gap = up.position - lo.position;  // lower hub to upper hub
    const double along = gap.dot(n_u);
    const double off_axis = (gap - along * n_u).norm();
    if (off_axis > kAxisTol * up.radius)
      Fail(c, e, "rotors '" + names[0] + "' and '" + names[1] +
                     "' are not coaxial: the hubs are " + std::to_string(off_axis) +
                     " m apart across the shaft axis (accepted: within " +
                     std::to_string(kAxisTol) + " R = " + std::to_string(kAxisTol * up.radius) +
                     " m)");
    if (along < -kAxisTol * up.radius)
      Fail(c, e, "rotor '" + names[0] + "' is not upstream of rotor '" + names[1] +
                     "' along the thrust axis (the upper hub is " + std::to_string(-along) +
                     " m downstream of the lower one): swap 'upper' and 'lower'");
    double coef[2] = {-1.0, -1.0};
    const char* cname[2] = {"upper_coefficient", "lower_coefficient"};
    for (int k = 0; k < 2; ++k)
      if (const char* v = e->Attribute(cname[k])) {
        coef[k] = ParseDouble(c, e, v, std::string("attribute '") + cname[k] + "'");
        if (!(coef[k] >= 0.0 && coef[k] <= 1.0))
          Fail(c, e, std::string("attribute '") + cname[k] +
                         "' must be in [0, 1] (the fraction of the partner's induced velocity), "
                         "got " + v);
      }
    double spacing = std::max(0.0, along / up.radius);
    if (const char* sv = e->Attribute("spacing")) {
      spacing = ParseDouble(c, e, sv, "attribute 'spacing'");
      if (!(spacing > 0.0))
        Fail(c, e, "attribute 'spacing' must be > 0 (hub distance as a fraction of the radius), "
                   "got " + std::string(sv));
    } else if (!(spacing > 1e-9) && (coef[0] < 0.0 || coef[1] < 0.0)) {
      Fail(c, e, "the hubs of '" + names[0] + "' and '" + names[1] +
                     "' are at the same place along the shaft: give 'spacing' (a fraction of "
                     "the radius), or both 'upper_coefficient' and 'lower_coefficient'");
    }
    up.inflow.coaxial = {names[1], true, spacing, coef[0]};
    lo.inflow.coaxial = {names[0], false, spacing, coef[1]};
    for (const std::string& n : names) paired[n] = e->GetLineNum();
  }
}

}  // namespace

AircraftDescription ParseAircraftFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the description file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string xml = ss.str();
  Context c{path, std::filesystem::path(path).parent_path()};
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw ConfigError(path + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML: " +
                      doc.ErrorStr());
  const XMLElement* robot = doc.RootElement();
  if (!robot) throw ConfigError(path + ":1: malformed XML: the file holds no element");
  if (std::string(robot->Name()) != "robot")
    Fail(c, robot, std::string("the root element is <") + robot->Name() +
                       "> but must be <robot> (a URDF file; accepted root: robot)");

  // Line numbers of links, joints and inertials, for the URDF pass's messages.
  std::map<std::string, int> lines;
  lines["robot"] = robot->GetLineNum();
  for (const XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const std::string n = OptionalAttribute(l, "name");
    lines["link:" + n] = l->GetLineNum();
    if (const XMLElement* i = l->FirstChildElement("inertial")) lines["inertial:" + n] = i->GetLineNum();
  }
  for (const XMLElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint"))
    lines["joint:" + OptionalAttribute(j, "name")] = j->GetLineNum();

  // Which colibri elements exist; unknown ones are errors.
  const std::vector<std::string> top = {"colibri:aircraft", "colibri:rotor",
                                        "colibri:coaxial",  "colibri:propulsion",
                                        "colibri:mixer",    "colibri:sas"};
  for (const XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string n = e->Name();
    if (n.rfind(kPrefix, 0) != 0) continue;
    bool ok = false;
    for (const auto& t : top) ok |= (t == n);
    if (!ok) Fail(c, e, "unknown colibri element (accepted under <robot>: " + Join(top) + ")");
  }
  const XMLElement* ac = robot->FirstChildElement("colibri:aircraft");
  if (!ac)
    Fail(c, robot, "missing required element <colibri:aircraft frame=\"FRD|FLU\"> (the element "
                   "that makes this URDF a colibri aircraft; accepted frames: FRD, FLU)");
  OnlyOne(c, robot, "colibri:aircraft");
  lines["colibri:aircraft"] = ac->GetLineNum();
  CheckAttributes(c, ac, {"frame", "base_link"});
  CheckChildren(c, ac, {"colibri:environment", "colibri:fuselage", "colibri:test_stand",
                        "colibri:flight_condition"});
  for (const char* n : {"colibri:environment", "colibri:fuselage", "colibri:test_stand",
                        "colibri:flight_condition"})
    OnlyOne(c, ac, n);

  AircraftDescription d;
  d.file = path;
  d.robot_where = Locate(c, robot);
  d.name = OptionalAttribute(robot, "name");
  d.frame = RequireAttribute(c, ac, "frame", "FRD, FLU");
  if (d.frame != "FRD" && d.frame != "FLU")
    Fail(c, ac, "attribute 'frame' must be FRD (x forward, y right, z down) or FLU (URDF's usual x forward, y left, z up), got '" + d.frame + "'");
  const bool flu = d.frame == "FLU";
  const internal::UrdfData urdf = internal::ReadUrdf(xml, path, OptionalAttribute(ac, "base_link"), lines);
  d.base_link = urdf.root_link;

  // Body: lumped inertia, converted once to FRD (flips the xy and xz terms).
  const Eigen::Matrix3d m = flu ? Eigen::Matrix3d(Eigen::Vector3d(1, -1, -1).asDiagonal())
                                : Eigen::Matrix3d::Identity();
  d.cg = m * urdf.cg;
  d.body.mass = urdf.mass;
  d.body.inertia = m * urdf.inertia * m;
  d.body_where = Locate(c, ac);

  if (const XMLElement* env = ac->FirstChildElement("colibri:environment")) {
    static const std::vector<ParamSpecXml> t = {
        {"gravity", Dimension::kAcceleration, false, IsaConstants::kStandardGravity},
        {"altitude", Dimension::kLength, false, 0.0},
        {"delta_isa", Dimension::kTemperatureDifference, false, 0.0},
        {"density", Dimension::kDensity, false, 0.0},
        {"wind_north", Dimension::kVelocity, false, 0.0},
        {"wind_east", Dimension::kVelocity, false, 0.0},
        {"wind_down", Dimension::kVelocity, false, 0.0}};
    CheckAttributes(c, env, {});
    CheckChildren(c, env, {"colibri:param"});
    const auto p = ReadParams(c, env, t);
    d.environment.gravity = Get(p, t, "gravity");
    d.environment.datum_altitude = Get(p, t, "altitude");
    d.environment.delta_isa = Get(p, t, "delta_isa");
    d.environment.fixed_density = Get(p, t, "density");
    d.environment.wind_ned =
        Eigen::Vector3d(Get(p, t, "wind_north"), Get(p, t, "wind_east"), Get(p, t, "wind_down"));
    RequireRange(c, env, p, "gravity", d.environment.gravity >= 0.0, "must be >= 0 m/s^2");
    RequireRange(c, env, p, "density", d.environment.fixed_density >= 0.0,
                 "must be > 0 kg/m^3 (or absent, for the ISA)");
  }
  if (const XMLElement* fus = ac->FirstChildElement("colibri:fuselage")) {
    static const std::vector<ParamSpecXml> t = {{"drag_area_x", Dimension::kArea, false, 0.0},
                                                {"drag_area_y", Dimension::kArea, false, 0.0},
                                                {"drag_area_z", Dimension::kArea, false, 0.0}};
    CheckAttributes(c, fus, {});
    CheckChildren(c, fus, {"colibri:param"});
    const auto p = ReadParams(c, fus, t);
    d.body.drag_area = Eigen::Vector3d(Get(p, t, "drag_area_x"), Get(p, t, "drag_area_y"),
                                       Get(p, t, "drag_area_z"));
    for (const char* n : {"drag_area_x", "drag_area_y", "drag_area_z"})
      RequireRange(c, fus, p, n, Get(p, t, n) >= 0.0, "must be >= 0 m^2");
  }
  if (const XMLElement* ts = ac->FirstChildElement("colibri:test_stand")) {
    CheckAttributes(c, ts, {});
    CheckChildren(c, ts, {});
    d.body.clamped = true;
  }
  if (const XMLElement* fc = ac->FirstChildElement("colibri:flight_condition")) {
    static const std::vector<ParamSpecXml> t = {
        {"airspeed", Dimension::kVelocity, false, 0.0},
        {"climb_rate", Dimension::kVelocity, false, 0.0},
        {"sideslip", Dimension::kAngle, false, 0.0},
        {"turn_rate", Dimension::kAngularVelocity, false, 0.0},
        {"heading", Dimension::kAngle, false, 0.0},
        {"altitude", Dimension::kLength, false, std::numeric_limits<double>::quiet_NaN()}};
    CheckAttributes(c, fc, {});
    CheckChildren(c, fc, {"colibri:param"});
    const auto p = ReadParams(c, fc, t);
    FlightCondition& f = d.flight_condition;
    f.airspeed = Get(p, t, "airspeed");
    f.climb_rate = Get(p, t, "climb_rate");
    f.sideslip = Get(p, t, "sideslip");
    f.turn_rate = Get(p, t, "turn_rate");
    f.heading = Get(p, t, "heading");
    f.altitude = Get(p, t, "altitude");
    RequireRange(c, fc, p, "airspeed", f.airspeed >= 0.0, "must be >= 0 m/s");
  }

  // Rotors.
  std::set<std::string> names = {"body"};
  for (const XMLElement* e = robot->FirstChildElement("colibri:rotor"); e;
       e = e->NextSiblingElement("colibri:rotor")) {
    RotorDescription rd = ReadRotor(c, e, urdf, flu);
    if (!names.insert(rd.config.name).second)
      Fail(c, e, "the name '" + rd.config.name + "' is used twice");
    rd.config.position -= d.cg;  // hub position relative to the CG
    d.body.load_sources.push_back(rd.config.name);
    d.rotors.push_back(std::move(rd));
  }

  // Coaxial pairs: <colibri:coaxial upper lower [spacing] [upper_coefficient]
  // [lower_coefficient]/> (inflow.hpp, SPEC §5.5).
  ReadCoaxialPairs(c, robot, &d);

  // Propulsion models (plugins): one per rotor in speed mode 'state'. Their
  // parameters' units come from the plugin's own parameter table, the unit and
  // range of their input from the input the model declares. The plugin search
  // looks in this file's folder for the models it names only
  // (plugin_loader.hpp).
  std::vector<std::string> named_models;
  for (const XMLElement* e = robot->FirstChildElement("colibri:propulsion"); e;
       e = e->NextSiblingElement("colibri:propulsion"))
    if (const char* m = e->Attribute("model")) named_models.push_back(m);
  // Each propulsion input signal, with the declaration of the model(s) reading it.
  struct PropulsionInput {
    Dimension dimension = Dimension::kVoltage;
    double min = 0.0, max = 0.0;  // the declared range (intersection if several read it)
    std::string readers;          // "the propulsion model 'M' of 'motor1'[, ...]"
    std::string declared;         // "throttle [-] in [0, 1]"
  };
  std::map<std::string, PropulsionInput> propulsion_inputs;
  for (const XMLElement* e = robot->FirstChildElement("colibri:propulsion"); e;
       e = e->NextSiblingElement("colibri:propulsion")) {
    CheckAttributes(c, e, {"name", "rotor", "model", "input"});
    CheckChildren(c, e, {"colibri:param"});
    if (!d.plugins)
      d.plugins = std::make_shared<PluginRegistry>(PluginRegistry::DefaultSearchPath(
          c.dir.empty() ? "." : c.dir.string(), named_models));
    PropulsionDescription pd;
    pd.where = Locate(c, e);
    PropulsionConfig& pc = pd.config;
    pc.name = RequireAttribute(c, e, "name");
    if (!names.insert(pc.name).second) Fail(c, e, "the name '" + pc.name + "' is used twice");
    pd.model = RequireAttribute(c, e, "model");
    PluginModelInfo info;
    try {
      info = d.plugins->Find(pd.model);
    } catch (const ConfigError& err) {
      Fail(c, e, err.what());
    }
    std::vector<ParamSpecXml> table;
    for (const auto& ps : info.params)
      table.push_back({ps.name, ps.dimension, ps.required, ps.default_value});
    for (const auto& [k, v] : ReadParams(c, e, table)) pc.params[k] = v.si;
    pc.rotor = RequireAttribute(c, e, "rotor");
    const RotorDescription* driven = nullptr;
    for (const auto& rd : d.rotors)
      if (rd.config.name == pc.rotor) driven = &rd;
    if (!driven) Fail(c, e, "rotor '" + pc.rotor + "' is not a <colibri:rotor> of this file");
    if (driven->config.speed.mode != SpeedMode::kState ||
        driven->config.speed.signal != pc.name + ".omega")
      Fail(c, e, "rotor '" + pc.rotor + "' must declare <colibri:speed mode=\"state\" propulsion=\"" +
                     pc.name + "\"> to be driven by it");
    pc.rotor_inertia = driven->config.rotor_inertia;
    // An individual-blade rotor loads its drive with Q_A plus the blades'
    // inertial torque (blade_element_rotor.hpp): its load_torque state.
    if (driven->model == "blades") {
      pc.load_torque = pc.rotor + ".load_torque";
      // rotor_inertia not given: the blades' own polar inertia, as the rotor
      // block takes it (blade_element_rotor.hpp), so that the motor's speed
      // equation carries the same inertia. A configuration the block refuses
      // is reported when it is built.
      if (pc.rotor_inertia == 0.0) {
        try {
          pc.rotor_inertia = BladeElementRotor(BladeRotorConfig(driven->config, driven->blades))
                                 .config()
                                 .rotor_inertia;
        } catch (const ConfigError&) {
        }
      }
    }
    pc.omega_nominal = driven->config.speed.omega;
    pc.input = OptionalAttribute(e, "input", pc.name + "." + info.input.name);
    pc.where = pd.where.ToString();
    const std::string reader = "the propulsion model '" + pd.model + "' of '" + pc.name + "'";
    auto [pi, fresh] = propulsion_inputs.try_emplace(pc.input);
    if (fresh) {
      pi->second = {info.input.dimension, info.input.min, info.input.max, reader,
                    info.input.Describe()};
    } else {
      if (pi->second.dimension != info.input.dimension)
        Fail(c, e, "input '" + pc.input + "' is read by " + pi->second.readers + " as " +
                       pi->second.declared + " and by " + reader + " as " + info.input.Describe() +
                       ": one signal cannot have two dimensions");
      pi->second.min = std::max(pi->second.min, info.input.min);
      pi->second.max = std::min(pi->second.max, info.input.max);
      pi->second.readers += ", " + reader;
      pi->second.declared += " and " + info.input.Describe();
      if (!(pi->second.min < pi->second.max))
        Fail(c, e, "input '" + pc.input + "' is read by " + pi->second.readers +
                       ", whose declared ranges (" + pi->second.declared + ") do not overlap");
    }
    d.propulsion.push_back(std::move(pd));
  }
  for (const auto& rd : d.rotors) {
    if (rd.config.speed.mode != SpeedMode::kState) continue;
    const std::string motor = rd.config.speed.signal.substr(0, rd.config.speed.signal.size() - 6);
    bool found = false;
    for (const auto& pd : d.propulsion) found |= pd.config.name == motor;
    if (!found)
      throw ConfigError(rd.where.ToString() + ": speed mode 'state' names the propulsion model '" +
                        motor + "', but the file has no <colibri:propulsion name=\"" + motor + "\">");
  }

  // Effectors the blocks read, for checking the mixer: effector -> unit, and for
  // a propulsion input the dimension and range its model(s) declare.
  std::map<std::string, std::string> readers;
  for (const auto& [in, pi] : propulsion_inputs) readers[in] = SiUnit(pi.dimension);
  for (const auto& rd : d.rotors) {
    const DiskRotorConfig& r = rd.config;
    if (r.speed.mode == SpeedMode::kControl)
      readers[r.speed.signal] = r.speed.squared ? "rad^2/s^2" : "rad/s";
    for (const std::string* s : {&r.theta0_effector, &r.theta1c_effector, &r.theta1s_effector})
      if (!s->empty()) readers[*s] = "rad";
  }

  if (const XMLElement* mx = robot->FirstChildElement("colibri:mixer")) {
    OnlyOne(c, robot, "colibri:mixer");
    CheckAttributes(c, mx, {"name", "inputs"});
    CheckChildren(c, mx, {"colibri:effector"});
    d.has_mixer = true;
    d.mixer_where = Locate(c, mx);
    d.mixer.name = OptionalAttribute(mx, "name", "mixer");
    const std::vector<std::string> inputs = Words(RequireAttribute(c, mx, "inputs"));
    if (inputs.empty()) Fail(c, mx, "attribute 'inputs' names no pilot input");
    for (const auto& in : inputs) {
      if (!names.insert(in).second) Fail(c, mx, "pilot input '" + in + "' is named twice");
      d.inputs.push_back({in, "-", 0.0, "pilot input"});
    }
    std::vector<const XMLElement*> rows;
    for (const XMLElement* ef = mx->FirstChildElement("colibri:effector"); ef;
         ef = ef->NextSiblingElement("colibri:effector"))
      rows.push_back(ef);
    if (rows.empty()) Fail(c, mx, "a mixer needs at least one <colibri:effector>");
    d.mixer.k = Eigen::MatrixXd::Zero(static_cast<long>(rows.size()), static_cast<long>(inputs.size()));
    d.mixer.bias = Eigen::VectorXd::Zero(static_cast<long>(rows.size()));
    std::set<std::string> seen;
    for (size_t i = 0; i < rows.size(); ++i) {
      const XMLElement* ef = rows[i];
      CheckAttributes(c, ef, {"name", "unit", "bias", "min", "max", "gains"});
      CheckChildren(c, ef, {});
      const std::string n = RequireAttribute(c, ef, "name");
      if (!seen.insert(n).second) Fail(c, ef, "effector '" + n + "' appears twice");
      auto rd = readers.find(n);
      if (rd == readers.end()) {
        std::vector<std::string> known;
        for (const auto& [k, u] : readers) known.push_back(k), (void)u;
        Fail(c, ef, "effector '" + n + "' drives no block (effectors the blocks read: " +
                        (known.empty() ? "none" : Join(known)) + ")");
      }
      const auto prop = propulsion_inputs.find(n);
      const Dimension dim = prop != propulsion_inputs.end() ? prop->second.dimension
                            : rd->second == "rad/s"         ? Dimension::kAngularVelocity
                            : rd->second == "rad"           ? Dimension::kAngle
                                                            : Dimension::kNone;
      const std::string unit = OptionalAttribute(ef, "unit");
      auto si = [&](double v, const char* what) {
        double out = 0.0;
        if (rd->second == "rad^2/s^2") {
          if (!unit.empty() && unit != "rad^2/s^2")
            Fail(c, ef, "unit of an omega_squared effector must be rad^2/s^2");
          return v;
        }
        if (!ConvertToSi(v, unit, dim, &out)) {
          std::string why;
          if (prop != propulsion_inputs.end())
            why = ": it drives the input of " + prop->second.readers + ", declared " +
                  (dim == Dimension::kNone ? std::string("dimensionless") : "in " + SiUnit(dim)) +
                  " (" + prop->second.declared + ")";
          Fail(c, ef, "unit '" + unit + "' is not a unit of this effector" + why + " (accepted: " +
                          AcceptedUnits(dim) + ")");
        }
        (void)what;
        return out;
      };
      const std::vector<double> gains =
          ParseList(c, ef, RequireAttribute(c, ef, "gains"), "gain");
      if (gains.size() != inputs.size())
        Fail(c, ef, "mixer row '" + n + "' has " + std::to_string(gains.size()) +
                        " gains but the mixer has " + std::to_string(inputs.size()) +
                        " inputs (" + Join(inputs) + "): K must be " +
                        std::to_string(rows.size()) + " x " + std::to_string(inputs.size()));
      for (size_t j = 0; j < gains.size(); ++j)
        d.mixer.k(static_cast<long>(i), static_cast<long>(j)) = si(gains[j], "gain");
      d.mixer.bias[static_cast<long>(i)] =
          si(ParseDouble(c, ef, RequireAttribute(c, ef, "bias"), "bias"), "bias");
      EffectorSpec spec;
      spec.name = n;
      spec.unit = rd->second;
      if (ef->Attribute("min")) spec.lower = si(ParseDouble(c, ef, ef->Attribute("min"), "min"), "min");
      if (ef->Attribute("max")) spec.upper = si(ParseDouble(c, ef, ef->Attribute("max"), "max"), "max");
      if (prop != propulsion_inputs.end()) {
        // A propulsion input's effector commands within the range its model
        // declares: limits left out are that range, limits given lie in it.
        const PropulsionInput& pi = prop->second;
        if (!ef->Attribute("min")) spec.lower = pi.min;
        if (!ef->Attribute("max")) spec.upper = pi.max;
        const bool low = spec.lower < pi.min, high = spec.upper > pi.max;
        if (low || high) {
          std::ostringstream os;
          os << "effector '" << n << "' can command " << (low ? spec.lower : spec.upper)
             << (pi.dimension == Dimension::kNone ? "" : " " + spec.unit) << " (its "
             << (low ? "min" : "max") << "), outside the range of the input of " << pi.readers
             << ": " << pi.declared << " (give min and max within it, or leave them out to take it)";
          Fail(c, ef, os.str());
        }
      }
      if (!(spec.lower < spec.upper)) Fail(c, ef, "min must be smaller than max");
      d.mixer.effectors.push_back(spec);
    }
    for (const auto& [k, u] : readers) {
      (void)u;
      if (!seen.count(k) && !propulsion_inputs.count(k))
        Fail(c, mx, "no <colibri:effector> drives '" + k + "', which a rotor reads");
    }
    d.mixer.signals = inputs;
  } else if (!readers.empty()) {
    // Point at the first rotor that reads an effector.
    for (const auto& rd : d.rotors) {
      const DiskRotorConfig& r = rd.config;
      std::string read;
      if (r.speed.mode == SpeedMode::kControl) read = r.speed.signal;
      for (const std::string* s : {&r.theta0_effector, &r.theta1c_effector, &r.theta1s_effector})
        if (read.empty() && !s->empty()) read = *s;
      if (read.empty()) continue;
      throw ConfigError(internal::Where(rd.where.file, rd.where.line, rd.where.element) +
                        "reads the effector '" + read +
                        "' but the file has no <colibri:mixer> to drive it (add a <colibri:mixer> "
                        "with an <colibri:effector name=\"" + read +
                        "\">, or use <colibri:speed mode=\"constant\"> and fixed pitch)");
    }
  }

  // Propulsion inputs that no mixer row drives are inputs of the aircraft
  // (set by a trim, a signal or the user), in the unit of the dimension their
  // model declares; default value 0 brought into the declared range.
  for (const auto& [in, pi] : propulsion_inputs) {
    bool mixed = false;
    for (const auto& e : d.mixer.effectors) mixed |= e.name == in;
    if (mixed) continue;
    if (!names.insert(in).second)
      throw ConfigError(path + ": the propulsion input '" + in + "' clashes with another name");
    d.inputs.push_back({in, SiUnit(pi.dimension), std::min(std::max(0.0, pi.min), pi.max),
                        "propulsion input of " + pi.readers + ": " + pi.declared});
  }

  if (const XMLElement* s = robot->FirstChildElement("colibri:sas")) {
    OnlyOne(c, robot, "colibri:sas");
    if (!d.has_mixer) Fail(c, s, "a SAS needs a <colibri:mixer> (it feeds back to its inputs)");
    CheckAttributes(c, s, {"name", "feedback", "engaged"});
    CheckChildren(c, s, {"colibri:gains"});
    d.has_sas = true;
    d.sas_where = Locate(c, s);
    d.sas.name = OptionalAttribute(s, "name", "sas");
    d.sas.engaged = BoolAttribute(c, s, "engaged", true);
    d.sas.inputs = d.mixer.signals;
    d.sas.feedback = Words(RequireAttribute(c, s, "feedback"));
    d.sas.gains = Eigen::MatrixXd::Zero(static_cast<long>(d.sas.inputs.size()),
                                        static_cast<long>(d.sas.feedback.size()));
    for (const XMLElement* g = s->FirstChildElement("colibri:gains"); g;
         g = g->NextSiblingElement("colibri:gains")) {
      CheckAttributes(c, g, {"input", "values"});
      CheckChildren(c, g, {});
      const std::string in = RequireAttribute(c, g, "input");
      long row = -1;
      for (size_t k = 0; k < d.sas.inputs.size(); ++k)
        if (d.sas.inputs[k] == in) row = static_cast<long>(k);
      if (row < 0) Fail(c, g, "input '" + in + "' is not a mixer input (" + Join(d.sas.inputs) + ")");
      const std::vector<double> v = ParseList(c, g, RequireAttribute(c, g, "values"), "gain");
      if (v.size() != d.sas.feedback.size())
        Fail(c, g, "has " + std::to_string(v.size()) + " gains but the SAS feeds back " +
                       std::to_string(d.sas.feedback.size()) + " states (" + Join(d.sas.feedback) + ")");
      for (size_t k = 0; k < v.size(); ++k) d.sas.gains(row, static_cast<long>(k)) = v[k];
    }
    d.mixer.signals.clear();
    for (const auto& in : d.sas.inputs) d.mixer.signals.push_back(d.sas.name + "." + in);
  }
  return d;
}

namespace {
// A blade-element rotor's configuration: its own fields, and the fields every
// rotor shares from the description's DiskRotorConfig.
BladeElementRotorConfig BladeRotorConfig(const DiskRotorConfig& r, BladeElementRotorConfig b) {
  b.name = r.name;
  b.body = r.body;
  b.position = r.position;
  b.orientation = r.orientation;
  b.sense = r.sense;
  b.speed = r.speed;
  b.omega_min = r.omega_min;
  b.num_blades = r.num_blades;
  b.radius = r.radius;
  b.root_cutout = r.root_cutout;
  b.chord = r.chord;
  b.twist = r.twist;
  b.lift_slope = r.lift_slope;
  b.drag0 = r.drag0;
  b.drag2 = r.drag2;
  b.small_angle = r.small_angle;
  b.flap = r.flap;
  b.flap_inertia = r.flap_inertia;
  b.flap_stiffness = r.flap_stiffness;
  b.precone = r.precone;
  b.rotor_inertia = r.rotor_inertia;
  b.drive_momentum_param = r.drive_momentum_param;
  b.body_accelerations = r.body_accelerations;
  b.theta0 = r.theta0, b.theta1c = r.theta1c, b.theta1s = r.theta1s;
  b.theta0_effector = r.theta0_effector;
  b.theta1c_effector = r.theta1c_effector;
  b.theta1s_effector = r.theta1s_effector;
  b.radial_points = r.radial_points;
  b.inflow = r.inflow;
  return b;
}
}  // namespace

std::unique_ptr<Aircraft> BuildAircraft(const AircraftDescription& d) {
  auto ac = std::make_unique<Aircraft>();
  ac->environment() = d.environment;
  auto located = [](const SourceLocation& w, auto&& make) {
    try {
      return make();
    } catch (const ConfigError& e) {
      throw ConfigError(w.ToString() + ": " + e.what());
    }
  };
  located(d.body_where, [&] {
    ac->Add(std::make_unique<RigidBody>(d.body));
    return 0;
  });
  for (const auto& r : d.rotors) {
    DiskRotorConfig config = r.config;
    // On a test stand the body's states are fixed: no accelerations to read.
    if (d.body.clamped) config.body_accelerations = false;
    if (r.model == "blades") {
      located(r.where, [&] {
        ac->Add(std::make_unique<BladeElementRotor>(BladeRotorConfig(config, r.blades)));
        return 0;
      });
      continue;
    }
    located(r.where, [&] {
      ac->Add(std::make_unique<DiskRotor>(config));
      return 0;
    });
  }
  for (const auto& pd : d.propulsion)
    located(pd.where, [&] {
      if (!d.plugins) throw ConfigError("no plugin registry for the propulsion models");
      ac->AddBlock(d.plugins->Create(pd.model, pd.config));
      return 0;
    });
  for (const auto& in : d.inputs) ac->AddInput(in);
  if (d.has_mixer)
    located(d.mixer_where, [&] {
      ac->Add(std::make_unique<Mixer>(d.mixer));
      return 0;
    });
  if (d.has_sas)
    located(d.sas_where, [&] {
      ac->Add(std::make_unique<Sas>(d.sas));
      return 0;
    });
  // Finalize names the block at fault ("block 'sas' reads ..."): report the
  // element that declared that block, else the <robot> element.
  try {
    ac->Finalize();
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    SourceLocation where = d.robot_where;
    size_t best = std::string::npos;
    auto consider = [&](const std::string& block, const SourceLocation& w) {
      const size_t at = msg.find("block '" + block + "'");
      if (at < best) best = at, where = w;
    };
    consider(d.body.name, d.body_where);
    for (const auto& r : d.rotors) consider(r.config.name, r.where);
    if (d.has_mixer) consider(d.mixer.name, d.mixer_where);
    if (d.has_sas) consider(d.sas.name, d.sas_where);
    throw ConfigError(where.ToString() + ": " + msg);
  }
  return ac;
}

std::unique_ptr<Aircraft> LoadAircraft(const std::string& path) {
  return BuildAircraft(ParseAircraftFile(path));
}

}  // namespace colibri
