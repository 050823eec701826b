#include "colibri/io/results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "colibri/blocks/blade_element_rotor.hpp"
#include "colibri/blocks/disk_rotor.hpp"
#include "colibri/blocks/mixer.hpp"
#include "colibri/blocks/rigid_body.hpp"
#include "colibri/core/errors.hpp"
#include "colibri/propulsion/propulsion_model.hpp"
#include "colibri/solvers/periodic.hpp"

namespace colibri {
namespace {

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string Num(double v) {
  if (!std::isfinite(v)) return "null";  // JSON has no NaN or Inf
  std::ostringstream os;
  os << std::setprecision(17) << v;
  return os.str();
}

std::ofstream Open(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw ConfigError("cannot write '" + path + "'");
  return out;
}

void Matrix(std::ostream& os, const Eigen::MatrixXd& m) {
  os << '[';
  for (long i = 0; i < m.rows(); ++i) {
    os << (i ? ",\n    [" : "\n    [");
    for (long j = 0; j < m.cols(); ++j) os << (j ? ", " : "") << Num(m(i, j));
    os << ']';
  }
  os << (m.rows() ? "\n  ]" : "]");
}

void Names(std::ostream& os, const std::vector<std::string>& v) {
  os << '[';
  for (size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << Quote(v[i]);
  os << ']';
}

}  // namespace

void WriteTrimJson(const Aircraft& ac, const TrimResult& t, const std::string& path) {
  std::ofstream os = Open(path);
  // Individual-blade rotors: outputs averaged over each rotor's revolution.
  const Eigen::VectorXd y = RevolutionAveragedOutputs(ac, t.op);
  os << "{\n  \"converged\": " << (t.converged ? "true" : "false")
     << ",\n  \"residual_norm\": " << Num(t.residual_norm)
     << ",\n  \"iterations\": " << t.iterations << ",\n  \"seconds\": " << Num(t.seconds)
     << ",\n  \"message\": " << Quote(t.message) << ",\n  \"unknowns\": {";
  for (size_t k = 0; k < t.unknown_names.size(); ++k)
    os << (k ? ",\n    " : "\n    ") << Quote(t.unknown_names[k]) << ": "
       << Num(t.unknowns[static_cast<long>(k)]);
  os << "\n  },\n  \"states\": {";
  for (int i = 0; i < ac.num_states(); ++i)
    os << (i ? ",\n    " : "\n    ") << Quote(ac.state(i).name) << ": " << Num(t.op.x[i]);
  os << "\n  },\n  \"inputs\": {";
  for (int i = 0; i < ac.num_inputs(); ++i)
    os << (i ? ", " : "") << Quote(ac.input(i).name) << ": " << Num(t.op.u[i]);
  os << "},\n  \"periodic\": {\"harmonics\": " << t.op.periodic_harmonics << ", \"coefficients\": {";
  const std::vector<std::string> coef = PeriodicCoefficientNames(ac, t.op.periodic_harmonics);
  for (long k = 0; k < t.op.periodic.size() && k < static_cast<long>(coef.size()); ++k)
    os << (k ? ",\n    " : "\n    ") << Quote(coef[static_cast<size_t>(k)]) << ": "
       << Num(t.op.periodic[k]);
  os << "}";
  for (int c : ac.clocks())
    os << ", " << Quote(ac.state(c).name + " rate") << ": " << Num(t.op.xdot[c]);
  os << "},\n  \"effectors\": {";
  bool first = true;
  double mass = 0.0;
  for (int b = 0; b < ac.num_blocks(); ++b) {
    if (const auto* body = dynamic_cast<const RigidBody*>(&ac.block(b))) mass += body->config().mass;
    // An individual-blade rotor owns its blades' mass (blade_element_rotor.hpp).
    if (const auto* be = dynamic_cast<const BladeElementRotor*>(&ac.block(b)))
      mass += be->config().num_blades * be->config().blade_mass;
    if (!dynamic_cast<const Mixer*>(&ac.block(b))) continue;
    for (int i = 0; i < ac.block(b).num_states(); ++i) {
      const int s = ac.state_offset(b) + i;
      os << (first ? "\n    " : ",\n    ") << Quote(ac.state(s).name) << ": " << Num(t.op.x[s]);
      first = false;
    }
  }
  os << "\n  },\n  \"rotors\": [";
  first = true;
  for (int b = 0; b < ac.num_blocks(); ++b) {
    const std::string& n = ac.block(b).name();
    // Rotor blocks of any model: thrust and torque states, rotor outputs.
    if (ac.FindState(n + ".thrust") < 0 || ac.FindOutput(n + ".ct_over_sigma") < 0) continue;
    auto out = [&](const char* k) { return Num(y[ac.OutputIndex(n + "." + k)]); };
    os << (first ? "\n    {" : ",\n    {") << "\"name\": " << Quote(n) << ", \"omega\": " << out("omega")
       << ", \"rpm\": " << out("rpm") << ", \"thrust\": " << Num(t.op.x[ac.StateIndex(n + ".thrust")])
       << ", \"torque\": " << Num(t.op.x[ac.StateIndex(n + ".torque")]) << ", \"power\": " << out("power")
       << ", \"ct\": " << out("ct") << ", \"cp\": " << out("cp")
       << ", \"ct_over_sigma\": " << out("ct_over_sigma") << '}';
    first = false;
  }
  os << "\n  ],\n  \"motors\": [";
  first = true;
  for (int b = 0; b < ac.num_blocks(); ++b) {
    const auto* m = dynamic_cast<const PropulsionModel*>(&ac.block(b));
    if (!m) continue;
    os << (first ? "\n    {" : ",\n    {") << "\"name\": " << Quote(m->name())
       << ", \"model\": " << Quote(m->type_name()) << ", \"rotor\": " << Quote(m->config().rotor)
       << ", \"omega\": " << Num(t.op.x[ac.StateIndex(m->OmegaName())]);
    const int o = ac.output_offset(b);
    for (int k = 0; k < m->num_outputs(); ++k) {
      std::string key = m->outputs()[k].name.substr(m->name().size() + 1);
      os << ", " << Quote(key) << ": " << Num(y[o + k]);
    }
    os << '}';
    first = false;
  }
  os << "\n  ],\n  \"active_limits\": ";
  Names(os, t.active_limits);
  os << ",\n  \"mass\": " << Num(mass) << ",\n  \"weight\": " << Num(mass * ac.environment().gravity)
     << "\n}\n";
}

void WriteLinearModelJson(const Aircraft& ac, const LinearModel& lm, const std::string& path) {
  std::ofstream os = Open(path);
  os << "{\n  \"states\": ";
  Names(os, lm.states);
  os << ",\n  \"inputs\": ";
  Names(os, lm.inputs);
  os << ",\n  \"outputs\": ";
  Names(os, lm.outputs);
  os << ",\n  \"A\": ";
  Matrix(os, lm.A);
  os << ",\n  \"B\": ";
  Matrix(os, lm.B);
  os << ",\n  \"C\": ";
  Matrix(os, lm.C);
  os << ",\n  \"D\": ";
  Matrix(os, lm.D);
  os << ",\n  \"eigenvalues\": [";
  for (size_t k = 0; k < lm.modes.size(); ++k) {
    const Mode& m = lm.modes[k];
    os << (k ? ",\n    {" : "\n    {") << "\"re\": " << Num(m.eigenvalue.real())
       << ", \"im\": " << Num(m.eigenvalue.imag()) << ", \"frequency\": " << Num(m.frequency)
       << ", \"damping\": " << Num(m.damping) << ", \"dominant_states\": ";
    Names(os, m.dominant_states);
    os << '}';
  }
  os << "\n  ],\n  \"trim\": {\"states\": {";
  for (int i = 0; i < ac.num_states(); ++i)
    os << (i ? ", " : "") << Quote(ac.state(i).name) << ": " << Num(lm.op.x[i]);
  os << "}, \"inputs\": {";
  for (int i = 0; i < ac.num_inputs(); ++i)
    os << (i ? ", " : "") << Quote(ac.input(i).name) << ": " << Num(lm.op.u[i]);
  os << "}}\n}\n";
}

void WriteLinearModelCsv(const LinearModel& lm, const std::string& prefix) {
  auto write = [&](const char* name, const Eigen::MatrixXd& m, const std::vector<std::string>& rows,
                   const std::vector<std::string>& cols) {
    std::ofstream os = Open(prefix + "_" + name + ".csv");
    os << name;
    for (const auto& c : cols) os << ',' << c;
    os << '\n';
    for (long r = 0; r < m.rows(); ++r) {
      os << rows[static_cast<size_t>(r)];
      for (long c = 0; c < m.cols(); ++c) os << ',' << Num(m(r, c));
      os << '\n';
    }
  };
  write("A", lm.A, lm.states, lm.states);
  write("B", lm.B, lm.states, lm.inputs);
  write("C", lm.C, lm.outputs, lm.states);
  write("D", lm.D, lm.outputs, lm.inputs);
}

namespace {

// MATLAB Level 5 MAT-file writer (MathWorks, "MAT-File Format", 2021):
// 128-byte header, then one miMATRIX element per variable, each sub-element
// padded to 8 bytes, little-endian.
class MatWriter {
 public:
  explicit MatWriter(const std::string& path) : os_(Open(path)) {
    std::string text = "MATLAB 5.0 MAT-file, written by colibri";
    text.resize(116, ' ');
    os_.write(text.data(), 116);
    const char subsys[8] = {0};
    os_.write(subsys, 8);
    const uint16_t version = 0x0100;
    os_.write(reinterpret_cast<const char*>(&version), 2);
    os_.write("IM", 2);  // endian indicator as written on a little-endian host
  }
  void Matrix(const std::string& name, const Eigen::MatrixXd& m) {
    std::string body;
    Flags(&body, 6);  // mxDOUBLE_CLASS
    Dims(&body, static_cast<int32_t>(m.rows()), static_cast<int32_t>(m.cols()));
    Name(&body, name);
    std::string data(static_cast<size_t>(m.size()) * 8, '\0');
    long k = 0;
    for (long c = 0; c < m.cols(); ++c)
      for (long r = 0; r < m.rows(); ++r, ++k) std::memcpy(&data[static_cast<size_t>(k) * 8], &m(r, c), 8);
    Element(&body, 9, data);  // miDOUBLE
    Write(body);
  }
  void Names(const std::string& name, const std::vector<std::string>& names) {
    size_t width = 0;
    for (const auto& n : names) width = std::max(width, n.size());
    std::string body;
    Flags(&body, 4);  // mxCHAR_CLASS
    Dims(&body, static_cast<int32_t>(names.size()), static_cast<int32_t>(width));
    Name(&body, name);
    std::string data(names.size() * width * 2, '\0');
    size_t k = 0;
    for (size_t c = 0; c < width; ++c)
      for (size_t r = 0; r < names.size(); ++r, ++k) {
        const uint16_t ch = c < names[r].size() ? static_cast<unsigned char>(names[r][c]) : ' ';
        std::memcpy(&data[k * 2], &ch, 2);
      }
    Element(&body, 4, data);  // miUINT16
    Write(body);
  }

