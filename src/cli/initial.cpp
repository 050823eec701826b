#include "commands.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace colibri_cli {

// Reads the "states" and "inputs" objects of a trim.json written by colibri
// (and, for a periodic aircraft, the blade harmonics). This is the reader the
// tool has had so far, kept as it is here; trim.json reading moves into the
// library (src/io/, with the JSON library), which replaces this file.
colibri::OperatingPoint ReadInitial(const colibri::Aircraft& ac, const std::string& path) {
  using colibri::ConfigError;
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the initial-condition file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string j = ss.str();
  colibri::OperatingPoint op = ac.DefaultOperatingPoint();
  auto section = [&](const std::string& key, auto&& assign) {
    const size_t at = j.find("\"" + key + "\": {");
    if (at == std::string::npos) throw ConfigError(path + ": no \"" + key + "\" object (not a trim.json?)");
    size_t pos = j.find('{', at) + 1;
    const size_t end = j.find('}', pos);
    while (true) {
      const size_t q0 = j.find('"', pos);
      if (q0 == std::string::npos || q0 > end) break;
      const size_t q1 = j.find('"', q0 + 1);
      const std::string name = j.substr(q0 + 1, q1 - q0 - 1);
      const size_t colon = j.find(':', q1);
      const double v = std::stod(j.substr(colon + 1));
      assign(name, v);
      pos = j.find_first_of(",}", colon);
      if (pos == std::string::npos || pos >= end) break;
      ++pos;
    }
  };
  int found = 0;
  section("states", [&](const std::string& n, double v) {
    const int i = ac.FindState(n);
    if (i < 0) throw ConfigError(path + ": state '" + n + "' is not a state of this aircraft");
    op.x[i] = v;
    ++found;
  });
  if (found != ac.num_states())
    throw ConfigError(path + ": has " + std::to_string(found) + " states, the aircraft has " +
                      std::to_string(ac.num_states()));
  section("inputs", [&](const std::string& n, double v) { op.u[ac.InputIndex(n)] = v; });
  if (ac.periodic()) {
    // The periodic orbit's harmonics (the blade states above are its point at ψ0).
    const size_t at = j.find("\"harmonics\": ");
    if (at == std::string::npos) throw ConfigError(path + ": no periodic harmonics (trim.json of another aircraft?)");
    op.periodic_harmonics = std::stoi(j.substr(at + 13));
    const std::vector<std::string> names = colibri::PeriodicCoefficientNames(ac, op.periodic_harmonics);
    op.periodic = Eigen::VectorXd::Zero(static_cast<long>(names.size()));
    section("coefficients", [&](const std::string& n, double v) {
      const auto it = std::find(names.begin(), names.end(), n);
      if (it == names.end()) throw ConfigError(path + ": '" + n + "' is not a blade harmonic of this aircraft");
      op.periodic[it - names.begin()] = v;
    });
  }
  return op;
}

}  // namespace colibri_cli
