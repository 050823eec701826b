#pragma once
/// @file
/// `Aircraft`: blocks assembled into one implicit system
///
///     F(ẋ, x, u, p, t) = 0,   x ∈ Rⁿ (states), u ∈ Rᵐ (pilot inputs), p (parameters).
///
/// Blocks are added, then `Finalize()` lays out x, p and the outputs, resolves
/// every reference to a fixed slot and checks that the system is well formed.
/// After that the aircraft is immutable: all per-evaluation storage lives in a
/// `Workspace`, so trim, simulation and linearization (and several threads, each
/// with its own workspace) can share one aircraft.
///
/// Name spaces: states, inputs and parameters share one name space (a reference
/// names exactly one of them); outputs have their own. A state and an output
/// may share a name when they are the same quantity (a control-mode rotor's
/// `rotor1.omega` output equals the mixer effector state of that name); look-ups
/// that accept either (trim targets, linear-model outputs) take the state.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "colibri/core/block.hpp"
#include "colibri/core/environment.hpp"

namespace colibri {

/// Deletes a block: with `delete`, or through the function of the plugin that
/// created it (which also keeps the plugin's library loaded until then).
struct BlockDeleter {
  std::shared_ptr<void> keep_alive;
  void (*destroy)(Block*) = nullptr;
  void operator()(Block* b) const {
    if (destroy) destroy(b);
    else delete b;
  }
};
using BlockPtr = std::unique_ptr<Block, BlockDeleter>;

/// Where a resolved reference points.
enum class RefSource { kState, kStateDerivative, kInput, kParam };

/// A pilot input (or any exogenous input channel).
struct InputSpec {
  std::string name;
  std::string unit;
  double value = 0.0;  ///< default value (initial guess for trim)
  std::string description;
};

/// Per-evaluation scratch memory. Create with `Aircraft::MakeWorkspace()`.
struct Workspace {
  std::vector<std::vector<double>> z;      ///< per block local vector
  std::vector<LocalScratch> scratch;       ///< per block differentiation scratch
  std::vector<Eigen::MatrixXd> local_jac;  ///< per block ∂rows/∂z
  std::vector<Eigen::MatrixXd> local_out;  ///< per block ∂outputs/∂z
};

/// Dense Jacobians of F (or of the outputs) with respect to ẋ, x, u and p.
struct SystemJacobians {
  Eigen::MatrixXd dxdot;  ///< ∂F/∂ẋ (= E)
  Eigen::MatrixXd dx;     ///< ∂F/∂x
  Eigen::MatrixXd du;     ///< ∂F/∂u
  Eigen::MatrixXd dp;     ///< ∂F/∂p
  /// With `CrossRotorReads` only: the derivatives with respect to the values
  /// read from `CrossRotorReads::xdot` / `x` (columns = states); zero-sized
  /// otherwise.
  Eigen::MatrixXd dxdot_cross, dx_cross;
};

/// Separate values for the *cross-rotor reads*: a block whose periodic states
/// belong to clock c (one rotor) reading a periodic state of another clock
/// c′ ≠ c (a coaxial partner's inflow, say) reads it from these arrays instead
/// of from x, ẋ. The reduced (harmonic) system passes the partner's revolution
/// means here: the rows of rotor c are projected on harmonics of ψ_c, and for
/// speeds with no common period a harmonic n ≥ 1 of ψ_c′ has no mean against
/// them (see HarmonicSystem). Every other read — by blocks without periodic
/// states (airframe, motors), and of a block's own rotor — uses x, ẋ.
struct CrossRotorReads {
  const double* xdot = nullptr;
  const double* x = nullptr;
};

/// A point at which the system is evaluated.
struct OperatingPoint {
  double t = 0.0;
  Eigen::VectorXd xdot, x, u, p;
  /// Periodic aircraft (azimuth clocks): the Fourier harmonics of every periodic
  /// (blade or rotor) state along the periodic orbit through this point (HarmonicSystem layout,
  /// `periodic_harmonics` = H of that layout); empty otherwise. A periodic trim
  /// fills it; linearization reads it.
  Eigen::VectorXd periodic;
  int periodic_harmonics = 0;
};

class Aircraft {
 public:
  Aircraft() = default;
  Aircraft(const Aircraft&) = delete;
  Aircraft& operator=(const Aircraft&) = delete;

  // ----- assembly -------------------------------------------------------------
  /// Adds a block; returns a reference to it (owned by the aircraft).
  template <class B>
  B& Add(std::unique_ptr<B> block) {
    B& ref = *block;
    AddBlock(std::move(block));
    return ref;
  }
  void AddBlock(std::unique_ptr<Block> block);
  /// Adds a block with its own deleter (plugin-made blocks).
  void AddBlock(BlockPtr block);
  /// Declares a pilot input channel, e.g. "lat" [-].
  void AddInput(InputSpec spec);
  /// The environment. It is a value, not structure: it may be edited at any
  /// time (blocks read it at every evaluation), but not while another thread
  /// evaluates this aircraft.
  Environment& environment();
  const Environment& environment() const { return env_; }
  /// Lays out and resolves everything. Throws ConfigError naming the block and
  /// reference at fault (unknown name, duplicate name, derivative of an
  /// algebraic state, ...).
  void Finalize();
  bool finalized() const { return finalized_; }

