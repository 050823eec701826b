#pragma once
/// @file
/// Result files: JSON through nlohmann-json, MAT-files through matio, CSV.
/// docs/results.md describes every file, key and variable; this header says
/// what each function does.
///
/// JSON (trim.json, linear_model.json): every file carries `"schema"` (what
/// it is: "colibri.trim", "colibri.linear_model"), `"schema_version"` (an
/// integer, bumped on an incompatible change) and `"colibri_version"` (the
/// colibri that wrote it). Numbers round-trip (a double written and read back
/// is the same double). JSON has no NaN or infinity: a non-finite number is
/// written as `null`. Readers accept any formatting and key order (a file
/// re-indented or key-sorted by another tool reads the same) and ignore keys
/// they do not know; a missing or mistyped key is a ConfigError naming the
/// file and the key's JSON pointer, e.g.
/// `trim.json: /states/body.u: expected a number, got a string`.
///
/// MAT-files: version 5 (MAT_FT_MAT5, readable by MATLAB and by
/// scipy.io.loadmat) for what is written at once — the linear model and a time
/// history held in memory; version 7.3 (MAT_FT_MAT73, HDF5; MATLAB and h5py
/// read it, scipy does not) for a history streamed sample by sample
/// (`MatHistoryStream`), because matio appends to 7.3 files only. Matrices
/// are doubles, names and units cell arrays (one column) of char row vectors.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "colibri/core/aircraft.hpp"
#include "colibri/solvers/linearize.hpp"
#include "colibri/solvers/simulate.hpp"
#include "colibri/solvers/trim.hpp"

