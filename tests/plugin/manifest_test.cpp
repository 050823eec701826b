// Declarative plugin manifests (plugin_manifest.hpp) and the registry that
// reads them (plugin_loader.hpp): the manifest the build writes beside a
// library describes it exactly; scanning reads manifests only and opens no
// library (checked in /proc/self/maps); a library is opened when one of its
// models or kinds is used, its live manifest compared with the file (a stale
// one is an error naming the file); a corrupt library with a good manifest is
// listed and fails only when used; a missing manifest and another ABI stamp
// are problems naming the file; plugin kinds (the battery example's
// <colibri:battery>) are found by element, keep their library loaded with
// everything made from them, follow the description-folder and duplicate rules
// of models; and the manifest writer, colibri-plugin-manifest.
//
// Hermetic: the libraries used are private copies in scratch folders (a copy
// is a library and its manifest, plugin_test::CopyPlugin), so that whether a
// file is mapped says what this registry did.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "colibri/core/errors.hpp"
#include "colibri/plugin/plugin_loader.hpp"
#include "colibri/plugin/plugin_manifest.hpp"
#include "colibri/testing/block_harness.hpp"
#include "plugin/fake_build_context.hpp"
#include "plugin/plugin_test_support.hpp"
#include "support/matchers.hpp"

namespace {

namespace fs = std::filesystem;
using colibri::ConfigError;
using colibri::PluginFolder;
using colibri::PluginManifest;
using colibri::PluginOrigin;
using colibri::PluginRegistry;
using plugin_test::CopyPlugin;
using plugin_test::ExpectContains;
using plugin_test::ScratchDir;

const std::string kBatteryFile = "libcolibri_battery.so";

// Whether a file is mapped into this process (a loaded library), from the
// kernel's own list: it does not load anything to find out.
bool IsMapped(const std::string& path) {
  const std::string want = fs::weakly_canonical(path).string();
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    const size_t at = line.find('/');
    if (at != std::string::npos && line.compare(at, std::string::npos, want) == 0) return true;
  }
  return false;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A private copy of the battery plugin (library and manifest) in its own folder.
std::string BatteryCopy(const std::string& scratch) {
  const std::string dir = ScratchDir(scratch);
  return CopyPlugin(plugin_test::BatteryPluginLib(), dir + "/" + kBatteryFile);
}

// Rewrites the manifest beside `lib` after `change`.
template <class Change>
void EditManifest(const std::string& lib, Change change) {
  const std::string path = colibri::PluginManifestPath(lib);
  PluginManifest m = colibri::ReadPluginManifest(path);
  change(m);
  std::ofstream(path) << colibri::PluginManifestToJson(m);
}

colibri::PropulsionConfig MotorConfig(const std::string& name) {
  colibri::PropulsionConfig c;
  c.name = name;
  c.rotor = "rotor1";
  c.rotor_inertia = 0.0038;
  c.omega_nominal = 261.8;
  c.params = {{"Ke", 0.05}, {"Rm", 0.05}};
  return c;
}

const char* kBatteryElement = R"(<colibri:battery name="pack" loads="motor1">
  <colibri:param name="capacity" value="2" unit="A*h"/>
  <colibri:param name="voltage_full" value="12.6" unit="V"/>
  <colibri:param name="voltage_empty" value="9.9" unit="V"/>
</colibri:battery>)";

struct ToolRun {
  int status = -1;
  std::string out;
};

