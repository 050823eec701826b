#pragma once
/// @file
/// `Block`: the unit from which an aircraft's implicit system is assembled.
///
/// A block owns a contiguous slice of the global state vector x and the same
/// number of residual rows of F(ẋ, x, u, p, t) = 0. It may own tunable
/// parameters (entries of the global parameter vector p, which a trim may free),
/// and it reads other quantities through named *references*: another block's
/// state, another block's state derivative, a pilot input, or a parameter.
/// References are resolved once, when the aircraft is finalized; the residual
/// evaluation only indexes arrays.
///
/// A block sees one *local vector*
///
///     z = [ ẋ_own (ns) | x_own (ns) | p_own (np) | refs (nr) ]
///
/// and writes ns residual rows (and, optionally, derived outputs). The aircraft
/// differentiates each block with respect to its own z only, so the cost of a
/// Jacobian grows with the number of blocks, not with the square of the system.
///
/// Blocks whose equations are written once as a template on the scalar (the
/// built-in ones) declare `COLIBRI_AUTODIFF_BLOCK()` and define
/// `template <typename T> void Residual(const EvalContext&, const LocalView<T>&, T* r) const`
/// (and `Outputs`); the Jacobian is then exact, computed with `colibri::Jet`. A
/// block that only overrides the double-precision hooks is differentiated by
/// central finite differences.

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "colibri/core/environment.hpp"
#include "colibri/core/types.hpp"
#include "colibri/core/units.hpp"

namespace colibri {

/// Whether a state appears with its time derivative (differential) or not
/// (algebraic). Algebraic rows must be regular in their own state (index 1).
enum class StateKind { kDifferential, kAlgebraic };

/// Declaration of one state owned by a block.
struct StateSpec {
  std::string name;         ///< global name, e.g. "body.u" or "rotor1.thrust"
  std::string unit;         ///< SI unit string, e.g. "m/s"
  StateKind kind = StateKind::kDifferential;
  double initial = 0.0;     ///< default value (initial guess for trim)
  double scale = 1.0;       ///< typical magnitude: absolute tolerances, dominant-state ranking
  double residual_scale = 1.0;  ///< typical magnitude of this state's residual row
  /// Weigh this state by the absolute tolerance only (clock states that grow
  /// without bound, such as a rotor azimuth).
  bool absolute_tolerance_only = false;
  /// Limits (effector saturation). In a trim they bound the unknown; in time
  /// marching the owning block saturates.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  std::string description;
  /// A command a mixer computes (its effector states): a linearization with
  /// effector inputs promotes these to inputs, trim.json lists them.
  bool effector = false;

