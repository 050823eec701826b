#pragma once
// Helpers shared by the plugin tests (plugin_loader_test.cpp,
// throttle_input_test.cpp). The folders come from tests/CMakeLists.txt:
//   COLIBRI_LIBRARY_DIR       where this build writes libcolibri
//   COLIBRI_BUILD_DIR         the build tree
//   COLIBRI_BROKEN_PLUGIN_DIR the deliberately broken plugins (tests/plugin/broken)
//   COLIBRI_INPUT_PLUGIN_DIR  the throttle/current-input plugin (tests/plugin/throttle)
//   COLIBRI_BATTERY_PLUGIN_DIR the battery example's plugin (tests/plugin/battery)
// The last three are never on the default search path.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <string>

#if !defined(COLIBRI_LIBRARY_DIR) || !defined(COLIBRI_BUILD_DIR) || \
    !defined(COLIBRI_BROKEN_PLUGIN_DIR) || !defined(COLIBRI_INPUT_PLUGIN_DIR) || \
    !defined(COLIBRI_BATTERY_PLUGIN_DIR)
#error "the plugin tests need the folders tests/CMakeLists.txt defines"
#endif

namespace plugin_test {

namespace fs = std::filesystem;

/// The plugin folder of this build: next to the libcolibri the test links,
/// whose folder CMake knows ($<TARGET_FILE_DIR:colibri>).
inline std::string BuildPluginDir() {
  return fs::weakly_canonical(fs::path(COLIBRI_LIBRARY_DIR) / "colibri" / "plugins").string();
}

/// The library of the throttle/current-input test plugin.
inline std::string InputPluginLib() {
  return std::string(COLIBRI_INPUT_PLUGIN_DIR) + "/libcolibri_test_input_motors.so";
}

/// Copies a plugin library to `to` (a file path) with its manifest, if it has
/// one, beside it (a plugin is the two files: colibri uses no library without
/// its manifest). Returns `to`.
inline std::string CopyPlugin(const std::string& from, const std::string& to) {
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  auto manifest = [](const std::string& lib) {
    const fs::path p(lib);
    return (p.parent_path() / (p.stem().string() + ".manifest.json")).string();
  };
  if (fs::exists(manifest(from)))
    fs::copy_file(manifest(from), manifest(to), fs::copy_options::overwrite_existing);
  return to;
}

/// The library of the battery example's plugin (<colibri:battery>, esc_dc_motor).
inline std::string BatteryPluginLib() {
  return std::string(COLIBRI_BATTERY_PLUGIN_DIR) + "/libcolibri_battery.so";
}

/// A fresh empty folder below the test's temporary directory.
inline std::string ScratchDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("colibri_plugin_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return fs::weakly_canonical(d).string();
}

/// Restores COLIBRI_PLUGIN_PATH when a test ends.
class PluginPathGuard {
 public:
  PluginPathGuard() {
    if (const char* v = std::getenv("COLIBRI_PLUGIN_PATH")) saved_ = v, had_ = true;
  }
  ~PluginPathGuard() {
    if (had_)
      setenv("COLIBRI_PLUGIN_PATH", saved_.c_str(), 1);
    else
      unsetenv("COLIBRI_PLUGIN_PATH");
  }
  PluginPathGuard(const PluginPathGuard&) = delete;
  PluginPathGuard& operator=(const PluginPathGuard&) = delete;

 private:
  std::string saved_;
  bool had_ = false;
};

/// Expects `text` to contain every fragment.
inline void ExpectContains(const std::string& text, std::initializer_list<std::string> fragments) {
  for (const auto& f : fragments)
    EXPECT_NE(text.find(f), std::string::npos) << "missing '" << f << "' in:\n" << text;
}

/// Number of times `what` occurs in `text`.
inline int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

struct CliRun {
  int status = -1;
  std::string out;  ///< stdout and stderr together
};

/// Runs the colibri CLI of this build with `args` (a shell fragment), with the
/// environment of this process plus `env` ("NAME='value' ...", may be empty).
inline CliRun RunCli(const std::string& args, const std::string& env = "") {
  CliRun r;
  const std::string cmd = (env.empty() ? std::string() : "env " + env + " ") + "'" +
                          COLIBRI_CLI_PATH + "' " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), pipe)) > 0) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace plugin_test
