// What every <colibri:rotor> model reads (rotor.hpp), and the coaxial pair
// element <colibri:coaxial> of the rotor family (inflow.hpp, SPEC §5.5).

#include <algorithm>
#include <cmath>
#include <map>

#include "colibri/components/rotor.hpp"
#include "colibri/core/errors.hpp"

namespace colibri {

namespace {

std::string Join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

}  // namespace

ElementSpec RotorElementSpec(const std::string& model, const std::string& doc, double radial_points) {
  ElementSpec s;
  s.element = "colibri:rotor";
  s.model = model;
  s.doc = doc;
  s.component_file = true;
  s.attributes = {
      {"name", true, "a name not used by another block", "the rotor's block name"},
      {"link", true, "a link of the URDF", "the link the hub hangs from (thrust along -z of the link)"},
      {"sense", true, "ccw, cw", "sense of rotation about the thrust axis, seen looking against the thrust"},
      {"model", false, "disk (default), blades, or a plugin's rotor model", "the rotor model"},
      {"inflow", false, "uniform (default), pitt_peters", "the induced-inflow model"},
      {"file", false, "a path relative to this file", "a component file holding a <colibri:rotor> whose attributes, parameters and children this element overrides"}};
  s.params = {
      {"blades", Dimension::kNone, true, 2, true, "number of blades, >= 1"},
      {"radius", Dimension::kLength, true, 0, false, "rotor radius, > 0"},
      {"root_cutout", Dimension::kNone, false, 0, false, "root cutout as a fraction of R, in [0, 1)"},
      {"rotor_inertia", Dimension::kInertia, false, 0, false, "polar inertia of everything spinning with the rotor, >= 0"},
      {"theta0", Dimension::kAngle, false, 0, false, "fixed collective pitch (when not mixed)"},
      {"theta1c", Dimension::kAngle, false, 0, false, "fixed lateral cyclic (cos psi)"},
      {"theta1s", Dimension::kAngle, false, 0, false, "fixed longitudinal cyclic (sin psi)"},
      {"omega_min", Dimension::kAngularVelocity, false, 0, false, "speed below which the model refuses (0: 5 % of nominal)"},
      {"radial_points", Dimension::kNone, false, radial_points, true, "Gauss stations along the blade, in [1, 64]"}};
  ElementSpec speed;
  speed.element = "colibri:speed";
  speed.doc = "The rotor speed source (SPEC §3): a constant, a mixer command reached through a "
              "speed loop, or a propulsion model's state. Required (here or in the component file).";
  speed.unique = true;
  speed.attributes = {
      {"mode", true, "constant, control, state", "where the speed comes from"},
      {"effector", false, "a name (default <rotor>.omega or <rotor>.omega_squared)", "control: the mixer effector"},
      {"squared", false, "true, false", "control: the effector is Omega^2 [rad^2/s^2]"},
      {"propulsion", false, "a <colibri:propulsion> name", "state: the drive whose speed state it is"}};
  speed.params = {
      {"omega", Dimension::kAngularVelocity, true, 0, false, "the speed (constant) or nominal speed, > 0"},
      {"time_constant", Dimension::kTime, false, 0.02, false, "control: the speed loop's time constant, > 0"}};
  ElementSpec controls;
  controls.element = "colibri:controls";
  controls.doc = "Mixed swashplate pitch: the effectors that set theta0, theta1c, theta1s.";
  controls.unique = true;
  controls.attributes = {{"theta0", false, "an effector name", "collective pitch"},
                         {"theta1c", false, "an effector name", "lateral cyclic (cos psi)"},
                         {"theta1s", false, "an effector name", "longitudinal cyclic (sin psi)"}};
  s.children = {speed, controls};
  return s;
}

void ReadRotorElement(const ElementReader& e, DescriptionContext& ctx, RotorConfig& r,
                      RotorElement* out) {
  r.name = e.Require("name");
  out->block_names = {r.name};
  const LinkFrame& frame = ctx.Link(e, "link");
  out->link = e.Attr("link");
  const std::string sense = e.Attr("sense");
  if (sense.empty())
    e.Fail("missing required attribute 'sense' (accepted: ccw, cw; on the instance or in its "
           "component file)");
  if (sense == "ccw") r.sense = RotationSense::kCcw;
  else if (sense == "cw") r.sense = RotationSense::kCw;
  else e.FailAttribute("sense", "attribute 'sense' must be 'ccw' or 'cw' (about the thrust axis, seen looking against the thrust), got '" + sense + "'");
  const std::string inflow = e.Choice("inflow", {"uniform", "pitt_peters"}, "uniform");
  r.inflow.model = inflow == "uniform" ? InflowModel::kUniform : InflowModel::kPittPeters;

  r.num_blades = e.IntParam("blades");
  r.radius = e.Param("radius");
  r.root_cutout = e.Param("root_cutout");
  r.rotor_inertia = e.Param("rotor_inertia");
  r.theta0 = e.Param("theta0");
  r.theta1c = e.Param("theta1c");
  r.theta1s = e.Param("theta1s");
  r.omega_min = e.Param("omega_min");
  e.Check("radius", r.radius > 0.0, "must be > 0 m");
  e.Check("blades", r.num_blades >= 1, "must be >= 1");
  e.Check("root_cutout", r.root_cutout >= 0.0 && r.root_cutout < 1.0,
          "must be in [0, 1) (a fraction of the radius)");
  e.Check("rotor_inertia", r.rotor_inertia >= 0.0, "must be >= 0 kg*m^2");

  // Speed: <colibri:speed mode="constant|control|state" effector squared propulsion> + omega.
  const auto sp = e.Child("colibri:speed");
  if (!sp) e.Fail("missing required element <colibri:speed mode=\"constant|control\">");
  const double omega = sp->Param("omega");
  sp->Check("omega", omega > 0.0, "must be > 0 rad/s");
  const std::string mode = sp->Require("mode");
  const bool squared = sp->Bool("squared", false);
  if (sp->Given("time_constant") && mode != "control")
    sp->Check("time_constant", false, "(the speed loop) applies to speed mode 'control' only");
  if (mode == "control")
    sp->Check("time_constant", sp->Param("time_constant") > 0.0,
              "must be > 0 s (the speed loop exchanges the rotor's angular momentum with the airframe)");
  if (mode == "constant") {
    if (sp->Has("effector") || squared) sp->Fail("a constant-speed rotor takes no effector");
    r.speed = SpeedSource::Constant(omega);
  } else if (mode == "control") {
    const std::string eff = sp->Attr("effector", r.name + (squared ? ".omega_squared" : ".omega"));
    r.speed = SpeedSource::Control(eff, omega, squared);
    r.speed.time_constant = sp->Param("time_constant");
  } else if (mode == "state") {
    if (sp->Has("effector") || squared)
      sp->Fail("a rotor whose speed is a propulsion state takes no effector (the mixer drives the propulsion input)");
    const std::string motor = sp->Require("propulsion");
    r.speed = SpeedSource::State(motor + ".omega", omega);
    // The rotor owns h = (I_r + s J r) Ω of everything spinning with Ω; the
    // motor's s J r is its parameter drive_momentum (propulsion_model.hpp).
    r.drive_momentum_param = motor + ".drive_momentum";
  } else {
    sp->Fail("speed mode '" + mode + "' is not known (accepted: constant, control, state)");
  }
  // Mixed pitch; like <colibri:speed>, the instance's element replaces the component's.
  if (const auto ctl = e.Child("colibri:controls")) {
    r.theta0_effector = ctl->Attr("theta0");
    r.theta1c_effector = ctl->Attr("theta1c");
    r.theta1s_effector = ctl->Attr("theta1s");
  }
  // Hub pose from the link (FRD), relative to the CG.
  r.position = frame.position - ctx.cg;
  r.orientation = frame.orientation;
  // On a test stand the body's states are fixed: no accelerations to read.
  r.body_accelerations = !ctx.clamped;
  ctx.ClaimName(e, r.name);
}

void RotorElement::Resolve(const std::vector<Component*>& all) {
  const RotorConfig& r = shared();
  if (r.speed.mode != SpeedMode::kState) return;
  const std::string motor = r.speed.signal.substr(0, r.speed.signal.size() - 6);
  for (const Component* c : all)
    for (const auto& n : c->block_names)
      if (n == motor && c != this) return;
  throw ConfigError(where.ToString() + ": speed mode 'state' names the propulsion model '" + motor +
                    "', but the file has no <colibri:propulsion name=\"" + motor + "\">");
}

RegisterRotorModel::RegisterRotorModel(
    ElementSpec spec,
    std::function<std::unique_ptr<RotorElement>(const ElementReader&, DescriptionContext&)> parse) {
  ComponentRegistry::BuiltIn().Register(MakeComponentKind(
      std::move(spec), [parse](const ElementReader& e, DescriptionContext& ctx) {
        std::unique_ptr<RotorElement> r = parse(e, ctx);
        r->model = e.spec().model;
        return std::unique_ptr<Component>(std::move(r));
      }));
}

// ---- <colibri:coaxial> ----------------------------------------------------------

namespace {

// A coaxial pair: both rotors exist, are distinct and in no other pair, have
// parallel shafts (same thrust direction) and their hubs on one axis, the same
// radius, and the upper hub is upstream (along the thrust). Checked and applied
// to the two rotors' inflow configurations once every element is parsed.
struct CoaxialElement final : Component {
  std::string names[2];
  double spacing = -1.0;  // < 0: from the hub positions
  double coef[2] = {-1.0, -1.0};
  int line = 0;
  int build_stage() const override { return build_order::kRotor; }
  int block_rank() const override { return block_rank::kRotor; }
  void Build(BuildContext&) const override {}
  void Resolve(const std::vector<Component*>& all) override;
};

ElementSpec CoaxialSpec() {
  ElementSpec s;
  s.element = "colibri:coaxial";
  s.doc = "Two rotors on one shaft axis: each adds to its own induced velocity a fraction of its "
          "partner's (inflow.hpp, SPEC §5.5).";
  s.attributes = {
      {"upper", true, "a <colibri:rotor> of this file", "the upstream rotor"},
      {"lower", true, "a <colibri:rotor> of this file", "the downstream rotor"},
      {"spacing", false, "a number > 0", "hub distance / R (default: from the hub positions)"},
      {"upper_coefficient", false, "a number in [0, 1]", "the fraction of the lower rotor's induced velocity the upper one sees (default: from the spacing)"},
      {"lower_coefficient", false, "a number in [0, 1]", "the fraction of the upper rotor's induced velocity the lower one sees (default: from the spacing)"}};
  return s;
}

std::unique_ptr<Component> ParseCoaxial(const ElementReader& e, DescriptionContext&) {
  auto c = std::make_unique<CoaxialElement>();
  // Missing upper/lower are reported once the rotors are known (Resolve).
  c->names[0] = e.Attr("upper");
  c->names[1] = e.Attr("lower");
  c->line = e.line();
  const char* cname[2] = {"upper_coefficient", "lower_coefficient"};
  for (int k = 0; k < 2; ++k)
    if (e.Has(cname[k])) {
      c->coef[k] = e.Number(cname[k], -1.0);
      if (!(c->coef[k] >= 0.0 && c->coef[k] <= 1.0))
        e.Fail(std::string("attribute '") + cname[k] +
               "' must be in [0, 1] (the fraction of the partner's induced velocity), got " +
               e.Attr(cname[k]));
    }
  if (e.Has("spacing")) {
    c->spacing = e.Number("spacing", 0.0);
    if (!(c->spacing > 0.0))
      e.Fail("attribute 'spacing' must be > 0 (hub distance as a fraction of the radius), got " +
             e.Attr("spacing"));
  }
  return c;
}

void CoaxialElement::Resolve(const std::vector<Component*>& all) {
  constexpr double kAngleTol = 0.01, kAxisTol = 0.01;  // shafts within 0.01 rad, hubs 0.01 R
  auto fail = [&](const std::string& what) -> void {
    throw ConfigError(where.ToString() + ": " + what);
  };
  std::vector<RotorElement*> rotors;
  std::vector<std::string> rotor_names;
  for (Component* c : all)
    if (auto* r = dynamic_cast<RotorElement*>(c)) rotors.push_back(r), rotor_names.push_back(r->shared().name);
  const std::string accepted = "a <colibri:rotor> of this file: " +
                               (rotor_names.empty() ? std::string("none") : Join(rotor_names));
  for (int k = 0; k < 2; ++k)
    if (names[k].empty())
      fail(std::string("missing required attribute '") + (k == 0 ? "upper" : "lower") +
           "' (accepted: " + accepted + ")");
  RotorElement* rd[2] = {nullptr, nullptr};
  for (int k = 0; k < 2; ++k) {
    for (RotorElement* r : rotors)
      if (r->shared().name == names[k]) rd[k] = r;
    if (!rd[k])
      fail(std::string("attribute '") + (k == 0 ? "upper" : "lower") + "': rotor '" + names[k] +
           "' is not " + accepted);
  }
  if (names[0] == names[1])
    fail("the upper and lower rotors must be two different rotors, both are '" + names[0] + "'");
  // A rotor has at most one partner: an earlier pair (document order) took it.
  for (Component* c : all) {
    if (c == this) break;
    if (const auto* o = dynamic_cast<const CoaxialElement*>(c))
      for (const std::string& n : names)
        if (n == o->names[0] || n == o->names[1])
          fail("rotor '" + n + "' is already in the coaxial pair at line " + std::to_string(o->line) +
               " (a rotor has at most one partner)");
  }
  RotorConfig& up = rd[0]->shared();
  RotorConfig& lo = rd[1]->shared();
  // Thrust axes: −z_L in body axes (the rotor link's frame, FRD).
  const Eigen::Vector3d n_u = -up.orientation.col(2), n_l = -lo.orientation.col(2);
  const double angle = std::atan2(n_u.cross(n_l).norm(), n_u.dot(n_l));
  if (!(angle <= kAngleTol))
    fail("rotors '" + names[0] + "' and '" + names[1] + "' are not coaxial: their thrust axes differ by " +
         std::to_string(angle / M_PI * 180.0) +
         " deg (accepted: parallel shafts thrusting the same way, within " +
         std::to_string(kAngleTol) + " rad)");
  if (std::abs(up.radius - lo.radius) > 1e-9 * up.radius)
    fail("rotors '" + names[0] + "' and '" + names[1] +
         "' must have the same radius for the coaxial interference model, got " +
         std::to_string(up.radius) + " m and " + std::to_string(lo.radius) + " m");
  const Eigen::Vector3d gap = up.position - lo.position;  // lower hub to upper hub
  const double along = gap.dot(n_u);
  const double off_axis = (gap - along * n_u).norm();
  if (off_axis > kAxisTol * up.radius)
    fail("rotors '" + names[0] + "' and '" + names[1] + "' are not coaxial: the hubs are " +
         std::to_string(off_axis) + " m apart across the shaft axis (accepted: within " +
         std::to_string(kAxisTol) + " R = " + std::to_string(kAxisTol * up.radius) + " m)");
  if (along < -kAxisTol * up.radius)
    fail("rotor '" + names[0] + "' is not upstream of rotor '" + names[1] +
         "' along the thrust axis (the upper hub is " + std::to_string(-along) +
         " m downstream of the lower one): swap 'upper' and 'lower'");
  double s = spacing > 0.0 ? spacing : std::max(0.0, along / up.radius);
  if (!(spacing > 0.0) && !(s > 1e-9) && (coef[0] < 0.0 || coef[1] < 0.0))
    fail("the hubs of '" + names[0] + "' and '" + names[1] +
         "' are at the same place along the shaft: give 'spacing' (a fraction of "
         "the radius), or both 'upper_coefficient' and 'lower_coefficient'");
  up.inflow.coaxial = {names[1], true, s, coef[0]};
  lo.inflow.coaxial = {names[0], false, s, coef[1]};
}

const RegisterComponent kCoaxial(MakeComponentKind(CoaxialSpec(), ParseCoaxial));

}  // namespace

}  // namespace colibri
