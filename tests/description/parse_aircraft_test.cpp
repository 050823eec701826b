// The aircraft description (src/description/): URDF + colibri extension
// elements, parsed into SI units and FRD body axes (docs/aircraft-format.md).
//
//  1. Good files: the example quadrotor, check_urdf, component files.
//  2. Inertia conventions and FLU files, each against a hand calculation.
//  3. Units converted at load.
//  4. Every validation error: file, line, element and what is accepted.
//  5. The reference (docs/aircraft-format.md) against the parser and the files.
//
// Tolerances. Parsing does a handful of floating-point operations per number
// (a unit factor, a rotation, a sum over links), so a parsed value differs
// from its hand-calculated reference by a few ulp: quantities of order 1 are
// compared at 1e-15 (≈ 5 ulp), larger ones at 1e-15 times their magnitude
// (written kTight * scale), unless the comment says otherwise; values that go
// through no arithmetic at all (an SI number as written) are compared exactly. Trims are discussed
// where they are used.

#include <gtest/gtest.h>

#include <thread>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "colibri/colibri.hpp"
#include "colibri/components/blade_element_rotor.hpp"
#include "colibri/description/aircraft_description.hpp"
#include "quadrotor.hpp"
#include "support/matchers.hpp"

namespace colibri {
namespace {

namespace fs = std::filesystem;

const fs::path kHere = fs::path(__FILE__).parent_path();
const fs::path kData = kHere / "data";
const fs::path kRepo = kHere.parent_path().parent_path();
const fs::path kExample = kRepo / "examples" / "quadrotor" / "quadrotor.urdf";
const fs::path kDoc = kRepo / "docs" / "aircraft-format.md";

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kIn = 0.0254, kFt = 0.3048, kLb = 0.45359237, kG0 = 9.80665;
constexpr double kSlug = kLb * kG0 / kFt;  // lbf s²/ft
constexpr double kTight = 1e-15;           // a few ulp of an O(1) value (file comment)

// ---------------------------------------------------------------------------
// Fixtures: small files whose line numbers the tests find by a marker.
// ---------------------------------------------------------------------------

// One rotor at constant speed on a test stand. Every error test below changes
// one thing in it (or in kMixed) with Replace().
const std::string kBase = R"(<?xml version="1.0"?>
<robot name="stand" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.08"/>
    </inertial>
  </link>
  <link name="hub_link"/>
  <joint name="hub_mount" type="fixed">
    <parent link="base_link"/>
    <child link="hub_link"/>
    <origin xyz="0.1 0 -0.2" rpy="0 0 0"/>
  </joint>
  <colibri:aircraft frame="FRD">
    <colibri:test_stand/>
  </colibri:aircraft>
  <colibri:rotor name="r1" link="hub_link" sense="ccw">
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.127" unit="m"/>
    <colibri:param name="chord" value="0.02" unit="m"/>
    <colibri:param name="theta0" value="0.3" unit="rad"/>
    <colibri:speed mode="constant">
      <colibri:param name="omega" value="600" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
</robot>
)";

// A coaxial pair whose speeds a mixer sets from two pilot inputs, with a SAS.
const std::string kMixed = R"(<?xml version="1.0"?>
<robot name="coax" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.08"/>
    </inertial>
  </link>
  <link name="upper_link"/>
  <joint name="upper_mount" type="fixed">
    <parent link="base_link"/>
    <child link="upper_link"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/>
  </joint>
  <link name="lower_link"/>
  <joint name="lower_mount" type="fixed">
    <parent link="base_link"/>
    <child link="lower_link"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/>
  </joint>
  <colibri:aircraft frame="FRD"/>
  <colibri:rotor name="upper" link="upper_link" sense="ccw">
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.127"/>
    <colibri:param name="chord" value="0.02"/>
    <colibri:param name="theta0" value="0.3"/>
    <colibri:speed mode="control">
      <colibri:param name="omega" value="600"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:rotor name="lower" link="lower_link" sense="cw">
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.127"/>
    <colibri:param name="chord" value="0.02"/>
    <colibri:param name="theta0" value="0.3"/>
    <colibri:speed mode="control">
      <colibri:param name="omega" value="600"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:mixer name="mixer" inputs="col ped">
    <colibri:effector name="upper.omega" unit="rad/s" bias="600" min="100" max="1000" gains="100 50"/>
    <colibri:effector name="lower.omega" unit="rad/s" bias="600" min="100" max="1000" gains="100 -50"/>
  </colibri:mixer>
  <colibri:sas name="sas" feedback="body.r body.w">
    <colibri:gains input="ped" values="2 0"/>
    <colibri:gains input="col" values="0 0.5"/>
  </colibri:sas>
</robot>
)";

// A component file for kBase's rotor (written next to it as comp/blade.xml).
const std::string kComponent = R"(<?xml version="1.0"?>
<colibri:rotor model="disk" flap="rigid">
  <colibri:param name="blades" value="3"/>
  <colibri:param name="radius" value="0.2" unit="m"/>
  <colibri:param name="chord" value="0.025" unit="m"/>
  <colibri:param name="twist" value="-0.1" unit="rad"/>
  <colibri:param name="theta0" value="0.25" unit="rad"/>
  <colibri:param name="drag0" value="0.009"/>
</colibri:rotor>
)";