  // ----- layout ---------------------------------------------------------------
  int num_states() const { return static_cast<int>(state_specs_.size()); }
  int num_inputs() const { return static_cast<int>(inputs_.size()); }
  int num_params() const { return static_cast<int>(param_specs_.size()); }
  int num_outputs() const { return static_cast<int>(output_specs_.size()); }
  int num_blocks() const { return static_cast<int>(blocks_.size()); }
  const Block& block(int i) const { return *blocks_[i]; }
  /// Finds a block by name (nullptr if absent).
  const Block* FindBlock(const std::string& name) const;
  int state_offset(int block) const { return state_offset_[block]; }
  int param_offset(int block) const { return param_offset_[block]; }
  int output_offset(int block) const { return output_offset_[block]; }
  /// Block that owns global state i.
  int state_block(int i) const { return state_block_[i]; }

  const StateSpec& state(int i) const { return state_specs_[i]; }
  const InputSpec& input(int i) const { return inputs_[i]; }
  const ParamSpec& param(int i) const { return param_specs_[i]; }
  const OutputSpec& output(int i) const { return output_specs_[i]; }
  bool is_differential(int i) const { return state_specs_[i].kind == StateKind::kDifferential; }
  /// Azimuth clock states (StateSpec::azimuth_clock), in state order.
  const std::vector<int>& clocks() const { return clocks_; }
  /// The clock a periodic state is periodic in, or -1.
  int clock_of(int i) const { return clock_of_[i]; }
  /// The clock of block b's periodic states (one per block), or -1.
  int block_clock(int b) const { return block_clock_[b]; }
  /// True when some state is an azimuth clock: trim, time marching and
  /// linearization then treat the system as periodic (SPEC §6).
  bool periodic() const { return !clocks_.empty(); }

  /// Index lookups: -1 when absent.
  int FindState(const std::string& name) const;
  int FindInput(const std::string& name) const;
  int FindParam(const std::string& name) const;
  int FindOutput(const std::string& name) const;
  /// Index lookups that throw ConfigError naming the nearest names (core/names.hpp).
  int StateIndex(const std::string& name) const;
  int InputIndex(const std::string& name) const;
  int ParamIndex(const std::string& name) const;
  int OutputIndex(const std::string& name) const;

  Eigen::VectorXd DefaultStates() const;
  Eigen::VectorXd DefaultInputs() const;
  Eigen::VectorXd DefaultParams() const;
  /// An operating point with default states, zero derivatives, default inputs
  /// and parameters.
  OperatingPoint DefaultOperatingPoint() const;

  // ----- evaluation -----------------------------------------------------------
  Workspace MakeWorkspace() const;

  /// F(ẋ, x, u, p, t) into `residual` (size n). Does not allocate. Throws
  /// ModelError naming the block and row if a residual is not finite.
  /// `cross`: see CrossRotorReads (nullptr: every read from x, ẋ).
  void Residual(const EvalContext& ctx, const double* xdot, const double* x, const double* u,
                const double* p, double* residual, Workspace& ws,
                const CrossRotorReads* cross = nullptr) const;
  /// Convenience overload.
  Eigen::VectorXd Residual(const OperatingPoint& op, bool saturate = false) const;

  /// Exact (Jet) Jacobians block by block; finite differences for blocks
  /// without a Jet implementation. Matrices are resized and overwritten. With
  /// `cross`, the derivatives with respect to the cross-rotor reads go to
  /// `dxdot_cross`, `dx_cross` (not to `dxdot`, `dx`).
  void Jacobians(const EvalContext& ctx, const double* xdot, const double* x, const double* u,
                 const double* p, SystemJacobians* jac, Workspace& ws,
                 const CrossRotorReads* cross = nullptr) const;
  SystemJacobians Jacobians(const OperatingPoint& op, bool saturate = false) const;

  /// All derived outputs.
  void Outputs(const EvalContext& ctx, const double* xdot, const double* x, const double* u,
               const double* p, double* y, Workspace& ws,
               const CrossRotorReads* cross = nullptr) const;
  Eigen::VectorXd Outputs(const OperatingPoint& op) const;
  /// Jacobians of the outputs (rows = outputs).
  void OutputJacobians(const EvalContext& ctx, const double* xdot, const double* x,
                       const double* u, const double* p, SystemJacobians* jac,
                       Workspace& ws, const CrossRotorReads* cross = nullptr) const;

  /// A context for this aircraft's environment at time t.
  EvalContext Context(double t, bool saturate = false) const {
    EvalContext ctx;
    ctx.t = t;
    ctx.env = &env_;
    ctx.saturate_effectors = saturate;
    return ctx;
  }

  /// Human-readable listing of blocks, states, inputs, parameters, outputs and
  /// couplings.
  std::string Describe() const;

 private:
  struct ResolvedRef {
    RefSource source;
    int index;
    bool cross = false;  // a periodic state of another clock than the block's
  };
  void RequireFinalized(const char* what) const;
  void ValidatePeriodicStates();
  void Gather(int b, const double* xdot, const double* x, const double* u, const double* p,
              double* z, const CrossRotorReads* cross) const;
  void Scatter(int b, const Eigen::MatrixXd& local, int row0, SystemJacobians* jac,
               bool cross) const;

  std::vector<BlockPtr> blocks_;
  std::vector<InputSpec> inputs_;
  Environment env_;
  bool finalized_ = false;

  std::vector<StateSpec> state_specs_;
  std::vector<ParamSpec> param_specs_;
  std::vector<OutputSpec> output_specs_;
  std::vector<int> state_offset_, param_offset_, output_offset_, state_block_;
  std::vector<int> clocks_, clock_of_, block_clock_;
  std::vector<std::vector<ResolvedRef>> resolved_;
  std::map<std::string, int> state_index_, input_index_, param_index_, output_index_;
};

}  // namespace colibri
