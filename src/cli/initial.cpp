#include "commands.hpp"

#include <cstdio>

namespace colibri_cli {

// The start point of `simulate --initial`: a trim.json read by the library
// (colibri::ReadTrimJson, docs/results.md). States the file lacks are taken
// at their declared initial values when the file's free derivatives list them
// or `allow_missing` does (`--free-derivative` on the simulate command line);
// what was taken from elsewhere is said on stdout.
colibri::OperatingPoint ReadInitial(const colibri::Aircraft& ac, const std::string& path,
                                    const std::vector<std::string>& allow_missing) {
  colibri::TrimReadOptions options;
  options.allow_missing = allow_missing;
  const colibri::TrimFile f = colibri::ReadTrimJson(ac, path, options);
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  if (!f.converged)
    std::fprintf(stderr, "colibri: warning: %s is a trim that did not converge (%s)\n",
                 path.c_str(), f.message.c_str());
  if (!f.defaulted_states.empty())
    std::printf("  not in %s, taken at their declared initial values: %s\n", path.c_str(),
                list(f.defaulted_states).c_str());
  if (!f.changed_parameters.empty())
    std::printf("  parameters as the trim had them (they differ from the description): %s\n",
                list(f.changed_parameters).c_str());
  return f.op;
}

}  // namespace colibri_cli
