// Adding a block kind is a local act (issue 11): this file alone defines and
// registers two kinds the library has never heard of — a rotor model (an
// ideal actuator disk, T = k_T Ω², Q_A = k_Q Ω²) and a new element (a load
// hung from a link) — and a description uses them like built-in ones: the
// parser, the builder, the mixer, the trim and trim.json treat them by what
// they declare, with no change anywhere else.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "colibri/components/rotor.hpp"
#include "colibri/core/rotation.hpp"
#include "colibri/description/aircraft_description.hpp"
#include "colibri/io/results.hpp"
#include "colibri/solvers/trim.hpp"

namespace {

using colibri::BlockPtr;
using colibri::BuildContext;
using colibri::Component;
using colibri::DescriptionContext;
using colibri::Dimension;
using colibri::ElementReader;
using colibri::ElementSpec;
using colibri::EvalContext;
using colibri::LocalView;
using colibri::StateKind;
using colibri::StateSpec;

// ---- a rotor model: the ideal actuator disk --------------------------------------

struct ActuatorDiskConfig : colibri::RotorConfig {
  double thrust_coefficient = 0.0;  ///< k_T [N s^2/rad^2]: T = k_T Ω²
  double torque_coefficient = 0.0;  ///< k_Q [N m s^2/rad^2]: Q_A = k_Q Ω²
  int radial_points = 1;            ///< Rotor::SetUpRotor checks it
};

class ActuatorDisk final : public colibri::Rotor {
 public:
  explicit ActuatorDisk(ActuatorDiskConfig c) : Rotor(c.name), c_(std::move(c)) {
    SetUpRotor(c_);
    auto alg = [&](const std::string& s, double scale) {
      StateSpec spec;
      spec.name = name() + "." + s;
      spec.kind = StateKind::kAlgebraic;
      spec.scale = spec.residual_scale = scale;
      return DeclareState(spec);
    };
    thrust_ = alg("thrust", 1.0);
    alg("torque", 0.1);
    for (const char* s : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) alg(s, 1.0);
    DeclareSpeedState(c_);
    DeclareRotorInputs(c_, false);
    DeclareRotorOutputs("");
    DeclareRotorFacts(c_, 0.1, c_.rotor_inertia);
  }
  std::string type_name() const override { return "ActuatorDisk"; }
  const colibri::RotorConfig& rotor_config() const override { return c_; }

