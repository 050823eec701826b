// colibri-plugin-manifest: writes a plugin library's declarative manifest
// (plugin_manifest.hpp) from its live one.
//
//     colibri-plugin-manifest LIBRARY [OUTPUT]
//     colibri-plugin-manifest --print LIBRARY
//
// Loads LIBRARY (a `libcolibri_<name>.so` made with COLIBRI_PLUGIN), checks its
// live manifest against this colibri (the ABI stamp, the tables) and writes
// the JSON manifest to OUTPUT, by default beside the library
// (`libcolibri_<name>.manifest.json`), or with --print to standard output.
// colibri_add_plugin (cmake/colibriPluginHelpers.cmake) runs it after every
// link of a plugin, so the manifest always describes the library next to it;
// it is installed with colibri and exported as the CMake target
// colibri::plugin_manifest for projects that build plugins out of tree.
//
// Exit status: 0 written; 1 the library cannot be used (the reason on
// standard error: not loadable, no entry symbol, another ABI stamp — a plugin
// built with other flags than this colibri — or a malformed table); 2 a bad
// command line.

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "colibri/core/errors.hpp"
#include "colibri/plugin/plugin_manifest.hpp"

namespace {

int Usage(const char* why) {
  std::fprintf(stderr,
               "colibri-plugin-manifest: %s\n"
               "usage: colibri-plugin-manifest LIBRARY [OUTPUT]\n"
               "       colibri-plugin-manifest --print LIBRARY\n"
               "Writes the declarative manifest of the colibri plugin LIBRARY to OUTPUT\n"
               "(default: beside it, libcolibri_<name>.manifest.json).\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  bool print = false;
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
    Usage("help");
    return 0;
  }
  if (!args.empty() && args[0] == "--print") {
    print = true;
    args.erase(args.begin());
  }
  if (args.empty()) return Usage("no LIBRARY given");
  if (args.size() > (print ? 1u : 2u)) return Usage("too many arguments");
  const std::string library = args[0];
  try {
    // A path without a folder would make dlopen search the library path.
    const std::string path = std::filesystem::absolute(library).string();
    const colibri::PluginManifest m = colibri::LoadLivePluginManifest(path);
    const std::string text = colibri::PluginManifestToJson(m);
    if (print) {
      std::fputs(text.c_str(), stdout);
      return 0;
    }
    const std::string out = args.size() > 1 ? args[1] : colibri::PluginManifestPath(path);
    // Written beside, then renamed over the old one: a reader never sees half a file.
    const std::string tmp = out + ".tmp";
    {
      std::ofstream f(tmp);
      f << text;
      if (!f) throw colibri::ConfigError("cannot write '" + tmp + "'");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, out, ec);
    if (ec) throw colibri::ConfigError("cannot write '" + out + "': " + ec.message());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "colibri-plugin-manifest: %s\n", e.what());
    return 1;
  }
  return 0;
}
