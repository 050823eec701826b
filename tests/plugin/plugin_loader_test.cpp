// The propulsion plugin loader (src/plugin/plugin_loader.cpp): finding the
// shipped plugins, COLIBRI_PLUGIN_PATH, refusing broken libraries with a
// message that names the file and the reason, the lifetime of plugin-made
// blocks, and the CLI's `plugins` command.
//
// The broken libraries are built from tests/plugin/broken/*.cpp into
// COLIBRI_BROKEN_PLUGIN_DIR (never into the default search path).

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "colibri/core/errors.hpp"
#include "colibri/plugin/plugin_abi.hpp"
#include "colibri/plugin/plugin_loader.hpp"
#include "colibri/testing/block_harness.hpp"
#include "support/matchers.hpp"

#ifndef COLIBRI_BROKEN_PLUGIN_DIR
#error "COLIBRI_BROKEN_PLUGIN_DIR must name the folder of the broken test plugins"
#endif

namespace {

namespace fs = std::filesystem;
using colibri::ConfigError;
using colibri::PluginModelInfo;
using colibri::PluginRegistry;

const std::string kBroken = COLIBRI_BROKEN_PLUGIN_DIR;

std::string BrokenLib(const std::string& stem) { return kBroken + "/libcolibri_" + stem + ".so"; }

// A fresh empty folder below the test's temporary directory.
std::string ScratchDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("colibri_plugin_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return fs::weakly_canonical(d).string();
}

// Restores COLIBRI_PLUGIN_PATH when a test ends.
class PluginPathGuard {
 public:
  PluginPathGuard() {
    if (const char* v = std::getenv("COLIBRI_PLUGIN_PATH")) saved_ = v, had_ = true;
  }
  ~PluginPathGuard() {
    if (had_) setenv("COLIBRI_PLUGIN_PATH", saved_.c_str(), 1);
    else unsetenv("COLIBRI_PLUGIN_PATH");
  }

 private:
  std::string saved_;
  bool had_ = false;
};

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
  EXPECT_EQ(fs::path(malpica->library).filename(), "libcolibri_malpica_dc_motor.so");
  EXPECT_EQ(fs::path(ind->library).filename(), "libcolibri_dc_motor_inductance.so");
  EXPECT_EQ(malpica->library_name, "malpica_dc_motor");
  EXPECT_EQ(malpica->version, "1.1.0");  // 1.1.0 added motor_sense
  // Find gives the same information.
  EXPECT_EQ(reg.Find("malpica_dc_motor").library, malpica->library);
}

TEST(PluginRegistry, PluginPathFoldersComeFirst) {
  PluginPathGuard guard;
  unsetenv("COLIBRI_PLUGIN_PATH");
  const std::vector<std::string> base = PluginRegistry::DefaultSearchPath("/some/aircraft/dir");
  ASSERT_FALSE(base.empty());
  EXPECT_EQ(base[0], "/some/aircraft/dir");  // the description's folder, then the installed ones

  // A copy of the malpica plugin in a folder named by COLIBRI_PLUGIN_PATH: it is
  // searched first, so its copy is the one Find returns.
  const std::string shipped =
      PluginRegistry(PluginRegistry::DefaultSearchPath()).Find("malpica_dc_motor").library;
  const std::string extra = ScratchDir("path_first");
  fs::copy_file(shipped, fs::path(extra) / "libcolibri_malpica_dc_motor.so");
  const std::string second = ScratchDir("path_second");
  setenv("COLIBRI_PLUGIN_PATH", (extra + ":" + second).c_str(), 1);

  const std::vector<std::string> path = PluginRegistry::DefaultSearchPath("/some/aircraft/dir");
  ASSERT_EQ(path.size(), base.size() + 2);
  EXPECT_EQ(path[0], extra);
  EXPECT_EQ(path[1], second);
  EXPECT_TRUE(std::equal(base.begin(), base.end(), path.begin() + 2));

  const PluginRegistry reg(PluginRegistry::DefaultSearchPath());
  EXPECT_EQ(reg.search_path()[0], extra);
  const PluginModelInfo found = reg.Find("malpica_dc_motor");
  EXPECT_EQ(fs::path(found.library).parent_path(), fs::path(extra));
  // Both copies are loaded (different files); the shipped one is listed after.
  int copies = 0;
  for (const auto& m : reg.Models()) copies += (m.name == "malpica_dc_motor");
  EXPECT_EQ(copies, 2);
  // The first library providing the model is the one Create uses: it works.
  const colibri::BlockPtr b = reg.Create("malpica_dc_motor", MalpicaConfig());
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->type_name(), "malpica_dc_motor");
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
  // The library says 99, this host COLIBRI_PLUGIN_ABI_VERSION = 2 (bumped for
  // the drive's angular momentum, plugin_abi.hpp).
  static_assert(COLIBRI_PLUGIN_ABI_VERSION == 2, "update the expected message");
  COLIBRI_EXPECT_THROW_WITH(reg.LoadLibrary(lib), ConfigError, lib.c_str(), "ABI mismatch",
                            "ABI version (plugin 99, host 2)");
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