  // ----- individual-blade rotors (SPEC §3, §6) --------------------------------
  /// This state is an azimuth clock ψ: its row is ψ̇ − Ω = 0, linear in ψ̇ with a
  /// unit coefficient, and Ω does not depend on ψ or on any periodic state. A
  /// trim drops the row (Ω follows from the solution, report Fig. 6); time
  /// marching and linearization keep it (Fig. 7). Clocks are differential and
  /// should set `absolute_tolerance_only`.
  bool azimuth_clock = false;
  /// Name of the azimuth clock this state is periodic in; empty: not periodic.
  /// Set it on every state of a rotor whose residual row is periodic in that
  /// rotor's azimuth ψ: its blade states, and its *rotor states* — the rotor's
  /// own inflow and its algebraic load states (thrust, torque, hub forces and
  /// moments), whose rows sum the blades' loads at ψ. A periodic trim represents
  /// such a state by its Fourier harmonics in the clock's azimuth (harmonic
  /// balance), and a periodic linearization by harmonics (or, for blade states,
  /// multiblade coordinates). States shared by rotors at different speeds (the
  /// airframe, a motor, a mixer) leave it empty: they are averaged. All periodic
  /// states of one block share one clock.
  std::string clock;
  /// Which azimuth the state follows (only with `clock` set):
  ///   - a blade state: the blade, 0 … num_blades − 1, whose azimuth is
  ///     ψ + 2π·blade/num_blades. The states of one clock are declared blade by
  ///     blade, each blade's in the same order, so that the q-th state of every
  ///     blade is the same quantity (multiblade coordinates rely on it);
  ///   - a rotor state: blade = −1 (num_blades unused). Its harmonics are in ψ
  ///     itself, x(ψ) = X₀ + Σₙ (X_nc cos nψ + X_ns sin nψ); multiblade
  ///     coordinates, the constant-coefficient special case, keep only X₀.
  int blade = -1;
  int num_blades = 0;
};

/// Declaration of one tunable parameter owned by a block.
struct ParamSpec {
  std::string name;
  std::string unit;
  double value = 0.0;
  std::string description;
};

/// What a reference reads: the value of a state / input / parameter, or the
/// time derivative of a differential state.
enum class RefKind { kValue, kDerivative };

struct RefSpec {
  std::string name;
  RefKind kind = RefKind::kValue;
};

/// Declaration of one derived output (a function of the block's local vector).
struct OutputSpec {
  std::string name;
  std::string unit;
  std::string description;
};

/// A signal a block reads that something outside it must drive: a mixer
/// effector or, where the block allows it, an aircraft input (SPEC §4).
/// Declared with `Block::DeclareCommand`, which also declares the reference.
/// The description builder checks every effector against the commands the
/// blocks declare (its unit, its range) and reports a command nothing drives.
struct CommandSpec {
  std::string signal;                      ///< global name read, e.g. "rotor1.omega"
  Dimension dimension = Dimension::kNone;  ///< the unit of its effector's gains, bias and limits
  double min = -std::numeric_limits<double>::infinity();  ///< physical range [SI]
  double max = std::numeric_limits<double>::infinity();
  /// true: when no mixer effector drives it, it is an input of the aircraft
  /// (a propulsion input, set by a trim, a signal or the user); false: it
  /// needs a mixer effector.
  bool input_if_unmixed = false;
  std::string reader;    ///< who reads it: "rotor 'rotor1'", "the propulsion model 'm' of 'motor1'"
  std::string declared;  ///< what it is: "throttle [-] in [0, 1]", "collective pitch [rad]"
  /// The end of the message when nothing drives it: "<element>: reads the
  /// effector 'x', <hint>" (default: "but nothing drives it").
  std::string hint;
};

/// What a rotor model declares about itself (Rotor, components/rotor.hpp, fills
/// it in): what result writers, a drive and a coaxial partner need to know.
struct RotorFacts {
  double radius = 0.0;     ///< m
  int num_blades = 0;
  double solidity = 0.0;   ///< blade area / disk area
  std::string body;        ///< the rigid body it reads and loads
  std::string thrust_state, torque_state;  ///< its thrust [N] and aerodynamic torque Q_A [N m]
  /// What a drive's speed equation reads as the load on the shaft: Q_A, or
  /// Q_A plus the blades' inertial torque (an individual-blade rotor).
  std::string load_torque_state;
  std::string speed_mode;    ///< "constant", "control" or "state" (SPEC §3)
  std::string speed_signal;  ///< control: the effector; state: the drive's speed state
  double omega_nominal = 0.0;  ///< rad/s
  /// Polar inertia of everything spinning with Ω [kg m²], as a drive's speed
  /// equation carries it (rotor_common.hpp).
  double rotor_inertia = 0.0;
  std::string coaxial_partner;  ///< empty when not in a coaxial pair
  bool coaxial_upper = false;
};

/// What a drive (a propulsion model) declares: the rotor it turns and its speed state.
struct DriveFacts {
  std::string rotor;
  std::string speed_state;  ///< e.g. "motor1.omega"
};

/// What a block declares about itself, beyond its rows, for the solvers, the
/// description builder and the result writers — so that they treat a block by
/// what it declares, never by its concrete type, and a plugin block like a
/// built-in one.
struct BlockFacts {
  /// Mass the block carries [kg] that is not in the URDF links: a rigid
  /// body's own mass, an individual-blade rotor's blades. Summed for the
  /// aircraft's weight in trim.json and `colibri info`.
  double carried_mass = 0.0;
  std::string carried_mass_note;  ///< e.g. "blades", for listings
  /// The rigid body whose load sources include this block (its Fx Fy Fz Mx My
  /// Mz states, body axes about the CG); empty: loads no body.
  std::string loads_body;
  /// A feedback switch: the global name of a parameter that is 1 when the
  /// block's feedback is engaged, 0 when not. A trim solves with it 0 (SPEC §4)
  /// and a bare-airframe linear model sets it 0.
  std::string engage_param;
  /// (state, parameter) pairs: the parameter holds the state's value at the
  /// trim point (a SAS's references), stored by the trim.
  std::vector<std::pair<std::string, std::string>> trim_references;
  /// The commands the block reads (DeclareCommand).
  std::vector<CommandSpec> commands;
  bool airframe = false;           ///< the rigid body of the aircraft (its 6-DoF states)
  std::optional<RotorFacts> rotor;  ///< set by rotor models
  std::optional<DriveFacts> drive;  ///< set by propulsion models
};

/// Per-evaluation information that is not a vector entry.
struct EvalContext {
  double t = 0.0;
  const Environment* env = nullptr;
  /// Effector limits saturate in time marching only (SPEC §4); in a trim an
  /// effector beyond its limit is a failed trim, enforced by bounds instead.
  bool saturate_effectors = false;
};

/// Read-only view of a block's local vector.
template <typename T>
class LocalView {
 public:
  LocalView(const T* z, int num_states, int num_params)
      : z_(z), ns_(num_states), np_(num_params) {}
  const T& xdot(int i) const { return z_[i]; }
  const T& x(int i) const { return z_[ns_ + i]; }
  const T& p(int i) const { return z_[2 * ns_ + i]; }
  const T& ref(int i) const { return z_[2 * ns_ + np_ + i]; }

