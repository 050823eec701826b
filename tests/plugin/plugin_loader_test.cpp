// The propulsion plugin loader (src/plugin/plugin_loader.cpp): the search path
// (COLIBRI_PLUGIN_PATH, next to libcolibri, a description's folder for the
// models it names) and nothing outside the build tree without
// COLIBRI_PLUGIN_PATH; duplicate model names (a warning when the user ordered
// them, else an error naming both files; the same file twice is no duplicate);
// refusing broken libraries with a message that names the file and the reason;
// the lifetime of plugin-made blocks; and the CLI's `plugins` command.
//
// Hermetic: every test that uses the default path sets or unsets
// COLIBRI_PLUGIN_PATH itself (and CTest unsets it, tests/CMakeLists.txt); the
// copies it makes live in scratch folders. The broken libraries are built from
// tests/plugin/broken/*.cpp into COLIBRI_BROKEN_PLUGIN_DIR and the
// throttle/current test plugin into COLIBRI_INPUT_PLUGIN_DIR (never into the
// default search path).

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "colibri/core/errors.hpp"
#include "colibri/plugin/plugin_abi.hpp"
#include "colibri/plugin/plugin_loader.hpp"
#include "colibri/plugin/plugin_manifest.hpp"
#include "colibri/testing/block_harness.hpp"
#include "colibri/version.hpp"
#include "plugin/plugin_test_support.hpp"
#include "support/matchers.hpp"