// `text` with the one occurrence of `from` replaced by `to`. A pattern that is
// absent or ambiguous would silently test the unmodified file: refuse it.
std::string Replace(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
    throw std::logic_error("Replace: '" + from + "' must occur exactly once");
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// 1-based number of the line holding `marker` (which must occur exactly once).
int LineOf(const std::string& text, const std::string& marker) {
  const size_t at = text.find(marker);
  if (at == std::string::npos || text.find(marker, at + 1) != std::string::npos)
    throw std::logic_error("LineOf: '" + marker + "' must occur exactly once");
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// "path:<line>:" — how every located message starts.
std::string At(const std::string& path, const std::string& text, const std::string& marker) {
  return path + ":" + std::to_string(LineOf(text, marker)) + ":";
}

std::string Slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool HaveCheckUrdf() { return std::system("command -v check_urdf > /dev/null 2>&1") == 0; }

// Exit status of `check_urdf path` (its output discarded).
int CheckUrdf(const std::string& path) {
  const int rc = std::system(("check_urdf '" + path + "' > /dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Every test gets its own scratch folder.
class DescriptionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("colibri_parse_aircraft_" + std::to_string(getpid()) + "_" +
                                        info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // Writes `text` to `name` (relative to the scratch folder); returns its path.
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  AircraftDescription Parse(const std::string& text, const std::string& name = "a.urdf") {
    return ParseAircraftFile(Write(name, text));
  }
  fs::path dir_;
};

class GoodFiles : public DescriptionTest {};
class ComponentFiles : public DescriptionTest {};
class InertiaConvention : public DescriptionTest {};
class FluFiles : public DescriptionTest {};
class UnitsAtLoad : public DescriptionTest {};
class Validation : public DescriptionTest {};
class BuildErrors : public DescriptionTest {};
class FormatReference : public DescriptionTest {};

double X(const Aircraft& ac, const OperatingPoint& op, const std::string& name) {
  return op.x[ac.StateIndex(name)];
}

// The parsed components (each kind's own Component, in document order;
// description/aircraft_description.hpp) and the blocks built from them.

// The description's rigid body: mass and inertia about the CG, drag, clamp.
const RigidBodyConfig& Body(const AircraftDescription& d) {
  const std::vector<RigidBodyElement*> b = d.All<RigidBodyElement>();
  if (b.size() != 1)
    throw std::runtime_error("the description has " + std::to_string(b.size()) +
                             " rigid bodies, not one");
  return b[0]->config;
}

// The k-th rotor element, of any model (std::out_of_range if none).
const RotorElement& RotorAt(const AircraftDescription& d, size_t k) {
  return *d.All<RotorElement>().at(k);
}

// The configuration of the k-th rotor, which must be a model="disk" one.
const DiskRotorConfig& Disk(const AircraftDescription& d, size_t k) {
  const auto* r = dynamic_cast<const DiskRotorElement*>(&RotorAt(d, k));
  if (r == nullptr) throw std::runtime_error("rotor " + std::to_string(k) + " is not a disk rotor");
  return r->config;
}

// The configuration of the k-th rotor, which must be a model="blades" one.
const BladeElementRotorConfig& Blades(const AircraftDescription& d, size_t k) {
  const auto* r = dynamic_cast<const BladeElementRotorElement*>(&RotorAt(d, k));
  if (r == nullptr)
    throw std::runtime_error("rotor " + std::to_string(k) + " is not a blade-element rotor");
  return r->config;
}

// The only block of type B in a built aircraft (its mixer, its SAS).
template <class B>
const B& OnlyBlock(const Aircraft& ac) {
  const B* found = nullptr;
  for (int i = 0; i < ac.num_blocks(); ++i)
    if (const auto* b = dynamic_cast<const B*>(&ac.block(i))) {
      if (found != nullptr) throw std::runtime_error("more than one block of the type asked for");
      found = b;
    }
  if (found == nullptr) throw std::runtime_error("no block of the type asked for");
  return *found;
}

// The built aircraft's input names, in order.
std::vector<std::string> InputNames(const Aircraft& ac) {
  std::vector<std::string> out;
  for (int i = 0; i < ac.num_inputs(); ++i) out.push_back(ac.input(i).name);
  return out;
}

// ---------------------------------------------------------------------------
// 1. Good files.
// ---------------------------------------------------------------------------

TEST_F(GoodFiles, ExampleQuadrotorParses) {
  const AircraftDescription d = ParseAircraftFile(kExample.string());
  EXPECT_EQ(d.name, "quadrotor");
  EXPECT_EQ(d.frame, "FRD");
  EXPECT_EQ(d.base_link, "base_link");
  // Mass and inertia: the base link's <inertial>, the only one, at the origin,
  // so they pass through no arithmetic (exact).
  EXPECT_EQ(Body(d).mass, 1.5);
  EXPECT_EQ(Body(d).inertia, Eigen::Matrix3d(Eigen::Vector3d(0.029, 0.029, 0.055).asDiagonal()));
  EXPECT_EQ(d.cg, Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(Body(d).drag_area, Eigen::Vector3d(0.01, 0.01, 0.02));
  EXPECT_FALSE(Body(d).clamped);
  // The body's load sources are filled at the build: the built body's.
  const std::unique_ptr<Aircraft> ac = BuildAircraft(d);
  ASSERT_NE(ac->FindBlock("body"), nullptr);
  EXPECT_EQ(dynamic_cast<const RigidBody&>(*ac->FindBlock("body")).config().load_sources,
            (std::vector<std::string>{"rotor1", "rotor2", "rotor3", "rotor4"}));

  // Rotors: layout of the file's header comment; the CG is at the base origin,
  // so the hub positions are the joint origins (exact).
  ASSERT_EQ(d.All<RotorElement>().size(), 4u);
  const struct {
    const char* name;
    double x, y;
    RotationSense sense;
  } expected[4] = {{"rotor1", 0.18, 0.18, RotationSense::kCcw},
                   {"rotor2", -0.18, -0.18, RotationSense::kCcw},
                   {"rotor3", 0.18, -0.18, RotationSense::kCw},
                   {"rotor4", -0.18, 0.18, RotationSense::kCw}};
  for (int k = 0; k < 4; ++k) {
    const DiskRotorConfig& r = Disk(d, k);
    SCOPED_TRACE(r.name);
    EXPECT_EQ(r.name, expected[k].name);
    EXPECT_EQ(RotorAt(d, k).link, std::string(expected[k].name) + "_link");
    EXPECT_EQ(r.position, Eigen::Vector3d(expected[k].x, expected[k].y, -0.03));
    EXPECT_EQ(r.orientation,
              Eigen::Matrix3d(Eigen::Matrix3d::Identity()));  // rpy 0: thrust up (−z_FRD)
    EXPECT_EQ(r.sense, expected[k].sense);
    EXPECT_EQ(r.speed.mode, SpeedMode::kControl);
    EXPECT_EQ(r.speed.signal, std::string(expected[k].name) + ".omega");  // the default name
    EXPECT_EQ(r.speed.omega, 620.0);
    EXPECT_FALSE(r.speed.squared);
    // From components/prop_10in.xml, reached by every instance.
    EXPECT_EQ(r.num_blades, 2);
    EXPECT_EQ(r.radius, 0.127);
    EXPECT_EQ(r.chord, 0.02);
    EXPECT_EQ(r.twist, -0.20);
    EXPECT_EQ(r.root_cutout, 0.15);
    EXPECT_EQ(r.theta0, 0.35);
    EXPECT_EQ(r.lift_slope, 5.73);
    EXPECT_EQ(r.drag0, 0.012);
    EXPECT_EQ(r.drag2, 0.6);
    EXPECT_EQ(r.rotor_inertia, 2.5e-5);
    EXPECT_EQ(r.flap, FlapModel::kRigid);
    EXPECT_FALSE(r.small_angle);
    // Defaults for what neither file sets (the table in docs/aircraft-format.md).
    EXPECT_EQ(r.radial_points, 8);
    EXPECT_EQ(r.azimuth_points, 24);
    EXPECT_EQ(r.theta1c, 0.0);
    EXPECT_EQ(r.theta1s, 0.0);
    EXPECT_TRUE(r.theta0_effector.empty());
  }

  // Mixer: K and b of the file (rows rotor1..4, columns lat lon col ped), in
  // SI on the built mixer.
  ASSERT_EQ(d.All<MixerElement>().size(), 1u);
  const MixerConfig& mixer = OnlyBlock<Mixer>(*ac).config();
  EXPECT_EQ(mixer.name, "mixer");
  Eigen::Matrix4d k;
  k << -50, 50, 100, 50,  //
      50, -50, 100, 50,   //
      50, 50, 100, -50,   //
      -50, -50, 100, -50;
  ASSERT_EQ(mixer.k.rows(), 4);
  ASSERT_EQ(mixer.k.cols(), 4);
  EXPECT_EQ(mixer.k, Eigen::MatrixXd(k));
  ASSERT_EQ(mixer.bias.size(), 4);
  EXPECT_EQ(mixer.bias, Eigen::VectorXd(Eigen::VectorXd::Constant(4, 620.0)));
  ASSERT_EQ(mixer.effectors.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(mixer.effectors[i].name, std::string(expected[i].name) + ".omega");
    EXPECT_EQ(mixer.effectors[i].unit, "rad/s");
    EXPECT_EQ(mixer.effectors[i].lower, 150.0);
    EXPECT_EQ(mixer.effectors[i].upper, 1200.0);
  }
  const std::vector<std::string> inputs = InputNames(*ac);
  EXPECT_EQ(inputs, (std::vector<std::string>{"lat", "lon", "col", "ped"}));
  // The SAS sits between the pilot and the mixer.
  EXPECT_EQ(mixer.signals,
            (std::vector<std::string>{"sas.lat", "sas.lon", "sas.col", "sas.ped"}));

  // SAS gains: rows lat lon col ped, columns p q r phi theta.
  ASSERT_EQ(d.All<SasElement>().size(), 1u);
  const SasConfig& sas = OnlyBlock<Sas>(*ac).config();
  EXPECT_TRUE(sas.engaged);
  EXPECT_EQ(sas.inputs, inputs);
  EXPECT_EQ(sas.feedback,
            (std::vector<std::string>{"body.p", "body.q", "body.r", "body.phi", "body.theta"}));
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(4, 5);
  g(0, 0) = 0.5, g(0, 3) = 2.0, g(1, 1) = 0.5, g(1, 4) = 2.0, g(3, 2) = 3.0;
  ASSERT_EQ(sas.gains.rows(), 4);
  ASSERT_EQ(sas.gains.cols(), 5);
  EXPECT_EQ(sas.gains, g);

  // Where each block was declared (for the messages of BuildAircraft).
  const std::string text = Slurp(kExample);
  EXPECT_EQ(RotorAt(d, 2).where.line, LineOf(text, "<colibri:rotor name=\"rotor3\""));
  EXPECT_EQ(RotorAt(d, 2).where.element, "colibri:rotor name='rotor3'");
  EXPECT_EQ(d.All<MixerElement>()[0]->where.line, LineOf(text, "<colibri:mixer"));
  EXPECT_EQ(d.All<SasElement>()[0]->where.line, LineOf(text, "<colibri:sas"));
}

TEST_F(GoodFiles, ExampleQuadrotorIsTheHostAppAircraft) {
  // examples/host_app/quadrotor.hpp builds the same aircraft in C++. Every
  // number of the two configurations is the same decimal literal, so the two
  // aircraft must be bit-identical: same layout, same defaults, and the same
  // residual at any point (compared exactly).
  auto loaded = LoadAircraft(kExample.string());
  auto built = quadrotor::Build();
  ASSERT_EQ(loaded->num_states(), built->num_states());
  ASSERT_EQ(loaded->num_params(), built->num_params());
  ASSERT_EQ(loaded->num_inputs(), built->num_inputs());
  for (int i = 0; i < built->num_states(); ++i)
    EXPECT_EQ(loaded->state(i).name, built->state(i).name);
  for (int i = 0; i < built->num_params(); ++i)
    EXPECT_EQ(loaded->param(i).name, built->param(i).name);
  EXPECT_EQ(loaded->DefaultParams(), built->DefaultParams());
  EXPECT_EQ(loaded->DefaultStates(), built->DefaultStates());

  // A point away from trim: the hover trim of the C++ aircraft, then a gust.
  OperatingPoint op = Trim(*built, TrimSpec{}).op;
  op.x[built->StateIndex("body.u")] += 2.0;
  op.x[built->StateIndex("body.q")] += 0.3;
  op.u[built->InputIndex("lat")] += 0.1;
  EXPECT_EQ(loaded->Residual(op), built->Residual(op));
  EXPECT_EQ(loaded->Outputs(op), built->Outputs(op));
}

TEST_F(GoodFiles, CheckUrdfAcceptsTheExampleAndTheTestFiles) {
  if (!HaveCheckUrdf()) GTEST_SKIP() << "check_urdf (liburdfdom-tools) is not installed";
  // The harness can fail: a joint to a link that does not exist is refused.
  const std::string broken = Write("broken.urdf", Replace(kBase, "<child link=\"hub_link\"/>",
                                                          "<child link=\"no_such_link\"/>"));
  EXPECT_NE(CheckUrdf(broken), 0);
  // The colibri elements keep a description a valid URDF.
  EXPECT_EQ(CheckUrdf(kExample.string()), 0);
  for (const char* f : {"everything.urdf", "tilted_quad_frd.urdf", "tilted_quad_flu.urdf"})
    EXPECT_EQ(CheckUrdf((kData / f).string()), 0) << f;
  EXPECT_EQ(CheckUrdf(Write("base.urdf", kBase)), 0);
  EXPECT_EQ(CheckUrdf(Write("mixed.urdf", kMixed)), 0);
}

TEST_F(GoodFiles, MixerRowsBindToRotorEffectorsAndTheSasRewiresTheMixerInputs) {
  const AircraftDescription d = Parse(kMixed);
  // The mixer's rows, inputs and the SAS gains are made at the build.
  auto ac = BuildAircraft(d);
  const MixerConfig& mixer = OnlyBlock<Mixer>(*ac).config();
  const SasConfig& sas = OnlyBlock<Sas>(*ac).config();
  // Rows in file order, named after what they drive.
  ASSERT_EQ(mixer.effectors.size(), 2u);
  EXPECT_EQ(mixer.effectors[0].name, "upper.omega");
  EXPECT_EQ(mixer.effectors[1].name, "lower.omega");
  EXPECT_EQ(Disk(d, 0).speed.signal, "upper.omega");
  EXPECT_EQ(Disk(d, 1).speed.signal, "lower.omega");
  Eigen::Matrix2d k;
  k << 100, 50, 100, -50;
  ASSERT_EQ(mixer.k.rows(), 2);
  ASSERT_EQ(mixer.k.cols(), 2);
  EXPECT_EQ(mixer.k, Eigen::MatrixXd(k));
  // The pilot inputs stay the mixer's inputs; the mixer reads the SAS outputs.
  ASSERT_EQ(ac->num_inputs(), 2);
  EXPECT_EQ(ac->input(0).name, "col");
  EXPECT_EQ(ac->input(1).name, "ped");
  EXPECT_EQ(sas.inputs, (std::vector<std::string>{"col", "ped"}));
  EXPECT_EQ(mixer.signals, (std::vector<std::string>{"sas.col", "sas.ped"}));
  // Gain rows are placed by input name, not file order (ped is written first).
  Eigen::Matrix2d g;
  g << 0, 0.5, 2, 0;
  ASSERT_EQ(sas.gains.rows(), 2);
  ASSERT_EQ(sas.gains.cols(), 2);
  EXPECT_EQ(sas.gains, Eigen::MatrixXd(g));

  // In the built aircraft the mixer reads sas.ped, not ped: with the SAS
  // output at 0.1 and the pilot's ped at 0, the upper.omega row is
  // x − (600 + 100·0 + 50·0.1) = 600 − 605 = −5 (exact in doubles).
  OperatingPoint op = ac->DefaultOperatingPoint();
  op.x[ac->StateIndex("upper.omega")] = 600.0;
  op.x[ac->StateIndex("sas.ped")] = 0.1;
  EXPECT_EQ(ac->Residual(op)[ac->StateIndex("upper.omega")], -5.0);
  op.x[ac->StateIndex("sas.ped")] = 0.0;
  op.u[ac->InputIndex("ped")] = 0.1;
  EXPECT_EQ(ac->Residual(op)[ac->StateIndex("upper.omega")], 0.0);
}

TEST_F(GoodFiles, EverythingFileGivesEveryValueInSi) {
  // data/everything.urdf uses every element, attribute and parameter; each
  // value below is the file's number times its unit's definition.
  const AircraftDescription d = ParseAircraftFile((kData / "everything.urdf").string());
  EXPECT_EQ(d.name, "everything");
  EXPECT_EQ(d.base_link, "base_link");
  const Environment& e = d.environment;
  EXPECT_NEAR(e.gravity, 32.174 * kFt, kTight * 10);   // 9.8066352 m/s²
  EXPECT_NEAR(e.datum_altitude, 304.8, kTight * 300);  // 1000 ft
  EXPECT_EQ(e.delta_isa, 10.0);                        // degC differences are K
  EXPECT_NEAR(e.fixed_density, 0.0023769 * kSlug / (kFt * kFt * kFt), kTight);  // ≈ 1.225 kg/m³
  EXPECT_NEAR(e.wind_ned.x(), 10.0 * 1852.0 / 3600.0, kTight * 5);              // 10 kt
  EXPECT_NEAR(e.wind_ned.y(), 10.0, kTight * 10);                               // 36 km/h
  EXPECT_NEAR(e.wind_ned.z(), kFt, kTight);                                     // 1 ft/s
  EXPECT_NEAR(Body(d).drag_area.x(), kFt * kFt, kTight);                         // 1 ft²
  EXPECT_NEAR(Body(d).drag_area.y(), 100.0 * kIn * kIn, kTight);                 // 100 in²
  EXPECT_NEAR(Body(d).drag_area.z(), 0.2, kTight);                               // 2000 cm²
  EXPECT_FALSE(Body(d).clamped);  // no <colibri:test_stand/> (kBase has one)
  const FlightCondition& f = d.flight_condition;
  EXPECT_NEAR(f.airspeed, 20.0 * 1852.0 / 3600.0, kTight * 10);  // 20 kt
  EXPECT_NEAR(f.climb_rate, 5.0 * kFt, kTight);                  // 5 ft/s
  EXPECT_NEAR(f.sideslip, 2.0 * kDeg, kTight);
  EXPECT_NEAR(f.turn_rate, 3.0 * kDeg, kTight);
  EXPECT_NEAR(f.heading, kPi / 2.0, kTight);
  EXPECT_EQ(f.altitude, 150.0);
  // Tensor element ixz = −0.1 as written (see InertiaConvention).
  EXPECT_EQ(Body(d).mass, 20.0);
  EXPECT_EQ(Body(d).inertia(0, 2), -0.1);

  ASSERT_EQ(d.All<RotorElement>().size(), 2u);
  const DiskRotorConfig& m = Disk(d, 0);
  EXPECT_EQ(m.name, "main");
  EXPECT_EQ(m.sense, RotationSense::kCcw);
  EXPECT_EQ(m.flap, FlapModel::kHinged);
  EXPECT_TRUE(m.small_angle);
  EXPECT_EQ(m.num_blades, 3);
  EXPECT_EQ(m.radius, 1.2);
  EXPECT_NEAR(m.chord, 0.08, kTight);  // 8 cm
  EXPECT_NEAR(m.twist, -8.0 * kDeg, kTight);
  EXPECT_EQ(m.root_cutout, 0.2);
  EXPECT_EQ(m.lift_slope, 6.0);
  EXPECT_EQ(m.drag0, 0.011);
  EXPECT_EQ(m.drag2, 0.4);
  EXPECT_EQ(m.rotor_inertia, 0.4);
  EXPECT_NEAR(m.flap_inertia, 0.05, kTight);  // 5e5 g cm² = 5e5 × 1e-7 kg m²
  EXPECT_EQ(m.flap_stiffness, 200.0);
  EXPECT_NEAR(m.precone, 2.0 * kDeg, kTight);
  EXPECT_NEAR(m.omega_min, 2.0 * kPi, kTight * 10);  // 1 Hz = 1 rev/s
  EXPECT_EQ(m.radial_points, 10);
  EXPECT_EQ(m.azimuth_points, 36);
  EXPECT_EQ(m.speed.mode, SpeedMode::kConstant);
  EXPECT_NEAR(m.speed.omega, 400.0 * kPi / 30.0, kTight * 50);  // 400 rpm ≈ 41.9 rad/s
  EXPECT_EQ(m.theta0_effector, "main.theta0");
  EXPECT_EQ(m.theta1c_effector, "main.theta1c");
  EXPECT_EQ(m.theta1s_effector, "main.theta1s");
  EXPECT_EQ(m.position, Eigen::Vector3d(0, 0, -0.5));  // CG at the base origin

  const DiskRotorConfig& t = Disk(d, 1);
  EXPECT_EQ(t.name, "tail");
  EXPECT_EQ(t.sense, RotationSense::kCw);  // from the component file
  EXPECT_EQ(t.flap, FlapModel::kRigid);
  EXPECT_FALSE(t.small_angle);
  EXPECT_EQ(t.num_blades, 4);
  EXPECT_NEAR(t.radius, 10.0 * kIn, kTight);  // 0.254 m
  EXPECT_NEAR(t.chord, 1.5 * kIn, kTight);    // 0.0381 m
  EXPECT_EQ(t.twist, 0.0);
  EXPECT_EQ(t.root_cutout, 0.1);
  EXPECT_EQ(t.theta0, 0.15);  // the instance overrides the component's 8 deg
  EXPECT_NEAR(t.theta1c, 0.5 * kDeg, kTight);
  EXPECT_NEAR(t.theta1s, -0.5 * kDeg, kTight);
  EXPECT_NEAR(t.rotor_inertia, 0.01 * kLb * kFt * kFt, kTight);  // 0.01 lb ft²
  EXPECT_EQ(t.speed.mode, SpeedMode::kControl);
  EXPECT_EQ(t.speed.signal, "tail.w2");
  EXPECT_TRUE(t.speed.squared);
  EXPECT_NEAR(t.speed.omega, 2000.0 * kPi / 30.0, kTight * 300);  // ≈ 209.4 rad/s
  EXPECT_NEAR(t.speed.time_constant, 0.035, kTight);  // 35 ms, the speed loop
  // Tail mount rolled 90° about x: thrust −z_L = −(0, −sin 90°, cos 90°) = (0, 1, 0),
  // to the right. cos(π/2) in doubles is 6e-17: compared at 1e-15.
  const Eigen::Vector3d thrust = -t.orientation.col(2);
  EXPECT_NEAR((thrust - Eigen::Vector3d(0, 1, 0)).norm(), 0.0, kTight);
  EXPECT_EQ(t.position, Eigen::Vector3d(-1.2, 0, -0.3));

  // Mixer: pitch effectors in degrees, the squared speed in rad²/s² (in SI
  // on the built mixer).
  auto ac = LoadAircraft((kData / "everything.urdf").string());
  const MixerConfig& mixer = OnlyBlock<Mixer>(*ac).config();
  const SasConfig& sas = OnlyBlock<Sas>(*ac).config();
  EXPECT_EQ(mixer.name, "mix");
  ASSERT_EQ(mixer.effectors.size(), 4u);
  ASSERT_EQ(mixer.k.cols(), 4);
  EXPECT_EQ(mixer.effectors[0].unit, "rad");
  EXPECT_NEAR(mixer.bias[0], 8.0 * kDeg, kTight);
  EXPECT_NEAR(mixer.k(0, 2), 4.0 * kDeg, kTight);
  EXPECT_EQ(mixer.effectors[0].lower, 0.0);
  EXPECT_NEAR(mixer.effectors[0].upper, 16.0 * kDeg, kTight);
  EXPECT_NEAR(mixer.k(1, 0), 5.0 * kDeg, kTight);
  EXPECT_NEAR(mixer.k(2, 1), -5.0 * kDeg, kTight);
  EXPECT_NEAR(mixer.effectors[2].lower, -8.0 * kDeg, kTight);
  EXPECT_EQ(mixer.effectors[3].name, "tail.w2");
  EXPECT_EQ(mixer.effectors[3].unit, "rad^2/s^2");
  EXPECT_EQ(mixer.bias[3], 40000.0);
  EXPECT_EQ(mixer.k(3, 3), 20000.0);
  EXPECT_EQ(mixer.effectors[3].upper, 90000.0);
  // SAS: named "aug", so the mixer reads aug.<input>; disengaged.
  EXPECT_EQ(sas.name, "aug");
  EXPECT_FALSE(sas.engaged);
  EXPECT_EQ(mixer.signals,
            (std::vector<std::string>{"aug.lat", "aug.lon", "aug.col", "aug.ped"}));
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(4, 3);
  g(0, 0) = 0.1, g(1, 1) = 0.1, g(3, 2) = 0.2;
  ASSERT_EQ(sas.gains.rows(), 4);
  ASSERT_EQ(sas.gains.cols(), 3);
  EXPECT_EQ(sas.gains, g);

  // The description is consistent with the blocks: it builds (above), and
  // the blocks have what the file asks for.
  EXPECT_GE(ac->FindState("main.beta0"), 0);  // hinged: flapping states
  EXPECT_GE(ac->FindState("tail.w2"), 0);     // the mixer's effector
  EXPECT_GE(ac->FindState("tail.speed"), 0);  // the speed loop's state
  ASSERT_GE(ac->FindParam("tail.speed_time_constant"), 0);
  EXPECT_NEAR(ac->DefaultParams()[ac->FindParam("tail.speed_time_constant")], 0.035, kTight);
  ASSERT_GE(ac->FindParam("aug.engage"), 0);
  EXPECT_EQ(ac->DefaultParams()[ac->FindParam("aug.engage")], 0.0);  // engaged="false"
}

// ---------------------------------------------------------------------------
// Component files.
// ---------------------------------------------------------------------------

TEST_F(ComponentFiles, InstanceParameterOverridesTheComponents) {
  Write("comp/blade.xml", kComponent);
  // kBase's rotor with only an override of theta0 (20 deg) and its speed.
  const std::string xml =
      Replace(kBase, R"(<colibri:rotor name="r1" link="hub_link" sense="ccw">
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.127" unit="m"/>
    <colibri:param name="chord" value="0.02" unit="m"/>
    <colibri:param name="theta0" value="0.3" unit="rad"/>)",
              R"(<colibri:rotor name="r1" link="hub_link" sense="ccw" file="comp/blade.xml">
    <colibri:param name="theta0" value="20" unit="deg"/>)");
  const AircraftDescription d = Parse(xml);
  const DiskRotorConfig& r = Disk(d, 0);
  EXPECT_NEAR(r.theta0, 20.0 * kDeg, kTight);  // the instance's, not the component's 0.25 rad
  // The rest is the component's (exact: SI values, no arithmetic).
  EXPECT_EQ(r.num_blades, 3);
  EXPECT_EQ(r.radius, 0.2);
  EXPECT_EQ(r.chord, 0.025);
  EXPECT_EQ(r.twist, -0.1);
  EXPECT_EQ(r.drag0, 0.009);
  EXPECT_EQ(r.lift_slope, 5.73);  // neither sets it: the default
}

TEST_F(ComponentFiles, InstanceMaySupplyARequiredParameterTheComponentLacks) {
  // A component without a radius (one blade design cut to several lengths).
  Write("comp/blade.xml",
        Replace(kComponent, "  <colibri:param name=\"radius\" value=\"0.2\" unit=\"m\"/>\n", ""));
  const std::string xml =
      Replace(kBase, R"(<colibri:rotor name="r1" link="hub_link" sense="ccw">
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.127" unit="m"/>
    <colibri:param name="chord" value="0.02" unit="m"/>
    <colibri:param name="theta0" value="0.3" unit="rad"/>)",
              R"(<colibri:rotor name="r1" link="hub_link" sense="ccw" file="comp/blade.xml">
    <colibri:param name="radius" value="9" unit="in"/>)");
  const AircraftDescription d = Parse(xml);
  EXPECT_NEAR(Disk(d, 0).radius, 9.0 * kIn, kTight);  // 0.2286 m
  EXPECT_EQ(Disk(d, 0).chord, 0.025);                 // the component's
}

TEST_F(ComponentFiles, SpeedControlsAndSenseComeFromTheComponentUnlessTheInstanceHasThem) {
  // The component carries the sense, a constant speed and mixed pitch; the
  // second instance replaces the speed element and the sense.
  Write("comp/blade.xml",
        Replace(kComponent, "<colibri:rotor model=\"disk\" flap=\"rigid\">",
                "<colibri:rotor model=\"disk\" flap=\"rigid\" sense=\"cw\">\n"
                "  <colibri:speed mode=\"constant\">\n"
                "    <colibri:param name=\"omega\" value=\"3000\" unit=\"rpm\"/>\n"
                "  </colibri:speed>\n"
                "  <colibri:controls theta0=\"pitch\"/>"));
  const std::string xml = R"(<?xml version="1.0"?>
<robot name="two" xmlns:colibri="https://colibri.invalid/urdf/1">
  <link name="base_link">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.08"/>
    </inertial>
  </link>
  <colibri:aircraft frame="FRD"/>
  <colibri:rotor name="a" link="base_link" file="comp/blade.xml"/>
  <colibri:rotor name="b" link="base_link" sense="ccw" file="comp/blade.xml">
    <colibri:speed mode="constant">
      <colibri:param name="omega" value="100" unit="rad/s"/>
    </colibri:speed>
  </colibri:rotor>
  <colibri:mixer inputs="col">
    <colibri:effector name="pitch" unit="rad" bias="0.2" gains="0.1"/>
  </colibri:mixer>
</robot>
)";
  const AircraftDescription d = Parse(xml);
  ASSERT_EQ(d.All<RotorElement>().size(), 2u);
  const DiskRotorConfig& a = Disk(d, 0);
  const DiskRotorConfig& b = Disk(d, 1);
  EXPECT_EQ(a.sense, RotationSense::kCw);
  EXPECT_NEAR(a.speed.omega, 100.0 * kPi, kTight * 400);  // 3000 rpm = 100π rad/s
  EXPECT_EQ(a.theta0_effector, "pitch");
  EXPECT_EQ(b.sense, RotationSense::kCcw);
  EXPECT_EQ(b.speed.omega, 100.0);
  EXPECT_EQ(b.theta0_effector, "pitch");  // the instance has no <colibri:controls>
  EXPECT_EQ(OnlyBlock<Mixer>(*BuildAircraft(d)).config().name, "mixer");  // the default name
}

TEST_F(ComponentFiles, PathIsRelativeToTheIncludingFile) {
  // The description is one folder down from the scratch root; its component
  // is found next to it, whatever the working directory.
  Write("sub/comp/blade.xml", kComponent);
  const std::string xml =
      Replace(kBase, R"(sense="ccw">)", R"(sense="ccw" file="comp/blade.xml">)");
  const AircraftDescription d = ParseAircraftFile(Write("sub/a.urdf", xml));
  EXPECT_EQ(Disk(d, 0).twist, -0.1);    // only the component sets the twist
  EXPECT_EQ(Disk(d, 0).radius, 0.127);  // the instance's radius overrides
}

// ---------------------------------------------------------------------------
// 2. Inertia conventions (hand calculations) and FLU files.
// ---------------------------------------------------------------------------

// kBase with the base link's <inertial> replaced by `inertial` and `links`
// (more links and fixed joints) added.
std::string WithBody(const std::string& inertial, const std::string& links = "",
                     const std::string& frame = "FRD") {
  std::string xml = Replace(kBase, R"(    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.08"/>
    </inertial>
)",
                            inertial);
  xml = Replace(xml, "  <colibri:aircraft frame=\"FRD\">",
                links + "  <colibri:aircraft frame=\"" + frame + "\">");
  return xml;
}

std::string Inertial(const std::string& xyz, const std::string& rpy, const std::string& mass,
                     const std::string& ixx, const std::string& ixy, const std::string& ixz,
                     const std::string& iyy, const std::string& iyz, const std::string& izz) {
  return "    <inertial>\n      <origin xyz=\"" + xyz + "\" rpy=\"" + rpy +
         "\"/>\n      <mass value=\"" + mass + "\"/>\n      <inertia ixx=\"" + ixx + "\" ixy=\"" +
         ixy + "\" ixz=\"" + ixz + "\" iyy=\"" + iyy + "\" iyz=\"" + iyz + "\" izz=\"" + izz +
         "\"/>\n    </inertial>\n";
}

// A link `name` on a fixed joint from base_link at xyz/rpy, with `inertial`.
std::string Link(const std::string& name, const std::string& xyz, const std::string& rpy,
                 const std::string& inertial) {
  return "  <link name=\"" + name + "\">\n" + inertial + "  </link>\n  <joint name=\"" + name +
         "_mount\" type=\"fixed\">\n    <parent link=\"base_link\"/>\n    <child link=\"" + name +
         "\"/>\n    <origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/>\n  </joint>\n";
}

TEST_F(InertiaConvention, UrdfOffDiagonalsAreTensorElements) {
  // URDF's ixz is the tensor element, −∫xz dm: ixz = −0.1 is a body with
  // product of inertia I_xz = +0.1, and RigidBodyConfig::inertia (a tensor too)
  // holds −0.1. One link at the CG: no arithmetic, exact.
  const AircraftDescription d =
      Parse(WithBody(Inertial("0 0 0", "0 0 0", "2.0", "1.0", "0", "-0.1", "2.0", "0", "1.5")));
  EXPECT_EQ(Body(d).inertia(0, 2), -0.1);
  EXPECT_EQ(Body(d).inertia(2, 0), -0.1);  // symmetric
  EXPECT_EQ(Body(d).inertia(0, 0), 1.0);
  EXPECT_EQ(Body(d).inertia(0, 1), 0.0);

  // The same product of inertia from geometry: two equal masses m = 1.25 kg at
  // (a, 0, a) and (−a, 0, −a), a = 0.2 m (forward-below and aft-above), each
  // with a small isotropic 0.01 kg m². I_xz = Σ m x z = 2 · 1.25 · 0.04 = +0.1,
  // so the tensor element is −0.1, as the file above says. Diagonal by hand:
  // xx = Σ m (y² + z²) + 2·0.01 = 0.1 + 0.02 = 0.12, yy = Σ m (x² + z²) + 0.02
  // = 0.22, zz = 0.12. A few operations on numbers of order 0.1: 1e-15.
  const std::string iso = Inertial("0 0 0", "0 0 0", "1.25", "0.01", "0", "0", "0.01", "0", "0.01");
  const AircraftDescription g =
      Parse(WithBody("", Link("fwd_low", "0.2 0 0.2", "0 0 0", iso) +
                             Link("aft_high", "-0.2 0 -0.2", "0 0 0", iso)),
            "g.urdf");
  EXPECT_NEAR(Body(g).mass, 2.5, kTight);
  EXPECT_NEAR(g.cg.norm(), 0.0, kTight);
  EXPECT_NEAR(Body(g).inertia(0, 2), -0.1, kTight);
  EXPECT_NEAR(Body(g).inertia(2, 0), -0.1, kTight);
  EXPECT_NEAR(Body(g).inertia(0, 0), 0.12, kTight);
  EXPECT_NEAR(Body(g).inertia(1, 1), 0.22, kTight);
  EXPECT_NEAR(Body(g).inertia(2, 2), 0.12, kTight);
  EXPECT_NEAR(Body(g).inertia(0, 1), 0.0, kTight);
  EXPECT_NEAR(Body(g).inertia(1, 2), 0.0, kTight);
}

TEST_F(InertiaConvention, FluFileFlipsTheXyAndXzElementsAndTheYAndZPositions) {
  // FLU → FRD is M = diag(1, −1, −1): positions p ↦ M p, tensors I ↦ M I M,
  // which negates exactly the xy and xz elements (yz has two sign flips).
  // Inertial at FLU (0.1, 0.2, 0.3): the CG is FRD (0.1, −0.2, −0.3). The hub's
  // FLU (0.1, 0, −0.2) is FRD (0.1, 0, 0.2), i.e. (0, 0.2, 0.5) from the CG.
  // Sign flips and one subtraction: exact up to 1 ulp; compared at 1e-15.
  const AircraftDescription d = Parse(
      WithBody(Inertial("0.1 0.2 0.3", "0 0 0", "2.0", "1.0", "0.01", "0.02", "1.2", "0.03", "1.5"),
               "", "FLU"));
  EXPECT_EQ(d.frame, "FLU");
  EXPECT_NEAR((d.cg - Eigen::Vector3d(0.1, -0.2, -0.3)).norm(), 0.0, kTight);
  Eigen::Matrix3d expected;
  expected << 1.0, -0.01, -0.02,  //
      -0.01, 1.2, 0.03,           //
      -0.02, 0.03, 1.5;
  EXPECT_NEAR((Body(d).inertia - expected).norm(), 0.0, kTight);
  EXPECT_NEAR((Disk(d, 0).position - Eigen::Vector3d(0.0, 0.2, 0.5)).norm(), 0.0,
              kTight);
}

TEST_F(InertiaConvention, InertialOriginOffsetMovesTheCgAndAddsTheParallelAxisTerm) {
  // Base: 3 kg at the origin, diag(0.01, 0.02, 0.03). Payload (fixed joint at
  // the origin): 1 kg whose <inertial> origin is offset to (0.4, 0, 0.2),
  // diag(0.001, 0.002, 0.003).
  // CG = (1 · (0.4, 0, 0.2)) / 4 = (0.1, 0, 0.05).
  // Parallel axis for both parts about the CG = μ (|s|² 1 − s sᵀ) with the
  // reduced mass μ = 3·1/4 = 0.75 and separation s = (0.4, 0, 0.2), |s|² = 0.2:
  //   xx = 0.75 (0.2 − 0.16) = 0.03, yy = 0.75 · 0.2 = 0.15,
  //   zz = 0.75 (0.2 − 0.04) = 0.12, xz = −0.75 · 0.08 = −0.06.
  // Plus the parts' own: xx 0.011, yy 0.022, zz 0.033.
  // The hub at (0.1, 0, −0.2) is (0, 0, −0.25) from the CG.
  const AircraftDescription d = Parse(WithBody(
      Inertial("0 0 0", "0 0 0", "3", "0.01", "0", "0", "0.02", "0", "0.03"),
      Link("payload", "0 0 0", "0 0 0",
           Inertial("0.4 0 0.2", "0 0 0", "1", "0.001", "0", "0", "0.002", "0", "0.003"))));
  EXPECT_EQ(Body(d).mass, 4.0);
  EXPECT_NEAR((d.cg - Eigen::Vector3d(0.1, 0, 0.05)).norm(), 0.0, kTight);
  Eigen::Matrix3d expected;
  expected << 0.041, 0, -0.06,  //
      0, 0.172, 0,              //
      -0.06, 0, 0.153;
  EXPECT_NEAR((Body(d).inertia - expected).norm(), 0.0, kTight);
  EXPECT_NEAR((Disk(d, 0).position - Eigen::Vector3d(0, 0, -0.25)).norm(), 0.0, kTight);
}

TEST_F(InertiaConvention, RotatedInertialOriginRotatesTheTensor) {
  // Principal moments diag(1, 2, 2.5) in an inertial frame yawed 30° (rpy
  // 0 0 π/6) from the link: I = R diag Rᵀ with R = Rz(30°), so
  //   xx = cos² · 1 + sin² · 2 = 0.75 + 0.5 = 1.25,  yy = 0.25 + 1.5 = 1.75,
  //   xy = (1 − 2) cos sin = −√3/4 = −0.43301270189221935,  zz = 2.5.
  // (Rᵀ diag R would give xy = +√3/4.) The axis of the smallest moment is
  // (cos 30°, sin 30°, 0) in the link frame: I times it is 1 times it.
  // π/6 is written to 16 digits (error ~1e-17 rad): compared at 1e-14.
  const AircraftDescription d = Parse(
      WithBody(Inertial("0 0 0", "0 0 0.5235987755982988", "2.0", "1", "0", "0", "2", "0", "2.5")));
  Eigen::Matrix3d expected;
  expected << 1.25, -std::sqrt(3.0) / 4.0, 0,  //
      -std::sqrt(3.0) / 4.0, 1.75, 0,          //
      0, 0, 2.5;
  EXPECT_NEAR((Body(d).inertia - expected).norm(), 0.0, 1e-14);
  const Eigen::Vector3d axis(std::sqrt(3.0) / 2.0, 0.5, 0.0);
  EXPECT_NEAR((Body(d).inertia * axis - axis).norm(), 0.0, 1e-14);
}

TEST_F(InertiaConvention, PayloadOnARotatedFixedJointIsLumpedAboutTheCompositeCg) {
  // Base: 1 kg at the origin, diag(0.01, 0.01, 0.01). Payload: a fixed joint at
  // (0, 0, 0.2) rolled 90° (rpy π/2 0 0); its 1 kg <inertial> sits at (0, 0.1, 0)
  // in the payload frame with diag(0.02, 0.03, 0.04).
  // In the base frame, Rx(90°) maps y to z: the payload's CG is
  // (0, 0, 0.2) + (0, 0, 0.1) = (0, 0, 0.3) and its tensor diag(0.02, 0.04, 0.03).
  // Composite CG (0, 0, 0.15); μ = 0.5, s = (0, 0, 0.3): μ (|s|² 1 − s sᵀ) =
  // diag(0.045, 0.045, 0). Total diag(0.075, 0.095, 0.04).
  // cos(π/2) = 6e-17 in doubles leaves off-diagonals ~1e-18: compared at 1e-15.
  // The hub at (0.1, 0, −0.2) is (0.1, 0, −0.35) from the CG.
  const AircraftDescription d = Parse(
      WithBody(Inertial("0 0 0", "0 0 0", "1", "0.01", "0", "0", "0.01", "0", "0.01"),
               Link("payload", "0 0 0.2", "1.5707963267948966 0 0",
                    Inertial("0 0.1 0", "0 0 0", "1", "0.02", "0", "0", "0.03", "0", "0.04"))));
  EXPECT_EQ(Body(d).mass, 2.0);
  EXPECT_NEAR((d.cg - Eigen::Vector3d(0, 0, 0.15)).norm(), 0.0, kTight);
  EXPECT_NEAR(
      (Body(d).inertia - Eigen::Matrix3d(Eigen::Vector3d(0.075, 0.095, 0.04).asDiagonal())).norm(),
      0.0, kTight);
  EXPECT_NEAR((Disk(d, 0).position - Eigen::Vector3d(0.1, 0, -0.35)).norm(), 0.0,
              kTight);
}

TEST_F(InertiaConvention, RotorLinkMassMovesTheCgAndHubsAreMeasuredFromIt) {
  // kBase's hub link given 0.5 kg (diag(0.001, 0.001, 0.002)) at the hub,
  // (0.1, 0, −0.2); base 2 kg at the origin.
  // CG = 0.5 (0.1, 0, −0.2) / 2.5 = (0.02, 0, −0.04); hub from CG (0.08, 0, −0.16).
  // μ = 2 · 0.5 / 2.5 = 0.4, s = (0.1, 0, −0.2), |s|² = 0.05:
  //   xx = 0.4 (0.05 − 0.01) = 0.016, yy = 0.02, zz = 0.4 (0.05 − 0.04) = 0.004,
  //   xz = −0.4 · (0.1 · −0.2) = +0.008 (a mass forward and above the CG has
  //   I_xz = Σ m x z < 0, hence a positive tensor element).
  // Own: xx 0.041, yy 0.051, zz 0.082. Total xx 0.057, yy 0.071, zz 0.086.
  const std::string xml =
      Replace(kBase, "  <link name=\"hub_link\"/>\n",
              "  <link name=\"hub_link\">\n" +
                  Inertial("0 0 0", "0 0 0", "0.5", "0.001", "0", "0", "0.001", "0", "0.002") +
                  "  </link>\n");
  const AircraftDescription d = Parse(xml);
  EXPECT_EQ(Body(d).mass, 2.5);
  EXPECT_NEAR((d.cg - Eigen::Vector3d(0.02, 0, -0.04)).norm(), 0.0, kTight);
  Eigen::Matrix3d expected;
  expected << 0.057, 0, 0.008,  //
      0, 0.071, 0,              //
      0.008, 0, 0.086;
  EXPECT_NEAR((Body(d).inertia - expected).norm(), 0.0, kTight);
  EXPECT_NEAR((Disk(d, 0).position - Eigen::Vector3d(0.08, 0, -0.16)).norm(), 0.0,
              kTight);
}

TEST_F(FluFiles, RotorLinkWithZeroRpyThrustsUpOnTheStand) {
  // kBase written in FLU: the hub at FLU (0.1, 0.05, 0.2) — forward, left and
  // above the CG — with rpy 0. Its thrust is +z_FLU = up = −z_FRD after the
  // conversion, and it is the same physical rotor: on the stand,
  //   F = (0, 0, −T),  r = (0.1, −0.05, −0.2) (FRD),
  //   M = r × F = (r_y F_z − r_z F_y, r_z F_x − r_x F_z, ·) = (0.05 T, 0.1 T, ·)
  // (left of the CG rolls right, forward of it pitches up), and the ccw drive
  // reaction is +Q about z_FRD (nose right, docs/conventions.md).
  std::string xml = Replace(kBase, "frame=\"FRD\"", "frame=\"FLU\"");
  xml = Replace(xml, "xyz=\"0.1 0 -0.2\"", "xyz=\"0.1 0.05 0.2\"");
  const AircraftDescription d = Parse(xml);
  const DiskRotorConfig& r = Disk(d, 0);
  EXPECT_EQ(r.orientation, Eigen::Matrix3d(Eigen::Matrix3d::Identity()));  // M I M, exact
  EXPECT_EQ(-r.orientation.col(2), Eigen::Vector3d(0, 0, -1));
  EXPECT_EQ(r.position, Eigen::Vector3d(0.1, -0.05, -0.2));  // sign flips only

  auto ac = BuildAircraft(d);
  TrimSpec spec;
  spec.tolerance = 1e-10;
  const TrimResult t = Trim(*ac, spec);
  ASSERT_TRUE(t.converged) << t.message;
  const double thrust = X(*ac, t.op, "r1.thrust");
  EXPECT_GT(thrust, 1.0);  // ≈ 5.7 N at 600 rad/s for this propeller: clearly lifting
  // The load states are balanced to ε · (load scale ~ thrust, ~1 N m) with
  // ε = 1e-10; a rigid rotor in hover has no in-plane hub force or moment by
  // symmetry of the azimuth grid. 1e-8 N (N m) leaves two orders of margin.
  EXPECT_NEAR(X(*ac, t.op, "r1.Fz"), -thrust, 1e-8);
  EXPECT_NEAR(X(*ac, t.op, "r1.Fx"), 0.0, 1e-8);
  EXPECT_NEAR(X(*ac, t.op, "r1.Fy"), 0.0, 1e-8);
  EXPECT_NEAR(X(*ac, t.op, "r1.Mx"), 0.05 * thrust, 1e-8);
  EXPECT_NEAR(X(*ac, t.op, "r1.My"), 0.1 * thrust, 1e-8);
  EXPECT_NEAR(X(*ac, t.op, "r1.Mz"), X(*ac, t.op, "r1.torque"), 1e-8);
}

TEST_F(FluFiles, FluAndFrdFilesOfTheSameAircraftGiveTheSameDescription) {
  // data/tilted_quad_flu.urdf is data/tilted_quad_frd.urdf written in FLU
  // (positions (x, −y, −z), rpy (r, −p, −y), ixy and ixz negated): tilted
  // rotors, a payload on a pitched mount with a yawed inertial, massive rotor
  // links. Both parse to the same FRD data. M R(r, p, y) M = R(r, −p, −y) holds
  // exactly in algebra; in doubles the two products differ by a few ulp, and
  // the CG/inertia sums by a few ulp of their terms: 1e-15 throughout.
  const AircraftDescription frd = ParseAircraftFile((kData / "tilted_quad_frd.urdf").string());
  const AircraftDescription flu = ParseAircraftFile((kData / "tilted_quad_flu.urdf").string());
  EXPECT_EQ(frd.frame, "FRD");
  EXPECT_EQ(flu.frame, "FLU");
  EXPECT_NEAR(Body(frd).mass, 1.5, kTight);  // 1.3 + 0.1 + 4 · 0.025
  EXPECT_NEAR(Body(flu).mass, Body(frd).mass, kTight);
  EXPECT_NEAR((flu.cg - frd.cg).norm(), 0.0, kTight);
  EXPECT_GT(frd.cg.x(), 0.005);  // the forward payload moves the CG forward (≈ 7 mm)
  EXPECT_NEAR((Body(flu).inertia - Body(frd).inertia).norm(), 0.0, kTight);
  EXPECT_LT(Body(frd).inertia(0, 2), 0.0);  // the base's ixz = −0.001 survives (FRD file)
  ASSERT_EQ(flu.All<RotorElement>().size(), 4u);
  for (size_t k = 0; k < 4; ++k) {
    const DiskRotorConfig& a = Disk(frd, k);
    const DiskRotorConfig& b = Disk(flu, k);
    SCOPED_TRACE(a.name);
    EXPECT_NEAR((b.position - a.position).norm(), 0.0, kTight);
    EXPECT_NEAR((b.orientation - a.orientation).norm(), 0.0, kTight);
    EXPECT_EQ(b.sense, a.sense);  // about the thrust axis: not a frame matter
    // Tilted by a few degrees from straight up: the thrust axis −z_L against
    // −z_FRD, cos(tilt) = (−z_L) · (−z_FRD) = (R_BL)_zz.
    const double tilt = std::acos(a.orientation(2, 2));
    EXPECT_GT(tilt, 0.03);
    EXPECT_LT(tilt, 0.07);  // roll 0.05 and pitch 0.03 rad: √(0.05² + 0.03²) ≈ 0.058
  }
}

TEST_F(FluFiles, FluAndFrdFilesTrimToTheSameRotorSpeeds) {
  // Same physical aircraft, so the same hover. The two problems are equal to
  // rounding (previous test); each trim converges to ε = 1e-10 on scaled rows
  // whose speed scale is Ω_nominal = 700 rad/s, i.e. Ω to ~1e-10 relative times
  // the conditioning of the hover (≈ 1–10 for this trim): compared at 1e-8
  // relative.
  TrimSpec spec;
  spec.tolerance = 1e-10;
  auto frd = LoadAircraft((kData / "tilted_quad_frd.urdf").string());
  auto flu = LoadAircraft((kData / "tilted_quad_flu.urdf").string());
  const TrimResult a = Trim(*frd, spec), b = Trim(*flu, spec);
  ASSERT_TRUE(a.converged) << a.message;
  ASSERT_TRUE(b.converged) << b.message;
  for (int k = 1; k <= 4; ++k) {
    const std::string n = "rotor" + std::to_string(k) + ".omega";
    const double wa = X(*frd, a.op, n), wb = X(*flu, b.op, n);
    EXPECT_NEAR(wb / wa - 1.0, 0.0, 1e-8) << n;
  }
  // Attitude too (the tilts and the payload make it non-zero): 1e-8 rad.
  for (const char* s : {"body.phi", "body.theta"})
    EXPECT_NEAR(X(*flu, b.op, s), X(*frd, a.op, s), 1e-8) << s;
  // Not a symmetric case: the CG is forward, so the front rotors (1, 3) turn
  // faster than the rear ones (2, 4) — by ≈ 60 rad/s in total here; the 1 rad/s
  // margin only makes this a sign check.
  EXPECT_GT(X(*frd, a.op, "rotor1.omega") + X(*frd, a.op, "rotor3.omega"),
            X(*frd, a.op, "rotor2.omega") + X(*frd, a.op, "rotor4.omega") + 1.0);
}

// ---------------------------------------------------------------------------
// 3. Units converted at load.
// ---------------------------------------------------------------------------

TEST_F(UnitsAtLoad, RotorParametersInNonSiUnits) {
  std::string xml = Replace(kBase, R"(value="0.127" unit="m")", R"(value="5" unit="in")");
  xml = Replace(xml, R"(value="0.02" unit="m")", R"(value="2" unit="cm")");
  xml = Replace(xml, R"(<colibri:param name="theta0" value="0.3" unit="rad"/>)",
                R"(<colibri:param name="theta0" value="17.188733853924695" unit="deg"/>
    <colibri:param name="twist" value="-11.459155902616465" unit="deg"/>
    <colibri:param name="rotor_inertia" value="1e-5" unit="slug*ft^2"/>
    <colibri:param name="precone" value="0.05" unit="rad"/>
    <colibri:param name="omega_min" value="600" unit="deg/s"/>)");
  xml = Replace(xml, R"(value="600" unit="rad/s")", R"(value="6000" unit="rpm")");
  const DiskRotorConfig r = Disk(Parse(xml), 0);
  EXPECT_NEAR(r.radius, 0.127, kTight);  // 5 in × 0.0254 m/in
  EXPECT_NEAR(r.chord, 0.02, kTight);    // 2 cm
  // 0.3 and −0.2 rad written in degrees to 17 digits (× 180/π).
  EXPECT_NEAR(r.theta0, 0.3, kTight);
  EXPECT_NEAR(r.twist, -0.2, kTight);
  // 1 slug ft² = 1.3558179483314004 kg m² (1 ft lbf s²).
  EXPECT_NEAR(r.rotor_inertia, 1.3558179483314004e-5, 1e-20);
  EXPECT_EQ(r.precone, 0.05);                              // rad: no conversion
  EXPECT_NEAR(r.omega_min, 600.0 * kDeg, kTight * 10);     // 10π/3 rad/s
  EXPECT_NEAR(r.speed.omega, 200.0 * kPi, kTight * 1000);  // 6000 rpm = 100 rev/s
}

TEST_F(UnitsAtLoad, FlapStiffnessInFootPoundsAndMixerEffectorsInRpm) {
  std::string xml =
      Replace(kMixed, R"(<colibri:rotor name="upper" link="upper_link" sense="ccw">)",
              R"(<colibri:rotor name="upper" link="upper_link" sense="ccw" flap="hinged">
    <colibri:param name="flap_inertia" value="0.01" unit="lb*ft^2"/>
    <colibri:param name="flap_stiffness" value="0.5" unit="ft*lbf/rad"/>
    <colibri:param name="rotor_inertia" value="0.001" unit="kg*m^2"/>)");
  // (rotor_inertia: the aircraft is built for its mixer, and a hinged rotor's
  // must hold its blades' 2 x 4.214e-4 kg m².)
  xml = Replace(
      xml, R"(name="upper.omega" unit="rad/s" bias="600" min="100" max="1000" gains="100 50")",
      R"(name="upper.omega" unit="rpm" bias="6000" min="1200" max="9000" gains="600 300")");
  const AircraftDescription d = Parse(xml);
  const DiskRotorConfig& r = Disk(d, 0);
  EXPECT_NEAR(r.flap_inertia, 0.01 * kLb * kFt * kFt, kTight);   // 4.214e-4 kg m²
  EXPECT_NEAR(r.flap_stiffness, 0.5 * kFt * kLb * kG0, kTight);  // 0.6779 N m/rad
  // Effector row in rpm: bias, limits and gains all × π/30 (rad/s per rpm), in
  // SI on the built mixer.
  const auto ac = BuildAircraft(d);
  const MixerConfig& mixer = OnlyBlock<Mixer>(*ac).config();
  EXPECT_NEAR(mixer.bias[0], 200.0 * kPi, kTight * 1000);             // 6000 rpm
  EXPECT_NEAR(mixer.effectors[0].lower, 40.0 * kPi, kTight * 200);    // 1200 rpm
  EXPECT_NEAR(mixer.effectors[0].upper, 300.0 * kPi, kTight * 1000);  // 9000 rpm
  EXPECT_NEAR(mixer.k(0, 0), 20.0 * kPi, kTight * 100);               // 600 rpm per unit
  EXPECT_NEAR(mixer.k(0, 1), 10.0 * kPi, kTight * 100);
  EXPECT_EQ(mixer.effectors[0].unit, "rad/s");  // stored in SI
  EXPECT_EQ(mixer.bias[1], 600.0);              // the other row, unitless = SI
}

TEST_F(UnitsAtLoad, WrongUnitForTheQuantityNamesTheAcceptedUnits) {
  const std::string xml = Replace(kBase, R"(value="0.127" unit="m")", R"(value="0.127" unit="kg")");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"radius\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:param name='radius'>", "unit 'kg'", "m, cm, mm, in, ft");
}

TEST_F(UnitsAtLoad, UnitOnADimensionlessParameterIsRefused) {
  const std::string xml = Replace(kBase, R"(<colibri:param name="blades" value="2"/>)",
                                  R"(<colibri:param name="blades" value="2"/>
    <colibri:param name="root_cutout" value="15" unit="cm"/>)");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"root_cutout\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:param name='root_cutout'>", "unit 'cm'", "accepted: -");
}

TEST_F(UnitsAtLoad, WrongUnitOnAMixerEffector) {
  const std::string xml =
      Replace(kMixed, R"(name="lower.omega" unit="rad/s")", R"(name="lower.omega" unit="deg")");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"lower.omega\"");
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(),
                            "<colibri:effector name='lower.omega'>", "unit 'deg'",
                            "rad/s, rpm, deg/s, Hz");
}