 private:
  const T* z_;
  int ns_;
  int np_;
};

/// Base class of every block. Non-copyable; owned by the aircraft.
class Block {
 public:
  explicit Block(std::string name);
  virtual ~Block() = default;
  Block(const Block&) = delete;
  Block& operator=(const Block&) = delete;

  const std::string& name() const { return name_; }
  /// A short type name for listings ("RigidBody", "DiskRotor", ...).
  virtual std::string type_name() const = 0;

  const std::vector<StateSpec>& states() const { return states_; }
  const std::vector<ParamSpec>& params() const { return params_; }
  const std::vector<RefSpec>& refs() const { return refs_; }
  const std::vector<OutputSpec>& outputs() const { return outputs_; }
  /// What the block declares about itself beyond its rows (BlockFacts).
  const BlockFacts& facts() const { return facts_; }
  int num_states() const { return static_cast<int>(states_.size()); }
  int num_params() const { return static_cast<int>(params_.size()); }
  int num_refs() const { return static_cast<int>(refs_.size()); }
  int num_outputs() const { return static_cast<int>(outputs_.size()); }
  /// Size of the local vector z.
  int local_size() const { return 2 * num_states() + num_params() + num_refs(); }

  /// Residual rows (ns of them) from the local vector, in double precision.
  void CalcResidual(const EvalContext& ctx, const double* z, double* r) const {
    DoCalcResidual(ctx, LocalView<double>(z, num_states(), num_params()), r);
  }
  /// Residual rows in Jet arithmetic; returns false if the block has no
  /// templated implementation (it is then differentiated by finite differences).
  bool CalcResidual(const EvalContext& ctx, const Jet* z, Jet* r) const {
    return DoCalcResidualJet(ctx, LocalView<Jet>(z, num_states(), num_params()), r);
  }
  void CalcOutputs(const EvalContext& ctx, const double* z, double* y) const {
    DoCalcOutputs(ctx, LocalView<double>(z, num_states(), num_params()), y);
  }
  bool CalcOutputs(const EvalContext& ctx, const Jet* z, Jet* y) const {
    return DoCalcOutputsJet(ctx, LocalView<Jet>(z, num_states(), num_params()), y);
  }

 protected:
  /// Declaration API: call from the constructor only. Each returns the local index.
  int DeclareState(StateSpec spec);
  int DeclareParam(ParamSpec spec);
  int DeclareRef(std::string name, RefKind kind = RefKind::kValue);
  int DeclareOutput(OutputSpec spec);
  /// Declares a reference to a command (CommandSpec) and records the command
  /// in facts(); returns the reference's local index.
  int DeclareCommand(CommandSpec spec);
  /// The facts, for a derived constructor to fill in.
  BlockFacts& mutable_facts() { return facts_; }
  /// A declared state, for adjusting its scales in a derived constructor.
  StateSpec& mutable_state(int i) { return states_[i]; }

