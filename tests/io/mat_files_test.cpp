// The MAT-files (src/io/mat_files.cpp) read back with matio's own reader:
// the linear model and a time history as version 5 files, a streamed history
// as a version 7.3 (HDF5) file. Independent readers (scipy.io.loadmat for v5,
// h5py for v7.3) check the same files in io.mat_files_read_by_scipy_and_h5py
// (tests/io/check_mat_files.py).

#include <matio.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "colibri/core/errors.hpp"
#include "colibri/io/results.hpp"
#include "colibri/version.hpp"

namespace colibri {
namespace {

namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("colibri_io_mat_files_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The text of a char variable: matio gives 8-bit (UTF-8) data for a v5 file
// and 16-bit code units for a v7.3 (HDF5) one, as MATLAB stores it there.
std::string Text(const matvar_t* v) {
  if (!v || !v->data || v->class_type != MAT_C_CHAR) return "";
  std::string s;
  const size_t n = v->dims[0] * v->dims[1];
  if (v->data_type == MAT_T_UINT16 || v->data_type == MAT_T_UTF16) {
    const auto* d = static_cast<const uint16_t*>(v->data);
    for (size_t k = 0; k < n; ++k) s += static_cast<char>(d[k]);  // ASCII names
  } else {
    s.assign(static_cast<const char*>(v->data), n);
  }
  return s;
}

// A MAT-file opened for reading; its variables read whole.
class Reader {
 public:
  explicit Reader(const fs::path& p) : mat_(Mat_Open(p.c_str(), MAT_ACC_RDONLY)) {}
  ~Reader() {
    for (matvar_t* v : vars_) Mat_VarFree(v);
    if (mat_) Mat_Close(mat_);
  }
  bool ok() const { return mat_ != nullptr; }
  mat_ft version() const { return Mat_GetVersion(mat_); }
  const matvar_t* Var(const char* name) {
    matvar_t* v = Mat_VarRead(mat_, name);
    if (v) vars_.push_back(v);
    return v;
  }
  /// A double matrix as Eigen (column-major in the file and in Eigen).
  Eigen::MatrixXd Doubles(const char* name) {
    const matvar_t* v = Var(name);
    EXPECT_TRUE(v) << name;
    if (!v) return {};
    EXPECT_EQ(v->class_type, MAT_C_DOUBLE) << name;
    EXPECT_EQ(v->rank, 2) << name;
    Eigen::MatrixXd m(static_cast<long>(v->dims[0]), static_cast<long>(v->dims[1]));
    if (m.size()) std::memcpy(m.data(), v->data, sizeof(double) * static_cast<size_t>(m.size()));
    return m;
  }
  /// An n×1 cell array of char row vectors.
  std::vector<std::string> Strings(const char* name) {
    matvar_t* v = const_cast<matvar_t*>(Var(name));
    EXPECT_TRUE(v) << name;
    if (!v) return {};
    EXPECT_EQ(v->class_type, MAT_C_CELL) << name;
    EXPECT_EQ(v->dims[1], v->dims[0] ? 1u : v->dims[1]) << name << ": one column";
    std::vector<std::string> out;
    const size_t n = v->dims[0] * v->dims[1];
    for (size_t k = 0; k < n; ++k) {
      const matvar_t* c = Mat_VarGetCell(v, static_cast<int>(k));
      EXPECT_TRUE(c && c->class_type == MAT_C_CHAR) << name << " " << k;
      out.push_back(Text(c));
    }
    return out;
  }
  std::string Chars(const char* name) {
    const matvar_t* v = Var(name);
    EXPECT_TRUE(v && v->class_type == MAT_C_CHAR) << name;
    return Text(v);
  }

 private:
  mat_t* mat_;
  std::vector<matvar_t*> vars_;
};

void ExpectEqual(const Eigen::MatrixXd& got, const Eigen::MatrixXd& want, const char* what) {
  ASSERT_EQ(got.rows(), want.rows()) << what;
  ASSERT_EQ(got.cols(), want.cols()) << what;
  // Doubles stored as IEEE bytes: bit-exact.
  for (long r = 0; r < got.rows(); ++r)
    for (long c = 0; c < got.cols(); ++c) EXPECT_EQ(got(r, c), want(r, c)) << what << "(" << r << "," << c << ")";
}

LinearModel Model() {
  LinearModel lm;
  lm.states = {"body.u", "rotor1.omega"};
  lm.inputs = {"col"};
  lm.outputs = {"body.climb_rate", "x", "rotor1.thrust"};
  lm.A.resize(2, 2);
  lm.A << -0.5, 1.25, 3.0e-7, -17.3;
  lm.B.resize(2, 1);
  lm.B << 0.1, 42.0;
  lm.C = Eigen::MatrixXd::Constant(3, 2, 0.3);
  lm.C(2, 1) = -1.0 / 3.0;
  lm.D = Eigen::MatrixXd::Zero(3, 1);
  return lm;
}

TEST(LinearModelMat, Version5WithMatricesAndNameCells) {
  const fs::path p = Scratch("lm") / "linear_model.mat";
  const LinearModel lm = Model();
  WriteLinearModelMat(lm, p.string());
  Reader r(p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.version(), MAT_FT_MAT5);
  ExpectEqual(r.Doubles("A"), lm.A, "A");
  ExpectEqual(r.Doubles("B"), lm.B, "B");
  ExpectEqual(r.Doubles("C"), lm.C, "C");
  ExpectEqual(r.Doubles("D"), lm.D, "D");
  EXPECT_EQ(r.Strings("states"), lm.states);
  EXPECT_EQ(r.Strings("inputs"), lm.inputs);
  EXPECT_EQ(r.Strings("outputs"), lm.outputs);
  EXPECT_EQ(r.Chars("colibri_version"), std::string(kVersion));
}

TEST(LinearModelMat, EmptyMatricesKeepTheirShape) {
  // No outputs: C is 0×2, D 0×1, `outputs` an empty cell (MATLAB's ss accepts them).
  LinearModel lm = Model();
  lm.outputs.clear();
  lm.C.resize(0, 2);
  lm.D.resize(0, 1);
  const fs::path p = Scratch("lm_empty") / "linear_model.mat";
  WriteLinearModelMat(lm, p.string());
  Reader r(p);
  ASSERT_TRUE(r.ok());
  const Eigen::MatrixXd c = r.Doubles("C");
  EXPECT_EQ(c.rows(), 0);
  EXPECT_EQ(c.cols(), 2);
  EXPECT_TRUE(r.Strings("outputs").empty());
}

TimeHistory History(int samples) {
  TimeHistory h;
  h.state_names = {"body.u", "body.w", "rotor1.thrust"};
  h.state_units = {"m/s", "m/s", "N"};
  h.input_names = {"lon"};
  h.input_units = {"-"};
  h.output_names = {"body.airspeed", "rotor1.rpm"};
  h.output_units = {"m/s", "rpm"};
  h.x.resize(samples, 3);
  h.xdot.resize(samples, 3);
  h.u.resize(samples, 1);
  h.y.resize(samples, 2);
  for (int k = 0; k < samples; ++k) {
    // Distinct values everywhere (a transposed or shifted block shows).
    h.time.push_back(0.01 * k);
    for (int i = 0; i < 3; ++i) {
      h.x(k, i) = 1.0 / (1 + k) + 10.0 * i;
      h.xdot(k, i) = -0.1 * k * (i + 1);
    }
    h.u(k, 0) = k % 2 ? 0.05 : -0.05;
    h.y(k, 0) = std::sqrt(1.0 + k);
    h.y(k, 1) = 6000.0 + k / 3.0;
  }
  return h;
}

void ExpectHistory(Reader& r, const TimeHistory& h) {
  const Eigen::MatrixXd t = r.Doubles("time");
  ASSERT_EQ(t.cols(), 1);
  ASSERT_EQ(t.rows(), static_cast<long>(h.time.size()));
  for (size_t k = 0; k < h.time.size(); ++k) EXPECT_EQ(t(static_cast<long>(k), 0), h.time[k]);
  ExpectEqual(r.Doubles("x"), h.x, "x");
  ExpectEqual(r.Doubles("xdot"), h.xdot, "xdot");
  ExpectEqual(r.Doubles("u"), h.u, "u");
  ExpectEqual(r.Doubles("y"), h.y, "y");
  EXPECT_EQ(r.Strings("states"), h.state_names);
  EXPECT_EQ(r.Strings("inputs"), h.input_names);
  EXPECT_EQ(r.Strings("outputs"), h.output_names);
  EXPECT_EQ(r.Strings("state_units"), h.state_units);
  EXPECT_EQ(r.Strings("input_units"), h.input_units);
  EXPECT_EQ(r.Strings("output_units"), h.output_units);
  EXPECT_EQ(r.Chars("colibri_version"), std::string(kVersion));
}

TEST(TimeHistoryMat, Version5HoldsSamplesInRows) {
  const TimeHistory h = History(11);
  const fs::path p = Scratch("th") / "time_history.mat";
  WriteTimeHistoryMat(h, p.string());
  Reader r(p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.version(), MAT_FT_MAT5);
  ExpectHistory(r, h);
}

TEST(TimeHistoryMat, MismatchedSizesAreAnError) {
  TimeHistory h = History(4);
  h.u.resize(3, 1);
  const fs::path p = Scratch("th_bad") / "time_history.mat";
  try {
    WriteTimeHistoryMat(h, p.string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + ": the time history's 'u' is 3x1, expected 4x1");
  }
}

// Feeds `h` sample by sample to a stream, as the simulator would.
void Stream(MatHistoryStream& s, const TimeHistory& h) {
  TimeHistory header = h;
  header.time.clear();
  header.x.resize(0, 0);
  header.xdot.resize(0, 0);
  header.u.resize(0, 0);
  header.y.resize(0, 0);
  s.Begin(header);
  for (size_t k = 0; k < h.time.size(); ++k) {
    const long i = static_cast<long>(k);
    s.Sample(h.time[k], h.x.row(i).transpose(), h.xdot.row(i).transpose(), h.u.row(i).transpose(),
             h.y.row(i).transpose());
  }
  s.End(SimulationStats{});
}

TEST(MatHistoryStream, Version73HoldsEverySampleGiven) {
  // 11 samples in blocks of 4: two full appends and a partial one at End.
  const TimeHistory h = History(11);
  const fs::path p = Scratch("stream") / "stream.mat";
  MatHistoryStream s(p.string(), 4);
  Stream(s, h);
  EXPECT_EQ(s.samples(), 11);
  Reader r(p);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.version(), MAT_FT_MAT73);
  ExpectHistory(r, h);
}

TEST(MatHistoryStream, BlockOfOneAndNoOutputs) {
  TimeHistory h = History(3);
  h.output_names.clear();
  h.output_units.clear();
  h.y.resize(3, 0);
  const fs::path p = Scratch("stream1") / "stream.mat";
  MatHistoryStream s(p.string(), 1);
  Stream(s, h);
  Reader r(p);
  ASSERT_TRUE(r.ok());
  ExpectHistory(r, h);
  const Eigen::MatrixXd y = r.Doubles("y");
  EXPECT_EQ(y.rows(), 3);  // N × 0
  EXPECT_EQ(y.cols(), 0);
}

TEST(MatHistoryStream, NoSamples) {
  const TimeHistory h = History(0);
  const fs::path p = Scratch("stream0") / "stream.mat";
  MatHistoryStream s(p.string());
  Stream(s, h);
  Reader r(p);
  ASSERT_TRUE(r.ok());
  const Eigen::MatrixXd x = r.Doubles("x");
  EXPECT_EQ(x.rows(), 0);
  EXPECT_EQ(x.cols(), 3);
  EXPECT_EQ(r.Strings("states"), h.state_names);
}

TEST(MatHistoryStream, TheDestructorFinishesTheFile) {
  const TimeHistory h = History(5);
  const fs::path p = Scratch("stream_dtor") / "stream.mat";
  {
    MatHistoryStream s(p.string(), 3);
    TimeHistory header = h;
    header.time.clear();
    s.Begin(header);
    for (long k = 0; k < 5; ++k)
      s.Sample(h.time[static_cast<size_t>(k)], h.x.row(k).transpose(), h.xdot.row(k).transpose(),
               h.u.row(k).transpose(), h.y.row(k).transpose());
  }  // no End()
  Reader r(p);
  ASSERT_TRUE(r.ok());
  ExpectEqual(r.Doubles("x"), h.x, "x");
}

TEST(MatHistoryStream, ErrorsNameTheFile) {
  const fs::path p = Scratch("stream_bad") / "stream.mat";
  const TimeHistory h = History(2);
  MatHistoryStream s(p.string());
  EXPECT_THROW(s.Sample(0.0, h.x.row(0).transpose(), h.xdot.row(0).transpose(),
                        h.u.row(0).transpose(), h.y.row(0).transpose()),
               ConfigError);
  s.Begin(h);
  try {
    s.Sample(0.0, Eigen::VectorXd::Zero(2), h.xdot.row(0).transpose(), h.u.row(0).transpose(),
             h.y.row(0).transpose());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              p.string() + ": sample 0 at t = 0.000000 s has 2 values of 'x', the header 3");
  }
  EXPECT_THROW(s.Begin(h), ConfigError);
  s.End(SimulationStats{});
  EXPECT_THROW(s.End(SimulationStats{}), ConfigError);
  try {
    MatHistoryStream bad("/nonexistent/dir/stream.mat");
    bad.Begin(h);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write the MAT-file '/nonexistent/dir/stream.mat'");
  }
  EXPECT_THROW(MatHistoryStream(p.string(), 0), ConfigError);
}

TEST(LinearModelMat, UnwritablePathIsAnError) {
  try {
    WriteLinearModelMat(Model(), "/nonexistent/dir/linear_model.mat");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write the MAT-file '/nonexistent/dir/linear_model.mat'");
  }
}

}  // namespace
}  // namespace colibri