namespace {

namespace fs = std::filesystem;
using colibri::ConfigError;
using colibri::PluginModelInfo;
using colibri::PluginRegistry;
using plugin_test::BuildPluginDir;
using plugin_test::ExpectContains;
using plugin_test::PluginPathGuard;
using plugin_test::ScratchDir;

const std::string kBroken = COLIBRI_BROKEN_PLUGIN_DIR;

std::string BrokenLib(const std::string& stem) { return kBroken + "/libcolibri_" + stem + ".so"; }

const PluginModelInfo* FindInfo(const std::vector<PluginModelInfo>& models, const std::string& n) {
  for (const auto& m : models)
    if (m.name == n) return &m;
  return nullptr;
}

std::vector<std::string> ParamNames(const PluginModelInfo& m) {
  std::vector<std::string> out;
  for (const auto& p : m.params) out.push_back(p.name);
  return out;
}

colibri::PropulsionConfig MalpicaConfig() {
  colibri::PropulsionConfig c;
  c.name = "motor1";
  c.rotor = "rotor1";
  c.rotor_inertia = 0.0038;
  c.omega_nominal = 261.8;
  c.params = {{"Ke", 0.05}, {"Ra", 0.05}};
  return c;
}

// ----- 1. shipped plugins and the search path ------------------------------------

TEST(PluginRegistry, FindsTheShippedPluginsInTheDefaultSearchPath) {
  PluginPathGuard guard;
  unsetenv("COLIBRI_PLUGIN_PATH");
  const PluginRegistry reg(PluginRegistry::DefaultSearchPath());
  EXPECT_TRUE(reg.problems().empty()) << reg.problems().front();
  EXPECT_TRUE(reg.warnings().empty());
  EXPECT_TRUE(reg.conflicts().empty());
  const auto models = reg.Models();
  const PluginModelInfo* malpica = FindInfo(models, "malpica_dc_motor");
  const PluginModelInfo* ind = FindInfo(models, "dc_motor_inductance");
  ASSERT_NE(malpica, nullptr);
  ASSERT_NE(ind, nullptr);
  EXPECT_EQ(ParamNames(*malpica),
            (std::vector<std::string>{"Ke", "Ra", "B", "J", "gear_ratio", "motor_sense"}));
  EXPECT_EQ(ParamNames(*ind), (std::vector<std::string>{"Ke", "Ra", "La", "B", "J", "gear_ratio",
                                                        "motor_sense"}));
  // Required flags and dimensions as the models declare them.
  EXPECT_TRUE(malpica->params[0].required);                       // Ke
  EXPECT_EQ(malpica->params[0].dimension, colibri::Dimension::kBackEmf);
  EXPECT_TRUE(malpica->params[1].required);                       // Ra
  EXPECT_FALSE(malpica->params[4].required);                      // gear_ratio
  EXPECT_DOUBLE_EQ(malpica->params[4].default_value, 1.0);        // r = 1 by default
  EXPECT_FALSE(malpica->params[5].required);                      // motor_sense
  EXPECT_EQ(malpica->params[5].dimension, colibri::Dimension::kNone);
  EXPECT_DOUBLE_EQ(malpica->params[5].default_value, 1.0);        // s = +1: same sense
  EXPECT_FALSE(ind->params[6].required);                          // motor_sense
  EXPECT_DOUBLE_EQ(ind->params[6].default_value, 1.0);
  EXPECT_TRUE(ind->params[2].required);                           // La
  EXPECT_EQ(ind->params[2].dimension, colibri::Dimension::kInductance);
  // Both read an armature voltage of either sign (their Input(), plugins/*/*.cpp).
  for (const PluginModelInfo* m : {malpica, ind}) {
    EXPECT_EQ(m->input.name, "voltage");
    EXPECT_EQ(m->input.dimension, colibri::Dimension::kVoltage);
    EXPECT_EQ(m->input.min, -std::numeric_limits<double>::infinity());
    EXPECT_EQ(m->input.max, std::numeric_limits<double>::infinity());
  }
  // Found next to the libcolibri this test runs with, in this build tree.
  EXPECT_EQ(fs::path(malpica->library), fs::path(BuildPluginDir()) / "libcolibri_malpica_dc_motor.so");
  EXPECT_EQ(fs::path(ind->library), fs::path(BuildPluginDir()) / "libcolibri_dc_motor_inductance.so");
  EXPECT_EQ(malpica->origin, colibri::PluginOrigin::kNextToLibrary);
  EXPECT_TRUE(malpica->duplicates.empty());
  EXPECT_EQ(malpica->library_name, "malpica_dc_motor");
  EXPECT_EQ(malpica->version, "1.1.0");  // 1.1.0 added motor_sense
  // Find gives the same information.
  EXPECT_EQ(reg.Find("malpica_dc_motor").library, malpica->library);
}

TEST(PluginRegistry, NothingOutsideTheBuildTreeIsSearchedWithoutPluginPath) {
  // Hermetic: without COLIBRI_PLUGIN_PATH the default path is one folder, the
  // plugin folder next to this build's libcolibri (no install prefix, no
  // build folder compiled in), plus a description's folder when given.
  PluginPathGuard guard;
  unsetenv("COLIBRI_PLUGIN_PATH");
  const auto path = PluginRegistry::DefaultSearchPath();
  ASSERT_EQ(path.size(), 1u);
  EXPECT_EQ(path[0].dir, BuildPluginDir());
  EXPECT_EQ(path[0].origin, colibri::PluginOrigin::kNextToLibrary);
  EXPECT_EQ(PluginRegistry::NextToLibraryDir(), BuildPluginDir());
  const std::string build = fs::weakly_canonical(COLIBRI_BUILD_DIR).string() + "/";
  EXPECT_EQ(path[0].dir.rfind(build, 0), 0u) << path[0].dir << " is not in " << build;
  // Every library the registry uses comes from there.
  const PluginRegistry reg(path);
  ASSERT_FALSE(reg.Models().empty());
  for (const auto& m : reg.Models())
    EXPECT_EQ(fs::path(m.library).parent_path(), fs::path(BuildPluginDir())) << m.library;
}

TEST(PluginRegistry, PluginPathFoldersComeFirst) {
  PluginPathGuard guard;
  unsetenv("COLIBRI_PLUGIN_PATH");
  const auto base = PluginRegistry::DefaultSearchPath("/some/aircraft/dir", {"my_motor"});
  // Next to libcolibri, then the description's folder for the models it names.
  ASSERT_EQ(base.size(), 2u);
  EXPECT_EQ(base[0].dir, BuildPluginDir());
  EXPECT_EQ(base[1].dir, "/some/aircraft/dir");
  EXPECT_EQ(base[1].origin, colibri::PluginOrigin::kDescription);
  EXPECT_EQ(base[1].models, std::vector<std::string>{"my_motor"});

  // A copy of the malpica plugin in a folder named by COLIBRI_PLUGIN_PATH: it is
  // searched first, so its copy is the one used.
  const std::string shipped = BuildPluginDir() + "/libcolibri_malpica_dc_motor.so";
  const std::string extra = ScratchDir("path_first");
  const std::string copy = extra + "/libcolibri_malpica_dc_motor.so";
  plugin_test::CopyPlugin(shipped, copy);
  const std::string second = ScratchDir("path_second");
  setenv("COLIBRI_PLUGIN_PATH", (extra + ":" + second).c_str(), 1);

  const auto path = PluginRegistry::DefaultSearchPath("/some/aircraft/dir", {"my_motor"});
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[0].dir, extra);
  EXPECT_EQ(path[0].origin, colibri::PluginOrigin::kPluginPath);
  EXPECT_EQ(path[1].dir, second);
  EXPECT_EQ(path[2].dir, base[0].dir);
  EXPECT_EQ(path[3].dir, base[1].dir);