TEST_F(UnitsAtLoad, SquaredSpeedEffectorTakesRadiansSquaredPerSecondSquared) {
  std::string xml = Replace(kMixed, R"(<colibri:rotor name="lower" link="lower_link" sense="cw">
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.127"/>
    <colibri:param name="chord" value="0.02"/>
    <colibri:param name="theta0" value="0.3"/>
    <colibri:speed mode="control">)",
                            R"(<colibri:rotor name="lower" link="lower_link" sense="cw">
    <colibri:param name="blades" value="2"/>
    <colibri:param name="radius" value="0.127"/>
    <colibri:param name="chord" value="0.02"/>
    <colibri:param name="theta0" value="0.3"/>
    <colibri:speed mode="control" squared="true">)");
  xml = Replace(xml, R"(name="lower.omega" unit="rad/s")",
                R"(name="lower.omega_squared" unit="rpm")");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"lower.omega_squared\"");
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(),
                            "<colibri:effector name='lower.omega_squared'>", "rad^2/s^2");
}

// ---------------------------------------------------------------------------
// 4. Validation: every error names file, line, element and what is accepted.
// ---------------------------------------------------------------------------

TEST_F(Validation, MissingFile) {
  const std::string path = (dir_ / "nowhere.urdf").string();
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, path.c_str(), "cannot open");
}