 private:
  static void Raw32(std::string* s, int32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);
    s->append(b, 4);
  }
  static void Element(std::string* s, int32_t type, const std::string& data) {
    Raw32(s, type);
    Raw32(s, static_cast<int32_t>(data.size()));
    s->append(data);
    s->append((8 - data.size() % 8) % 8, '\0');
  }
  static void Flags(std::string* s, int32_t cls) {
    std::string d;
    Raw32(&d, cls);
    Raw32(&d, 0);
    Element(s, 6, d);  // miUINT32
  }
  static void Dims(std::string* s, int32_t rows, int32_t cols) {
    std::string d;
    Raw32(&d, rows);
    Raw32(&d, cols);
    Element(s, 5, d);  // miINT32
  }
  static void Name(std::string* s, const std::string& name) { Element(s, 1, name); }  // miINT8
  void Write(const std::string& body) {
    std::string head;
    Raw32(&head, 14);  // miMATRIX
    Raw32(&head, static_cast<int32_t>(body.size()));
    os_.write(head.data(), static_cast<std::streamsize>(head.size()));
    os_.write(body.data(), static_cast<std::streamsize>(body.size()));
  }
  std::ofstream os_;
};

}  // namespace

void WriteLinearModelMat(const LinearModel& lm, const std::string& path) {
  MatWriter w(path);
  w.Matrix("A", lm.A);
  w.Matrix("B", lm.B);
  w.Matrix("C", lm.C);
  w.Matrix("D", lm.D);
  w.Names("states", lm.states);
  w.Names("inputs", lm.inputs);
  w.Names("outputs", lm.outputs);
}

}  // namespace colibri