  const PluginRegistry reg(PluginRegistry::DefaultSearchPath());
  ASSERT_EQ(reg.search_path().size(), 3u);  // extra, second, next to libcolibri
  const PluginModelInfo found = reg.Find("malpica_dc_motor");
  EXPECT_EQ(found.library, copy);
  EXPECT_EQ(found.origin, colibri::PluginOrigin::kPluginPath);
  // The model is listed once; the shipped copy is its duplicate, not used,
  // and a warning (not an error: the user set the order) names both.
  int listed = 0;
  for (const auto& m : reg.Models()) listed += (m.name == "malpica_dc_motor");
  EXPECT_EQ(listed, 1);
  ASSERT_EQ(found.duplicates.size(), 1u);
  EXPECT_NE(found.duplicates[0].find(shipped), std::string::npos) << found.duplicates[0];
  EXPECT_TRUE(found.conflict.empty());
  EXPECT_TRUE(reg.conflicts().empty());
  ASSERT_EQ(reg.warnings().size(), 1u);
  ExpectContains(reg.warnings()[0], {"'malpica_dc_motor'", copy.c_str(), shipped.c_str(),
                  ("using " + copy).c_str()});
  // The library used is the one Create builds from: it works.
  const colibri::BlockPtr b = reg.Create("malpica_dc_motor", MalpicaConfig());
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->type_name(), "malpica_dc_motor");
}

TEST(PluginRegistry, DuplicateWithoutAnOrderIsAnErrorNamingBothFiles) {
  // Two copies, one next to libcolibri, one in a description's folder that
  // names the model: neither came through COLIBRI_PLUGIN_PATH, so nothing says
  // which is meant. The scan lists the conflict; asking for the model throws
  // it; the other models stay usable.
  const std::string lib_dir = ScratchDir("conflict_lib");
  const std::string desc_dir = ScratchDir("conflict_desc");
  for (const char* stem : {"malpica_dc_motor", "dc_motor_inductance"})
    plugin_test::CopyPlugin(BuildPluginDir() + "/libcolibri_" + stem + ".so",
                  lib_dir + "/libcolibri_" + stem + ".so");
  plugin_test::CopyPlugin(BuildPluginDir() + "/libcolibri_malpica_dc_motor.so",
                desc_dir + "/libcolibri_malpica_dc_motor.so");
  const std::string a = lib_dir + "/libcolibri_malpica_dc_motor.so";
  const std::string b = desc_dir + "/libcolibri_malpica_dc_motor.so";
  std::unique_ptr<PluginRegistry> reg;
  ASSERT_NO_THROW(reg = std::make_unique<PluginRegistry>(std::vector<colibri::PluginFolder>{
                      {lib_dir, colibri::PluginOrigin::kNextToLibrary},
                      {desc_dir, colibri::PluginOrigin::kDescription, {"malpica_dc_motor"}}}));
  EXPECT_TRUE(reg->warnings().empty());
  ASSERT_EQ(reg->conflicts().size(), 1u);
  ExpectContains(reg->conflicts()[0], {"'malpica_dc_motor'", a.c_str(), b.c_str(),
                  "COLIBRI_PLUGIN_PATH"});
  int listed = 0;
  for (const auto& m : reg->Models()) listed += (m.name == "malpica_dc_motor");
  EXPECT_EQ(listed, 1);
  COLIBRI_EXPECT_THROW_WITH(reg->Find("malpica_dc_motor"), ConfigError, "two libraries", a.c_str(),
                            b.c_str());
  COLIBRI_EXPECT_THROW_WITH(reg->Create("malpica_dc_motor", MalpicaConfig()), ConfigError,
                            "two libraries", a.c_str(), b.c_str());
  EXPECT_NO_THROW(reg->Find("dc_motor_inductance"));
  // The listing shows it as an error, naming both files.
  const std::string text = colibri::DescribePlugins(*reg);
  ExpectContains(text, {"error: ", a.c_str(), b.c_str(), "CONFLICT"});

  // The same two copies with the description's folder on COLIBRI_PLUGIN_PATH
  // instead (searched first): a warning, and its copy is used.
  const PluginRegistry ordered({{desc_dir, colibri::PluginOrigin::kPluginPath},
                                {lib_dir, colibri::PluginOrigin::kNextToLibrary}});
  EXPECT_TRUE(ordered.conflicts().empty());
  ASSERT_EQ(ordered.warnings().size(), 1u);
  ExpectContains(ordered.warnings()[0], {"using " + b, a});
  EXPECT_EQ(ordered.Find("malpica_dc_motor").library, b);
}