TEST_F(Validation, MalformedXml) {
  // An attribute value without quotes on the hub link's line.
  const std::string xml = Replace(kBase, R"(<link name="hub_link"/>)", R"(<link name=hub_link/>)");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<link name=hub_link/>");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "malformed XML",
                            "link");
}

TEST_F(Validation, FileWithoutAnyElement) {
  const std::string xml = "<?xml version=\"1.0\"?>\n<!-- nothing here -->\n";
  const std::string path = Write("a.urdf", xml);
  const std::string at = path + ":1:";  // no element to point at: the file's first line
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "malformed XML",
                            "no element");
}

TEST_F(Validation, RootIsNotRobot) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<!-- an SDF file -->\n<sdf version=\"1.6\">\n</sdf>\n";
  const std::string path = Write("a.sdf", xml);
  const std::string at = At(path, xml, "<sdf");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<sdf>",
                            "must be <robot>", "accepted root: robot");
}

TEST_F(Validation, MissingAircraftElement) {
  const std::string xml = Replace(kBase, R"(  <colibri:aircraft frame="FRD">
    <colibri:test_stand/>
  </colibri:aircraft>
)",
                                  "");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<robot");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<robot name='stand'>", "missing required element <colibri:aircraft",
                            "FRD, FLU");
}

TEST_F(Validation, SecondAircraftElement) {
  const std::string xml =
      Replace(kBase, "  <colibri:rotor name=\"r1\"",
              "  <colibri:aircraft frame=\"FLU\"/>\n  <colibri:rotor name=\"r1\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:aircraft frame=\"FLU\"/>");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:aircraft>",
                            "only one <colibri:aircraft>");
}

