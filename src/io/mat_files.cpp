// MAT-files through matio: the linear model and a time history held in memory
// as version 5 files, a streamed time history as a version 7.3 (HDF5) file,
// because matio's Mat_VarWriteAppend appends to 7.3 files only. The variables
// are listed in docs/results.md.

#include <matio.h>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "colibri/core/errors.hpp"
#include "colibri/io/results.hpp"
#include "colibri/version.hpp"

namespace colibri {
namespace {

// The 116-byte descriptive text of the header (matio writes the version and
// endian fields after it).
std::string HeaderText(const char* version) {
  return std::string("MATLAB ") + version + " MAT-file, Created by: colibri " + kVersion +
         " (libmatio " + MATIO_VERSION_STR + ")";
}

// An open MAT-file; closed when it goes out of scope.
class MatFile {
 public:
  MatFile(std::string path, mat_ft version) : path_(std::move(path)) {
    // An unwritable path is reported here, plainly (the HDF5 layer of a 7.3
    // file would print its own diagnostics on stderr first); matio then
    // truncates the file it creates.
    if (!std::ofstream(path_)) throw ConfigError("cannot write the MAT-file '" + path_ + "'");
    const std::string text = HeaderText(version == MAT_FT_MAT73 ? "7.3" : "5.0");
    mat_ = Mat_CreateVer(path_.c_str(), text.c_str(), version);
    if (!mat_) throw ConfigError("cannot write the MAT-file '" + path_ + "'");
  }
  ~MatFile() {
    if (mat_) Mat_Close(mat_);  // an error here has no one to go to; Close() reports it
  }
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  /// Closes the file (ConfigError if matio reports a failure).
  void Close() {
    if (!mat_) return;
    const int err = Mat_Close(mat_);
    mat_ = nullptr;
    if (err)
      throw ConfigError(path_ + ": matio could not close the MAT-file");
  }

  /// Writes `var` (which this call frees) under its name.
  void Write(matvar_t* var, const char* name) {
    if (!var) throw ConfigError(path_ + ": matio could not create the variable '" + name + "'");
    const int err = Mat_VarWrite(mat_, var, MAT_COMPRESSION_NONE);
    Mat_VarFree(var);
    if (err) throw ConfigError(path_ + ": matio could not write the variable '" + name + "'");
  }
  /// Appends the rows of `var` (which this call frees) to the variable of its
  /// name, creating it at the first call (version 7.3 files only).
  void Append(matvar_t* var, const char* name) {
    if (!var) throw ConfigError(path_ + ": matio could not create the variable '" + name + "'");
    const int err = Mat_VarWriteAppend(mat_, var, MAT_COMPRESSION_NONE, 1);
    Mat_VarFree(var);
    if (err) throw ConfigError(path_ + ": matio could not append to the variable '" + name + "'");
  }

 private:
  std::string path_;
  mat_t* mat_ = nullptr;
};

// A rows × cols double matrix, column-major data (Eigen's and MATLAB's order).
// The data is not copied: it must outlive the variable.
matvar_t* Doubles(const char* name, size_t rows, size_t cols, const double* data) {
  static double empty = 0.0;  // matio wants a pointer even for no elements
  size_t dims[2] = {rows, cols};
  return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                       const_cast<double*>(rows * cols != 0 ? data : &empty), MAT_F_DONT_COPY_DATA);
}

// A char row vector (0×0 when empty, as MATLAB stores '').
matvar_t* Chars(const char* name, const std::string& s) {
  size_t dims[2] = {s.empty() ? 0u : 1u, s.size()};
  static char empty = 0;
  return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UTF8, 2, dims,
                       s.empty() ? &empty : const_cast<char*>(s.data()), 0);
}

// An n×1 cell array of char row vectors.
matvar_t* Cells(const char* name, const std::vector<std::string>& v) {
  size_t dims[2] = {v.size(), 1};
  matvar_t* cell = Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
  if (!cell) return nullptr;
  for (size_t k = 0; k < v.size(); ++k) {
    matvar_t* s = Chars(nullptr, v[k]);
    if (!s) {
      Mat_VarFree(cell);
      return nullptr;
    }
    Mat_VarSetCell(cell, static_cast<int>(k), s);
  }
  return cell;
}

void WriteMatrix(MatFile& f, const char* name, const Eigen::MatrixXd& m) {
  f.Write(Doubles(name, static_cast<size_t>(m.rows()), static_cast<size_t>(m.cols()), m.data()),
          name);
}

void WriteCells(MatFile& f, const char* name, const std::vector<std::string>& v) {
  f.Write(Cells(name, v), name);
}

// Names and units of a time history.
void WriteHistoryNames(MatFile& f, const TimeHistory& h) {
  WriteCells(f, "states", h.state_names);
  WriteCells(f, "inputs", h.input_names);
  WriteCells(f, "outputs", h.output_names);
  WriteCells(f, "state_units", h.state_units);
  WriteCells(f, "input_units", h.input_units);
  WriteCells(f, "output_units", h.output_units);
  f.Write(Chars("colibri_version", kVersion), "colibri_version");
}

}  // namespace

void WriteLinearModelMat(const LinearModel& lm, const std::string& path) {
  MatFile f(path, MAT_FT_MAT5);
  WriteMatrix(f, "A", lm.A);
  WriteMatrix(f, "B", lm.B);
  WriteMatrix(f, "C", lm.C);
  WriteMatrix(f, "D", lm.D);
  WriteCells(f, "states", lm.states);
  WriteCells(f, "inputs", lm.inputs);
  WriteCells(f, "outputs", lm.outputs);
  f.Write(Chars("colibri_version", kVersion), "colibri_version");
  f.Close();
}

