#pragma once
// Private helpers shared by the two passes over a description file.

#include <map>
#include <string>

#include <Eigen/Core>

#include "colibri/description/aircraft_description.hpp"

namespace colibri::internal {

/// A link's frame in the base link's frame (in the file's own axes).
struct LinkFrame {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
};

/// What the URDF pass gives the extension pass.
struct UrdfData {
  std::string root_link;
  std::map<std::string, LinkFrame> frames;  ///< every link, base-link frame, file axes
  double mass = 0.0;
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();      ///< base frame, file axes
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero(); ///< about the CG, file axes
};

/// Reads links, fixed joints and inertials with urdfdom (its console output
/// silenced, its first error quoted in ours); `lines` maps "link:<name>",
/// "joint:<name>", "inertial:<link>", "robot" and "colibri:aircraft" to their
/// line numbers for messages. Lumps every link's inertial about the composite CG.
UrdfData ReadUrdf(const std::string& xml, const std::string& file, const std::string& base_link,
                  const std::map<std::string, int>& lines);

/// "file:line: <element>: " prefix.
std::string Where(const std::string& file, int line, const std::string& element);

}  // namespace colibri::internal