TEST_F(Validation, BadFrame) {
  const std::string xml = Replace(kBase, "frame=\"FRD\"", "frame=\"NED\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:aircraft");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:aircraft>",
                            "'NED'", "FRD", "FLU");
}

TEST_F(Validation, MissingFrame) {
  const std::string xml = Replace(kBase, " frame=\"FRD\"", "");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:aircraft");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:aircraft>",
                            "missing required attribute 'frame'", "accepted: FRD, FLU");
}

TEST_F(Validation, UnknownColibriElementUnderRobot) {
  const std::string xml = Replace(kBase, "</robot>", "  <colibri:engine name=\"e1\"/>\n</robot>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:engine");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:engine name='e1'>", "unknown colibri element",
                            "(accepted under <robot>: colibri:aircraft, colibri:coaxial, colibri:rotor, "
                            "colibri:mixer, colibri:sas, colibri:propulsion)");
}

TEST_F(Validation, UnknownChildElement) {
  const std::string xml =
      Replace(kBase, "    <colibri:speed mode=\"constant\">",
              "    <colibri:blade count=\"2\"/>\n    <colibri:speed mode=\"constant\">");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:blade");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:blade>",
                            "inside <colibri:rotor>",
                            "accepted: colibri:param, colibri:speed, colibri:controls");
}

TEST_F(Validation, UnknownChildElementOfTheAircraft) {
  const std::string xml = Replace(kBase, "<colibri:test_stand/>", "<colibri:engine/>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:engine/>");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:engine>",
                            "colibri:environment, colibri:fuselage, colibri:test_stand, "
                            "colibri:flight_condition");
}

TEST_F(Validation, SecondEnvironmentElement) {
  const std::string xml =
      Replace(kBase, "<colibri:test_stand/>",
              "<colibri:environment/>\n    <colibri:environment>"
              "<colibri:param name=\"gravity\" value=\"9.8\"/></colibri:environment>");
  const std::string path = Write("a.urdf", xml);
  const std::string at =
      At(path, xml, "<colibri:environment><colibri:param");  // the second is at fault
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:environment>", "only one <colibri:environment>");
}

TEST_F(Validation, UnknownAttribute) {
  const std::string xml = Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" direction=\"up\">");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "unknown attribute 'direction'",
                            // the rotor's model (disk, the default) decides the rest: the
                            // blade model's airfoil and tip_loss are not accepted here
                            "(accepted: name, link, sense, model, inflow, file, flap, small_angle)");
}

TEST_F(Validation, UnknownAttributeOnAnElementThatTakesNone) {
  const std::string xml =
      Replace(kBase, "<colibri:test_stand/>", "<colibri:test_stand height=\"1\"/>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:test_stand");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:test_stand>", "unknown attribute 'height'", "accepted: none");
}

TEST_F(Validation, RotorWithoutName) {
  const std::string xml = Replace(kBase, "<colibri:rotor name=\"r1\" ", "<colibri:rotor ");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:rotor>",
                            "missing required attribute 'name'");
}

TEST_F(Validation, RotorWithoutLink) {
  const std::string xml = Replace(kBase, " link=\"hub_link\" sense", " sense");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "missing required attribute 'link'",
                            "base_link, hub_link");
}

TEST_F(Validation, RotorWithoutSense) {
  const std::string xml = Replace(kBase, " sense=\"ccw\"", "");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "missing required attribute 'sense'",
                            "accepted: ccw, cw");
}

TEST_F(Validation, BadSense) {
  const std::string xml = Replace(kBase, "sense=\"ccw\"", "sense=\"clockwise\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "'clockwise'", "'ccw' or 'cw'");
}

TEST_F(Validation, BadModelFlapAndSmallAngle) {
  struct Case {
    const char* attr;
    const char* accepted;
  } cases[] = {{"model=\"blade_element\"", "accepted: disk"},
               {"flap=\"flexible\"", "'rigid' or 'hinged'"},
               {"small_angle=\"yes\"", "true or false"}};
  for (const Case& k : cases) {
    SCOPED_TRACE(k.attr);
    const std::string xml =
        Replace(kBase, "sense=\"ccw\">", std::string("sense=\"ccw\" ") + k.attr + ">");
    const std::string path = Write("a.urdf", xml);
    const std::string at = At(path, xml, "<colibri:rotor");
    COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                              "<colibri:rotor name='r1'>", k.accepted);
  }
}

TEST_F(Validation, UnknownParameter) {
  const std::string xml = Replace(kBase, "name=\"radius\"", "name=\"radii\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"radii\"");
  COLIBRI_EXPECT_THROW_WITH(
      ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:param name='radii'>",
      "unknown parameter 'radii'", "<colibri:rotor name='r1'>",
      // the parameters every rotor model shares, then the disk model's own
      "(accepted: blades, radius, root_cutout, rotor_inertia, theta0, theta1c, theta1s, omega_min, "
      "radial_points, chord, twist, lift_slope, drag0, drag2, flap_inertia, flap_stiffness, "
      "precone, azimuth_points)");
}

TEST_F(Validation, UnknownEnvironmentParameter) {
  const std::string xml =
      Replace(kBase, "<colibri:test_stand/>",
              "<colibri:environment>\n      <colibri:param name=\"temperature\" "
              "value=\"300\"/>\n    </colibri:environment>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"temperature\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:param name='temperature'>",
                            "accepted: gravity, altitude, delta_isa, density, wind_north, "
                            "wind_east, wind_down");
}

TEST_F(Validation, MissingRequiredParameter) {
  const std::string xml =
      Replace(kBase, "    <colibri:param name=\"radius\" value=\"0.127\" unit=\"m\"/>\n", "");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "missing required parameter 'radius' [m]",
                            "<colibri:param name=\"radius\"");
}

TEST_F(Validation, MissingSpeedOmega) {
  const std::string xml =
      Replace(kBase, "      <colibri:param name=\"omega\" value=\"600\" unit=\"rad/s\"/>\n", "");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:speed");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:speed>",
                            "missing required parameter 'omega' [rad/s]");
}

TEST_F(Validation, MissingSpeedElement) {
  const std::string xml = Replace(kBase, R"(    <colibri:speed mode="constant">
      <colibri:param name="omega" value="600" unit="rad/s"/>
    </colibri:speed>
)",
                                  "");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "missing required element <colibri:speed",
                            "constant|control");
}

TEST_F(Validation, NonNumericValue) {
  const std::string xml = Replace(kBase, "value=\"0.127\"", "value=\"0.127m\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "value=\"0.127m\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:param name='radius'>", "'0.127m' is not a finite number");
}

TEST_F(Validation, NonWholeNumberOfBlades) {
  const std::string xml =
      Replace(kBase, "name=\"blades\" value=\"2\"", "name=\"blades\" value=\"2.5\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"blades\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:param name='blades'>", "whole number");
}

TEST_F(Validation, NegativeMass) {
  const std::string xml = Replace(kBase, "<mass value=\"2.0\"/>", "<mass value=\"-2.0\"/>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<inertial>");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<inertial>",
                            "link 'base_link'", "mass must be > 0 kg");
}

TEST_F(Validation, InertiaNotPositiveDefinite) {
  const std::string xml = Replace(kBase, "iyy=\"0.05\"", "iyy=\"-0.05\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<inertial>");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<inertial>",
                            "link 'base_link'", "not positive definite",
                            "ixy, ixz, iyz are tensor elements");
}

TEST_F(Validation, InertiaOffDiagonalWithTheWrongSignConvention) {
  // |ixz| larger than √(ixx izz) = √(0.04 · 0.08) ≈ 0.057: no sign makes it physical.
  const std::string xml = Replace(kBase, "ixz=\"0\"", "ixz=\"0.06\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<inertial>");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<inertial>",
                            "not positive definite");
}

TEST_F(Validation, TriangleInequality) {
  // 0.04 + 0.05 < 0.10: no body has these principal moments.
  const std::string xml = Replace(kBase, "izz=\"0.08\"", "izz=\"0.10\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<inertial>");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<inertial>",
                            "link 'base_link'", "triangle inequality");
}

TEST_F(Validation, NoInertialAnywhere) {
  const std::string xml = WithBody("");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<robot");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<robot>",
                            "no link has an <inertial>");
}

TEST_F(Validation, ZeroRadius) {
  const std::string xml = Replace(kBase, "value=\"0.127\"", "value=\"0\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"radius\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:param name='radius'>", "must be > 0 m");
}

TEST_F(Validation, ChordNotSmallerThanRadius) {
  const std::string xml =
      Replace(kBase, "name=\"chord\" value=\"0.02\"", "name=\"chord\" value=\"0.127\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"chord\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:param name='chord'>", "smaller than the radius");
}

TEST_F(Validation, RootCutoutNotBelowOne) {
  const std::string xml = Replace(kBase, "<colibri:param name=\"blades\" value=\"2\"/>",
                                  "<colibri:param name=\"blades\" value=\"2\"/>\n    "
                                  "<colibri:param name=\"root_cutout\" value=\"1.0\"/>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"root_cutout\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:param name='root_cutout'>", "in [0, 1)");
}

TEST_F(Validation, HingedRotorWithoutFlapInertia) {
  const std::string xml = Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" flap=\"hinged\">");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "'flap_inertia'", "hinged rotor");
}

TEST_F(Validation, UnknownLinkForARotor) {
  const std::string xml = Replace(kBase, "link=\"hub_link\" sense", "link=\"hub\" sense");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "link 'hub' is not a link",
                            "links: base_link, hub_link");
}

TEST_F(Validation, NonFixedJoint) {
  const std::string xml = Replace(kBase, "type=\"fixed\"", "type=\"continuous\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<joint");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<joint name='hub_mount'>", "not fixed", "accepted: type=\"fixed\"");
}

TEST_F(Validation, InvalidUrdfStructure) {
  // A joint to a link that does not exist: urdfdom refuses the model, and its
  // reason is quoted.
  const std::string xml =
      Replace(kBase, "<child link=\"hub_link\"/>", "<child link=\"no_such_link\"/>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<robot");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<robot>",
                            "not a valid URDF", "urdfdom says", "no_such_link");
}

TEST_F(Validation, BaseLinkThatIsNotALink) {
  const std::string xml = Replace(kBase, "frame=\"FRD\"", "frame=\"FRD\" base_link=\"fuselage\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:aircraft");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:aircraft>",
                            "base_link 'fuselage'", "base_link, hub_link");
}

TEST_F(Validation, BaseLinkThatIsNotTheRoot) {
  const std::string xml = Replace(kBase, "frame=\"FRD\"", "frame=\"FRD\" base_link=\"hub_link\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:aircraft");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:aircraft>",
                            "must be the root", "accepted: base_link");
}

TEST_F(Validation, UnknownSpeedMode) {
  const std::string xml = Replace(kBase, "mode=\"constant\"", "mode=\"variable\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:speed");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:speed>",
                            "'variable'", "accepted: constant, control");
}

TEST_F(Validation, SpeedModeStateNeedsAPropulsionElement) {
  // Speed mode 'state' names the propulsion block that owns the speed.
  std::string xml = Replace(kBase, "mode=\"constant\"", "mode=\"state\"");
  std::string path = Write("a.urdf", xml);
  std::string at = At(path, xml, "<colibri:speed");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:speed>",
                            "missing required attribute 'propulsion'");
  // ... and that block must exist.
  xml = Replace(kBase, "mode=\"constant\"", "mode=\"state\" propulsion=\"m1\"");
  path = Write("b.urdf", xml);
  at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "no <colibri:propulsion name=\"m1\">");
  // An unknown mode lists the three accepted ones.
  xml = Replace(kBase, "mode=\"constant\"", "mode=\"electric\"");
  path = Write("c.urdf", xml);
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, "accepted: constant, control, state");
}

TEST_F(Validation, ConstantSpeedWithAnEffector) {
  const std::string xml =
      Replace(kBase, "mode=\"constant\"", "mode=\"constant\" effector=\"r1.omega\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:speed");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:speed>",
                            "constant-speed rotor takes no effector");
}

