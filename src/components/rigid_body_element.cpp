// The airframe kind: <colibri:aircraft> and its children (rigid_body.hpp).

#include <limits>

#include "colibri/components/rigid_body.hpp"
#include "colibri/core/environment.hpp"
#include "colibri/core/errors.hpp"

namespace colibri {

namespace {

ElementSpec AircraftSpec() {
  ElementSpec s;
  s.element = "colibri:aircraft";
  s.doc = "Makes the URDF a colibri aircraft: its body axes, base link, environment, fuselage "
          "drag, test stand and default flight condition; the body's mass and inertia are the "
          "URDF links' (RigidBody).";
  s.unique = true;
  s.required = true;
  s.attributes = {
      {"frame", true, "FRD, FLU", "body axes the file is written in (FLU: URDF's usual x forward, y left, z up)"},
      {"base_link", false, "a link of the URDF", "the body's link (default: the URDF's root link)"}};
  ElementSpec env;
  env.element = "colibri:environment";
  env.doc = "The atmosphere (ISA, or a fixed density), gravity and a steady wind (NED).";
  env.unique = true;
  env.params = {
      {"gravity", Dimension::kAcceleration, false, IsaConstants::kStandardGravity, false, "gravity, >= 0"},
      {"altitude", Dimension::kLength, false, 0.0, false, "altitude of the NED origin (ISA)"},
      {"delta_isa", Dimension::kTemperatureDifference, false, 0.0, false, "ISA temperature offset"},
      {"density", Dimension::kDensity, false, 0.0, false, "fixed air density, > 0 (0: the ISA)"},
      {"wind_north", Dimension::kVelocity, false, 0.0, false, "steady wind, north component"},
      {"wind_east", Dimension::kVelocity, false, 0.0, false, "steady wind, east component"},
      {"wind_down", Dimension::kVelocity, false, 0.0, false, "steady wind, down component"}};
  ElementSpec fus;
  fus.element = "colibri:fuselage";
  fus.doc = "Flat-plate drag areas along the body axes (F = -1/2 rho |V| f_i V_i).";
  fus.unique = true;
  fus.params = {{"drag_area_x", Dimension::kArea, false, 0.0, false, "along x, >= 0"},
                {"drag_area_y", Dimension::kArea, false, 0.0, false, "along y, >= 0"},
                {"drag_area_z", Dimension::kArea, false, 0.0, false, "along z, >= 0"}};
  ElementSpec stand;
  stand.element = "colibri:test_stand";
  stand.doc = "The body is clamped: its states are fixed (a rotor or propeller stand).";
  stand.unique = true;
  ElementSpec fc;
  fc.element = "colibri:flight_condition";
  fc.doc = "The default trim condition (the CLI's --airspeed etc. override it).";
  fc.unique = true;
  fc.params = {
      {"airspeed", Dimension::kVelocity, false, 0.0, false, "airspeed, >= 0 (0: hover)"},
      {"climb_rate", Dimension::kVelocity, false, 0.0, false, "climb rate, positive up"},
      {"sideslip", Dimension::kAngle, false, 0.0, false, "sideslip (forward flight)"},
      {"turn_rate", Dimension::kAngularVelocity, false, 0.0, false, "turn rate, positive right"},
      {"heading", Dimension::kAngle, false, 0.0, false, "heading (hover) or air-relative course"},
      {"altitude", Dimension::kLength, false, std::numeric_limits<double>::quiet_NaN(), false,
       "altitude (absent: keep the guess)"}};
  s.children = {env, fus, stand, fc};
  return s;
}

std::unique_ptr<Component> ParseAircraft(const ElementReader& e, DescriptionContext& ctx) {
  auto c = std::make_unique<RigidBodyElement>();
  RigidBodyConfig& body = c->config;
  body.mass = ctx.mass;
  body.inertia = ctx.inertia;
  c->block_names = {body.name};
  if (auto env = e.Child("colibri:environment")) {
    Environment& v = ctx.environment;
    v.gravity = env->Param("gravity");
    v.datum_altitude = env->Param("altitude");
    v.delta_isa = env->Param("delta_isa");
    v.fixed_density = env->Param("density");
    v.wind_ned = Eigen::Vector3d(env->Param("wind_north"), env->Param("wind_east"),
                                 env->Param("wind_down"));
    env->Check("gravity", v.gravity >= 0.0, "must be >= 0 m/s^2");
    env->Check("density", v.fixed_density >= 0.0, "must be > 0 kg/m^3 (or absent, for the ISA)");
  }
  if (auto fus = e.Child("colibri:fuselage")) {
    body.drag_area = Eigen::Vector3d(fus->Param("drag_area_x"), fus->Param("drag_area_y"),
                                     fus->Param("drag_area_z"));
    for (const char* n : {"drag_area_x", "drag_area_y", "drag_area_z"})
      fus->Check(n, fus->Param(n) >= 0.0, "must be >= 0 m^2");
  }
  if (e.Child("colibri:test_stand")) body.clamped = true;
  ctx.clamped = body.clamped;
  if (auto fc = e.Child("colibri:flight_condition")) {
    FlightCondition& f = ctx.flight_condition;
    f.airspeed = fc->Param("airspeed");
    f.climb_rate = fc->Param("climb_rate");
    f.sideslip = fc->Param("sideslip");
    f.turn_rate = fc->Param("turn_rate");
    f.heading = fc->Param("heading");
    f.altitude = fc->Param("altitude");
    fc->Check("airspeed", f.airspeed >= 0.0, "must be >= 0 m/s");
  }
  ctx.ClaimName(e, body.name);
  return c;
}

const RegisterComponent kAircraft(MakeComponentKind(AircraftSpec(), ParseAircraft));

}  // namespace

void RigidBodyElement::Build(BuildContext& ctx) const {
  RigidBodyConfig c = config;
  // The body's load sources: every block that declares loads on it, in build order.
  for (const Block* b : ctx.blocks())
    if (b->facts().loads_body == c.name) c.load_sources.push_back(b->name());
  ctx.Add(BlockPtr(new RigidBody(c)), block_rank());
}

}  // namespace colibri
