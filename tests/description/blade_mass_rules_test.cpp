// The blade mass rules of an individual-blade rotor in a description
// (docs/aircraft-format.md, model="blades"): `blade_mass` M, `flap_moment`
// S_β and `flap_inertia` I_β about the hinge are moments of one non-negative
// mass distribution m(r) over the blade length L = (1 − e) R outboard of the
// hinge, so S_β ≤ M L, I_β ≤ M L² and S_β² ≤ M I_β (Cauchy–Schwarz); a given
// `flap_moment` reaches the block (BladeElementRotor::flap_moment) in place of
// the uniform blade's M L / 2.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/colibri.hpp"
#include "colibri/core/errors.hpp"

namespace colibri {
namespace {

namespace fs = std::filesystem;

// A hinged two-bladed rotor of R = 1 m, e = 0.05 (L = 0.95 m), on a stand.
// PARAMS is replaced by the mass parameters of each case.
const std::string kStand = R"(<?xml version="1.0"?>
<robot name="stand" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="20.0"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
  </link>
  <link name="hub_link"/>
  <joint name="hub_mount" type="fixed">
    <parent link="base_link"/>
    <child link="hub_link"/>
    <origin xyz="0 0 -0.5" rpy="0 0 0"/>
  </joint>
  <colibri:aircraft frame="FRD"/>
  <colibri:rotor name="r1" link="hub_link" sense="ccw" model="blades" flap="hinged">
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="1.0" unit="m"/>
    <colibri:param name="chord" value="0.08" unit="m"/>
    <colibri:param name="root_cutout" value="0.1"/>
    <colibri:param name="hinge_offset" value="0.05"/>
    <colibri:param name="theta0" value="8" unit="deg"/>
PARAMS
    <colibri:speed mode="constant">
      <colibri:param name="omega" value="60" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
</robot>
)";

constexpr double kL = 0.95;  // blade length outboard of the hinge, (1 − e) R [m]

std::string Write(const std::string& params) {
  std::string xml = kStand;
  xml.replace(xml.find("PARAMS"), 6, params);
  const fs::path dir = fs::temp_directory_path() / ("colibri_blade_mass_" + std::to_string(getpid()));
  fs::create_directories(dir);
  static int n = 0;
  const fs::path file = dir / ("case" + std::to_string(n++) + ".urdf");
  std::ofstream(file) << xml;
  return file.string();
}

std::string Param(const std::string& name, double value, const std::string& unit) {
  return "    <colibri:param name=\"" + name + "\" value=\"" + std::to_string(value) +
         "\" unit=\"" + unit + "\"/>\n";
}

// The message of the ConfigError the file raises, or "" if it builds.
std::string Error(const std::string& params) {
  try {
    BuildAircraft(ParseAircraftFile(Write(params)));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const BladeElementRotor& Rotor(const Aircraft& ac) {
  for (int b = 0; b < ac.num_blocks(); ++b)
    if (const auto* r = dynamic_cast<const BladeElementRotor*>(&ac.block(b))) return *r;
  throw std::runtime_error("no blade rotor");
}

TEST(BladeMassRules, GivenFlapMomentReachesTheBlockInItsUnit) {
  // A 0.6 kg blade with S_β = 3000 g*cm = 3000 × 1e-3 kg × 1e-2 m = 0.03 kg m
  // (a root-heavy blade), within S ≤ M L = 0.57 kg m; I_β defaults to
  // M L² / 3 = 0.1805 kg m², and S² = 0.0009 ≤ M I = 0.1083: consistent.
  // The value goes through one unit factor (1e-5): equal to a few ulp.
  const auto ac = BuildAircraft(ParseAircraftFile(
      Write(Param("blade_mass", 0.6, "kg") + Param("flap_moment", 3000.0, "g*cm"))));
  EXPECT_DOUBLE_EQ(Rotor(*ac).flap_moment(), 3000.0 * 1e-5);
  // Not given: the uniform blade's M L / 2 (blade_element_rotor.cpp).
  const auto uniform =
      BuildAircraft(ParseAircraftFile(Write(Param("blade_mass", 0.6, "kg"))));
  EXPECT_DOUBLE_EQ(Rotor(*uniform).flap_moment(), 0.6 * kL / 2.0);
}

TEST(BladeMassRules, FlapMomentNeedsMass) {
  // S = ∫ m r dr > 0 with M = ∫ m dr = 0 is impossible for m ≥ 0.
  const std::string e =
      Error(Param("flap_inertia", 0.1, "kg*m^2") + Param("flap_moment", 0.2, "kg*m"));
  EXPECT_NE(e.find("parameter 'flap_moment' needs blade_mass > 0 kg"), std::string::npos) << e;
  EXPECT_NE(e.find(".urdf:"), std::string::npos) << e;  // located in the file
}

TEST(BladeMassRules, FlapMomentAboveAllMassAtTheTipIsRefused) {
  // M L = 0.6 × 0.95 = 0.57 kg m is the largest first moment of 0.6 kg on 0.95 m.
  const std::string e = Error(Param("blade_mass", 0.6, "kg") + Param("flap_moment", 0.58, "kg*m"));
  EXPECT_NE(e.find("parameter 'flap_moment' (0.58 kg*m) must be <= blade_mass x blade length"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("(0.57 kg*m"), std::string::npos) << e;
  // Just below the bound builds: S = 0.56 kg m with I_β = M L² = 0.5415 kg m²
  // (the tip-mass value; the default M L² / 3 would break S² ≤ M I: 0.3136 > 0.1083).
  EXPECT_EQ(Error(Param("blade_mass", 0.6, "kg") + Param("flap_moment", 0.56, "kg*m") +
                  Param("flap_inertia", 0.5415, "kg*m^2")),
            "");
}

TEST(BladeMassRules, FlapInertiaAboveAllMassAtTheTipIsRefused) {
  // M L² = 0.6 × 0.9025 = 0.5415 kg m².
  const std::string e =
      Error(Param("blade_mass", 0.6, "kg") + Param("flap_inertia", 0.55, "kg*m^2"));
  EXPECT_NE(e.find("parameter 'flap_inertia' (0.55 kg*m^2) must be <= blade_mass x"),
            std::string::npos)
      << e;
}

TEST(BladeMassRules, CauchySchwarzBoundIsChecked) {
  // M = 0.6 kg, I_β = 0.1 kg m², S_β = 0.25 kg m: each below its tip-mass bound
  // (0.5415, 0.57), but S² = 0.0625 > M I = 0.06: no distribution has these moments.
  const std::string e = Error(Param("blade_mass", 0.6, "kg") + Param("flap_inertia", 0.1, "kg*m^2") +
                              Param("flap_moment", 0.25, "kg*m"));
  EXPECT_NE(e.find("parameter 'flap_moment' breaks flap_moment^2 <= blade_mass x flap_inertia "
                   "(0.0625 > 0.06"),
            std::string::npos)
      << e;
  // A small flap_inertia with the uniform blade's S_β = M L / 2 = 0.285 kg m:
  // S² = 0.081225 > M I = 0.6 × 0.12 = 0.072; the message names flap_inertia.
  const std::string f =
      Error(Param("blade_mass", 0.6, "kg") + Param("flap_inertia", 0.12, "kg*m^2"));
  EXPECT_NE(f.find("parameter 'flap_inertia' breaks flap_moment^2 <= blade_mass x flap_inertia"),
            std::string::npos)
      << f;
  // At the bound (a point mass: S² = M I exactly, S = 0.3, I = 0.15) it builds.
  EXPECT_EQ(Error(Param("blade_mass", 0.6, "kg") + Param("flap_inertia", 0.15, "kg*m^2") +
                  Param("flap_moment", 0.3, "kg*m")),
            "");
}

TEST(BladeMassRules, FlapMomentIsAMassMoment) {
  // kg*m^2 is an inertia, not a first moment: refused with the accepted units.
  const std::string e = Error(Param("blade_mass", 0.6, "kg") + Param("flap_moment", 0.3, "kg*m^2"));
  EXPECT_NE(e.find("kg*m, g*cm, slug*ft, lb*ft"), std::string::npos) << e;
}

}  // namespace
}  // namespace colibri
