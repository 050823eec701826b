// <colibri:rotor model="blades"> (blade_element_rotor.hpp): the individual-blade
// rotor's element.

#include <filesystem>
#include <iomanip>
#include <sstream>

#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/core/errors.hpp"

namespace colibri {

namespace {

// The linear-blade parameters that a sectioned blade replaces.
const char* const kLinearBladeParams[] = {"chord", "tip_chord", "twist", "thickness",
                                          "tip_thickness"};

ElementSpec BladesSpec() {
  ElementSpec s = RotorElementSpec(
      "blades",
      "An individual-blade rotor: each blade with its own flap state on the rotor's azimuth "
      "clock, sections, airfoil tables, tip loss (BladeElementRotor).",
      12);
  s.attributes.push_back({"flap", false, "rigid (default), hinged", "blade flapping"});
  s.attributes.push_back({"small_angle", false, "true, false (default)", "the classical small-angle section forms (airfoil linear only)"});
  s.attributes.push_back({"airfoil", false, "linear (default), generic, or a CSV table path relative to the file", "the section aerodynamics"});
  s.attributes.push_back({"tip_loss", false, "none (default), prandtl, factor", "the tip-loss model"});
  const std::vector<ParamRule> own = {
      {"chord", Dimension::kLength, false, 0, false, "chord at the root cutout, > 0 and < radius (required without sections)"},
      {"tip_chord", Dimension::kLength, false, 0, false, "chord at the tip (0: constant chord)"},
      {"twist", Dimension::kAngle, false, 0, false, "linear twist, root to tip"},
      {"thickness", Dimension::kNone, false, 0.12, false, "thickness / chord at the root, in (0, 1)"},
      {"tip_thickness", Dimension::kNone, false, 0, false, "thickness / chord at the tip, in [0, 1) (0: constant)"},
      {"lift_slope", Dimension::kNone, false, 5.73, false, "lift-curve slope per radian, > 0 (airfoil linear)"},
      {"drag0", Dimension::kNone, false, 0.01, false, "c_d = drag0 + drag1 alpha + drag2 alpha^2 (airfoil linear)"},
      {"drag1", Dimension::kNone, false, 0, false, "see drag0"},
      {"drag2", Dimension::kNone, false, 0, false, "see drag0"},
      {"hinge_offset", Dimension::kNone, false, 0, false, "flap hinge offset / R, in [0, 0.5)"},
      {"flap_inertia", Dimension::kInertia, false, 0, false, "I_beta about the hinge (0: the uniform blade's)"},
      {"flap_moment", Dimension::kFirstMoment, false, 0, false, "S_beta about the hinge (0: the uniform blade's)"},
      {"flap_stiffness", Dimension::kStiffness, false, 0, false, "root spring"},
      {"flap_damping", Dimension::kViscousFriction, false, 0, false, "root damper, >= 0"},
      {"precone", Dimension::kAngle, false, 0, false, "precone angle"},
      {"blade_mass", Dimension::kMass, false, 0, false, "mass of one blade outboard of the hinge, >= 0 (hinged: > 0 or flap_inertia)"},
      {"tip_loss_factor", Dimension::kNone, false, 0.97, false, "tip_loss factor: no lift outboard of B R, B in (root_cutout, 1)"},
      {"induced_power_factor", Dimension::kNone, false, 1, false, "kappa, in [1, 3]"},
      {"azimuth0", Dimension::kAngle, false, 0, false, "initial azimuth of blade 0"}};
  s.params.insert(s.params.end(), own.begin(), own.end());
  ElementSpec sec;
  sec.element = "colibri:section";
  sec.doc = "A station of a piecewise-linear blade (at least two, r increasing, from the root "
            "cutout or inboard of it to the tip).";
  sec.attributes = {{"r", true, "a number in [0, 1]", "station, fraction of the radius"},
                    {"chord", true, "a length > 0 and < radius", "chord"},
                    {"unit", false, "a length unit (default m)", "unit of chord"},
                    {"twist", false, "an angle (default 0)", "twist"},
                    {"twist_unit", false, "an angle unit (default rad)", "unit of twist"},
                    {"thickness", false, "a number in (0, 1) (default 0.12)", "thickness / chord"}};
  s.children.push_back(sec);
  return s;
}

std::string Num(double v) {
  std::ostringstream os;
  os << std::setprecision(6) << v;
  return os.str();
}

std::vector<BladeSection> ReadSections(const ElementReader& rotor, double radius, double root_cutout) {
  std::vector<BladeSection> out;
  const std::vector<ElementReader> all = rotor.Children("colibri:section");
  for (const ElementReader& s : all) {
    BladeSection b;
    b.r = s.RequireNumber("r");
    const double chord = s.RequireNumber("chord");
    const std::string unit = s.Attr("unit");
    if (!ConvertToSi(chord, unit, Dimension::kLength, &b.chord))
      s.Fail("chord: unit '" + unit + "' is not a length unit (accepted: " +
             AcceptedUnits(Dimension::kLength) + ")");
    const double twist = s.Number("twist", 0.0);
    const std::string tunit = s.Attr("twist_unit");
    if (!ConvertToSi(twist, tunit, Dimension::kAngle, &b.twist))
      s.Fail("twist: unit '" + tunit + "' is not an angle unit (accepted: " +
             AcceptedUnits(Dimension::kAngle) + ")");
    b.thickness = s.Number("thickness", 0.12);
    if (!(b.r >= 0.0 && b.r <= 1.0))
      s.Fail("r must be in [0, 1] (a fraction of the radius), got " + std::to_string(b.r));
    if (!out.empty() && !(b.r > out.back().r))
      s.Fail("r must increase from section to section (the previous section, line " +
             std::to_string((&s - 1)->line()) + ", has r = " + std::to_string(out.back().r) + ")");
    if (!(b.chord > 0.0 && b.chord < radius)) s.Fail("chord must be > 0 m and smaller than the radius");
    if (!(b.thickness > 0.0 && b.thickness < 1.0)) s.Fail("thickness must be in (0, 1) (thickness / chord)");
    out.push_back(b);
  }
  if (out.size() < 2)
    rotor.Fail("a sectioned blade needs at least two <colibri:section> elements (found " +
               std::to_string(out.size()) + ")");
  if (out.front().r > root_cutout + 1e-12)
    all.front().Fail("the first section must lie at or inboard of the root cutout (r = " +
                     std::to_string(out.front().r) + " > root_cutout = " +
                     std::to_string(root_cutout) + ")");
  if (out.back().r < 1.0 - 1e-12)
    all.back().Fail("the last section must be at the tip, r = 1 (got r = " +
                    std::to_string(out.back().r) + ")");
  return out;
}

std::unique_ptr<RotorElement> ParseBlades(const ElementReader& e, DescriptionContext& ctx) {
  auto out = std::make_unique<BladeElementRotorElement>();
  BladeElementRotorConfig& b = out->config;
  ReadRotorElement(e, ctx, b, out.get());
  const std::string flap = e.Choice("flap", {"rigid", "hinged"}, "rigid");
  b.flap = flap == "rigid" ? FlapModel::kRigid : FlapModel::kHinged;
  b.small_angle = e.Bool("small_angle", false);
  b.radial_points = e.IntParam("radial_points");
  b.chord = e.Param("chord");
  b.twist = e.Param("twist");
  b.lift_slope = e.Param("lift_slope");
  b.drag0 = e.Param("drag0");
  b.drag2 = e.Param("drag2");
  b.flap_inertia = e.Param("flap_inertia");
  b.flap_stiffness = e.Param("flap_stiffness");
  b.precone = e.Param("precone");
  e.Check("lift_slope", b.lift_slope > 0.0, "must be > 0 per radian");
  // Blade sections: the instance's, else the component's.
  if (!e.Children("colibri:section").empty()) {
    b.sections = ReadSections(e, b.radius, b.root_cutout);
    for (const char* n : kLinearBladeParams)
      if (e.Given(n))
        e.Check(n, false,
                "does not apply to a sectioned blade (its <colibri:section> elements give chord, "
                "twist and thickness along the span)");
  } else {
    if (!e.Given("chord"))
      e.Fail("missing required parameter 'chord' [m] (write <colibri:param name=\"chord\" "
             "value=\"...\" unit=\"...\"/>, or describe the blade by <colibri:section> elements)");
    e.Check("chord", b.chord > 0.0 && b.chord < b.radius, "must be > 0 m and smaller than the radius");
  }
  const std::string airfoil = e.Attr("airfoil", "linear");
  if (airfoil == "linear") {
    b.airfoil = AirfoilModel::kLinear;
  } else {
    if (b.small_angle)
      e.Fail("small_angle=\"true\" applies to airfoil=\"linear\" only, not to the table '" + airfoil + "'");
    std::string path;
    if (airfoil == "generic") {
      try {
        path = GenericAirfoilPath();
      } catch (const ConfigError& err) {
        e.Fail(std::string("airfoil 'generic': ") + err.what());
      }
    } else {
      path = (std::filesystem::path(e.Dir("airfoil")) / airfoil).string();
    }
    try {
      b.table = std::make_shared<AirfoilTable>(AirfoilTable::Load(path));
    } catch (const ConfigError& err) {
      e.Fail(std::string("airfoil table (accepted: linear, generic or a CSV path relative "
                         "to the file): ") + err.what());
    }
    b.airfoil = AirfoilModel::kTable;
  }
  const std::string tip_loss = e.Choice("tip_loss", {"none", "prandtl", "factor"}, "none");
  b.tip_loss = tip_loss == "none"      ? TipLossModel::kNone
               : tip_loss == "prandtl" ? TipLossModel::kPrandtl
                                       : TipLossModel::kFactor;
  b.hinge_offset = e.Param("hinge_offset");
  b.flap_damping = e.Param("flap_damping");
  b.blade_mass = e.Param("blade_mass");
  b.flap_moment = e.Param("flap_moment");
  b.tip_chord = e.Param("tip_chord");
  b.thickness = e.Param("thickness");
  b.tip_thickness = e.Param("tip_thickness");
  b.drag1 = e.Param("drag1");
  b.tip_loss_factor = e.Param("tip_loss_factor");
  b.induced_power_factor = e.Param("induced_power_factor");
  b.initial_azimuth = e.Param("azimuth0");
  e.Check("hinge_offset", b.hinge_offset >= 0.0 && b.hinge_offset < 0.5,
          "must be in [0, 0.5) (a fraction of the radius)");
  e.Check("root_cutout", b.root_cutout >= b.hinge_offset,
          "must be >= hinge_offset (the lifting blade starts outboard of the hinge)");
  e.Check("blade_mass", b.blade_mass >= 0.0, "must be >= 0 kg");
  e.Check("flap_damping", b.flap_damping >= 0.0, "must be >= 0 N*m*s/rad");
  e.Check("tip_chord", b.tip_chord >= 0.0 && b.tip_chord < b.radius,
          "must be >= 0 m (0: constant chord) and smaller than the radius");
  e.Check("thickness", b.thickness > 0.0 && b.thickness < 1.0, "must be in (0, 1) (thickness / chord)");
  e.Check("tip_thickness", b.tip_thickness >= 0.0 && b.tip_thickness < 1.0,
          "must be in [0, 1) (0: constant thickness)");
  if (b.tip_loss == TipLossModel::kFactor)
    e.Check("tip_loss_factor", b.tip_loss_factor > b.root_cutout && b.tip_loss_factor < 1.0,
            "must be in (root_cutout, 1)");
  e.Check("induced_power_factor", b.induced_power_factor >= 1.0 && b.induced_power_factor <= 3.0,
          "must be in [1, 3] (1: ideal momentum inflow)");
  if (b.flap == FlapModel::kHinged && !(b.blade_mass > 0.0 || b.flap_inertia > 0.0))
    e.Check("blade_mass", false, "must be > 0 kg (or give flap_inertia > 0) for a hinged rotor");
  // The blade's mass M, first moment S_beta and second moment I_beta about the
  // hinge, over its length L = (1 - e) R outboard of it, are moments of one
  // non-negative mass distribution m(r) on [0, L]: S = int m r dr <= M L,
  // I = int m r^2 dr <= M L^2, and S^2 <= M I (Cauchy-Schwarz). A uniform blade
  // (the defaults: S = M L / 2, I = M L^2 / 3) satisfies all three.
  e.Check("flap_moment", b.flap_moment >= 0.0, "must be >= 0 kg*m");
  if (b.flap_moment > 0.0 && !(b.blade_mass > 0.0))
    e.Check("flap_moment", false, "needs blade_mass > 0 kg (a first moment of mass needs mass)");
  if (b.blade_mass > 0.0) {
    const double len = (1.0 - b.hinge_offset) * b.radius;
    const double m = b.blade_mass;
    const double s1 = b.flap_moment > 0.0 ? b.flap_moment : m * len / 2.0;
    const double i2 = b.flap_inertia > 0.0 ? b.flap_inertia : m * len * len / 3.0;
    e.Check("flap_moment", s1 <= m * len * (1.0 + 1e-12),
            "(" + Num(s1) + " kg*m) must be <= blade_mass x blade length outboard of the "
            "hinge (" + Num(m * len) + " kg*m: all the mass at the tip)");
    e.Check("flap_inertia", i2 <= m * len * len * (1.0 + 1e-12),
            "(" + Num(i2) + " kg*m^2) must be <= blade_mass x (blade length outboard of the "
            "hinge)^2 (" + Num(m * len * len) + " kg*m^2: all the mass at the tip)");
    e.Check(b.flap_moment > 0.0 ? "flap_moment" : "flap_inertia", s1 * s1 <= m * i2 * (1.0 + 1e-12),
            "breaks flap_moment^2 <= blade_mass x flap_inertia (" + Num(s1 * s1) + " > " +
                Num(m * i2) + " kg^2*m^2), which holds for any distribution of mass along "
                "the blade (a flap_moment not given is the uniform blade's, blade_mass x "
                "length / 2; a flap_inertia not given, blade_mass x length^2 / 3)");
  }
  return out;
}

const RegisterRotorModel kBlades(BladesSpec(), ParseBlades);

}  // namespace

void BladeElementRotorElement::Build(BuildContext& ctx) const {
  ctx.Add(BlockPtr(new BladeElementRotor(config)), block_rank());
}

}  // namespace colibri