TEST(PluginRegistry, SameFileReachedTwiceIsNotADuplicate) {
  // One library reached four ways: its folder twice, a symbolic link to the
  // folder, and a symbolic link to the file in another folder. All with an
  // origin for which a real duplicate would be an error.
  const std::string dir = ScratchDir("same_file");
  const std::string lib = dir + "/libcolibri_malpica_dc_motor.so";
  plugin_test::CopyPlugin(BuildPluginDir() + "/libcolibri_malpica_dc_motor.so", lib);
  const std::string links = ScratchDir("same_file_links");
  fs::create_directory_symlink(dir, links + "/folder");
  fs::create_symlink(lib, links + "/libcolibri_malpica_dc_motor.so");
  const auto o = colibri::PluginOrigin::kNextToLibrary;
  const PluginRegistry reg({{dir, o}, {dir, o}, {links + "/folder", o}, {links, o}});
  EXPECT_TRUE(reg.conflicts().empty());
  EXPECT_TRUE(reg.warnings().empty());
  ASSERT_EQ(reg.Models().size(), 1u);
  EXPECT_TRUE(reg.Models()[0].duplicates.empty());
  EXPECT_EQ(reg.Find("malpica_dc_motor").library, lib);
  // Loading it again by another path is not a duplicate either.
  PluginRegistry again({{dir, o}});
  EXPECT_NO_THROW(again.LoadLibrary(links + "/libcolibri_malpica_dc_motor.so"));
  EXPECT_TRUE(again.warnings().empty());
  EXPECT_EQ(again.Models().size(), 1u);
}

// Whether the library at `path` is currently mapped in this process.
bool IsLoaded(const std::string& path) {
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (h) dlclose(h);  // undo the reference RTLD_NOLOAD took
  return h != nullptr;
}

TEST(PluginRegistry, DescriptionFolderIsSearchedOnlyForTheModelsItNames) {
  // A description's folder holding a private copy of malpica (also shipped
  // next to libcolibri) and the throttle/current test library, for a
  // description that names test_throttle_motor only.
  const std::string dir = ScratchDir("desc_only_named");
  const std::string malpica = dir + "/libcolibri_malpica_dc_motor.so";
  const std::string inputs = dir + "/libcolibri_test_input_motors.so";
  plugin_test::CopyPlugin(BuildPluginDir() + "/libcolibri_malpica_dc_motor.so", malpica);
  plugin_test::CopyPlugin(plugin_test::InputPluginLib(), inputs);
  const PluginRegistry reg(PluginRegistry::DefaultSearchPath(dir, {"test_throttle_motor"}));
  // The malpica copy provides no model the description names: ignored, closed,
  // so no conflict with the shipped one.
  EXPECT_TRUE(reg.conflicts().empty());
  EXPECT_TRUE(reg.warnings().empty());
  ASSERT_EQ(reg.ignored().size(), 1u);
  ExpectContains(reg.ignored()[0], {malpica.c_str(), "malpica_dc_motor"});
  EXPECT_FALSE(IsLoaded(malpica));
  EXPECT_EQ(reg.Find("malpica_dc_motor").origin, colibri::PluginOrigin::kNextToLibrary);
  // The named model is used from there; the library's other model is not.
  const PluginModelInfo t = reg.Find("test_throttle_motor");
  EXPECT_EQ(t.library, inputs);
  EXPECT_EQ(t.origin, colibri::PluginOrigin::kDescription);
  EXPECT_EQ(FindInfo(reg.Models(), "test_current_motor"), nullptr);
  COLIBRI_EXPECT_THROW_WITH(reg.Find("test_current_motor"), ConfigError, "no plugin provides",
                            "the description's folder, for test_throttle_motor");
  // The listing says which models that folder is searched for.
  ExpectContains(colibri::DescribePlugins(reg),
                 {dir + "  [the description's folder; only for the models it names: "
                        "test_throttle_motor]",
                  "ignored: " + malpica});
}

// ----- 2. broken libraries -----------------------------------------------------------

TEST(PluginLoader, LibraryWithoutEntrySymbolIsRefused) {
  PluginRegistry reg({});
  const std::string lib = BrokenLib("broken_no_entry");
  ASSERT_TRUE(fs::exists(lib)) << lib;
  COLIBRI_EXPECT_THROW_WITH(reg.LoadLibrary(lib), ConfigError, lib.c_str(),
                            "exports no symbol 'colibri_plugin_manifest_v1'");
  EXPECT_TRUE(reg.Models().empty());
}

TEST(PluginLoader, AbiVersionMismatchIsRefused) {
  PluginRegistry reg({});
  const std::string lib = BrokenLib("broken_abi_version");
  // The library says 99, this host COLIBRI_PLUGIN_ABI_VERSION = 4 (bumped for
  // the component kinds, plugin_abi.hpp). It has no manifest (the writer
  // refuses it): LoadLibrary reads the live one.
  static_assert(COLIBRI_PLUGIN_ABI_VERSION == 4, "update the expected message");
  COLIBRI_EXPECT_THROW_WITH(reg.LoadLibrary(lib), ConfigError, lib.c_str(), "ABI mismatch",
                            "ABI version (plugin 99, host 4)");
  EXPECT_TRUE(reg.Models().empty());
}

