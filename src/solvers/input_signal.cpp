#include "colibri/solvers/input_signal.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "colibri/core/errors.hpp"

namespace colibri {

double InputSignal::Value(double t) const {
  const double a = amplitude, t0 = start, d = duration;
  switch (kind) {
    case Kind::kStep: return t >= t0 ? a : 0.0;
    case Kind::kPulse: return (t >= t0 && t < t0 + d) ? a : 0.0;
    case Kind::kDoublet:
      if (t >= t0 && t < t0 + d) return a;
      if (t >= t0 + d && t < t0 + 2 * d) return -a;
      return 0.0;
    case Kind::k3211: {
      const double edges[5] = {t0, t0 + 3 * d, t0 + 5 * d, t0 + 6 * d, t0 + 7 * d};
      const double sign[4] = {1.0, -1.0, 1.0, -1.0};
      for (int k = 0; k < 4; ++k)
        if (t >= edges[k] && t < edges[k + 1]) return sign[k] * a;
      return 0.0;
    }
    case Kind::kSweep: {
      if (t < t0 || t >= t0 + d) return 0.0;
      const double s = t - t0;
      const double phase = 2.0 * M_PI * (f0 * s + 0.5 * (f1 - f0) / d * s * s);
      return a * std::sin(phase);
    }
    case Kind::kRamp:
      if (t < t0) return 0.0;
      if (t >= t0 + d) return a;
      return a * (t - t0) / d;
    case Kind::kTable: {
      if (times.empty()) return 0.0;
      if (t <= times.front()) return values.front();
      if (t >= times.back()) return values.back();
      const auto it = std::upper_bound(times.begin(), times.end(), t);
      const size_t k = static_cast<size_t>(it - times.begin());
      const double w = (t - times[k - 1]) / (times[k] - times[k - 1]);
      return values[k - 1] + w * (values[k] - values[k - 1]);
    }
  }
  return 0.0;
}

std::vector<double> InputSignal::Breakpoints() const {
  const double t0 = start, d = duration;
  switch (kind) {
    case Kind::kStep: return {t0};
    case Kind::kPulse: return {t0, t0 + d};
    case Kind::kDoublet: return {t0, t0 + d, t0 + 2 * d};
    case Kind::k3211: return {t0, t0 + 3 * d, t0 + 5 * d, t0 + 6 * d, t0 + 7 * d};
    case Kind::kSweep: return {t0, t0 + d};
    case Kind::kRamp: return {t0, t0 + d};
    case Kind::kTable: return times;
  }
  return {};
}

namespace {
double ParseNumber(const std::string& s, const std::string& what, const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    throw ConfigError("input signal '" + text + "': " + what + " '" + s + "' is not a number");
  }
}
}  // namespace

InputSignal InputSignal::Parse(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ':')) parts.push_back(item);
  const std::string form =
      "expected CHANNEL:KIND:AMPLITUDE[:START[:DURATION]] with KIND one of step, pulse, "
      "doublet, 3211, sweep, ramp";
  if (parts.size() < 3 || parts.size() > 5 || parts[0].empty() || text.back() == ':')
    throw ConfigError("input signal '" + text + "': " + form);
  InputSignal s;
  s.channel = parts[0];
  const std::string& k = parts[1];
  if (k == "step") s.kind = Kind::kStep;
  else if (k == "pulse") s.kind = Kind::kPulse;
  else if (k == "doublet") s.kind = Kind::kDoublet;
  else if (k == "3211") s.kind = Kind::k3211;
  else if (k == "sweep") s.kind = Kind::kSweep;
  else if (k == "ramp") s.kind = Kind::kRamp;
  else throw ConfigError("input signal '" + text + "': unknown kind '" + k + "'; " + form);
  s.amplitude = ParseNumber(parts[2], "amplitude", text);
  s.start = parts.size() > 3 ? ParseNumber(parts[3], "start", text) : 1.0;
  s.duration = parts.size() > 4 ? ParseNumber(parts[4], "duration", text)
                                : (s.kind == Kind::kSweep ? 10.0 : 0.5);
  if (s.start < 0.0) throw ConfigError("input signal '" + text + "': start must be >= 0 s");
  if (!(s.duration > 0.0)) throw ConfigError("input signal '" + text + "': duration must be > 0 s");
  return s;
}

std::vector<InputSignal> InputSignal::ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("cannot open input file '" + path + "'");
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string c;
    while (std::getline(ss, c, ',')) {
      c.erase(0, c.find_first_not_of(" \t\r"));
      c.erase(c.find_last_not_of(" \t\r") + 1);
      out.push_back(c);
    }
    return out;
  };
  if (!std::getline(in, line)) throw ConfigError(path + ": empty input file");
  const auto header = split(line);
  if (header.size() < 2 || header[0] != "time")
    throw ConfigError(path + ":1: the header must be 'time,<channel>[,<channel>...]'");
  std::vector<InputSignal> sig(header.size() - 1);
  for (size_t c = 1; c < header.size(); ++c) {
    if (header[c].empty()) throw ConfigError(path + ":1: column " + std::to_string(c + 1) + " has no channel name");
    for (size_t k = 1; k < c; ++k)
      if (header[k] == header[c])
        throw ConfigError(path + ":1: channel '" + header[c] + "' appears twice in the header");
    sig[c - 1].channel = header[c];
    sig[c - 1].kind = Kind::kTable;
  }
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto cells = split(line);
    if (cells.size() != header.size())
      throw ConfigError(path + ":" + std::to_string(lineno) + ": expected " +
                        std::to_string(header.size()) + " columns, found " +
                        std::to_string(cells.size()));
    const std::string where = path + ":" + std::to_string(lineno);
    const double t = ParseNumber(cells[0], "time", where);
    if (!sig[0].times.empty() && !(t > sig[0].times.back()))
      throw ConfigError(where + ": times must increase strictly");
    for (size_t c = 1; c < cells.size(); ++c) {
      sig[c - 1].times.push_back(t);
      sig[c - 1].values.push_back(ParseNumber(cells[c], "value", where));
    }
  }
  if (sig[0].times.empty()) throw ConfigError(path + ": no data rows");
  return sig;
}

}  // namespace colibri