// The speed loop's time constant (rotor_common.hpp) belongs to mode control
// and must be positive: a zero would drop the rotor's angular momentum
// exchange with the airframe that the loop exists for.
TEST_F(Validation, SpeedTimeConstantOnlyInControlModeAndPositive) {
  const std::string omega = "<colibri:param name=\"omega\" value=\"600\" unit=\"rad/s\"/>";
  const std::string tau = "<colibri:param name=\"time_constant\" value=\"0.03\" unit=\"s\"/>";
  {
    const std::string xml = Replace(kBase, omega, omega + tau);
    const std::string path = Write("a.urdf", xml);
    const std::string at = At(path, xml, "name=\"time_constant\"");
    COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                              "'time_constant'", "speed mode 'control' only");
  }
  {
    const std::string from = "<colibri:param name=\"omega\" value=\"600\"/>\n    </colibri:speed>\n  </colibri:rotor>\n  <colibri:rotor name=\"lower\"";
    const std::string xml = Replace(kMixed, from,
        "<colibri:param name=\"omega\" value=\"600\"/><colibri:param name=\"time_constant\" value=\"0\" unit=\"ms\"/>\n    </colibri:speed>\n  </colibri:rotor>\n  <colibri:rotor name=\"lower\"");
    const std::string path = Write("b.urdf", xml);
    const std::string at = At(path, xml, "name=\"time_constant\"");
    COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                              "'time_constant' must be > 0 s");
  }
}

TEST_F(Validation, BadBooleanAttribute) {
  const std::string xml = Replace(
      kMixed,
      "<colibri:speed mode=\"control\">\n      <colibri:param name=\"omega\" value=\"600\"/>\n    "
      "</colibri:speed>\n  </colibri:rotor>\n  <colibri:rotor name=\"lower\"",
      "<colibri:speed mode=\"control\" squared=\"yes\">\n      <colibri:param name=\"omega\" "
      "value=\"600\"/>\n    </colibri:speed>\n  </colibri:rotor>\n  <colibri:rotor name=\"lower\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "squared=\"yes\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:speed>",
                            "'squared' must be true or false", "'yes'");
}

TEST_F(Validation, MixerRowWithTheWrongNumberOfGains) {
  const std::string xml = Replace(kMixed, "gains=\"100 -50\"", "gains=\"100\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"lower.omega\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:effector name='lower.omega'>", "has 1 gains",
                            "2 inputs (col, ped)", "K must be 2 x 2");
}

TEST_F(Validation, MixerRowWithANonNumericGain) {
  const std::string xml = Replace(kMixed, "gains=\"100 -50\"", "gains=\"100 -5O\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"lower.omega\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:effector name='lower.omega'>",
                            "'-5O' is not a finite number");
}

TEST_F(Validation, MixerRowWithoutBias) {
  const std::string xml = Replace(kMixed, "name=\"lower.omega\" unit=\"rad/s\" bias=\"600\"",
                                  "name=\"lower.omega\" unit=\"rad/s\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"lower.omega\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:effector name='lower.omega'>",
                            "missing required attribute 'bias'");
}

TEST_F(Validation, EffectorLimitsInTheWrongOrder) {
  const std::string xml =
      Replace(kMixed, "name=\"lower.omega\" unit=\"rad/s\" bias=\"600\" min=\"100\" max=\"1000\"",
              "name=\"lower.omega\" unit=\"rad/s\" bias=\"600\" min=\"1000\" max=\"100\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"lower.omega\"");
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(),
                            "<colibri:effector name='lower.omega'>",
                            "min must be smaller than max");
}

TEST_F(Validation, EffectorThatDrivesNoBlock) {
  const std::string xml = Replace(kMixed, "name=\"lower.omega\"", "name=\"lower.speed\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"lower.speed\"");
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(),
                            "<colibri:effector name='lower.speed'>", "drives no block",
                            "effectors the blocks read: lower.omega, upper.omega");
}

TEST_F(Validation, EffectorRowTwice) {
  const std::string xml = Replace(kMixed, "name=\"lower.omega\"", "name=\"upper.omega\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "gains=\"100 -50\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:effector name='upper.omega'>", "appears twice");
}

TEST_F(Validation, RotorEffectorThatNoMixerRowDrives) {
  const std::string xml = Replace(kMixed,
                                  "    <colibri:effector name=\"lower.omega\" unit=\"rad/s\" "
                                  "bias=\"600\" min=\"100\" max=\"1000\" gains=\"100 -50\"/>\n",
                                  "");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:mixer");
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(),
                            "<colibri:mixer name='mixer'>",
                            "no <colibri:effector> drives 'lower.omega'");
}

TEST_F(Validation, NoMixerAlthoughRotorsReadEffectors) {
  std::string xml = kMixed.substr(0, kMixed.find("  <colibri:mixer")) + "</robot>\n";
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor name=\"upper\"");
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='upper'>", "reads the effector 'upper.omega'",
                            "no <colibri:mixer>", "constant");
}

TEST_F(Validation, MixerWithoutEffectorRows) {
  const std::string xml = Replace(
      kMixed,
      R"(    <colibri:effector name="upper.omega" unit="rad/s" bias="600" min="100" max="1000" gains="100 50"/>
    <colibri:effector name="lower.omega" unit="rad/s" bias="600" min="100" max="1000" gains="100 -50"/>
)",
      "");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:mixer");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:mixer name='mixer'>", "at least one <colibri:effector>");
}

TEST_F(Validation, SecondMixer) {
  const std::string xml = Replace(kMixed, "  <colibri:sas",
                                  "  <colibri:mixer name=\"m2\" inputs=\"x\"/>\n  <colibri:sas");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"m2\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:mixer name='m2'>", "only one <colibri:mixer>");
}

TEST_F(Validation, DuplicateRotorNames) {
  const std::string xml = Replace(kMixed, "name=\"lower\" link", "name=\"upper\" link");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"upper\" link=\"lower_link\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='upper'>", "the name 'upper' is used twice");
}

TEST_F(Validation, RotorNamedLikeTheBody) {
  const std::string xml = Replace(kBase, "name=\"r1\"", "name=\"body\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='body'>", "'body' is used twice");
}

TEST_F(Validation, DuplicatePilotInput) {
  const std::string xml = Replace(kMixed, "inputs=\"col ped\"", "inputs=\"col col\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:mixer");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:mixer name='mixer'>", "pilot input 'col' is named twice");
}

TEST_F(Validation, SasGainsWithTheWrongCount) {
  const std::string xml = Replace(kMixed, "values=\"2 0\"", "values=\"2\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "input=\"ped\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:gains>",
                            "has 1 gains", "feeds back 2 states (body.r, body.w)");
}

TEST_F(Validation, SasInputThatIsNotAMixerInput) {
  const std::string xml = Replace(kMixed, "input=\"ped\"", "input=\"yaw\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "input=\"yaw\"");
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(), "<colibri:gains>",
                            "input 'yaw' is not a mixer input (col, ped)");
}

TEST_F(Validation, SasWithoutMixer) {
  const std::string xml =
      Replace(kBase, "</robot>", "  <colibri:sas feedback=\"body.p\"/>\n</robot>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:sas");
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(), "<colibri:sas>",
                            "needs a <colibri:mixer>");
}

TEST_F(Validation, SecondSas) {
  const std::string xml =
      Replace(kMixed, "</robot>", "  <colibri:sas name=\"sas2\" feedback=\"body.p\"/>\n</robot>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "name=\"sas2\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:sas name='sas2'>", "only one <colibri:sas>");
}

TEST_F(Validation, BadSasEngaged) {
  const std::string xml =
      Replace(kMixed, "feedback=\"body.r body.w\"", "feedback=\"body.r body.w\" engaged=\"on\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:sas");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:sas name='sas'>", "'engaged' must be true or false");
}

TEST_F(Validation, UnreadableComponentFile) {
  const std::string xml =
      Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" file=\"comp/missing.xml\">");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "cannot read component file",
                            "comp/missing.xml");
}

TEST_F(Validation, ComponentFileWithTheWrongRoot) {
  Write("comp/blade.xml", "<?xml version=\"1.0\"?>\n<colibri:propeller/>\n");
  const std::string xml =
      Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" file=\"comp/blade.xml\">");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "comp/blade.xml",
                            "must hold one <colibri:rotor>");
}

TEST_F(Validation, ErrorInsideAComponentFileNamesTheComponentFile) {
  const std::string comp = Replace(kComponent, "name=\"drag0\"", "name=\"drag_0\"");
  const std::string comp_path = Write("comp/blade.xml", comp);
  const std::string xml =
      Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" file=\"comp/blade.xml\">");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(comp_path, comp, "name=\"drag_0\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "<colibri:param name='drag_0'>", "unknown parameter 'drag_0'",
                            "accepted: blades, radius");
}

TEST_F(Validation, ComponentRootTakesOnlyTheSharedAttributes) {
  // A component describes a rotor type, so it has no name, link or file.
  const std::string comp =
      Replace(kComponent, "<colibri:rotor model", "<colibri:rotor link=\"hub_link\" model");
  const std::string comp_path = Write("comp/blade.xml", comp);
  const std::string xml =
      Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" file=\"comp/blade.xml\">");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(comp_path, comp, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(), "<colibri:rotor>",
                            "unknown attribute 'link'",
                            "(accepted: sense, model, inflow, flap, small_angle)");
}

// Errors found by the blocks when the description is built carry the location
// of the element that declared the block.

TEST_F(BuildErrors, RotorConfigurationRefusedByTheBlock) {
  const std::string xml = Replace(kBase, "<colibri:param name=\"blades\" value=\"2\"/>",
                                  "<colibri:param name=\"blades\" value=\"2\"/>\n    "
                                  "<colibri:param name=\"radial_points\" value=\"0\"/>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:rotor");
  EXPECT_NO_THROW(ParseAircraftFile(path));  // the range is the block's to check
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(),
                            "<colibri:rotor name='r1'>", "radial_points must be in [1, 64]");
}

TEST_F(BuildErrors, HingedRotorOnATestStandReadsNoBodyAccelerations) {
  // A hinged rotor's flap equation reads the body's angular accelerations; a
  // clamped body (all rows algebraic) has none, and needs none: it does not
  // move. The builder tells such rotors not to read them, so the stand builds
  // and trims (this used to be an error at build).
  const std::string xml = Replace(kBase, "sense=\"ccw\">", R"(sense="ccw" flap="hinged">
    <colibri:param name="flap_inertia" value="6e-6" unit="kg*m^2"/>
    <colibri:param name="rotor_inertia" value="2e-5" unit="kg*m^2"/>)");
  const std::string path = Write("a.urdf", xml);
  const colibri::AircraftDescription d = ParseAircraftFile(path);
  ASSERT_TRUE(Body(d).clamped);
  auto ac = colibri::BuildAircraft(d);
  const colibri::Block* rotor = ac->FindBlock("r1");
  ASSERT_NE(rotor, nullptr);
  for (const auto& ref : rotor->refs()) EXPECT_NE(ref.kind, colibri::RefKind::kDerivative) << ref.name;
  EXPECT_TRUE(colibri::Trim(*ac, colibri::TrimSpec{}).converged);
}

TEST_F(BuildErrors, SasFeedbackOfAStateThatDoesNotExist) {
  const std::string xml =
      Replace(kMixed, "feedback=\"body.r body.w\"", "feedback=\"body.r body.yaw\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:sas");
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(), "<colibri:sas name='sas'>",
                            "body.yaw", "known names");
}

TEST_F(BuildErrors, MixerNamedLikeARotor) {
  const std::string xml =
      Replace(kMixed, "<colibri:mixer name=\"mixer\"", "<colibri:mixer name=\"upper\"");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:mixer");
  COLIBRI_EXPECT_THROW_WITH(LoadAircraft(path), ConfigError, at.c_str(),
                            "<colibri:mixer name='upper'>", "two blocks are named 'upper'");
}

// ---------------------------------------------------------------------------
// 4b. Sectioned blades: <colibri:section> children of a model="blades" rotor.
// ---------------------------------------------------------------------------

// kBase as a sectioned individual-blade rotor (the chord parameter replaced by
// a root cutout at 0.1 R and three sections; `extra` goes after the last one).
std::string Sectioned(const std::string& extra = "") {
  std::string xml = Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" model=\"blades\">");
  return Replace(xml, "    <colibri:param name=\"chord\" value=\"0.02\" unit=\"m\"/>\n",
                 "    <colibri:param name=\"root_cutout\" value=\"0.1\"/>\n"
                 "    <colibri:section r=\"0.1\" chord=\"3\" unit=\"cm\" twist=\"10\" "
                 "twist_unit=\"deg\" thickness=\"0.2\"/>\n"
                 "    <colibri:section r=\"0.5\" chord=\"0.025\" twist=\"0.1\"/>\n"
                 "    <colibri:section r=\"1\" chord=\"15\" unit=\"mm\" thickness=\"0.1\"/>\n" +
                     extra);
}

TEST_F(GoodFiles, SectionedBladeInSiAndInTheBlock) {
  const std::string xml = Sectioned();
  const AircraftDescription d = Parse(xml);
  ASSERT_EQ(d.All<RotorElement>().size(), 1u);
  const std::vector<BladeSection>& s = Blades(d, 0).sections;
  ASSERT_EQ(s.size(), 3u);
  // The literals above: 3 cm, 10°, t/c 0.2; SI chord and radian twist; the
  // defaults twist 0 and thickness 0.12 (docs/aircraft-format.md).
  EXPECT_EQ(s[0].r, 0.1);
  EXPECT_NEAR(s[0].chord, 0.03, kTight);
  EXPECT_NEAR(s[0].twist, 10.0 * kDeg, kTight);
  EXPECT_EQ(s[0].thickness, 0.2);
  EXPECT_EQ(s[1].chord, 0.025);
  EXPECT_EQ(s[1].twist, 0.1);
  EXPECT_EQ(s[1].thickness, 0.12);
  EXPECT_NEAR(s[2].chord, 0.015, kTight);
  EXPECT_EQ(s[2].twist, 0.0);
  EXPECT_EQ(s[2].thickness, 0.1);
  // The block gets them unchanged; its solidity is the sectioned blade's
  // (BladeElementRotor::solidity): σ = Nb · 3∫₀¹ c r² dr /(πR) with the first
  // segment extended to r = 0: c = 0.03125 − 0.0125 r on [0, ½], then
  // 0.035 − 0.02 r on [½, 1]; 3∫ (a + b r) r² dr = [a r³ + ¾ b r⁴]. Rounding: 1e-14.
  const std::unique_ptr<Aircraft> ac = BuildAircraft(d);
  const auto* rotor = dynamic_cast<const BladeElementRotor*>(ac->FindBlock("r1"));
  ASSERT_NE(rotor, nullptr);
  ASSERT_EQ(rotor->config().sections.size(), 3u);
  EXPECT_EQ(rotor->config().sections[2].chord, s[2].chord);
  const double in = 0.03125 * 0.125 - 0.0125 * 0.75 * 0.0625;
  const double out = 0.035 * (1.0 - 0.125) - 0.02 * 0.75 * (1.0 - 0.0625);
  EXPECT_NEAR(rotor->solidity(), 2.0 * (in + out) / (kPi * 0.127), 1e-14);
}

TEST_F(ComponentFiles, SectionsComeFromTheComponentUnlessTheInstanceHasThem) {
  // A component with two sections; an instance without any uses them, one
  // with its own replaces them all.
  Write("comp/blade.xml", R"(<?xml version="1.0"?>
<colibri:rotor model="blades">
  <colibri:param name="blades" value="2"/>
  <colibri:param name="radius" value="0.2" unit="m"/>
  <colibri:section r="0" chord="0.03"/>
  <colibri:section r="1" chord="0.02"/>
</colibri:rotor>
)");
  const std::string base = Replace(
      Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" file=\"comp/blade.xml\">"),
      "    <colibri:param name=\"chord\" value=\"0.02\" unit=\"m\"/>\n", "");
  const AircraftDescription a = Parse(base);
  ASSERT_EQ(Blades(a, 0).sections.size(), 2u);
  EXPECT_EQ(Blades(a, 0).sections[1].chord, 0.02);
  const AircraftDescription b = Parse(Replace(
      base, "    <colibri:speed", "    <colibri:section r=\"0\" chord=\"0.05\"/>\n"
                                  "    <colibri:section r=\"0.5\" chord=\"0.04\"/>\n"
                                  "    <colibri:section r=\"1\" chord=\"0.01\"/>\n"
                                  "    <colibri:speed"));
  ASSERT_EQ(Blades(b, 0).sections.size(), 3u);
  EXPECT_EQ(Blades(b, 0).sections[0].chord, 0.05);
  // The component's chord law may not be mixed with the instance's chord.
  const std::string mixed = Replace(base, "    <colibri:speed",
                                    "    <colibri:param name=\"tip_chord\" value=\"0.01\"/>\n"
                                    "    <colibri:speed");
  const std::string path = Write("m.urdf", mixed);
  const std::string at = At(path, mixed, "name=\"tip_chord\"");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "parameter 'tip_chord' does not apply to a sectioned blade");
}