  template <typename T>
  void Residual(const EvalContext& ctx, const LocalView<T>& in, T* r) const {
    const auto m = HubMotion(ctx, in);
    const T thrust = c_.thrust_coefficient * m.omega * m.omega;
    const T torque = c_.torque_coefficient * m.omega * m.omega;
    r[thrust_] = in.x(thrust_) - thrust;
    r[thrust_ + 1] = in.x(thrust_ + 1) - torque;
    // Hub frame H (rotor_common.hpp): thrust along z_H, the drive reaction
    // -Q_A about z_H (a pseudovector: det G).
    const colibri::Vector3<T> f = g_.cast<T>() * colibri::Vector3<T>(T(0), T(0), thrust);
    const colibri::Vector3<T> q = det_g_ * (g_.cast<T>() * colibri::Vector3<T>(T(0), T(0), -torque));
    const colibri::Vector3<T> mom = colibri::Vector3<T>(c_.position.cast<T>()).cross(f) + q;
    for (int k = 0; k < 3; ++k) {
      r[thrust_ + 2 + k] = in.x(thrust_ + 2 + k) - f[k];
      r[thrust_ + 5 + k] = in.x(thrust_ + 5 + k) - mom[k];
    }
    SpeedLoopRow(in, r);
  }
  template <typename T>
  void Outputs(const EvalContext& ctx, const LocalView<T>& in, T* y) const {
    const T omega = Speed(in);
    const T rho = ctx.env->Density(in.ref(ref_body_ + 9));
    const T area_ref = rho * (M_PI * c_.radius * c_.radius) * omega * omega * c_.radius * c_.radius;
    y[0] = omega;
    y[1] = omega * (30.0 / M_PI);
    y[2] = in.x(thrust_ + 1) * omega;
    y[3] = in.x(thrust_) / area_ref;
    y[4] = in.x(thrust_ + 1) / (area_ref * c_.radius);
    y[5] = y[3] / 0.1;
    y[6] = T(0);
  }
  COLIBRI_AUTODIFF_BLOCK()
  ActuatorDiskConfig c_;
  int thrust_ = 0;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(ActuatorDisk)

struct ActuatorDiskElement final : colibri::RotorElement {
  ActuatorDiskConfig config;
  colibri::RotorConfig& shared() override { return config; }
  void Build(BuildContext& ctx) const override {
    ctx.Add(BlockPtr(new ActuatorDisk(config)), block_rank());
  }
};

ElementSpec ActuatorDiskSpec() {
  ElementSpec s = colibri::RotorElementSpec("actuator_disk", "an ideal actuator disk", 1);
  s.params.push_back({"thrust_coefficient", Dimension::kNone, true, 0, false, "k_T, > 0"});
  s.params.push_back({"torque_coefficient", Dimension::kNone, true, 0, false, "k_Q, >= 0"});
  return s;
}

const colibri::RegisterRotorModel kActuatorDisk(
    ActuatorDiskSpec(), [](const ElementReader& e, DescriptionContext& ctx) {
      auto out = std::make_unique<ActuatorDiskElement>();
      colibri::ReadRotorElement(e, ctx, out->config, out.get());
      out->config.thrust_coefficient = e.Param("thrust_coefficient");
      out->config.torque_coefficient = e.Param("torque_coefficient");
      e.Check("thrust_coefficient", out->config.thrust_coefficient > 0.0, "must be > 0");
      return std::unique_ptr<colibri::RotorElement>(std::move(out));
    });

// ---- a new element: a load hung from the body ----------------------------------

/// A weight W hung at the CG: F = W ẑ_earth in body axes, no moment.
class HungLoad final : public colibri::Block {
 public:
  HungLoad(const std::string& name, double weight) : Block(name), weight_(weight) {
    for (const char* s : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) {
      StateSpec spec;
      spec.name = name + "." + s;
      spec.kind = StateKind::kAlgebraic;
      DeclareState(spec);
    }
    for (const char* s : {"phi", "theta", "psi"}) DeclareRef(std::string("body.") + s);
    mutable_facts().loads_body = "body";
  }
  std::string type_name() const override { return "HungLoad"; }
  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    const colibri::Matrix3<T> r_eb = colibri::RotationEarthFromBody(in.ref(0), in.ref(1), in.ref(2));
    const colibri::Vector3<T> f = r_eb.transpose() * colibri::Vector3<T>(T(0), T(0), T(weight_));
    for (int k = 0; k < 3; ++k) r[k] = in.x(k) - f[k];
    for (int k = 3; k < 6; ++k) r[k] = in.x(k);
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}
  COLIBRI_AUTODIFF_BLOCK()
  double weight_;
};
COLIBRI_DEFINE_AUTODIFF_BLOCK(HungLoad)

struct HungLoadElement final : Component {
  std::string name;
  double weight = 0.0;
  int build_stage() const override { return colibri::build_order::kRotor; }
  int block_rank() const override { return colibri::block_rank::kDrive; }
  void Build(BuildContext& ctx) const override {
    ctx.Add(BlockPtr(new HungLoad(name, weight)), block_rank());
  }
};

ElementSpec HungLoadSpec() {
  ElementSpec s;
  s.element = "colibri:hung_load";
  s.doc = "a weight hung at the CG";
  s.attributes = {{"name", true, "a name", "block name"}};
  s.params = {{"weight", Dimension::kNone, true, 0, false, "W [N], >= 0"}};
  return s;
}

const colibri::RegisterComponent kHungLoad(colibri::MakeComponentKind(
    HungLoadSpec(), [](const ElementReader& e, DescriptionContext& ctx) {
      auto c = std::make_unique<HungLoadElement>();
      c->name = e.Require("name");
      c->block_names = {c->name};
      c->weight = e.Param("weight");
      e.Check("weight", c->weight >= 0.0, "must be >= 0 N");
      ctx.ClaimName(e, c->name);
      return std::unique_ptr<Component>(std::move(c));
    }));

// ---- the description --------------------------------------------------------------

const double kMass = 1.5, kG = 9.80665, kWeight = 4.0, kThrustCoef = 1.2e-5;

std::string Rotor(int k, const char* sense, const char* xyz) {
  const std::string n = "rotor" + std::to_string(k);
  return "  <link name=\"" + n + "_link\"/>\n  <joint name=\"" + n +
         "_mount\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"" + n +
         "_link\"/><origin xyz=\"" + xyz + "\" rpy=\"0 0 0\"/></joint>\n" +
         "  <colibri:rotor name=\"" + n + "\" link=\"" + n + "_link\" sense=\"" + sense +
         "\" model=\"actuator_disk\">\n"
         "    <colibri:param name=\"blades\" value=\"2\"/>\n"
         "    <colibri:param name=\"radius\" value=\"0.127\" unit=\"m\"/>\n"
         "    <colibri:param name=\"thrust_coefficient\" value=\"1.2e-5\"/>\n"
         "    <colibri:param name=\"torque_coefficient\" value=\"1.5e-7\"/>\n"
         "    <colibri:speed mode=\"control\"><colibri:param name=\"omega\" value=\"600\" unit=\"rad/s\"/></colibri:speed>\n"
         "  </colibri:rotor>\n";
}

std::string Description() {
  std::string x = R"(<?xml version="1.0"?>
<robot name="toy" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="1.5"/>
    <inertia ixx="0.029" ixy="0" ixz="0" iyy="0.029" iyz="0" izz="0.055"/></inertial></link>
  <colibri:aircraft frame="FRD" base_link="base_link"/>
)";
  x += Rotor(1, "ccw", "0.18 0.18 0") + Rotor(2, "ccw", "-0.18 -0.18 0") +
       Rotor(3, "cw", "0.18 -0.18 0") + Rotor(4, "cw", "-0.18 0.18 0");
  x += R"(  <colibri:hung_load name="hook"><colibri:param name="weight" value="4"/></colibri:hung_load>
  <colibri:mixer inputs="lat lon col ped">
    <colibri:effector name="rotor1.omega" bias="600" gains="-50 50 100 50"/>
    <colibri:effector name="rotor2.omega" bias="600" gains="50 -50 100 50"/>
    <colibri:effector name="rotor3.omega" bias="600" gains="50 50 100 -50"/>
    <colibri:effector name="rotor4.omega" bias="600" gains="-50 -50 100 -50"/>
  </colibri:mixer>
</robot>
)";
  return x;
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("colibri_new_kind_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(NewKind, ARotorModelAndAnElementRegisteredHereAreParsedBuiltAndTrimmed) {
  const auto ac = colibri::LoadAircraft(WriteTemp("toy.urdf", Description()));
  // The body's load sources: the four rotors and the hook, from their facts.
  ASSERT_NE(ac->FindBlock("hook"), nullptr);
  EXPECT_EQ(ac->FindBlock("rotor1")->type_name(), "ActuatorDisk");
  ASSERT_GE(ac->FindState("hook.Fz"), 0);

  colibri::TrimSpec spec;  // hover
  const colibri::TrimResult t = colibri::Trim(*ac, spec);
  ASSERT_TRUE(t.converged) << t.message;
  // Hover: 4 k_T Ω² = m g + W, all four at one speed (the yaw moments of the
  // ccw and cw pairs cancel at equal speeds): Ω = sqrt((m g + W)/(4 k_T)).
  const double omega = std::sqrt((kMass * kG + kWeight) / (4.0 * kThrustCoef));
  for (int k = 1; k <= 4; ++k) {
    const std::string n = "rotor" + std::to_string(k);
    // 1e-8 relative: the trim's residual tolerance on O(1) rows.
    EXPECT_NEAR(t.op.x[ac->StateIndex(n + ".speed")], omega, 1e-8 * omega) << n;
    EXPECT_NEAR(t.op.x[ac->StateIndex(n + ".thrust")], (kMass * kG + kWeight) / 4.0, 1e-8) << n;
  }
  // The mixer commanded them through its col column: 600 + 100 col = Ω.
  EXPECT_NEAR(t.op.u[ac->InputIndex("col")], (omega - 600.0) / 100.0, 1e-8);

  // trim.json lists the plugin-free new rotors like built-in ones (RotorFacts).
  const std::string json = WriteTemp("trim.json", "");
  colibri::WriteTrimJson(*ac, t, json);
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["rotors"].size(), 4u);
  EXPECT_EQ(j["rotors"][0]["name"], "rotor1");
  // disk_area = π R² of the declared radius (0.127 m).
  EXPECT_NEAR(j["rotors"][0]["disk_area"].get<double>(), M_PI * 0.127 * 0.127, 1e-15);
}

TEST(NewKind, ItsElementIsValidatedByItsOwnSpec) {
  std::string x = Description();
  const std::string from = "<colibri:param name=\"weight\" value=\"4\"/>";
  x.replace(x.find(from), from.size(), "<colibri:param name=\"mass\" value=\"4\"/>");
  try {
    colibri::LoadAircraft(WriteTemp("bad.urdf", x));
    FAIL() << "an unknown parameter of the new element was accepted";
  } catch (const colibri::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown parameter 'mass' in <colibri:hung_load name='hook'> (accepted: weight)"),
              std::string::npos)
        << m;
  }
}

}  // namespace
