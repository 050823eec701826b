#pragma once
/// @file
/// The aircraft description: a URDF file (links, fixed joints, inertials —
/// parsed by urdfdom) with colibri extension elements (parsed with tinyxml2,
/// keeping line numbers). Parsing produces plain data in SI units and FRD body
/// axes (`AircraftDescription`); `BuildAircraft` turns it into blocks. The
/// format is documented in docs/aircraft-format.md.
///
/// Every error names the file, the line, the element and what is accepted.

#include <memory>
#include <string>
#include <vector>

#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/components/disk_rotor.hpp"
#include "colibri/components/mixer.hpp"
#include "colibri/components/rigid_body.hpp"
#include "colibri/components/sas.hpp"
#include "colibri/core/aircraft.hpp"
#include "colibri/plugin/plugin_loader.hpp"
#include "colibri/registry/component.hpp"
#include "colibri/components/propulsion_model.hpp"
#include "colibri/solvers/trim.hpp"

namespace colibri {

struct RotorDescription {
  /// The fields every rotor model shares (name, pose, sense, speed, pitch,
  /// rotor_inertia, omega_min, ...) live here whatever the model; with
  /// model "disk" it is the whole DiskRotorConfig. `config.inflow` holds the
  /// rotor's `inflow` attribute and, if a <colibri:coaxial> names it, its
  /// partner, side, spacing / R and explicit coefficient (both models).
  DiskRotorConfig config;
  std::string model = "disk";  ///< "disk" (DiskRotor) or "blades" (BladeElementRotor)
  /// model "blades": the blade-element fields; BuildAircraft copies the shared
  /// fields from `config` into it.
  BladeElementRotorConfig blades;
  std::string link;
  SourceLocation where;
};

struct PropulsionDescription {
  std::string model;  ///< registered plugin model name
  PropulsionConfig config;
  SourceLocation where;
};

struct AircraftDescription {
  std::string name;            ///< the robot's name
  std::string file;            ///< path of the description file
  std::string frame = "FRD";   ///< body axes the file is written in (FRD or FLU)
  std::string base_link;
  SourceLocation robot_where;  ///< the <robot> element
  RigidBodyConfig body;        ///< lumped mass, inertia about the CG (FRD), drag, clamp
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();  ///< CG in the base link frame, FRD [m]
  SourceLocation body_where;
  std::vector<RotorDescription> rotors;
  std::vector<PropulsionDescription> propulsion;
  /// The plugins found for this description (set when it has propulsion).
  std::shared_ptr<PluginRegistry> plugins;
  std::vector<InputSpec> inputs;  ///< pilot inputs (the mixer's)
  bool has_mixer = false;
  MixerConfig mixer;
  SourceLocation mixer_where;
  bool has_sas = false;
  SasConfig sas;
  SourceLocation sas_where;
  Environment environment;
  FlightCondition flight_condition;  ///< the default trim condition
};

/// Parses a description file. Throws ConfigError ("file:line: <element>: ...").
AircraftDescription ParseAircraftFile(const std::string& path);

/// Assembles and finalizes the aircraft a description describes. Errors from
/// the blocks are reported with the location of the element that declared them.
std::unique_ptr<Aircraft> BuildAircraft(const AircraftDescription& description);

/// ParseAircraftFile then BuildAircraft.
std::unique_ptr<Aircraft> LoadAircraft(const std::string& path);

}  // namespace colibri