ToolRun RunTool(const std::string& args) {
  ToolRun r;
  FILE* pipe = popen(("'" + std::string(COLIBRI_MANIFEST_TOOL) + "' " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// ---- 1. the manifest file ---------------------------------------------------------------

TEST(PluginManifest, TheBuildWritesBesideTheLibraryWhatTheLibraryDeclares) {
  const std::string lib = BatteryCopy("manifest_written");
  const std::string file = colibri::PluginManifestPath(lib);
  EXPECT_EQ(fs::path(file).filename(), "libcolibri_battery.manifest.json");
  ASSERT_TRUE(fs::exists(file));
  const PluginManifest m = colibri::ReadPluginManifest(file);
  // The library's own declaration (it is loaded here, once, to read it):
  // the file says the same in every field.
  const PluginManifest live = colibri::LoadLivePluginManifest(lib);
  EXPECT_TRUE(colibri::PluginManifestDifferences(m, live).empty());
  // What examples/battery_plugin/plugin.cpp registers.
  EXPECT_EQ(m.library, "battery");
  EXPECT_EQ(m.version, "1.0.0");
  EXPECT_EQ(m.file, kBatteryFile);
  EXPECT_EQ(colibri::CompareStamps(m.stamp, colibri::internal::MakeStamp()), "");
  ASSERT_EQ(m.models.size(), 1u);
  EXPECT_EQ(m.models[0].name, "esc_dc_motor");
  ASSERT_EQ(m.models[0].params.size(), 5u);  // Ke Rm J gear_ratio motor_sense (esc_dc_motor.cpp)
  EXPECT_EQ(m.models[0].params[0].name, "Ke");
  EXPECT_EQ(m.models[0].params[0].dimension, colibri::Dimension::kBackEmf);
  EXPECT_TRUE(m.models[0].params[0].required);
  EXPECT_EQ(m.models[0].params[3].default_value, 1.0);  // r = 1
  // ThrottleInput(): "throttle", dimensionless, [0, 1].
  EXPECT_EQ(m.models[0].input.name, "throttle");
  EXPECT_EQ(m.models[0].input.dimension, colibri::Dimension::kNone);
  EXPECT_EQ(m.models[0].input.min, 0.0);
  EXPECT_EQ(m.models[0].input.max, 1.0);
  ASSERT_EQ(m.kinds.size(), 1u);
  EXPECT_EQ(m.kinds[0].element, "colibri:battery");
  EXPECT_EQ(m.kinds[0].model, "");
  const colibri::ParamRule* capacity = m.kinds[0].spec.Param("capacity");
  ASSERT_NE(capacity, nullptr);
  EXPECT_EQ(capacity->dimension, colibri::Dimension::kCharge);
  EXPECT_TRUE(capacity->required);
  ASSERT_NE(m.kinds[0].spec.Attribute("loads"), nullptr);
  EXPECT_TRUE(m.kinds[0].spec.Attribute("loads")->required);
  // The text: schema, dimensions by name, the stamp's fields.
  ExpectContains(ReadText(file),
                 {"\"schema\": \"colibri.plugin_manifest\"", "\"schema_version\": 1",
                  "\"dimension\": \"back_emf\"", "\"dimension\": \"charge\"",
                  "\"element\": \"colibri:battery\"", "\"abi_version\": 4", "\"string_size\"",
                  "\"cxx11_abi\"", "\"element_reader_size\"", "\"compiler\""});
}

TEST(PluginManifest, OpenEndsOfAnInputRangeAreWrittenAsInfinity) {
  // malpica_dc_motor reads a voltage of any value: (-inf, +inf), which JSON
  // cannot write as a number.
  const std::string file =
      colibri::PluginManifestPath(plugin_test::BuildPluginDir() + "/libcolibri_malpica_dc_motor.so");
  ExpectContains(ReadText(file), {"\"min\": \"-infinity\"", "\"max\": \"infinity\""});
  const PluginManifest m = colibri::ReadPluginManifest(file);
  ASSERT_EQ(m.models.size(), 1u);
  EXPECT_EQ(m.models[0].input.min, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.models[0].input.max, std::numeric_limits<double>::infinity());
  // Written and read back, it is the same manifest.
  const PluginManifest again = colibri::PluginManifestFromJson(colibri::PluginManifestToJson(m), "x");
  EXPECT_TRUE(colibri::PluginManifestDifferences(m, again).empty());
}

TEST(PluginManifest, AMalformedManifestNamesTheFileAndTheField) {
  const std::string file = colibri::PluginManifestPath(plugin_test::BatteryPluginLib());
  const std::string good = ReadText(file);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
  };
  COLIBRI_EXPECT_THROW_WITH(colibri::PluginManifestFromJson("{ not json", "m.json"), ConfigError,
                            "m.json", "not valid JSON");
  COLIBRI_EXPECT_THROW_WITH(
      colibri::PluginManifestFromJson(replaced("colibri.plugin_manifest", "other"), "m.json"),
      ConfigError, "m.json", "the schema 'other'");
  COLIBRI_EXPECT_THROW_WITH(
      colibri::PluginManifestFromJson(replaced("\"schema_version\": 1", "\"schema_version\": 2"),
                                      "m.json"),
      ConfigError, "schema_version 2", "this colibri reads 1");
  COLIBRI_EXPECT_THROW_WITH(
      colibri::PluginManifestFromJson(replaced("\"dimension\": \"back_emf\"", "\"dimension\": \"furlongs\""),
                                      "m.json"),
      ConfigError, "models[0].params[0]", "unknown dimension 'furlongs'", "back_emf");
  COLIBRI_EXPECT_THROW_WITH(
      colibri::PluginManifestFromJson(replaced("\"dimension\": \"back_emf\"", "\"dim\": \"back_emf\""),
                                      "m.json"),
      ConfigError, "models[0].params[0] has no \"dimension\"");
}

// ---- 2. scanning reads manifests only --------------------------------------------------------

TEST(PluginRegistry, ScanningOpensNoLibraryAndUsingAKindOpensItsOwn) {
  const std::string lib = BatteryCopy("scan_only");
  const std::string dir = fs::path(lib).parent_path().string();
  const PluginRegistry reg({dir});
  EXPECT_TRUE(reg.problems().empty()) << reg.problems().front();
  ASSERT_EQ(reg.Models().size(), 1u);
  EXPECT_EQ(reg.Models()[0].name, "esc_dc_motor");
  EXPECT_EQ(reg.Models()[0].library, lib);
  ASSERT_EQ(reg.Kinds().size(), 1u);
  EXPECT_EQ(reg.Kinds()[0].Label(), "<colibri:battery>");
  EXPECT_EQ(reg.Kinds()[0].spec.Param("capacity")->dimension, colibri::Dimension::kCharge);
  EXPECT_EQ(reg.Elements(), (std::vector<std::string>{"colibri:propulsion", "colibri:battery"}));
  EXPECT_TRUE(reg.loaded().empty());
  EXPECT_FALSE(IsMapped(lib));
  // The listing comes from the manifests too.
  ExpectContains(colibri::DescribePlugins(reg),
                 {"kinds (1):", "<colibri:battery>  (battery 1.0.0, " + lib + ")",
                  "attribute loads (required", "capacity     [C]", "(required)",
                  "esc_dc_motor  (battery 1.0.0, " + lib + ")"});
  EXPECT_FALSE(IsMapped(lib));
  // Asking for the kind opens the library (once: the kind is cached).
  const auto kind = reg.FindKind("colibri:battery", "");
  ASSERT_NE(kind, nullptr);
  EXPECT_EQ(kind->spec().element, "colibri:battery");
  EXPECT_EQ(reg.FindKind("colibri:battery", "").get(), kind.get());
  EXPECT_EQ(reg.loaded(), std::vector<std::string>{lib});
  EXPECT_TRUE(IsMapped(lib));
}

TEST(PluginRegistry, ACorruptLibraryWithAGoodManifestIsListedAndFailsOnlyWhenUsed) {
  const std::string dir = ScratchDir("corrupt");
  const std::string lib = dir + "/" + kBatteryFile;
  fs::copy_file(colibri::PluginManifestPath(plugin_test::BatteryPluginLib()),
                colibri::PluginManifestPath(lib));
  std::ofstream(lib) << "not an ELF file: the manifest beside it is fine\n";
  const PluginRegistry reg({dir});
  EXPECT_TRUE(reg.problems().empty());
  EXPECT_EQ(reg.Models().size(), 1u);
  EXPECT_EQ(reg.Kinds().size(), 1u);
  // `colibri plugins` lists it (it runs no plugin code), with nothing it could not use.
  const plugin_test::CliRun r = plugin_test::RunCli("plugins", "COLIBRI_PLUGIN_PATH='" + dir + "'");
  EXPECT_EQ(r.status, 0) << r.out;
  ExpectContains(r.out, {"esc_dc_motor  (battery 1.0.0, " + lib + ")",
                         "<colibri:battery>  (battery 1.0.0, " + lib + ")"});
  EXPECT_EQ(r.out.find("could not use"), std::string::npos) << r.out;
  // Using it fails, naming the library and why.
  COLIBRI_EXPECT_THROW_WITH(reg.Find("esc_dc_motor"), ConfigError,
                            "the propulsion model 'esc_dc_motor' cannot be used", lib.c_str(),
                            "cannot load the plugin library");
  COLIBRI_EXPECT_THROW_WITH(reg.FindKind("colibri:battery", ""), ConfigError,
                            "the kind <colibri:battery> cannot be used", lib.c_str(),
                            "cannot load the plugin library");
  EXPECT_TRUE(reg.loaded().empty());
}

TEST(PluginRegistry, ALibraryWithoutItsManifestIsAProblemSayingWhatToDo) {
  const std::string dir = ScratchDir("no_manifest");
  const std::string lib = dir + "/" + kBatteryFile;
  fs::copy_file(plugin_test::BatteryPluginLib(), lib);
  const PluginRegistry reg({dir});
  ASSERT_EQ(reg.problems().size(), 1u);
  ExpectContains(reg.problems()[0],
                 {lib + ": no plugin manifest beside it (" + dir +
                      "/libcolibri_battery.manifest.json)",
                  "colibri_add_plugin", "colibri-plugin-manifest " + lib});
  EXPECT_TRUE(reg.Models().empty());
  EXPECT_EQ(reg.FindKind("colibri:battery", ""), nullptr);  // an element no plugin provides
  COLIBRI_EXPECT_THROW_WITH(reg.Find("esc_dc_motor"), ConfigError, "no plugin provides",
                            "could not use", "no plugin manifest");
  EXPECT_FALSE(IsMapped(lib));
}

TEST(PluginRegistry, AManifestWithAnotherStampIsAProblemListingEachField) {
  const std::string lib = BatteryCopy("other_stamp");
  const ColibriPluginStamp host = colibri::internal::MakeStamp();
  EditManifest(lib, [&](PluginManifest& m) {
    m.stamp.string_size = host.string_size + 1;
    m.stamp.cxx11_abi = host.cxx11_abi == 1 ? 0 : 1;
  });
  const PluginRegistry reg({fs::path(lib).parent_path().string()});
  ASSERT_EQ(reg.problems().size(), 1u);
  ExpectContains(reg.problems()[0],
                 {lib + ": ABI mismatch, rebuild the plugin against this colibri:",
                  "sizeof(std::string) (plugin " + std::to_string(host.string_size + 1) +
                      ", host " + std::to_string(host.string_size) + ")",
                  "_GLIBCXX_USE_CXX11_ABI (plugin " + std::to_string(host.cxx11_abi == 1 ? 0 : 1) +
                      ", host " + std::to_string(host.cxx11_abi) + ")",
                  "from its manifest"});
  EXPECT_EQ(reg.problems()[0].find("sizeof(Jet)"), std::string::npos);  // only what differs
  EXPECT_TRUE(reg.Models().empty());
  EXPECT_FALSE(IsMapped(lib));
}

TEST(PluginRegistry, AStaleManifestIsAnErrorNamingTheFileWhenTheLibraryIsUsed) {
  // The manifest says gear_ratio defaults to 2 (the library: 1): listed as the
  // manifest says, refused when the library is opened and disagrees.
  const std::string lib = BatteryCopy("stale");
  EditManifest(lib, [](PluginManifest& m) { m.models[0].params[3].default_value = 2.0; });
  const PluginRegistry reg({fs::path(lib).parent_path().string()});
  EXPECT_TRUE(reg.problems().empty());
  ASSERT_EQ(reg.Models().size(), 1u);
  EXPECT_EQ(reg.Models()[0].params[3].default_value, 2.0);
  const std::string manifest = colibri::PluginManifestPath(lib);
  const std::string rewrite = "colibri-plugin-manifest " + lib;
  COLIBRI_EXPECT_THROW_WITH(reg.Find("esc_dc_motor"), ConfigError, manifest.c_str(),
                            "stale plugin manifest", "/models/0/params/3/default", rewrite.c_str());
  // The kind is in the same library: refused for the same reason.
  COLIBRI_EXPECT_THROW_WITH(reg.FindKind("colibri:battery", ""), ConfigError, manifest.c_str(),
                            "stale plugin manifest");
  COLIBRI_EXPECT_THROW_WITH(reg.Create("esc_dc_motor", MotorConfig("motor1")), ConfigError,
                            "stale plugin manifest");
  EXPECT_TRUE(reg.loaded().empty());
  EXPECT_FALSE(IsMapped(lib));  // opened to compare, and closed again
}

TEST(PluginRegistry, LoadLibraryReadsTheManifestBesideTheFileAndRefusesAStaleOne) {
  // Through a link of another name: the manifest is the one beside the file
  // the link points to (named as the build named it).
  const std::string lib = BatteryCopy("load_link");
  const std::string links = ScratchDir("load_link_links");
  const std::string link = links + "/libcolibri_other_name.so";
  fs::create_symlink(lib, link);
  PluginRegistry reg({});
  ASSERT_NO_THROW(reg.LoadLibrary(link));
  EXPECT_EQ(reg.Models().size(), 1u);
  EXPECT_EQ(reg.Kinds().size(), 1u);
  EXPECT_EQ(reg.loaded(), std::vector<std::string>{link});
  // A stale manifest beside a library loaded by path is refused as when found.
  const std::string stale = BatteryCopy("load_stale");
  EditManifest(stale, [](PluginManifest& m) { m.kinds[0].description = "something else"; });
  PluginRegistry other({});
  COLIBRI_EXPECT_THROW_WITH(other.LoadLibrary(stale), ConfigError, "stale plugin manifest",
                            "/kinds/0/description");
  EXPECT_TRUE(other.Models().empty());
}

// ---- 3. kinds ----------------------------------------------------------------------------------

TEST(PluginRegistry, AnUnknownModelOfAPluginElementSaysWhereItLooked) {
  const std::string lib = BatteryCopy("kind_model");
  const std::string dir = fs::path(lib).parent_path().string();
  const PluginRegistry reg({dir});
  EXPECT_EQ(reg.FindKind("colibri:nothing", ""), nullptr);
  COLIBRI_EXPECT_THROW_WITH(reg.FindKind("colibri:battery", "lipo"), ConfigError,
                            "no plugin provides <colibri:battery model='lipo'>", "looked in:",
                            dir.c_str(), "kinds found for <colibri:battery>: <colibri:battery> (",
                            lib.c_str());
  COLIBRI_EXPECT_THROW_WITH(reg.FindKind("colibri:propulsion", ""), ConfigError,
                            "missing required attribute 'model'", "esc_dc_motor");
  EXPECT_FALSE(IsMapped(lib));
}

TEST(PluginRegistry, AKindItsComponentsAndTheirBlocksKeepTheLibraryLoaded) {
  const std::string lib = BatteryCopy("kind_lifetime");
  plugin_test::FakeBuildContext ctx;
  {
    auto reg = std::make_unique<PluginRegistry>(
        std::vector<PluginFolder>{fs::path(lib).parent_path().string()});
    std::shared_ptr<const colibri::ComponentKind> kind = reg->FindKind("colibri:battery", "");
    ASSERT_NE(kind, nullptr);
    // The motor the battery feeds, made by the same library's model.
    colibri::PropulsionConfig motor = MotorConfig("motor1");
    ctx.Add(reg->Create("esc_dc_motor", motor), colibri::block_rank::kDrive);
    plugin_test::XmlElement e(kBatteryElement);
    const colibri::ElementReader reader(e.element, kind->spec(), "test.urdf", ".");
    std::unique_ptr<colibri::Component> component = kind->Parse(reader, ctx.desc);
    component->where = reader.Where();
    EXPECT_EQ(component->block_names, std::vector<std::string>{"pack"});
    reg.reset();   // the registry is gone,
    kind.reset();  // and the kind: the component holds the library
    EXPECT_TRUE(IsMapped(lib));
    component->Build(ctx);  // plugin code, through the host's wrapper
    EXPECT_EQ(ctx.driven, std::vector<std::string>{"motor1.supply_voltage"});
  }  // the component is gone: the blocks hold the library
  ASSERT_EQ(ctx.added.size(), 2u);
  EXPECT_TRUE(IsMapped(lib));
  const colibri::Block& pack = *ctx.added[1].first;
  EXPECT_EQ(pack.type_name(), "battery");  // a virtual call into the plugin
  {
    colibri::testing::BlockHarness h(pack);
    h.SetStateDot("pack.soc", -1e-3);
    h.SetRef("motor1.throttle", 0.5);
    h.SetRef("motor1.current", 4.0);
    // (3): Q soc' + I_bus with Q = 2 A h = 7200 C, I_bus = 0.5 * 4 = 2 A: -7.2 + 2 = -5.2 A.
    EXPECT_NEAR(h.Residual()[0], 7200.0 * -1e-3 + 2.0, 1e-12);
  }
  ctx.added.clear();  // the last objects made from it
  EXPECT_FALSE(IsMapped(lib));
}

TEST(PluginRegistry, ADescriptionFolderProvidesTheElementsTheDescriptionUses) {
  const std::string lib = BatteryCopy("desc_elements");
  const std::string dir = fs::path(lib).parent_path().string();
  // The description uses <colibri:battery> but no esc_dc_motor: the kind only.
  const PluginRegistry kinds({PluginFolder(dir, PluginOrigin::kDescription, {}, {"colibri:battery"})});
  ASSERT_EQ(kinds.Kinds().size(), 1u);
  EXPECT_EQ(kinds.Kinds()[0].origin, PluginOrigin::kDescription);
  EXPECT_TRUE(kinds.Models().empty());
  COLIBRI_EXPECT_THROW_WITH(kinds.Find("esc_dc_motor"), ConfigError, "no plugin provides",
                            "the description's folder, for <colibri:battery>");
  // It names the model but not the element: the model only.
  const PluginRegistry models({PluginFolder(dir, PluginOrigin::kDescription, {"esc_dc_motor"}, {})});
  EXPECT_EQ(models.Models().size(), 1u);
  EXPECT_TRUE(models.Kinds().empty());
  // Neither: ignored, listed with what it provides.
  const PluginRegistry neither({PluginFolder(dir, PluginOrigin::kDescription)});
  ASSERT_EQ(neither.ignored().size(), 1u);
  ExpectContains(neither.ignored()[0],
                 {lib, "(provides esc_dc_motor, <colibri:battery>; the description names none"});
  // What a description file names: its model attributes and the elements
  // that are not built in (not <colibri:propulsion>: its models say it).
  const std::string urdf = dir + "/pack.urdf";
  std::ofstream(urdf) << R"(<?xml version="1.0"?>
<robot name="r" xmlns:colibri="https://colibri.invalid/urdf/1">
  <colibri:propulsion name="motor1" rotor="rotor1" model="esc_dc_motor"/>
  <colibri:battery name="pack" loads="motor1"/>
</robot>
)";
  const std::vector<PluginFolder> path = colibri::DescriptionPluginSearchPath(urdf);
  ASSERT_FALSE(path.empty());
  const PluginFolder& last = path.back();
  EXPECT_EQ(last.dir, dir);
  EXPECT_EQ(last.origin, PluginOrigin::kDescription);
  EXPECT_EQ(last.models, std::vector<std::string>{"esc_dc_motor"});
  EXPECT_EQ(last.elements, std::vector<std::string>{"colibri:battery"});
}

TEST(PluginRegistry, DuplicateKindsFollowTheRulesOfModels) {
  const std::string a = BatteryCopy("dup_kind_a");
  const std::string b = BatteryCopy("dup_kind_b");
  const std::string da = fs::path(a).parent_path().string(), db = fs::path(b).parent_path().string();
  // Next to libcolibri and a description's folder: nothing orders them.
  const PluginRegistry conflict({PluginFolder(da, PluginOrigin::kNextToLibrary),
                                 PluginFolder(db, PluginOrigin::kDescription, {}, {"colibri:battery"})});
  ASSERT_EQ(conflict.conflicts().size(), 1u);
  ExpectContains(conflict.conflicts()[0],
                 {"the kind <colibri:battery> is provided by two libraries", a, b});
  COLIBRI_EXPECT_THROW_WITH(conflict.FindKind("colibri:battery", ""), ConfigError,
                            "two libraries", a.c_str(), b.c_str());
  ASSERT_EQ(conflict.Kinds().size(), 1u);
  EXPECT_EQ(conflict.Kinds()[0].duplicates.size(), 1u);
  // The second's folder on COLIBRI_PLUGIN_PATH, searched first: a warning, and it is used.
  const PluginRegistry ordered(
      {PluginFolder(db, PluginOrigin::kPluginPath), PluginFolder(da, PluginOrigin::kNextToLibrary)});
  EXPECT_TRUE(ordered.conflicts().empty());
  bool warned = false;
  for (const auto& w : ordered.warnings())
    warned |= w.find("the kind <colibri:battery> is provided by " + b) != std::string::npos &&
              w.find("using " + b) != std::string::npos;
  EXPECT_TRUE(warned);
  EXPECT_EQ(ordered.Kinds()[0].library, b);
}

// ---- 4. the manifest writer ---------------------------------------------------------------------

TEST(PluginManifestTool, WritesTheManifestBesideTheLibraryOrPrintsIt) {
  const std::string dir = ScratchDir("tool");
  const std::string lib = dir + "/" + kBatteryFile;
  fs::copy_file(plugin_test::BatteryPluginLib(), lib);
  const ToolRun w = RunTool("'" + lib + "'");
  EXPECT_EQ(w.status, 0) << w.out;
  const std::string written = colibri::PluginManifestPath(lib);
  ASSERT_TRUE(fs::exists(written));
  // The same text as the build's (the same library).
  EXPECT_EQ(ReadText(written), ReadText(colibri::PluginManifestPath(plugin_test::BatteryPluginLib())));
  EXPECT_TRUE(PluginRegistry({dir}).problems().empty());
  const ToolRun p = RunTool("--print '" + lib + "'");
  EXPECT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(p.out, ReadText(written));
  // To another file.
  const ToolRun o = RunTool("'" + lib + "' '" + dir + "/other.json'");
  EXPECT_EQ(o.status, 0) << o.out;
  EXPECT_EQ(ReadText(dir + "/other.json"), ReadText(written));
}

TEST(PluginManifestTool, RefusesALibraryThisColibriCannotUse) {
  const std::string broken = COLIBRI_BROKEN_PLUGIN_DIR;
  const ToolRun jet = RunTool("'" + broken + "/libcolibri_broken_jet_size.so'");
  EXPECT_EQ(jet.status, 1) << jet.out;
  ExpectContains(jet.out, {"libcolibri_broken_jet_size.so", "ABI mismatch", "sizeof(Jet)"});
  EXPECT_FALSE(fs::exists(broken + "/libcolibri_broken_jet_size.manifest.json"));
  const ToolRun entry = RunTool("'" + broken + "/libcolibri_broken_no_entry.so'");
  EXPECT_EQ(entry.status, 1) << entry.out;
  ExpectContains(entry.out, {"exports no symbol 'colibri_plugin_manifest_v1'"});
  const ToolRun none = RunTool("");
  EXPECT_EQ(none.status, 2) << none.out;
  ExpectContains(none.out, {"no LIBRARY given", "usage: colibri-plugin-manifest LIBRARY [OUTPUT]"});
}

}  // namespace