TEST(PluginLoader, JetSizeMismatchIsRefused) {
  PluginRegistry reg({});
  const std::string lib = BrokenLib("broken_jet_size");
  // The library's stamp has sizeof(Jet) + 8 (tests/plugin/broken/jet_size.cpp).
  const std::string want = "sizeof(Jet) (plugin " + std::to_string(sizeof(colibri::Jet) + 8) +
                           ", host " + std::to_string(sizeof(colibri::Jet)) + ")";
  COLIBRI_EXPECT_THROW_WITH(reg.LoadLibrary(lib), ConfigError, lib.c_str(), "ABI mismatch",
                            want.c_str());
  // Only that field differs: no other field is reported.
  try {
    reg.LoadLibrary(lib);
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find("alignof(Jet)"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("ABI version"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("compiler"), std::string::npos) << msg;
  }
  EXPECT_TRUE(reg.Models().empty());
}

TEST(PluginLoader, EmptyInputRangeIsRefused) {
  PluginRegistry reg({});
  const std::string lib = BrokenLib("broken_input");
  // tests/plugin/broken/input_range.cpp declares the throttle range [1, 0].
  COLIBRI_EXPECT_THROW_WITH(reg.LoadLibrary(lib), ConfigError, lib.c_str(),
                            "'backwards_throttle_motor'", "declares the input range [1, 0]",
                            "min must be smaller than max");
  EXPECT_TRUE(reg.Models().empty());
}

TEST(PluginLoader, ModelWithoutInputDeclarationReadsAVoltage) {
  // broken_throwing's model (tests/plugin/broken/throwing.cpp) has no Input():
  // COLIBRI_PLUGIN_MODEL gives it VoltageInput(), "<name>.voltage" in V, any
  // value — source compatibility with models written before the declaration.
  PluginRegistry reg({});
  ASSERT_NO_THROW(reg.LoadLibrary(BrokenLib("broken_throwing")));
  const PluginModelInfo m = reg.Find("throwing_motor");
  EXPECT_EQ(m.input.name, "voltage");
  EXPECT_EQ(m.input.dimension, colibri::Dimension::kVoltage);
  EXPECT_EQ(m.input.min, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.input.max, std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.input.Describe(), "voltage [V], any value");
}

TEST(PluginLoader, ThrowingConstructorIsReportedNotFatal) {
  PluginRegistry reg({});
  const std::string lib = BrokenLib("broken_throwing");
  ASSERT_NO_THROW(reg.LoadLibrary(lib));  // its manifest is fine
  ASSERT_EQ(reg.Models().size(), 1u);
  EXPECT_EQ(reg.Models()[0].name, "throwing_motor");
  colibri::PropulsionConfig c = MalpicaConfig();
  c.params = {};  // valid for this model (its only parameter K is optional)
  COLIBRI_EXPECT_THROW_WITH(reg.Create("throwing_motor", c), ConfigError,
                            "throwing_motor refuses to be built (deliberately)", lib.c_str());
  // Parameter validation in the base class also comes back as a message.
  c.params = {{"nonsense", 1.0}};
  COLIBRI_EXPECT_THROW_WITH(reg.Create("throwing_motor", c), ConfigError,
                            "unknown parameter 'nonsense'", "accepted: K");
}

TEST(PluginLoader, UnloadableFileIsRefused) {
  const std::string dir = ScratchDir("garbage");
  const std::string lib = dir + "/libcolibri_garbage.so";
  std::ofstream(lib) << "this is not an ELF shared object\n";
  PluginRegistry reg({});
  COLIBRI_EXPECT_THROW_WITH(reg.LoadLibrary(lib), ConfigError, lib.c_str(),
                            "cannot load the plugin library");
  // A path that does not exist at all, likewise.
  COLIBRI_EXPECT_THROW_WITH(reg.LoadLibrary(dir + "/libcolibri_missing.so"), ConfigError,
                            "libcolibri_missing.so", "cannot load the plugin library");
}

// The manifest a library with the model "broken_stamp_model" of
// tests/plugin/broken/stamp_manifest.hpp would have, altered by `alter`,
// written beside `lib` (the writer refuses those libraries: their stamps or
// inputs are wrong, which is what these manifests say).
template <class Alter>
void WriteBrokenManifest(const std::string& lib, Alter alter) {
  colibri::PluginManifest m;
  m.library = "broken_stamp";
  m.version = "0";
  m.file = fs::path(lib).filename().string();
  m.stamp = colibri::internal::MakeStamp();
  colibri::PluginManifest::Model model;
  model.name = "broken_stamp_model";
  model.input = {"voltage", colibri::Dimension::kVoltage, -std::numeric_limits<double>::infinity(),
                 std::numeric_limits<double>::infinity(), "input voltage"};
  m.models.push_back(model);
  alter(m);
  std::ofstream(colibri::PluginManifestPath(lib)) << colibri::PluginManifestToJson(m);
}

TEST(PluginRegistry, ScanningRecordsBrokenLibrariesAsProblems) {
  // The broken folder plus a garbage file, scanned: no exception, one problem
  // per unusable library, the usable one (throwing_motor) listed. The scan
  // reads manifests only: the reasons are those the manifests give (another
  // ABI version, another sizeof(Jet), an empty input range) or that there is
  // no manifest (the library without an entry symbol, the garbage file: the
  // build writes none for them).
  const std::string dir = ScratchDir("scan");
  for (const char* stem : {"broken_no_entry", "broken_abi_version", "broken_jet_size",
                           "broken_throwing", "broken_input"})
    plugin_test::CopyPlugin(BrokenLib(stem), dir + "/libcolibri_" + std::string(stem) + ".so");
  WriteBrokenManifest(dir + "/libcolibri_broken_abi_version.so",
                      [](colibri::PluginManifest& m) { m.stamp.abi_version = 99; });
  WriteBrokenManifest(dir + "/libcolibri_broken_jet_size.so",
                      [](colibri::PluginManifest& m) { m.stamp.jet_size += 8; });
  WriteBrokenManifest(dir + "/libcolibri_broken_input.so", [](colibri::PluginManifest& m) {
    m.models[0].input = {"throttle", colibri::Dimension::kNone, 1.0, 0.0, "min > max"};
  });
  std::ofstream(dir + "/libcolibri_garbage.so") << "garbage\n";
  std::ofstream(dir + "/not_a_plugin.so") << "ignored: not named libcolibri_*\n";

  std::unique_ptr<PluginRegistry> reg;
  ASSERT_NO_THROW(reg = std::make_unique<PluginRegistry>(std::vector<colibri::PluginFolder>{dir}));
  const auto& problems = reg->problems();
  ASSERT_EQ(problems.size(), 5u);
  auto problem_of = [&](const std::string& file) -> std::string {
    for (const auto& p : problems)
      if (p.find(file) != std::string::npos) return p;
    return "";
  };
  EXPECT_NE(problem_of("libcolibri_broken_no_entry.so").find("no plugin manifest beside it"),
            std::string::npos);
  EXPECT_NE(problem_of("libcolibri_broken_abi_version.so").find("ABI version (plugin 99, host 4)"),
            std::string::npos);
  EXPECT_NE(problem_of("libcolibri_broken_input.so").find("input range [1, 0]"), std::string::npos);
  EXPECT_NE(problem_of("libcolibri_broken_jet_size.so").find("sizeof(Jet)"), std::string::npos);
  EXPECT_NE(problem_of("libcolibri_garbage.so").find("no plugin manifest beside it"),
            std::string::npos);
  EXPECT_EQ(problem_of("not_a_plugin.so"), "");
  ASSERT_EQ(reg->Models().size(), 1u);
  EXPECT_EQ(reg->Models()[0].name, "throwing_motor");
  EXPECT_TRUE(reg->loaded().empty());  // scanning opened nothing

  // Find of an unknown model explains: where it looked, what it found, and what
  // it could not use.
  COLIBRI_EXPECT_THROW_WITH(reg->Find("warp_drive"), ConfigError, "'warp_drive'", "looked in:",
                            dir.c_str(), "COLIBRI_PLUGIN_PATH", "models found:", "throwing_motor",
                            "could not use", "libcolibri_broken_no_entry.so",
                            "libcolibri_broken_abi_version.so", "libcolibri_broken_jet_size.so",
                            "libcolibri_garbage.so", "ABI mismatch", "no plugin manifest");
  // Create of an unknown model gives the same explanation.
  COLIBRI_EXPECT_THROW_WITH(reg->Create("warp_drive", MalpicaConfig()), ConfigError,
                            "'warp_drive'", "looked in:", "could not use");
}

TEST(PluginRegistry, FindInAnEmptyFolderSaysNoneFound) {
  const std::string dir = ScratchDir("empty");
  const PluginRegistry reg({dir, dir + "/does_not_exist"});
  EXPECT_TRUE(reg.problems().empty());
  COLIBRI_EXPECT_THROW_WITH(reg.Find("malpica_dc_motor"), ConfigError, "looked in:", dir.c_str(),
                            "does_not_exist", "models found: none");
}

// ----- 3. lifetime -------------------------------------------------------------------

TEST(PluginRegistry, BlockKeepsItsLibraryLoadedAfterTheRegistryIsGone) {
  // A private copy of the plugin, so that no other registry in this process
  // holds the same library.
  const std::string dir = ScratchDir("lifetime");
  const std::string lib = dir + "/libcolibri_malpica_dc_motor.so";
  plugin_test::CopyPlugin(BuildPluginDir() + "/libcolibri_malpica_dc_motor.so", lib);
  ASSERT_FALSE(IsLoaded(lib));
  colibri::BlockPtr block;
  {
    PluginRegistry reg({dir});
    ASSERT_TRUE(reg.problems().empty());
    block = reg.Create("malpica_dc_motor", MalpicaConfig());
    ASSERT_NE(block, nullptr);
    EXPECT_TRUE(IsLoaded(lib));
  }
  // The registry is gone; the block still holds its library.
  EXPECT_TRUE(IsLoaded(lib));
  EXPECT_EQ(block->type_name(), "malpica_dc_motor");  // virtual call into the plugin
  {
    colibri::testing::BlockHarness h(*block);
    h.SetRef("motor1.voltage", 14.0);
    h.SetRef("rotor1.torque", 1.0);
    h.SetState("motor1.omega", 200.0);
    h.SetStateDot("motor1.omega", 0.0);
    // r = −[(K_e/R_a)(V − K_e Ω) − Q] (B = 0, r = 1, defaults):
    //   (0.05/0.05)(14 − 10) − 1 = 3 N m ⇒ r = −3 N m (hand); rounding only.
    EXPECT_NEAR(h.Residual()[0], -3.0, 1e-12);
    EXPECT_NEAR(h.Output("motor1.current"), 80.0, 1e-12);  // (14 − 10)/0.05 A
  }
  // Destroy it by replacing the BlockPtr (its deleter, which holds the library,
  // goes with it; BlockPtr::reset() alone would run the plugin's destroy but
  // keep the deleter, and so the library, until the BlockPtr itself dies).
  block = colibri::BlockPtr();
  // The last reference is gone: the library is closed. (The shipped plugins
  // have hidden visibility: no STB_GNU_UNIQUE symbols pin them in memory.)
  EXPECT_FALSE(IsLoaded(lib));
}

TEST(PluginRegistry, ResetBlockPtrKeepsTheLibraryUntilThePointerDies) {
  // Documents the behaviour noted above (harmless: the library is unloaded
  // when the empty BlockPtr is destroyed).
  const std::string dir = ScratchDir("lifetime_reset");
  const std::string lib = dir + "/libcolibri_malpica_dc_motor.so";
  plugin_test::CopyPlugin(BuildPluginDir() + "/libcolibri_malpica_dc_motor.so", lib);
  {
    colibri::BlockPtr block = PluginRegistry({dir}).Create("malpica_dc_motor", MalpicaConfig());
    ASSERT_NE(block, nullptr);
    block.reset();
    EXPECT_EQ(block, nullptr);
    EXPECT_TRUE(IsLoaded(lib));  // the deleter still holds the library
  }
  EXPECT_FALSE(IsLoaded(lib));
}

// ----- 4. the CLI -----------------------------------------------------------------------

TEST(PluginCli, PluginsCommandListsTheShippedModelsOnceWithTheirInput) {
  PluginPathGuard guard;
  unsetenv("COLIBRI_PLUGIN_PATH");
  const plugin_test::CliRun r = plugin_test::RunCli("plugins");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string& out = r.out;
  // The version the build generated from project(colibri VERSION ...) into
  // colibri/version.hpp; the folder next to this build's libcolibri and where
  // it came from; each model's library, input and parameters.
  ExpectContains(out, {std::string("colibri ") + colibri::kVersion + "\n", "search path, in order:",
                       BuildPluginDir() + "  [next to libcolibri]",
                       "  malpica_dc_motor  (malpica_dc_motor 1.1.0, " + BuildPluginDir() +
                           "/libcolibri_malpica_dc_motor.so)",
                       "dc_motor_inductance", "input: <name>.voltage [V], any value", "Ke",
                       "[V*s/rad]", "Ra", "[ohm]", "gear_ratio", "(required)", "La", "[H]"});
  // Once each (it used to list every shipped model twice: the build folder
  // was compiled in as well as found next to libcolibri).
  EXPECT_EQ(plugin_test::Count(out, "  malpica_dc_motor  ("), 1) << out;
  EXPECT_EQ(plugin_test::Count(out, "  dc_motor_inductance  ("), 1) << out;
  EXPECT_EQ(plugin_test::Count(out, "[next to libcolibri]"), 1) << out;
  for (const char* absent : {"could not use", "warning:", "error:", "COLIBRI_PLUGIN_PATH]"})
    EXPECT_EQ(out.find(absent), std::string::npos) << "unexpected '" << absent << "' in:\n" << out;
}

TEST(PluginCli, PluginsCommandShowsPluginPathFoldersAndTheirDuplicatesAsWarnings) {
  PluginPathGuard guard;
  const std::string extra = ScratchDir("cli_path");
  const std::string copy = extra + "/libcolibri_malpica_dc_motor.so";
  plugin_test::CopyPlugin(BuildPluginDir() + "/libcolibri_malpica_dc_motor.so", copy);
  unsetenv("COLIBRI_PLUGIN_PATH");
  const plugin_test::CliRun r = plugin_test::RunCli("plugins", "COLIBRI_PLUGIN_PATH='" + extra + "'");
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string shipped = BuildPluginDir() + "/libcolibri_malpica_dc_motor.so";
  // The folder is listed first with its origin; the model once, from the copy
  // found through it, the shipped one as its unused duplicate; a warning names
  // both and the one used.
  ExpectContains(r.out, {extra + "  [COLIBRI_PLUGIN_PATH]",
                         "  malpica_dc_motor  (malpica_dc_motor 1.1.0, " + copy + ")",
                         "found: COLIBRI_PLUGIN_PATH",
                         "also provided by " + shipped + " (next to libcolibri): not used",
                         "warning: the propulsion model 'malpica_dc_motor' is provided by " + copy,
                         "using " + copy});
  EXPECT_LT(r.out.find(extra + "  [COLIBRI_PLUGIN_PATH]"), r.out.find("[next to libcolibri]"));
  EXPECT_EQ(plugin_test::Count(r.out, "  malpica_dc_motor  ("), 1) << r.out;
  EXPECT_EQ(r.out.find("error:"), std::string::npos) << r.out;
}

TEST(PluginCli, ConflictIsListedByPluginsAndStopsADescriptionThatUsesTheModel) {
  // A copy of malpica next to a copy of the TRV-80 stand (which names
  // malpica_dc_motor): the description's folder and the folder next to
  // libcolibri both provide it, and no COLIBRI_PLUGIN_PATH orders them.
  PluginPathGuard guard;
  unsetenv("COLIBRI_PLUGIN_PATH");
  const std::string dir = ScratchDir("cli_conflict");
  const std::string copy = dir + "/libcolibri_malpica_dc_motor.so";
  const std::string shipped = BuildPluginDir() + "/libcolibri_malpica_dc_motor.so";
  plugin_test::CopyPlugin(shipped, copy);
  const std::string stand = dir + "/stand.urdf";
  fs::copy_file(std::string(COLIBRI_SOURCE_DIR) +
                    "/examples/trv80_rotor_stand/trv80_rotor_stand.urdf",
                stand);
  // `colibri plugins` still lists everything (exit 0) and shows the conflict.
  const plugin_test::CliRun listing = plugin_test::RunCli("plugins '" + stand + "'");
  EXPECT_EQ(listing.status, 0) << listing.out;
  ExpectContains(listing.out,
                 {dir + "  [the description's folder; only for the models it names: "
                        "malpica_dc_motor]",
                  "also provided by " + copy + " (the description's folder): CONFLICT",
                  "error: the propulsion model 'malpica_dc_motor' is provided by two libraries, " +
                      shipped + " (next to libcolibri) and " + copy + " (the description's folder)"});
  // Using the description is an error naming both files, at the element.
  const plugin_test::CliRun info = plugin_test::RunCli("info '" + stand + "'");
  EXPECT_NE(info.status, 0) << info.out;
  ExpectContains(info.out, {stand + ":", "<colibri:propulsion name='motor1'>", "two libraries",
                            shipped, copy});
  // With the description's folder on COLIBRI_PLUGIN_PATH the user chose: the
  // stand trims (the copy is used, with a warning on stderr naming the one used).
  const plugin_test::CliRun chosen =
      plugin_test::RunCli("trim '" + stand + "' --target rotor1.rpm=2500 --out '" + dir + "/out'",
                          "COLIBRI_PLUGIN_PATH='" + dir + "'");
  EXPECT_EQ(chosen.status, 0) << chosen.out;
  ExpectContains(chosen.out, {"trim converged",
                              "colibri: warning: the propulsion model 'malpica_dc_motor' is provided by",
                              "using " + copy + ", the first in the order COLIBRI_PLUGIN_PATH sets"});
}

}  // namespace