TEST(PluginRegistry, ScanningRecordsBrokenLibrariesAsProblems) {
  // The broken folder plus the garbage file, scanned: no exception, one problem
  // per unusable library, the usable one (throwing_motor) listed.
  const std::string dir = ScratchDir("scan");
  for (const char* stem : {"broken_no_entry", "broken_abi_version", "broken_jet_size",
                           "broken_throwing"})
    fs::copy_file(BrokenLib(stem), fs::path(dir) / ("libcolibri_" + std::string(stem) + ".so"));
  std::ofstream(dir + "/libcolibri_garbage.so") << "garbage\n";
  std::ofstream(dir + "/not_a_plugin.so") << "ignored: not named libcolibri_*\n";

  std::unique_ptr<PluginRegistry> reg;
  ASSERT_NO_THROW(reg = std::make_unique<PluginRegistry>(std::vector<std::string>{dir}));
  const auto& problems = reg->problems();
  ASSERT_EQ(problems.size(), 4u);
  auto problem_of = [&](const std::string& file) -> std::string {
    for (const auto& p : problems)
      if (p.find(file) != std::string::npos) return p;
    return "";
  };
  EXPECT_NE(problem_of("libcolibri_broken_no_entry.so").find("exports no symbol"), std::string::npos);
  EXPECT_NE(problem_of("libcolibri_broken_abi_version.so").find("ABI version (plugin 99, host 2)"),
            std::string::npos);
  EXPECT_NE(problem_of("libcolibri_broken_jet_size.so").find("sizeof(Jet)"), std::string::npos);
  EXPECT_NE(problem_of("libcolibri_garbage.so").find("cannot load"), std::string::npos);
  EXPECT_EQ(problem_of("not_a_plugin.so"), "");
  ASSERT_EQ(reg->Models().size(), 1u);
  EXPECT_EQ(reg->Models()[0].name, "throwing_motor");

  // Find of an unknown model explains: where it looked, what it found, and what
  // it could not use.
  COLIBRI_EXPECT_THROW_WITH(reg->Find("warp_drive"), ConfigError, "'warp_drive'", "looked in:",
                            dir.c_str(), "COLIBRI_PLUGIN_PATH", "models found:", "throwing_motor",
                            "could not use", "libcolibri_broken_no_entry.so",
                            "libcolibri_broken_abi_version.so", "libcolibri_broken_jet_size.so",
                            "libcolibri_garbage.so", "ABI mismatch");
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

// Whether the library at `path` is currently mapped in this process.
bool IsLoaded(const std::string& path) {
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (h) dlclose(h);  // undo the reference RTLD_NOLOAD took
  return h != nullptr;
}

TEST(PluginRegistry, BlockKeepsItsLibraryLoadedAfterTheRegistryIsGone) {
  // A private copy of the plugin, so that no other registry in this process
  // holds the same library.
  const std::string dir = ScratchDir("lifetime");
  std::string lib;
  {
    const std::string shipped =
        PluginRegistry(PluginRegistry::DefaultSearchPath()).Find("malpica_dc_motor").library;
    lib = dir + "/libcolibri_malpica_dc_motor.so";
    fs::copy_file(shipped, lib);
  }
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
  fs::copy_file(PluginRegistry(PluginRegistry::DefaultSearchPath()).Find("malpica_dc_motor").library,
                lib);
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

TEST(PluginCli, PluginsCommandListsTheShippedModels) {
  PluginPathGuard guard;
  unsetenv("COLIBRI_PLUGIN_PATH");
  const std::string cmd = std::string("'") + COLIBRI_CLI_PATH + "' plugins 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) out.append(buf, n);
  const int status = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(status)) << out;
  EXPECT_EQ(WEXITSTATUS(status), 0) << out;
  for (const char* frag : {"search path:", "malpica_dc_motor", "dc_motor_inductance", "Ke",
                           "[V*s/rad]", "Ra", "[ohm]", "gear_ratio", "(required)", "La", "[H]"})
    EXPECT_NE(out.find(frag), std::string::npos) << "missing '" << frag << "' in:\n" << out;
  EXPECT_EQ(out.find("could not use"), std::string::npos) << out;
}

}  // namespace