void WriteTimeHistoryMat(const TimeHistory& h, const std::string& path) {
  const size_t n = h.time.size();
  auto check = [&](const Eigen::MatrixXd& m, const char* name, size_t cols) {
    // An empty matrix (no columns, or no samples kept) is accepted as N×cols.
    if (m.size() != 0 && (static_cast<size_t>(m.rows()) != n || static_cast<size_t>(m.cols()) != cols))
      throw ConfigError(path + ": the time history's '" + name + "' is " +
                        std::to_string(m.rows()) + "x" + std::to_string(m.cols()) + ", expected " +
                        std::to_string(n) + "x" + std::to_string(cols));
  };
  check(h.x, "x", h.state_names.size());
  check(h.xdot, "xdot", h.state_names.size());
  check(h.u, "u", h.input_names.size());
  check(h.y, "y", h.output_names.size());
  MatFile f(path, MAT_FT_MAT5);
  f.Write(Doubles("time", n, 1, h.time.data()), "time");
  auto matrix = [&](const char* name, const Eigen::MatrixXd& m, size_t cols) {
    f.Write(Doubles(name, m.size() ? n : (cols ? 0 : n), cols, m.data()), name);
  };
  matrix("x", h.x, h.state_names.size());
  matrix("xdot", h.xdot, h.state_names.size());
  matrix("u", h.u, h.input_names.size());
  matrix("y", h.y, h.output_names.size());
  WriteHistoryNames(f, h);
  f.Close();
}

// ----- MatHistoryStream -------------------------------------------------------

struct MatHistoryStream::File {
  File(const std::string& path) : mat(path, MAT_FT_MAT73) {}
  MatFile mat;
  // Variables in file order: time, x, xdot, u, y; their column counts.
  static constexpr int kVars = 5;
  static constexpr const char* kNames[kVars] = {"time", "x", "xdot", "u", "y"};
  size_t cols[kVars] = {1, 0, 0, 0, 0};
  std::vector<double> rows[kVars];  // buffered samples, row by row
  long buffered = 0;                // rows in the buffers
  long written = 0;                 // rows appended to the file
};

MatHistoryStream::MatHistoryStream(std::string path, int block_rows)
    : path_(std::move(path)), block_rows_(block_rows) {
  if (block_rows_ < 1)
    throw ConfigError("MatHistoryStream '" + path_ + "': block_rows must be >= 1, got " +
                      std::to_string(block_rows_));
}

MatHistoryStream::~MatHistoryStream() {
  if (!file_) return;
  try {
    End(SimulationStats{});
  } catch (...) {
    // A destructor cannot report it; End() called in time would have.
  }
}

void MatHistoryStream::Begin(const TimeHistory& header) {
  if (file_) throw ConfigError(path_ + ": MatHistoryStream::Begin called twice");
  file_ = std::make_unique<File>(path_);
  samples_ = 0;
  File& f = *file_;
  f.cols[1] = f.cols[2] = header.state_names.size();
  f.cols[3] = header.input_names.size();
  f.cols[4] = header.output_names.size();
  for (int v = 0; v < File::kVars; ++v) f.rows[v].reserve(f.cols[v] * static_cast<size_t>(block_rows_));
  WriteHistoryNames(f.mat, header);
}

void MatHistoryStream::Sample(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot,
                              const Eigen::VectorXd& u, const Eigen::VectorXd& y) {
  if (!file_) throw ConfigError(path_ + ": MatHistoryStream::Sample before Begin");
  File& f = *file_;
  const Eigen::VectorXd* v[File::kVars] = {nullptr, &x, &xdot, &u, &y};
  for (int k = 1; k < File::kVars; ++k)
    if (static_cast<size_t>(v[k]->size()) != f.cols[k])
      throw ConfigError(path_ + ": sample " + std::to_string(samples_) + " at t = " +
                        std::to_string(t) + " s has " + std::to_string(v[k]->size()) +
                        " values of '" + File::kNames[k] + "', the header " +
                        std::to_string(f.cols[k]));
  f.rows[0].push_back(t);
  for (int k = 1; k < File::kVars; ++k)
    f.rows[k].insert(f.rows[k].end(), v[k]->data(), v[k]->data() + v[k]->size());
  ++f.buffered;
  ++samples_;
  if (f.buffered >= block_rows_) Flush();
}

void MatHistoryStream::Flush() {
  if (!file_ || file_->buffered == 0) return;
  File& f = *file_;
  const size_t n = static_cast<size_t>(f.buffered);
  std::vector<double> block;
  for (int k = 0; k < File::kVars; ++k) {
    const size_t cols = f.cols[k];
    if (cols == 0) continue;  // written once, empty, at End
    // Row-major buffer → column-major block of n rows.
    block.resize(n * cols);
    for (size_t r = 0; r < n; ++r)
      for (size_t c = 0; c < cols; ++c) block[c * n + r] = f.rows[k][r * cols + c];
    f.mat.Append(Doubles(File::kNames[k], n, cols, block.data()), File::kNames[k]);
    f.rows[k].clear();
  }
  f.written += f.buffered;
  f.buffered = 0;
}

void MatHistoryStream::End(const SimulationStats&) {
  if (!file_) throw ConfigError(path_ + ": MatHistoryStream::End before Begin");
  // However this ends, the stream is finished (and the file closed) once.
  struct Finish {
    std::unique_ptr<File>& file;
    ~Finish() { file.reset(); }
  } finish{file_};
  Flush();
  File& f = *file_;
  // Variables that were never appended to: no columns, or no samples at all.
  for (int k = 0; k < File::kVars; ++k)
    if (f.cols[k] == 0 || f.written == 0)
      f.mat.Write(Doubles(File::kNames[k], static_cast<size_t>(f.written), f.cols[k], nullptr),
                  File::kNames[k]);
  f.mat.Close();
}

}  // namespace colibri
