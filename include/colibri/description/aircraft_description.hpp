#pragma once
/// @file
/// The aircraft description: a URDF file (links, fixed joints, inertials —
/// parsed by urdfdom) with colibri extension elements (parsed with tinyxml2,
/// keeping line numbers). The parser knows no block kind: it reads the
/// `<colibri:aircraft frame base_link>` attributes and the URDF, then hands
/// every `colibri:` element under `<robot>` to the kind registered for it
/// (registry/component.hpp; built-in kinds register in their own source files
/// under src/components, plugins add theirs), which gives a `Component`.
/// `BuildAircraft` builds the components' blocks (in their build stages) into
/// one aircraft. The format is documented in docs/aircraft-format.md, checked
/// against the registry by a test.
///
/// Every error names the file, the line, the element and what is accepted.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "colibri/core/aircraft.hpp"
#include "colibri/core/flight_condition.hpp"
#include "colibri/plugin/plugin_loader.hpp"
#include "colibri/registry/component.hpp"

namespace colibri {

struct AircraftDescription {
  std::string name;            ///< the robot's name
  std::string file;            ///< path of the description file
  std::string frame = "FRD";   ///< body axes the file is written in (FRD or FLU)
  std::string base_link;
  SourceLocation robot_where;  ///< the <robot> element
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();  ///< CG in the base link frame, FRD [m]
  Environment environment;
  FlightCondition flight_condition;  ///< the default trim condition
  /// The parsed elements, in document order (each kind's own Component).
  std::vector<std::shared_ptr<Component>> components;
  /// The plugins found for this description (set when it used one).
  std::shared_ptr<PluginRegistry> plugins;

  /// The components of type T (a kind's own Component class), in document order.
  template <class T>
  std::vector<T*> All() const {
    std::vector<T*> out;
    for (const auto& c : components)
      if (auto* t = dynamic_cast<T*>(c.get())) out.push_back(t);
    return out;
  }
  /// The component that declares block `name`, as type T; std::out_of_range if none.
  template <class T>
  T& Get(const std::string& block) const {
    for (const auto& c : components)
      for (const auto& n : c->block_names)
        if (n == block)
          if (auto* t = dynamic_cast<T*>(c.get())) return *t;
    throw std::out_of_range("no component of that type declares block '" + block + "'");
  }
};

/// Parses a description file. Throws ConfigError ("file:line: <element>: ...").
AircraftDescription ParseAircraftFile(const std::string& path);

/// Assembles and finalizes the aircraft a description describes. Errors from
/// the blocks are reported with the location of the element that declared them.
std::unique_ptr<Aircraft> BuildAircraft(const AircraftDescription& description);

/// The reference of every element the built-in kinds read, generated from
/// their ElementSpecs (Markdown: docs/elements.md is this text, checked by a
/// test; `colibri elements` prints it), with the attributes every propulsion
/// model's `<colibri:propulsion>` shares (its parameters are the model's own:
/// `colibri plugins`).
std::string DescribeBuiltInElements();

/// ParseAircraftFile then BuildAircraft.
std::unique_ptr<Aircraft> LoadAircraft(const std::string& path);

}  // namespace colibri