TEST_F(Validation, SectionErrorsAreLocated) {
  struct Case {
    std::string xml, marker;  // the line the message must name
    std::vector<std::string> words;
  };
  const std::string s0 = "<colibri:section r=\"0.1\"";
  const std::string s1 = "<colibri:section r=\"0.5\"";
  const std::string s2 = "<colibri:section r=\"1\"";
  const std::vector<Case> cases = {
      // A section on a disk rotor.
      {Replace(Sectioned("    <colibri:param name=\"chord\" value=\"0.02\"/>\n"),
               " model=\"blades\"", ""),
       s0, {"unknown element <colibri:section> inside <colibri:rotor>",
            "(accepted: colibri:param, colibri:speed, colibri:controls)"}},
      // Linear-blade parameters with sections.
      {Sectioned("    <colibri:param name=\"chord\" value=\"0.02\"/>\n"),
       "name=\"chord\" value=\"0.02\"/>", {"parameter 'chord' does not apply to a sectioned blade"}},
      {Sectioned("    <colibri:param name=\"thickness\" value=\"0.2\"/>\n"),
       "name=\"thickness\"", {"parameter 'thickness' does not apply"}},
      // Neither sections nor a chord.
      {Replace(Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" model=\"blades\">"),
               "    <colibri:param name=\"chord\" value=\"0.02\" unit=\"m\"/>\n", ""),
       "<colibri:rotor", {"missing required parameter 'chord' [m]", "<colibri:section> elements"}},
      // One section only.
      {Replace(Replace(Sectioned(), "    " + s1 + " chord=\"0.025\" twist=\"0.1\"/>\n", ""),
               "    " + s2 + " chord=\"15\" unit=\"mm\" thickness=\"0.1\"/>\n", ""),
       "<colibri:rotor", {"at least two <colibri:section> elements (found 1)"}},
      // Order, range, units, attributes.
      {Replace(Sectioned(), s1, "<colibri:section r=\"0.05\""), "r=\"0.05\"",
       {"r must increase from section to section", "r = 0.100000"}},
      {Replace(Sectioned(), s2, "<colibri:section r=\"1.2\""), "r=\"1.2\"", {"r must be in [0, 1]"}},
      {Replace(Sectioned(), s2 + " chord=\"15\" unit=\"mm\"", "<colibri:section r=\"0.9\" chord=\"15\" unit=\"mm\""),
       "r=\"0.9\"", {"the last section must be at the tip"}},
      {Sectioned("    <colibri:param name=\"root_cutout\" value=\"0.05\"/>\n"),
       s0, {"the first section must lie at or inboard of the root cutout"}},
      {Replace(Sectioned(), "unit=\"cm\"", "unit=\"kg\""), s0,
       {"chord: unit 'kg' is not a length unit", "accepted: m, cm, mm, in, ft"}},
      {Replace(Sectioned(), "twist_unit=\"deg\"", "twist_unit=\"m\""), s0,
       {"twist: unit 'm' is not an angle unit"}},
      {Replace(Sectioned(), "chord=\"0.025\"", "chord=\"0.2\""), s1,
       {"chord must be > 0 m and smaller than the radius"}},
      {Replace(Sectioned(), "thickness=\"0.2\"", "thickness=\"1.5\""), s0,
       {"thickness must be in (0, 1)"}},
      {Replace(Sectioned(), "chord=\"0.025\"", "chord=\"wide\""), s1,
       {"attribute 'chord' 'wide' is not a finite number"}},
      {Replace(Sectioned(), s1, s1 + " sweep=\"0\""), s1,
       {"unknown attribute 'sweep'", "accepted: r, chord, unit, twist, twist_unit, thickness"}},
      {Replace(Sectioned(), "chord=\"0.025\" twist=\"0.1\"/>", "twist=\"0.1\"/>"), s1,
       {"missing required attribute 'chord'"}},
  };
  for (const Case& c : cases) {
    const std::string path = Write("a.urdf", c.xml);
    SCOPED_TRACE(c.words.front());
    std::string message;
    try {
      ParseAircraftFile(path);
    } catch (const ConfigError& e) {
      message = e.what();
    }
    ASSERT_FALSE(message.empty()) << "not refused";
    EXPECT_NE(message.find(At(path, c.xml, c.marker)), std::string::npos) << message;
    for (const std::string& w : c.words) EXPECT_NE(message.find(w), std::string::npos) << message;
  }
}

// ---------------------------------------------------------------------------
// 4c. Inflow models and coaxial pairs (inflow="...", <colibri:coaxial>).
// ---------------------------------------------------------------------------

class Coaxial : public DescriptionTest {};

// kMixed (upper hub at z = −0.3 m, lower at −0.2 m, R = 0.127 m) with a pair.
const std::string kPair = "<colibri:coaxial upper=\"upper\" lower=\"lower\"/>\n  <colibri:mixer name";

TEST_F(Coaxial, GoodFileMixesTheModelsAndPairsThem) {
  const AircraftDescription d = ParseAircraftFile((kData / "coaxial.urdf").string());
  ASSERT_EQ(d.All<RotorElement>().size(), 2u);
  // A disk rotor above a blade-element one: the pairing is in the fields they share.
  const RotorConfig& up = RotorAt(d, 0).shared();
  const RotorConfig& lo = RotorAt(d, 1).shared();
  EXPECT_EQ(RotorAt(d, 0).model, "disk");
  EXPECT_EQ(RotorAt(d, 1).model, "blades");
  EXPECT_EQ(up.inflow.model, InflowModel::kPittPeters);
  EXPECT_EQ(lo.inflow.model, InflowModel::kUniform);
  EXPECT_EQ(up.inflow.coaxial.partner, "lower");
  EXPECT_TRUE(up.inflow.coaxial.upper);
  EXPECT_EQ(lo.inflow.coaxial.partner, "upper");
  EXPECT_FALSE(lo.inflow.coaxial.upper);
  // The literals of the file: exact.
  EXPECT_EQ(up.inflow.coaxial.spacing, 0.3);
  EXPECT_EQ(lo.inflow.coaxial.spacing, 0.3);
  EXPECT_EQ(up.inflow.coaxial.coefficient, 0.6);
  EXPECT_EQ(lo.inflow.coaxial.coefficient, 1.0);
  // Built: a DiskRotor and a BladeElementRotor that read each other's v0.
  const auto ac = BuildAircraft(d);
  const auto* disk = dynamic_cast<const DiskRotor*>(ac->FindBlock("upper"));
  const auto* blades = dynamic_cast<const BladeElementRotor*>(ac->FindBlock("lower"));
  ASSERT_NE(disk, nullptr);
  ASSERT_NE(blades, nullptr);
  EXPECT_EQ(disk->coaxial_coefficient(), 0.6);
  EXPECT_EQ(blades->coaxial_coefficient(), 1.0);
  EXPECT_EQ(ac->state(ac->StateIndex("upper.v0")).kind, StateKind::kDifferential);  // Pitt–Peters
  EXPECT_EQ(ac->state(ac->StateIndex("lower.v0")).kind, StateKind::kAlgebraic);     // uniform pair
  // The stand trims (periodic trim: the blade rotor's clock), the lower rotor
  // working in the upper one's induced flow: its own inflow below the upper's.
  TrimSpec spec;
  spec.tolerance = 1e-10;
  const TrimResult r = Trim(*ac, spec);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_GT(X(*ac, r.op, "upper.v0"), X(*ac, r.op, "lower.v0"));
}

TEST_F(Coaxial, SpacingDefaultsToTheHubDistanceAlongTheShaft) {
  const AircraftDescription d = Parse(Replace(kMixed, "<colibri:mixer name", kPair));
  // Hubs 0.1 m apart along the shaft, R = 0.127 m: s = 0.1/0.127 (rounding of
  // the joint positions' difference, 1e-15).
  const double s = 0.1 / 0.127;
  EXPECT_NEAR(Disk(d, 0).inflow.coaxial.spacing, s, 1e-14);
  EXPECT_NEAR(Disk(d, 1).inflow.coaxial.spacing, s, 1e-14);
  EXPECT_EQ(Disk(d, 0).inflow.coaxial.coefficient, -1.0);  // default: from the spacing
  const auto ac = BuildAircraft(d);
  const auto* up = dynamic_cast<const DiskRotor*>(ac->FindBlock("upper"));
  const auto* lo = dynamic_cast<const DiskRotor*>(ac->FindBlock("lower"));
  ASSERT_NE(up, nullptr);
  ASSERT_NE(lo, nullptr);
  // inflow.hpp defaults: δ_ul(s) on the upper rotor, 1 on the lower (continuity).
  EXPECT_NEAR(up->coaxial_coefficient(), inflow::UpstreamFluxFraction(s), 1e-14);
  EXPECT_EQ(lo->coaxial_coefficient(), 1.0);
  // Both are uniform-inflow rotors of a pair: each owns v0.
  EXPECT_GE(ac->FindState("upper.v0"), 0);
  EXPECT_GE(ac->FindState("lower.v0"), 0);
}

TEST_F(Coaxial, InflowAttributeOnTheInstanceOrItsComponentFile) {
  Write("comp/blade.xml",
        Replace(kComponent, "<colibri:rotor model", "<colibri:rotor inflow=\"pitt_peters\" model"));
  const std::string inst = Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" file=\"comp/blade.xml\">");
  EXPECT_EQ(Disk(Parse(inst), 0).inflow.model, InflowModel::kPittPeters);
  // The instance's attribute wins.
  EXPECT_EQ(Disk(Parse(Replace(inst, "file=", "inflow=\"uniform\" file=")), 0).inflow.model,
            InflowModel::kUniform);
  // Default: uniform.
  EXPECT_EQ(Disk(Parse(kBase), 0).inflow.model, InflowModel::kUniform);
  // model="blades" takes it too, and the built block has the Pitt–Peters states.
  const std::string blades =
      Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" model=\"blades\" inflow=\"pitt_peters\">");
  const auto ac = BuildAircraft(Parse(blades));
  EXPECT_EQ(ac->state(ac->StateIndex("r1.v1s")).kind, StateKind::kDifferential);
}

TEST_F(Coaxial, BadInflowValueIsLocatedInTheFileThatGivesIt) {
  {
    const std::string xml = Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" inflow=\"dynamic\">");
    const std::string path = Write("a.urdf", xml);
    const std::string at = At(path, xml, "<colibri:rotor");
    COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                              "<colibri:rotor name='r1'>",
                              "'uniform' or 'pitt_peters', got 'dynamic'");
  }
  const std::string comp =
      Replace(kComponent, "<colibri:rotor model", "<colibri:rotor inflow=\"peters\" model");
  const std::string cpath = Write("comp/blade.xml", comp);
  const std::string xml = Replace(kBase, "sense=\"ccw\">", "sense=\"ccw\" file=\"comp/blade.xml\">");
  const std::string at = At(cpath, comp, "<colibri:rotor");
  COLIBRI_EXPECT_THROW_WITH(Parse(xml), ConfigError, at.c_str(),
                            "'uniform' or 'pitt_peters', got 'peters'");
}

TEST_F(Coaxial, PairingErrorsNameFileLineAndWhatIsAccepted) {
  struct Case {
    std::string from, to;  // applied to kMixed with the pair added
    std::vector<std::string> expect;
  };
  const std::string p = "<colibri:coaxial upper=\"upper\" lower=\"lower\"/>";
  const std::vector<Case> cases = {
      {p, "<colibri:coaxial upper=\"top\" lower=\"lower\"/>",
       {"attribute 'upper': rotor 'top' is not a <colibri:rotor> of this file: upper, lower"}},
      {p, "<colibri:coaxial lower=\"lower\"/>",
       {"missing required attribute 'upper'", "(accepted: a <colibri:rotor> of this file: upper, lower)"}},
      {p, "<colibri:coaxial upper=\"upper\" lower=\"upper\"/>",
       {"two different rotors, both are 'upper'"}},
      {p, p + "\n  <colibri:coaxial upper=\"upper\" lower=\"lower\" spacing=\"0.5\"/>",
       {"rotor 'upper' is already in the coaxial pair at line", "at most one partner"}},
      {p, "<colibri:coaxial upper=\"lower\" lower=\"upper\"/>",
       {"rotor 'lower' is not upstream of rotor 'upper'", "swap 'upper' and 'lower'"}},
      {"<origin xyz=\"0 0 -0.2\" rpy=\"0 0 0\"/>", "<origin xyz=\"0 0 -0.2\" rpy=\"0.1 0 0\"/>",
       {"are not coaxial: their thrust axes differ by 5.7", "accepted: parallel shafts"}},
      {"<origin xyz=\"0 0 -0.2\" rpy=\"0 0 0\"/>", "<origin xyz=\"0.01 0 -0.2\" rpy=\"0 0 0\"/>",
       {"are not coaxial: the hubs are 0.01", "across the shaft axis (accepted: within 0.01"}},
      {p, "<colibri:coaxial upper=\"upper\" lower=\"lower\" spacing=\"-0.2\"/>",
       {"attribute 'spacing' must be > 0", "got -0.2"}},
      {p, "<colibri:coaxial upper=\"upper\" lower=\"lower\" spacing=\"wide\"/>",
       {"attribute 'spacing' 'wide' is not a finite number"}},
      {p, "<colibri:coaxial upper=\"upper\" lower=\"lower\" upper_coefficient=\"1.2\"/>",
       {"attribute 'upper_coefficient' must be in [0, 1]", "got 1.2"}},
      {p, "<colibri:coaxial upper=\"upper\" lower=\"lower\" lower_coefficient=\"-1\"/>",
       {"attribute 'lower_coefficient' must be in [0, 1]"}},
      {p, "<colibri:coaxial upper=\"upper\" lower=\"lower\"><colibri:param name=\"x\" value=\"1\"/></colibri:coaxial>",
       {"unknown element <colibri:param> inside <colibri:coaxial> (accepted: none)"}},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.to);
    const std::string xml = Replace(Replace(kMixed, "<colibri:mixer name", kPair), k.from, k.to);
    const std::string path = Write("a.urdf", xml);
    // Located at the pairing element (the last one where there are two), or,
    // for the child element, at that child.
    const bool child = k.to.find("<colibri:param name=\"x\"") != std::string::npos;
    const std::string marker = child ? "<colibri:param name=\"x\""
                               : k.to.find("spacing=\"0.5\"") != std::string::npos
                                   ? "spacing=\"0.5\""
                                   : "<colibri:coaxial";
    const std::string at = At(path, xml, marker);
    std::string msg;
    try {
      ParseAircraftFile(path);
    } catch (const ConfigError& e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find(at), std::string::npos) << msg;
    for (const std::string& x : k.expect) EXPECT_NE(msg.find(x), std::string::npos) << msg;
  }
  // Different radii: the lower rotor's radius changed.
  const std::string two =
      Replace(kMixed, "<colibri:mixer name", kPair);
  const size_t second = two.find("<colibri:param name=\"radius\" value=\"0.127\"/>",
                                 two.find("<colibri:rotor name=\"lower\""));
  std::string xml = two;
  xml.replace(second, std::string("<colibri:param name=\"radius\" value=\"0.127\"/>").size(),
              "<colibri:param name=\"radius\" value=\"0.15\"/>");
  const std::string path = Write("a.urdf", xml);
  const std::string at = At(path, xml, "<colibri:coaxial");
  COLIBRI_EXPECT_THROW_WITH(ParseAircraftFile(path), ConfigError, at.c_str(),
                            "must have the same radius", "0.127000 m and 0.150000 m");
  // Hubs at the same place along the shaft with a default coefficient: no spacing.
  const std::string same = Replace(Replace(kMixed, "<colibri:mixer name", kPair),
                                   "<origin xyz=\"0 0 -0.2\"", "<origin xyz=\"0 0 -0.3\"");
  COLIBRI_EXPECT_THROW_WITH(Parse(same), ConfigError, "are at the same place along the shaft",
                            "give 'spacing'");
  // ... which both explicit coefficients make unnecessary.
  EXPECT_NO_THROW(Parse(Replace(same, "lower=\"lower\"/>",
                                "lower=\"lower\" upper_coefficient=\"1\" lower_coefficient=\"1\"/>")));
}

