// <colibri:rotor model="disk"> (disk_rotor.hpp): the solid-disk rotor's element.

#include "colibri/components/disk_rotor.hpp"

namespace colibri {

namespace {

ElementSpec DiskSpec() {
  ElementSpec s = RotorElementSpec(
      "disk",
      "A solid-disk rotor: blade-element theory integrated over the disk, uniform or Pitt-Peters "
      "inflow, rigid or quasi-steady hinged flapping (DiskRotor).",
      8);
  s.default_model = true;
  s.attributes.push_back({"flap", false, "rigid (default), hinged", "blade flapping"});
  s.attributes.push_back({"small_angle", false, "true, false (default)", "the classical small-angle section forms"});
  const std::vector<ParamRule> own = {
      {"chord", Dimension::kLength, true, 0, false, "blade chord, > 0 and < radius"},
      {"twist", Dimension::kAngle, false, 0, false, "linear twist, root to tip"},
      {"lift_slope", Dimension::kNone, false, 5.73, false, "lift-curve slope per radian, > 0"},
      {"drag0", Dimension::kNone, false, 0.01, false, "profile drag coefficient at zero lift"},
      {"drag2", Dimension::kNone, false, 0, false, "drag growth: c_d = drag0 + drag2 sin^2 alpha"},
      {"flap_inertia", Dimension::kInertia, false, 0, false, "per blade about the hinge (hinged: > 0)"},
      {"flap_stiffness", Dimension::kStiffness, false, 0, false, "root spring (hinged)"},
      {"precone", Dimension::kAngle, false, 0, false, "precone angle"},
      {"azimuth_points", Dimension::kNone, false, 24, true, "azimuths of the disk integral, in [4, 720]"}};
  s.params.insert(s.params.end(), own.begin(), own.end());
  return s;
}

std::unique_ptr<RotorElement> ParseDisk(const ElementReader& e, DescriptionContext& ctx) {
  auto out = std::make_unique<DiskRotorElement>();
  DiskRotorConfig& r = out->config;
  ReadRotorElement(e, ctx, r, out.get());
  const std::string flap = e.Choice("flap", {"rigid", "hinged"}, "rigid");
  r.flap = flap == "rigid" ? FlapModel::kRigid : FlapModel::kHinged;
  r.small_angle = e.Bool("small_angle", false);
  r.chord = e.Param("chord");
  r.twist = e.Param("twist");
  r.lift_slope = e.Param("lift_slope");
  r.drag0 = e.Param("drag0");
  r.drag2 = e.Param("drag2");
  r.flap_inertia = e.Param("flap_inertia");
  r.flap_stiffness = e.Param("flap_stiffness");
  r.precone = e.Param("precone");
  r.radial_points = e.IntParam("radial_points");
  r.azimuth_points = e.IntParam("azimuth_points");
  e.Check("chord", r.chord > 0.0 && r.chord < r.radius, "must be > 0 m and smaller than the radius");
  e.Check("lift_slope", r.lift_slope > 0.0, "must be > 0 per radian");
  if (r.flap == FlapModel::kHinged)
    e.Check("flap_inertia", r.flap_inertia > 0.0, "must be > 0 kg*m^2 for a hinged rotor");
  return out;
}

const RegisterRotorModel kDisk(DiskSpec(), ParseDisk);

}  // namespace

void DiskRotorElement::Build(BuildContext& ctx) const {
  ctx.Add(BlockPtr(new DiskRotor(config)), block_rank());
}

}  // namespace colibri
