// First pass over a description: the URDF proper, read by urdfdom.

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <functional>
#include <mutex>

#include "colibri/core/errors.hpp"
#include "internal.hpp"

namespace colibri::internal {

std::string Where(const std::string& file, int line, const std::string& element) {
  return file + ":" + std::to_string(line) + ": <" + element + ">: ";
}

namespace {

Eigen::Matrix3d Rotation(const urdf::Rotation& q) {
  return Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
}
Eigen::Vector3d Vector(const urdf::Vector3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

int LineOf(const std::map<std::string, int>& lines, const std::string& key) {
  auto it = lines.find(key);
  return it == lines.end() ? 0 : it->second;
}

// Keeps urdfdom's first error message (instead of printing it) so that ours
// can quote it.
class KeepFirstError : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first.empty()) first = text;
  }
  std::string first;
};

}  // namespace

UrdfData ReadUrdf(const std::string& xml, const std::string& file, const std::string& base_link,
                  const std::map<std::string, int>& lines) {
  // urdfdom reports its errors through console_bridge; keep the first one
  // (nothing is printed) and quote it in our message. The guard restores the
  // previous handler however parseURDF returns.
  KeepFirstError keep;
  struct Restore {
    ~Restore() { console_bridge::restorePreviousOutputHandler(); }
  };
  urdf::ModelInterfaceSharedPtr model;
  {
    // console_bridge's handler is process-wide: one parse at a time swaps it.
    static std::mutex console_mutex;
    const std::lock_guard<std::mutex> lock(console_mutex);
    console_bridge::useOutputHandler(&keep);
    const Restore restore;
    model = urdf::parseURDF(xml);
  }
  const std::string robot = Where(file, LineOf(lines, "robot"), "robot");
  const std::string aircraft = Where(file, LineOf(lines, "colibri:aircraft"), "colibri:aircraft");
  if (!model)
    throw ConfigError(robot +
                      "not a valid URDF: urdfdom could not build a model from its <link> and "
                      "<joint> elements (each link needs a unique name, each joint a type, a "
                      "parent and a child link, and the links must form one tree)" +
                      (keep.first.empty() ? std::string() : "; urdfdom says: " + keep.first));
  UrdfData out;
  out.root_link = model->getRoot() ? model->getRoot()->name : "";
  const std::string base = base_link.empty() ? out.root_link : base_link;
  if (!model->getLink(base)) {
    std::vector<urdf::LinkSharedPtr> all;
    model->getLinks(all);
    std::string names;
    for (const auto& l : all) names += (names.empty() ? "" : ", ") + l->name;
    throw ConfigError(aircraft + "base_link '" + base + "' is not a link of the URDF (links: " +
                      names + ")");
  }
  if (base != out.root_link)
    throw ConfigError(aircraft + "base_link '" + base + "' must be the root of the URDF tree (accepted: " +
                      out.root_link + ", or leave base_link out)");

  // Frames of every link relative to the base, through fixed joints only.
  std::function<void(const urdf::LinkConstSharedPtr&, const LinkFrame&)> walk =
      [&](const urdf::LinkConstSharedPtr& link, const LinkFrame& f) {
        out.frames[link->name] = f;
        for (const auto& j : link->child_joints) {
          if (j->type != urdf::Joint::FIXED)
            throw ConfigError(Where(file, LineOf(lines, "joint:" + j->name),
                                    "joint name='" + j->name + "'") +
                              "joint '" + j->name +
                              "' is not fixed: colibri reads rotor mounts and payloads as "
                              "fixed joints only (accepted: type=\"fixed\")");
          const urdf::Pose& o = j->parent_to_joint_origin_transform;
          LinkFrame c;
          c.r = f.r * Rotation(o.rotation);
          c.p = f.p + f.r * Vector(o.position);
          walk(model->getLink(j->child_link_name), c);
        }
      };
  walk(model->getLink(base), LinkFrame{});

  // Lump every link's inertial about the composite centre of gravity.
  struct Part {
    double m;
    Eigen::Vector3d p;
    Eigen::Matrix3d i;
  };
  std::vector<Part> parts;
  for (const auto& [name, f] : out.frames) {
    const urdf::LinkConstSharedPtr link = model->getLink(name);
    if (!link->inertial) continue;
    const urdf::Inertial& in = *link->inertial;
    const std::string where = Where(file, LineOf(lines, "inertial:" + name), "inertial");
    if (!(in.mass > 0.0) || !std::isfinite(in.mass))
      throw ConfigError(where + "link '" + name + "': mass must be > 0 kg, got " +
                        std::to_string(in.mass));
    Eigen::Matrix3d t;
    t << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(t);
    const Eigen::Vector3d pm = eig.eigenvalues();
    if (!t.allFinite() || pm[0] <= 0.0)
      throw ConfigError(where + "link '" + name +
                        "': the inertia tensor is not positive definite (principal moments " +
                        std::to_string(pm[0]) + ", " + std::to_string(pm[1]) + ", " +
                        std::to_string(pm[2]) +
                        " kg m^2); ixy, ixz, iyz are tensor elements, i.e. minus the products "
                        "of inertia");
    if (pm[0] + pm[1] < pm[2] * (1.0 - 1e-9))
      throw ConfigError(where + "link '" + name +
                        "': the principal moments of inertia violate the triangle inequality "
                        "(no physical body has them)");
    const Eigen::Matrix3d r = f.r * Rotation(in.origin.rotation);
    parts.push_back({in.mass, f.p + f.r * Vector(in.origin.position), r * t * r.transpose()});
  }
  if (parts.empty())
    throw ConfigError(robot + "no link has an <inertial>: the aircraft has no mass (give the "
                              "base link an <inertial> with <mass> and <inertia>)");
  for (const Part& q : parts) {
    out.mass += q.m;
    out.cg += q.m * q.p;
  }
  out.cg /= out.mass;
  for (const Part& q : parts) {
    const Eigen::Vector3d d = q.p - out.cg;
    // Parallel-axis theorem for the tensor: I + m (|d|² 1 − d dᵀ).
    out.inertia += q.i + q.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return out;
}

}  // namespace colibri::internal