// ---------------------------------------------------------------------------
// 5. docs/aircraft-format.md against the parser and the good files.
// ---------------------------------------------------------------------------

// The names the reference's checklist holds: `element`, `element@attribute`
// and `element#parameter`, between the checklist markers.
std::set<std::string> DocumentedNames() {
  const std::string doc = Slurp(kDoc);
  const size_t b = doc.find("<!-- checklist:begin -->");
  const size_t e = doc.find("<!-- checklist:end -->");
  EXPECT_NE(b, std::string::npos) << "no checklist in " << kDoc;
  EXPECT_NE(e, std::string::npos);
  std::set<std::string> out;
  if (b == std::string::npos || e == std::string::npos) return out;
  const std::string list = doc.substr(b, e - b);
  static const std::regex item(R"(colibri:[a-z_]+(?:[@#][a-z_0-9]+)?)");
  for (auto it = std::sregex_iterator(list.begin(), list.end(), item); it != std::sregex_iterator();
       ++it)
    out.insert(it->str());
  return out;
}

// The same kind of names, as used by a (well-formed) file: elements, their
// attributes and the parameters of each element (a colibri:param's parent).
void UsedNames(const std::string& xml, std::set<std::string>* out) {
  static const std::regex attr(R"re(([A-Za-z_:][-A-Za-z0-9_:.]*)\s*=\s*"([^"]*)")re");
  std::vector<std::string> open;
  size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = xml.find("-->", i);
      continue;
    }
    const size_t end = xml.find('>', i);
    const std::string tag = xml.substr(i + 1, end - i - 1);
    i = end;
    if (tag.empty() || tag[0] == '?') continue;
    if (tag[0] == '/') {
      if (!open.empty()) open.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    std::map<std::string, std::string> attrs;
    for (auto it = std::sregex_iterator(tag.begin(), tag.end(), attr); it != std::sregex_iterator();
         ++it)
      attrs[(*it)[1]] = (*it)[2];
    if (name.rfind("colibri:", 0) == 0) {
      out->insert(name);
      for (const auto& [a, v] : attrs) out->insert(name + "@" + a), (void)v;
      if (name == "colibri:param" && !open.empty()) out->insert(open.back() + "#" + attrs["name"]);
    }
    if (tag.back() != '/') open.push_back(name);
  }
}

// The names listed in a message's "(accepted: a, b, c)" (or "accepted under <robot>:").
std::vector<std::string> AcceptedIn(const std::string& message) {
  size_t at = message.find("(accepted");
  if (at == std::string::npos) return {};
  at = message.find(": ", at) + 2;
  const std::string list = message.substr(at, message.find(')', at) - at);
  std::vector<std::string> out;
  std::stringstream ss(list);
  for (std::string s; std::getline(ss, s, ',');) {
    s.erase(0, s.find_first_not_of(' '));
    if (s != "none") out.push_back(s);
  }
  return out;
}

TEST_F(FormatReference, DocumentsEveryNameTheParserAccepts) {
  // Provoke the parser's "unknown ..." messages on every element: each lists
  // what that element accepts, which the reference must document.
  const std::set<std::string> documented = DocumentedNames();
  ASSERT_GT(documented.size(), 60u);  // the checklist is there and not truncated
  Write("comp/blade.xml",
        Replace(kComponent, "<colibri:rotor model", "<colibri:rotor bogus=\"1\" model"));
  const std::string env =
      "<colibri:environment><colibri:param name=\"gravity\" value=\"9.8\"/></colibri:environment>";
  const std::string fus =
      "<colibri:fuselage><colibri:param name=\"drag_area_x\" value=\"0\"/></colibri:fuselage>";
  const std::string fc =
      "<colibri:flight_condition><colibri:param name=\"airspeed\" "
      "value=\"0\"/></colibri:flight_condition>";
  struct Probe {
    const std::string* base;
    std::string from, to;
    std::string element;  // whose names the message lists
    char kind;            // '@' attributes, '#' parameters, '>' elements
  };
  const std::vector<Probe> probes = {
      {&kBase, "</robot>", "<colibri:bogus/></robot>", "", '>'},
      {&kBase, "frame=\"FRD\"", "frame=\"FRD\" bogus=\"1\"", "colibri:aircraft", '@'},
      {&kBase, "<colibri:test_stand/>", "<colibri:bogus/>", "", '>'},
      {&kBase, "<colibri:test_stand/>", "<colibri:test_stand bogus=\"1\"/>", "colibri:test_stand",
       '@'},
      {&kBase, "<colibri:test_stand/>", "<colibri:test_stand><colibri:bogus/></colibri:test_stand>",
       "", '>'},
      {&kBase, "<colibri:test_stand/>",
       Replace(env, "<colibri:environment>", "<colibri:environment bogus=\"1\">"),
       "colibri:environment", '@'},
      {&kBase, "<colibri:test_stand/>",
       Replace(env, "<colibri:param", "<colibri:bogus/><colibri:param"), "", '>'},
      {&kBase, "<colibri:test_stand/>", Replace(env, "gravity", "bogus"), "colibri:environment",
       '#'},
      {&kBase, "<colibri:test_stand/>",
       Replace(fus, "<colibri:fuselage>", "<colibri:fuselage bogus=\"1\">"), "colibri:fuselage",
       '@'},
      {&kBase, "<colibri:test_stand/>",
       Replace(fus, "<colibri:param", "<colibri:bogus/><colibri:param"), "", '>'},
      {&kBase, "<colibri:test_stand/>", Replace(fus, "drag_area_x", "bogus"), "colibri:fuselage",
       '#'},
      {&kBase, "<colibri:test_stand/>",
       Replace(fc, "<colibri:flight_condition>", "<colibri:flight_condition bogus=\"1\">"),
       "colibri:flight_condition", '@'},
      {&kBase, "<colibri:test_stand/>",
       Replace(fc, "<colibri:param", "<colibri:bogus/><colibri:param"), "", '>'},
      {&kBase, "<colibri:test_stand/>", Replace(fc, "airspeed", "bogus"),
       "colibri:flight_condition", '#'},
      {&kBase, "sense=\"ccw\">", "sense=\"ccw\" bogus=\"1\">", "colibri:rotor", '@'},
      {&kBase, "<colibri:speed mode", "<colibri:bogus/><colibri:speed mode", "", '>'},
      {&kBase, "name=\"radius\"", "name=\"bogus\"", "colibri:rotor", '#'},
      {&kBase, "name=\"radius\"", "name=\"radius\" bogus=\"1\"", "colibri:param", '@'},
      {&kBase, "<colibri:param name=\"radius\" value=\"0.127\" unit=\"m\"/>",
       "<colibri:param name=\"radius\" value=\"0.127\" unit=\"m\"><colibri:bogus/></colibri:param>",
       "", '>'},
      {&kBase, "mode=\"constant\"", "mode=\"constant\" bogus=\"1\"", "colibri:speed", '@'},
      {&kBase, "unit=\"rad/s\"/>", "unit=\"rad/s\"/><colibri:bogus/>", "", '>'},
      {&kBase, "name=\"omega\"", "name=\"bogus\"", "colibri:speed", '#'},
      {&kBase, "</colibri:speed>", "</colibri:speed><colibri:controls bogus=\"1\"/>",
       "colibri:controls", '@'},
      {&kBase, "</colibri:speed>",
       "</colibri:speed><colibri:controls><colibri:bogus/></colibri:controls>", "", '>'},
      {&kBase, "sense=\"ccw\">", "sense=\"ccw\" file=\"comp/blade.xml\">", "colibri:rotor", '@'},
      {&kBase, "sense=\"ccw\">",
       "sense=\"ccw\" model=\"blades\"><colibri:section r=\"0\" chord=\"0.02\" bogus=\"1\"/>",
       "colibri:section", '@'},
      {&kMixed, "inputs=\"col ped\"", "inputs=\"col ped\" bogus=\"1\"", "colibri:mixer", '@'},
      {&kMixed, "inputs=\"col ped\">", "inputs=\"col ped\"><colibri:bogus/>", "", '>'},
      {&kMixed, "gains=\"100 50\"", "gains=\"100 50\" bogus=\"1\"", "colibri:effector", '@'},
      {&kMixed, "gains=\"100 50\"/>", "gains=\"100 50\"><colibri:bogus/></colibri:effector>", "",
       '>'},
      {&kMixed, "feedback=\"body.r body.w\"", "feedback=\"body.r body.w\" bogus=\"1\"",
       "colibri:sas", '@'},
      {&kMixed, "feedback=\"body.r body.w\">", "feedback=\"body.r body.w\"><colibri:bogus/>", "",
       '>'},
      {&kMixed, "values=\"2 0\"", "values=\"2 0\" bogus=\"1\"", "colibri:gains", '@'},
      {&kMixed, "<colibri:mixer name", "<colibri:coaxial upper=\"upper\" lower=\"lower\" bogus=\"1\"/><colibri:mixer name",
       "colibri:coaxial", '@'},
      {&kMixed, "values=\"2 0\"/>", "values=\"2 0\"><colibri:bogus/></colibri:gains>", "", '>'},
  };
  int listed = 0;
  for (const Probe& p : probes) {
    SCOPED_TRACE(p.to);
    std::string message;
    try {
      Parse(Replace(*p.base, p.from, p.to));
    } catch (const ConfigError& e) {
      message = e.what();
    }
    ASSERT_NE(message.find("bogus"), std::string::npos) << "not refused for the probe: " << message;
    for (const std::string& n : AcceptedIn(message)) {
      const std::string name = p.kind == '>' ? n : p.element + p.kind + n;
      EXPECT_TRUE(documented.count(name)) << name << " is accepted but not in the checklist";
      ++listed;
    }
  }
  EXPECT_GT(listed, 60);  // the messages did list what they accept
}

TEST_F(FormatReference, FullExampleParses) {
  // The annotated example in the reference is the example quadrotor with other
  // comments: written next to a copy of its component file, it parses to the
  // same description (every compared number is the same literal: exact).
  const std::string doc = Slurp(kDoc);
  const size_t b = doc.find("<!-- example:begin -->");
  const size_t e = doc.find("<!-- example:end -->");
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  const size_t open = doc.find("```xml\n", b);
  const size_t close = doc.rfind("```", e);
  ASSERT_LT(open, close);
  const std::string xml = doc.substr(open + 7, close - open - 7);
  Write("components/prop_10in.xml", Slurp(kExample.parent_path() / "components" / "prop_10in.xml"));
  const AircraftDescription d = Parse(xml, "quadrotor.urdf");
  const AircraftDescription ex = ParseAircraftFile(kExample.string());
  EXPECT_EQ(Body(d).mass, Body(ex).mass);
  EXPECT_EQ(Body(d).inertia, Body(ex).inertia);
  EXPECT_EQ(Body(d).drag_area, Body(ex).drag_area);
  ASSERT_EQ(d.All<RotorElement>().size(), ex.All<RotorElement>().size());
  for (size_t k = 0; k < d.All<RotorElement>().size(); ++k) {
    EXPECT_EQ(Disk(d, k).name, Disk(ex, k).name);
    EXPECT_EQ(Disk(d, k).position, Disk(ex, k).position);
    EXPECT_EQ(Disk(d, k).sense, Disk(ex, k).sense);
    EXPECT_EQ(Disk(d, k).radius, Disk(ex, k).radius);
    EXPECT_EQ(Disk(d, k).speed.omega, Disk(ex, k).speed.omega);
  }
  // The mixer and the SAS, made at the build.
  const auto dac = BuildAircraft(d), exac = BuildAircraft(ex);
  const MixerConfig& dm = OnlyBlock<Mixer>(*dac).config();
  const MixerConfig& em = OnlyBlock<Mixer>(*exac).config();
  const SasConfig& ds = OnlyBlock<Sas>(*dac).config();
  const SasConfig& es = OnlyBlock<Sas>(*exac).config();
  ASSERT_EQ(dm.k.rows(), em.k.rows());
  ASSERT_EQ(dm.k.cols(), em.k.cols());
  EXPECT_EQ(dm.k, em.k);
  EXPECT_EQ(dm.bias, em.bias);
  EXPECT_EQ(dm.signals, em.signals);
  ASSERT_EQ(ds.gains.rows(), es.gains.rows());
  ASSERT_EQ(ds.gains.cols(), es.gains.cols());
  EXPECT_EQ(ds.gains, es.gains);
  EXPECT_EQ(ds.feedback, es.feedback);
}

TEST_F(FormatReference, EveryDocumentedNameIsUsedByAGoodFile) {
  // The corpus: the example and every good file the tests above parse. Each
  // must parse; together they must use every name the checklist documents.
  std::set<std::string> used;
  for (const fs::path& p : {kExample, kData / "everything.urdf", kData / "tilted_quad_frd.urdf",
                            kData / "tilted_quad_flu.urdf", kData / "blade_rotor.urdf", kData / "coaxial.urdf",
                            kRepo / "tests" / "validation" / "data" / "harrington_rotor1.urdf",
                            kExample.parent_path().parent_path() / "trv80_rotor_stand" /
                                "trv80_rotor_stand.urdf"}) {
    EXPECT_NO_THROW(ParseAircraftFile(p.string())) << p;
    UsedNames(Slurp(p), &used);
  }
  for (const fs::path& p :
       {kExample.parent_path() / "components" / "prop_10in.xml",
        kData / "components" / "tail_rotor.xml", kData / "components" / "prop_9in.xml"})
    UsedNames(Slurp(p), &used);  // parsed through the files above
  for (const std::string* s : {&kBase, &kMixed}) {
    EXPECT_NO_THROW(Parse(*s));
    UsedNames(*s, &used);
  }
  ASSERT_TRUE(used.count("colibri:rotor#radius"));  // the scanner works
  for (const std::string& n : DocumentedNames())
    EXPECT_TRUE(used.count(n)) << n << " is documented but no good file in the tests uses it";
}

}  // namespace
}  // namespace colibri

namespace {

// Descriptions may be parsed from several threads at once (urdfdom reports
// through a process-wide console handler, which the parser swaps under a
// lock): four threads parse the example quadrotor and all get the same mass.
TEST(ParseConcurrently, FourThreadsParseTheExample) {
  const std::string file = std::string(COLIBRI_SOURCE_DIR) + "/examples/quadrotor/quadrotor.urdf";
  double mass[4] = {0, 0, 0, 0};
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (int n = 0; n < 20; ++n) mass[k] = colibri::Body(colibri::ParseAircraftFile(file)).mass;
    });
  for (auto& t : threads) t.join();
  for (double m : mass) EXPECT_EQ(m, 1.5);  // examples/quadrotor/quadrotor.urdf base_link mass
}

}  // namespace