  virtual void DoCalcResidual(const EvalContext& ctx, const LocalView<double>& in,
                              double* r) const = 0;
  virtual bool DoCalcResidualJet(const EvalContext&, const LocalView<Jet>&, Jet*) const {
    return false;
  }
  virtual void DoCalcOutputs(const EvalContext&, const LocalView<double>&, double*) const {}
  virtual bool DoCalcOutputsJet(const EvalContext&, const LocalView<Jet>&, Jet*) const {
    return num_outputs() == 0;
  }

 private:
  std::string name_;
  std::vector<StateSpec> states_;
  std::vector<ParamSpec> params_;
  std::vector<RefSpec> refs_;
  std::vector<OutputSpec> outputs_;
  BlockFacts facts_;
};

/// Scratch memory for `CalcLocalJacobian` (sized once per block).
struct LocalScratch {
  std::vector<double> z, r1, r2;
  std::vector<Jet> zj, rj;
  void Resize(const Block& block);
};

/// Jacobian of one block's residual rows (or, with `outputs`, of its outputs)
/// with respect to its local vector z, written into `jac` (rows × local_size).
/// Exact (Jet passes of kJetWidth columns) when the block has a templated
/// implementation, central finite differences otherwise. Columns of ẋ for the
/// block's algebraic states are zero by definition and are not evaluated.
/// Does not allocate once `scratch` is sized. Returns true if exact.
bool CalcLocalJacobian(const Block& block, const EvalContext& ctx, const double* z, bool outputs,
                       Eigen::Ref<Eigen::MatrixXd> jac, LocalScratch& scratch);

}  // namespace colibri

/// Inside a block class: declares the double and Jet hooks that forward to the
/// block's templates `Residual<T>` and `Outputs<T>`.
#define COLIBRI_AUTODIFF_BLOCK()                                                        \
 protected:                                                                             \
  void DoCalcResidual(const ::colibri::EvalContext& ctx,                                \
                      const ::colibri::LocalView<double>& in, double* r) const override; \
  bool DoCalcResidualJet(const ::colibri::EvalContext& ctx,                             \
                         const ::colibri::LocalView<::colibri::Jet>& in,                \
                         ::colibri::Jet* r) const override;                             \
  void DoCalcOutputs(const ::colibri::EvalContext& ctx,                                 \
                     const ::colibri::LocalView<double>& in, double* y) const override; \
  bool DoCalcOutputsJet(const ::colibri::EvalContext& ctx,                              \
                        const ::colibri::LocalView<::colibri::Jet>& in,                 \
                        ::colibri::Jet* y) const override;                              \
                                                                                        \
 private:

/// In exactly one source file, after the template definitions: defines the hooks
/// and thereby instantiates the templates for double and Jet.
#define COLIBRI_DEFINE_AUTODIFF_BLOCK(Class)                                             \
  void Class::DoCalcResidual(const ::colibri::EvalContext& ctx,                          \
                             const ::colibri::LocalView<double>& in, double* r) const {  \
    Residual<double>(ctx, in, r);                                                        \
  }                                                                                      \
  bool Class::DoCalcResidualJet(const ::colibri::EvalContext& ctx,                       \
                                const ::colibri::LocalView<::colibri::Jet>& in,          \
                                ::colibri::Jet* r) const {                               \
    Residual<::colibri::Jet>(ctx, in, r);                                                \
    return true;                                                                         \
  }                                                                                      \
  void Class::DoCalcOutputs(const ::colibri::EvalContext& ctx,                           \
                            const ::colibri::LocalView<double>& in, double* y) const {   \
    Outputs<double>(ctx, in, y);                                                         \
  }                                                                                      \
  bool Class::DoCalcOutputsJet(const ::colibri::EvalContext& ctx,                        \
                               const ::colibri::LocalView<::colibri::Jet>& in,           \
                               ::colibri::Jet* y) const {                                \
    Outputs<::colibri::Jet>(ctx, in, y);                                                 \
    return true;                                                                         \
  }