namespace colibri {

/// `"schema"` of trim.json and of linear_model.json.
inline constexpr const char* kTrimSchema = "colibri.trim";
inline constexpr const char* kLinearModelSchema = "colibri.linear_model";
/// `"schema_version"` these functions write and read. Adding keys does not
/// change it; removing, renaming or changing the meaning of one does.
inline constexpr int kTrimSchemaVersion = 1;
inline constexpr int kLinearModelSchemaVersion = 1;

// ----- trim.json -------------------------------------------------------------

/// Writes trim.json: the solver's report (converged, residual_norm,
/// iterations, seconds, message, unknowns, active_limits), the operating point
/// (states, state_derivatives, inputs, parameters, periodic harmonics), the
/// free derivatives, the mixer's effectors, per-rotor and per-motor results,
/// coaxial pair totals, the aircraft's totals (shaft and electrical power) and
/// its mass and weight. Rotor loads of individual-blade rotors are averaged
/// over each rotor's revolution (RevolutionAveragedOutputs). Throws
/// ConfigError if the file cannot be written.
void WriteTrimJson(const Aircraft& aircraft, const TrimResult& trim, const std::string& path);

/// What ReadTrimJson returns.
struct TrimFile {
  /// The trimmed point: x, ẋ, u, p and (periodic aircraft) the harmonics.
  OperatingPoint op;
  /// The file's free derivatives (TrimResult::free_derivatives), in the
  /// aircraft's state order.
  std::vector<std::pair<std::string, double>> free_derivatives;
  /// States the file did not have, taken at their declared initial values
  /// (StateSpec::initial) with the derivative the file's free_derivatives
  /// gives them, or zero. See TrimReadOptions for when that is allowed.
  std::vector<std::string> defaulted_states;
  /// Parameters whose value in the file differs from the aircraft's (solved
  /// by the trim, or set on its command line); op.p holds the file's values.
  /// A SAS's references (`<sas>.ref.<state>`, the trim's states by design)
  /// are not listed.
  std::vector<std::string> changed_parameters;
  bool converged = false;        ///< as the trim reported it
  std::string message;           ///< the trim's message
  std::string colibri_version;   ///< of the colibri that wrote the file
};

/// Which states a trim file may lack. A state missing from the file's
/// `states` is taken at its declared initial value only if the file's
/// `free_derivatives` lists it (the trim left it drifting) or `allow_missing`
/// does, and only if it belongs neither to a rigid body nor to a rotor: the
/// body's and the rotors' states define the trim and are always required. Any
/// other missing state is an error.
struct TrimReadOptions {
  std::vector<std::string> allow_missing;
};

/// Reads a trim.json written by WriteTrimJson for `aircraft` (schema
/// colibri.trim, version kTrimSchemaVersion). Throws ConfigError naming the
/// file and the key at fault: not JSON, another schema or a newer version, a
/// file without a schema (colibri 0.1 wrote none: re-run the trim), a missing
/// or mistyped key, a name the aircraft does not have, a non-number value, a
/// missing state (TrimReadOptions), an input or parameter the file lacks, and
/// for an aircraft with individual-blade rotors missing or extra harmonics.
TrimFile ReadTrimJson(const Aircraft& aircraft, const std::string& path,
                      const TrimReadOptions& options = {});

/// Figure of merit of a rotor, ideal induced power over actual power:
/// FM = T^1.5 / (sqrt(2 ρ A) P) (momentum theory in hover), with T the thrust
/// [N], P the shaft power [W], ρ the density [kg/m³] and A the disk area [m²].
/// NaN where it has no meaning: T ≤ 0, P ≤ 0, ρ A ≤ 0 or anything not finite.
double FigureOfMerit(double thrust, double power, double density, double disk_area);

// ----- linear_model.json, .csv, .mat ----------------------------------------

/// Writes linear_model.json: names, A, B, C, D (arrays of rows), the
/// eigenvalues with frequency, damping and dominant states, and the trim the
/// model was taken about (states and inputs by name).
void WriteLinearModelJson(const Aircraft& aircraft, const LinearModel& model,
                          const std::string& path);
/// Reads a linear_model.json: names, matrices (a null entry reads as NaN) and
/// modes; `op` is left empty (it needs the aircraft). ConfigError as for
/// ReadTrimJson, and when a matrix's size does not match the names.
LinearModel ReadLinearModelJson(const std::string& path);
/// Writes `<prefix>_A.csv` … `<prefix>_D.csv`: a header row of the column
/// names, the row names in the first column, 17 significant digits.
void WriteLinearModelCsv(const LinearModel& model, const std::string& prefix);
/// Writes a version 5 MAT-file: the double matrices A, B, C, D, the names
/// `states`, `inputs`, `outputs` (n×1 cell arrays of char row vectors) and
/// `colibri_version` (char). MATLAB: `load linear_model.mat; sys = ss(A,B,C,D)`;
/// Python: `scipy.io.loadmat`.
void WriteLinearModelMat(const LinearModel& model, const std::string& path);

// ----- time histories ------------------------------------------------------

/// Writes a time history held in memory to a version 5 MAT-file: `time`
/// (N×1) and `x`, `xdot`, `u`, `y` (N × number of states, inputs, outputs;
/// sample k in row k), the names `states`, `inputs`, `outputs` and units
/// `state_units`, `input_units`, `output_units` (cell arrays) and
/// `colibri_version`.
void WriteTimeHistoryMat(const TimeHistory& history, const std::string& path);

/// A SampleObserver that streams a simulation to a version 7.3 MAT-file with
/// the variables of WriteTimeHistoryMat (HDF5: MATLAB and h5py read it,
/// scipy.io.loadmat does not). Begin() creates the file and writes the names
/// and units; samples are kept in a buffer of `block_rows` rows and appended
/// to the file's matrices whenever it is full (matio's Mat_VarWriteAppend; an
/// append costs about a millisecond whatever its size, so appending every
/// sample would slow a long run down more than the simulation itself); End()
/// appends the rest and closes the file. The file is complete only after
/// End() (or the destructor, which does the same but cannot report errors).
///
///     colibri::MatHistoryStream stream("run.mat");
///     options.observer = &stream;
///     options.keep_samples = false;  // nothing held in memory
///     colibri::Simulate(aircraft, start, signals, options);
class MatHistoryStream final : public SampleObserver {
 public:
  explicit MatHistoryStream(std::string path, int block_rows = 256);
  ~MatHistoryStream() override;
  MatHistoryStream(const MatHistoryStream&) = delete;
  MatHistoryStream& operator=(const MatHistoryStream&) = delete;

  /// Creates the file (ConfigError if it cannot) and writes names and units.
  void Begin(const TimeHistory& header) override;
  /// Buffers one sample; ConfigError if its sizes differ from the header's.
  void Sample(double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xdot,
              const Eigen::VectorXd& u, const Eigen::VectorXd& y) override;
  /// Appends the buffered samples now (End does it too).
  void Flush();
  /// Appends what is left and closes the file.
  void End(const SimulationStats& stats) override;

  const std::string& path() const { return path_; }
  /// Samples received so far.
  long samples() const { return samples_; }

 private:
  struct File;
  std::string path_;
  int block_rows_;
  long samples_ = 0;
  std::unique_ptr<File> file_;
};

}  // namespace colibri
