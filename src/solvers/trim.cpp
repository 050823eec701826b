#include "colibri/solvers/trim.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <type_traits>
#include <utility>

#include <ceres/ceres.h>

#include "colibri/core/errors.hpp"
#include "colibri/solvers/periodic.hpp"
#include "internal/trim_structure.hpp"

namespace colibri {
namespace {

// kDerivative: ẋ of a state named in TrimSpec::free_derivatives (index = its
// state), solved from that state's own row while the state is held.
enum class Kind { kState, kInput, kParam, kDerivative };
struct Unknown {
  Kind kind;
  int index;
  std::string name;
  double lower, upper;
};
struct Target {
  bool is_state;
  int index;
  std::string name;
  double value;
  double scale;
};

// The trim is written once for the aircraft's own system and for its reduced
// (harmonic) system when it has azimuth clocks; `Sys` is one of the two.
template <class Sys>
struct Problem {
  static constexpr bool kPeriodic = std::is_same_v<Sys, HarmonicSystem>;
  const Sys* ac;
  OperatingPoint base;  // given values (and ẋ_trim)
  std::vector<Unknown> unknowns;
  std::vector<int> rows;  // equation rows of F
  std::vector<Target> targets;
  bool any_output_target = false;
  int climb_row = -1;  // body.z row dropped when the climb rate is free
  std::vector<int> free_derivative_states;  // TrimSpec::free_derivatives, as state indices

  int num_equations() const { return static_cast<int>(rows.size() + targets.size()); }
  int num_unknowns() const { return static_cast<int>(unknowns.size()); }

  /// The value an unknown has in `op` (the inverse of Apply).
  static double ValueIn(const OperatingPoint& op, const Unknown& u) {
    switch (u.kind) {
      case Kind::kState: return op.x[u.index];
      case Kind::kInput: return op.u[u.index];
      case Kind::kParam: return op.p[u.index];
      case Kind::kDerivative: return op.xdot[u.index];
    }
    return 0.0;
  }

  void Apply(const double* y, OperatingPoint* op) const {
    for (int k = 0; k < num_unknowns(); ++k) {
      const Unknown& u = unknowns[k];
      switch (u.kind) {
        case Kind::kState: op->x[u.index] = y[k]; break;
        case Kind::kInput: op->u[u.index] = y[k]; break;
        case Kind::kParam: op->p[u.index] = y[k]; break;
        case Kind::kDerivative: op->xdot[u.index] = y[k]; break;
      }
    }
  }
  std::vector<std::string> EquationNames() const {
    std::vector<std::string> n;
    for (int r : rows) n.push_back("F(" + ac->state(r).name + ")");
    for (const auto& t : targets) n.push_back("target " + t.name);
    return n;
  }
};

// Evaluates scaled residuals and, optionally, their Jacobian (row-major).
template <class Sys>
class TrimCost final : public ceres::CostFunction {
 public:
  explicit TrimCost(const Problem<Sys>& p) : p_(p), ws_(p.ac->MakeWorkspace()), op_(p.base) {
    set_num_residuals(p.num_equations());
    mutable_parameter_block_sizes()->push_back(p.num_unknowns());
    f_.resize(p.ac->num_states());
    y_.resize(p.ac->num_outputs());
  }

  bool Eval(const double* y, double* res, double* jac) const {
    const Sys& ac = *p_.ac;
    p_.Apply(y, &op_);
    const EvalContext ctx = ac.Context(op_.t);
    try {
      if constexpr (Problem<Sys>::kPeriodic) {
        // Report Fig. 6: every rotor speed from its mode at this trial point,
        // then the averaged residuals with the ψ rows dropped.
        ac.ClockRates(ctx, op_.x.data(), op_.u.data(), op_.p.data(), &omega_,
                      jac ? &d_omega_ : nullptr, ws_);
        for (int c = 0; c < ac.num_clocks(); ++c) op_.xdot[ac.clock_state(c)] = omega_[c];
      }
      ac.Residual(ctx, op_.xdot.data(), op_.x.data(), op_.u.data(), op_.p.data(), f_.data(), ws_);
      if (p_.any_output_target)
        ac.Outputs(ctx, op_.xdot.data(), op_.x.data(), op_.u.data(), op_.p.data(), y_.data(), ws_);
      if (jac) {
        ac.Jacobians(ctx, op_.xdot.data(), op_.x.data(), op_.u.data(), op_.p.data(), &j_, ws_);
        if (p_.any_output_target)
          ac.OutputJacobians(ctx, op_.xdot.data(), op_.x.data(), op_.u.data(), op_.p.data(),
                             &h_, ws_);
      }
    } catch (const ModelError&) {
      return false;  // infeasible trial point: Ceres shrinks the step
    }
    const int nr = static_cast<int>(p_.rows.size());
    const int nu = p_.num_unknowns();
    for (int i = 0; i < nr; ++i) {
      const int row = p_.rows[i];
      const double s = 1.0 / ac.state(row).residual_scale;
      res[i] = f_[row] * s;
      if (jac)
        for (int k = 0; k < nu; ++k) jac[i * nu + k] = s * Total(j_, row, p_.unknowns[k]);
    }
    for (size_t t = 0; t < p_.targets.size(); ++t) {
      const Target& tg = p_.targets[t];
      const int i = nr + static_cast<int>(t);
      const double val = tg.is_state ? op_.x[tg.index] : y_[tg.index];
      res[i] = (val - tg.value) / tg.scale;
      if (jac)
        for (int k = 0; k < nu; ++k) {
          const Unknown& u = p_.unknowns[k];
          double d;
          if (tg.is_state)
            d = (u.kind == Kind::kState && u.index == tg.index) ? 1.0 : 0.0;
          else
            d = Total(h_, tg.index, u);
          jac[i * nu + k] = d / tg.scale;
        }
    }
    return true;
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    return Eval(parameters[0], residuals, jacobians ? jacobians[0] : nullptr);
  }

 private:
  static double Column(const SystemJacobians& j, int row, const Unknown& u) {
    switch (u.kind) {
      case Kind::kState: return j.dx(row, u.index);
      case Kind::kInput: return j.du(row, u.index);
      case Kind::kParam: return j.dp(row, u.index);
      case Kind::kDerivative: return j.dxdot(row, u.index);
    }
    return 0.0;
  }
  // With clocks, ψ̇_c = Ω_c(y): the chain rule through each clock rate.
  double Total(const SystemJacobians& j, int row, const Unknown& u) const {
    double d = Column(j, row, u);
    if constexpr (Problem<Sys>::kPeriodic)
      for (int c = 0; c < p_.ac->num_clocks(); ++c)
        d += j.dxdot(row, p_.ac->clock_state(c)) * Column(d_omega_, c, u);
    return d;
  }
  const Problem<Sys>& p_;
  mutable decltype(std::declval<const Sys&>().MakeWorkspace()) ws_;
  mutable OperatingPoint op_;
  mutable Eigen::VectorXd f_, y_, omega_;
  mutable SystemJacobians j_, h_, d_omega_;
};

// Reports each solver iteration to TrimSpec::progress: the iteration number
// and ‖ε‖∞ at the iterate (one extra residual evaluation per iteration, only
// when a callback is set; Ceres keeps the iterate in the user's array because
// update_state_every_iteration is on).
template <class Sys>
class ProgressReporter final : public ceres::IterationCallback {
 public:
  ProgressReporter(const ProgressCallback& cb, const TrimCost<Sys>& cost, const double* y,
                   int num_residuals, double tolerance)
      : cb_(cb), cost_(cost), y_(y), res_(num_residuals), tolerance_(tolerance) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    char line[120];
    if (cost_.Eval(y_, res_.data(), nullptr))
      std::snprintf(line, sizeof(line), "iteration %d, |eps|inf %.3g (tolerance %.3g)",
                    s.iteration, res_.lpNorm<Eigen::Infinity>(), tolerance_);
    else
      std::snprintf(line, sizeof(line), "iteration %d, the model cannot be evaluated here",
                    s.iteration);
    cb_({Problem<Sys>::kPeriodic ? "periodic trim" : "trim", -1.0, line, false});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const ProgressCallback& cb_;
  const TrimCost<Sys>& cost_;
  const double* y_;
  Eigen::VectorXd res_;
  double tolerance_;
};

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// The unit of the time derivative of a quantity in `unit`.
std::string RateUnit(const std::string& unit) {
  if (unit.empty() || unit == "-") return "1/s";
  if (unit.size() > 2 && unit.compare(unit.size() - 2, 2, "/s") == 0) return unit + "^2";
  return unit + "/s";
}

// The unknown that stands for ẋ of state `state` (TrimResult::unknown_names).
std::string DerivativeName(const std::string& state) { return "d/dt(" + state + ")"; }

// TrimSpec::free_derivatives as state indices of `ac`, each checked: a
// differential state of its own coordinates (not periodic, not a clock), not
// also freed, fixed or a target, listed once.
template <class Sys>
std::vector<int> FreeDerivativeStates(const Sys& ac, const TrimSpec& spec, bool free_body) {
  std::vector<int> out;
  for (const auto& name : spec.free_derivatives) {
    const std::string what = "Trim: free derivative '" + name + "': ";
    int i = ac.FindState(name);
    if constexpr (std::is_same_v<Sys, HarmonicSystem>) {
      const Aircraft& full = ac.aircraft();
      const int fi = full.FindState(name);
      if (i < 0 && fi >= 0) i = -2;  // a blade state: no coordinate of its own
      if (i == -2 || (i >= 0 && ac.is_periodic_coordinate(i))) {
        const std::string clock = fi >= 0 ? full.state(fi).clock : std::string();
        throw ConfigError(what + "the state is periodic in the azimuth" +
                          (clock.empty() ? std::string() : " of clock '" + clock + "'") +
                          " (a blade or rotor state): a periodic trim represents it by its "
                          "harmonics, so its derivative is not a constant it could leave free; "
                          "only states shared by the whole aircraft qualify");
      }
    }
    if (i < 0) {
      if (ac.FindInput(name) >= 0)
        throw ConfigError(what + "it is a pilot input, not a state; a free derivative names a "
                                 "differential state");
      if (ac.FindParam(name) >= 0)
        throw ConfigError(what + "it is a parameter, not a state; a free derivative names a "
                                 "differential state");
      throw ConfigError(what + "no state has that name");
    }
    const StateSpec& s = ac.state(i);
    if (s.azimuth_clock)
      throw ConfigError(what + "it is an azimuth clock: its derivative is its rotor's speed, "
                               "which the periodic trim takes from the clock's own row");
    if (!ac.is_differential(i))
      throw ConfigError(what + "it is an algebraic state: F has no derivative of it to leave "
                               "free");
    if (Contains(spec.fixed, name))
      throw ConfigError(what + "it is also fixed; a free derivative already holds the state "
                               "at its guess");
    if (Contains(spec.free, name))
      throw ConfigError(what + "it is also freed (an unknown); a free derivative holds the "
                               "state at its guess");
    for (const auto& t : spec.targets)
      if (t.first == name)
        throw ConfigError(what + "it is also a target; a free derivative holds the state at "
                                 "its guess");
    if (spec.free_climb_rate && free_body && name == spec.body + ".z")
      throw ConfigError(what + "free_climb_rate already leaves the climb rate free (it drops "
                               "that row); use one or the other");
    if (std::find(out.begin(), out.end(), i) != out.end())
      throw ConfigError(what + "listed twice");
    out.push_back(i);
  }
  return out;
}

template <class Sys>
std::string StructureAdvice(const Problem<Sys>& p, const TrimSpec& spec);
template <class Sys>
std::string NotSquare(const Problem<Sys>& p);

template <class Sys>
Problem<Sys> Setup(const Sys& ac, const TrimSpec& spec, const OperatingPoint& start,
                   bool user_guess, bool require_square = true) {
  Problem<Sys> p;
  p.ac = &ac;
  p.base = start;
  const OperatingPoint* guess = user_guess ? &start : nullptr;
  if (p.base.x.size() != ac.num_states() || p.base.u.size() != ac.num_inputs() ||
      p.base.p.size() != ac.num_params())
    throw ConfigError("Trim: the initial guess does not match the aircraft's sizes");
  p.base.xdot = Eigen::VectorXd::Zero(ac.num_states());
  const FlightCondition& fc = spec.condition;
  for (double v : {fc.airspeed, fc.climb_rate, fc.sideslip, fc.turn_rate, fc.heading})
    if (!std::isfinite(v)) throw ConfigError("Trim: the flight condition has a non-finite value");
  if (fc.airspeed < 0.0) throw ConfigError("Trim: airspeed must be >= 0 m/s");

  // The body whose kinematic states the flight condition sets (absent or
  // clamped: nothing to set).
  const std::string& b = spec.body;
  const int iu = ac.FindState(b + ".u");
  const bool free_body = iu >= 0 && ac.is_differential(iu);
  std::vector<int> given;  // states held at their given values
  bool sideslip_target = false;
  if (free_body) {
    const int ipsi = ac.StateIndex(b + ".psi"), ix = ac.StateIndex(b + ".x"),
              iy = ac.StateIndex(b + ".y"), iz = ac.StateIndex(b + ".z");
    Eigen::Vector3d v_air;
    if (fc.airspeed > 0.0) {
      if (std::abs(fc.climb_rate) > fc.airspeed)
        throw ConfigError("Trim: climb rate " + std::to_string(fc.climb_rate) +
                          " m/s exceeds the airspeed " + std::to_string(fc.airspeed) + " m/s");
      const double gamma = std::asin(fc.climb_rate / fc.airspeed);
      v_air = fc.airspeed * Eigen::Vector3d(std::cos(gamma) * std::cos(fc.heading),
                                            std::cos(gamma) * std::sin(fc.heading),
                                            -std::sin(gamma));
      sideslip_target = true;
    } else {
      if (fc.sideslip != 0.0) throw ConfigError("Trim: sideslip needs an airspeed > 0");
      v_air = Eigen::Vector3d(0.0, 0.0, -fc.climb_rate);
    }
    const Eigen::Vector3d v_ground = v_air + ac.environment().Wind(p.base.t);
    p.base.xdot[ix] = v_ground[0];
    p.base.xdot[iy] = v_ground[1];
    p.base.xdot[iz] = v_ground[2];
    p.base.xdot[ipsi] = fc.turn_rate;
    // In hover ψ is a given of the condition (its heading), whatever the guess;
    // in forward flight ψ is an unknown and a guess's ψ is its starting value.
    if (!guess || !sideslip_target) p.base.x[ipsi] = fc.heading - fc.sideslip;
    if (std::isfinite(fc.altitude)) p.base.x[iz] = ac.environment().datum_altitude - fc.altitude;
    given = {ix, iy, iz};
    if (!sideslip_target) given.push_back(ipsi);
    // A first guess for the body velocity along the flight path.
    if (!guess) {
      const Eigen::Vector3d v0 = v_ground;  // attitude guess is level, heading ψ
      const double c = std::cos(p.base.x[ipsi]), s = std::sin(p.base.x[ipsi]);
      p.base.x[iu] = c * v0[0] + s * v0[1];
      p.base.x[iu + 1] = -s * v0[0] + c * v0[1];
      p.base.x[iu + 2] = v0[2];
    }
  } else if (fc.airspeed != 0.0 || fc.climb_rate != 0.0 || fc.turn_rate != 0.0) {
    throw ConfigError("Trim: a flight condition needs a free rigid body named '" + b +
                      "' (the body is absent or clamped on a test stand)");
  }
  for (const auto& f : spec.fixed) {
    const int i = ac.FindState(f);
    if (i >= 0) {
      given.push_back(i);
      continue;
    }
    if (ac.FindInput(f) < 0)
      throw ConfigError("Trim: cannot fix '" + f + "': it is neither a state nor an input");
  }
  for (const auto& f : spec.free) {
    const int i = ac.FindState(f);
    if (i >= 0) given.erase(std::remove(given.begin(), given.end(), i), given.end());
  }
  // Azimuth clocks: the phases are given (the initial azimuths) and the ψ rows
  // are dropped; Ω follows from the solution (SPEC §3, report Fig. 6).
  std::vector<int> clock_rows;
  for (int i = 0; i < ac.num_states(); ++i)
    if (ac.state(i).azimuth_clock) {
      given.push_back(i);
      clock_rows.push_back(i);
    }
  p.free_derivative_states = FreeDerivativeStates(ac, spec, free_body);
  // Each such state is held at its guess (it leaves the unknowns, as with
  // `fixed`); its ẋ joins them, after the inputs, solved from its own row.
  for (int i : p.free_derivative_states)
    if (std::find(given.begin(), given.end(), i) == given.end()) given.push_back(i);
  for (int i = 0; i < ac.num_states(); ++i) {
    if (std::find(given.begin(), given.end(), i) != given.end()) continue;
    const StateSpec& s = ac.state(i);
    p.unknowns.push_back({Kind::kState, i, s.name, s.lower, s.upper});
  }
  for (int i = 0; i < ac.num_inputs(); ++i) {
    const std::string& n = ac.input(i).name;
    if (Contains(spec.fixed, n)) continue;
    p.unknowns.push_back({Kind::kInput, i, n, -std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::infinity()});
  }
  for (const auto& f : spec.free) {
    if (ac.FindState(f) >= 0 || ac.FindInput(f) >= 0) continue;
    const int i = ac.FindParam(f);
    if (i < 0)
      throw ConfigError("Trim: cannot free '" + f +
                        "': no state, input or parameter has that name");
    p.unknowns.push_back({Kind::kParam, i, f, -std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::infinity()});
  }
  for (int i : p.free_derivative_states)
    p.unknowns.push_back({Kind::kDerivative, i, DerivativeName(ac.state(i).name),
                          -std::numeric_limits<double>::infinity(),
                          std::numeric_limits<double>::infinity()});
  int dropped_row = -1;
  if (spec.free_climb_rate) {
    if (!free_body)
      throw ConfigError("Trim: free_climb_rate needs a free rigid body named '" + b + "'");
    dropped_row = ac.StateIndex(b + ".z");
  }
  p.climb_row = dropped_row;
  for (int i = 0; i < ac.num_states(); ++i)
    if (i != dropped_row &&
        std::find(clock_rows.begin(), clock_rows.end(), i) == clock_rows.end())
      p.rows.push_back(i);
  if (sideslip_target) {
    p.targets.push_back({false, ac.OutputIndex(b + ".sideslip"), b + ".sideslip", fc.sideslip,
                         0.01});
    p.any_output_target = true;
  }
  for (const auto& [name, value] : spec.targets) {
    if (!std::isfinite(value)) throw ConfigError("Trim: target '" + name + "' is not finite");
    const int i = ac.FindState(name);
    const double scale = std::max(1.0, std::abs(value)) * 1e-3;
    if (i >= 0) {
      p.targets.push_back({true, i, name, value, scale});
      continue;
    }
    const int o = ac.FindOutput(name);
    if (o < 0)
      throw ConfigError("Trim: target '" + name + "' is neither a state nor an output");
    p.targets.push_back({false, o, name, value, scale});
    p.any_output_target = true;
  }
  if (require_square && p.num_equations() != p.num_unknowns()) {
    std::string advice = StructureAdvice(p, spec);
    if (!advice.empty() && advice.back() == '\n') advice.pop_back();
    throw ConfigError("Trim: " + NotSquare(p) + "\n" + advice);
  }
  return p;
}

template <class Sys>
std::string NotSquare(const Problem<Sys>& p) {
  std::ostringstream os;
  os << "the problem is not square: " << p.num_unknowns() << " unknowns but "
     << p.num_equations() << " equations (" << p.rows.size() << " rows of F + "
     << p.targets.size() << " targets). ";
  os << (p.num_unknowns() > p.num_equations()
             ? "Add targets or fix unknowns (for example an unused input)."
             : "Free more unknowns (--free) or remove targets.");
  return os.str();
}

// Which unknowns each equation depends on, and what would make the problem
// square (internal/trim_structure.hpp). The pattern is that of the scaled
// Jacobian at the starting point and at two points near it (a zero at one
// point, such as a coupling that vanishes in hover, is not taken for a missing
// dependence), widened by every state, input and parameter that is not an
// unknown and by every derived output (as targets), for the suggestions. The
// SAS is left as the guess has it: engaged, its rows also read the fed-back
// states, which only adds dependences to rows that always hold their own
// signal state.
template <class Sys>
std::string StructureAdvice(const Problem<Sys>& p, const TrimSpec& spec) {
  const Sys& ac = *p.ac;
  Problem<Sys> wide = p;
  std::vector<internal::StructureColumn> cols;
  // Suggestion order: undo a change the user made, then inputs, parameters,
  // differential and algebraic states, and last the blade harmonics of a
  // periodic trim.
  auto priority = [&](Kind kind, int i, const std::string& toggle) {
    if (toggle.rfind("drop ", 0) == 0) return 0;
    if (kind == Kind::kInput) return 1;
    if (kind == Kind::kParam) return 2;
    if (!ac.state(i).clock.empty()) return 5;
    return ac.state(i).kind == StateKind::kDifferential ? 3 : 4;
  };
  // One letter per Kind, in its order (a free derivative is its state's 'd').
  const char kind_char[] = {'s', 'i', 'p', 'd'};
  static_assert(sizeof(kind_char) == static_cast<size_t>(Kind::kDerivative) + 1,
                "a letter for every Kind of unknown");
  for (const Unknown& u : p.unknowns) {
    const bool freed = u.kind == Kind::kParam || (u.kind == Kind::kState && Contains(spec.free, u.name));
    // A free derivative is undone by dropping its --free-derivative.
    const std::string toggle = u.kind == Kind::kDerivative
                                   ? "drop --free-derivative " + ac.state(u.index).name
                                   : (freed ? "drop --free " : "--fix ") + u.name;
    cols.push_back({u.name, kind_char[static_cast<int>(u.kind)], true, toggle,
                    priority(u.kind, u.index, toggle)});
  }
  auto is_unknown = [&](Kind kind, int i) {
    for (const Unknown& u : p.unknowns)
      if (u.kind == kind && u.index == i) return true;
    return false;
  };
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < ac.num_states(); ++i) {
    const StateSpec& s = ac.state(i);
    if (s.azimuth_clock || is_unknown(Kind::kState, i)) continue;
    wide.unknowns.push_back({Kind::kState, i, s.name, s.lower, s.upper});
    const std::string toggle = (Contains(spec.fixed, s.name) ? "drop --fix " : "--free ") + s.name;
    cols.push_back({s.name, 's', false, toggle, priority(Kind::kState, i, toggle)});
  }
  for (int i = 0; i < ac.num_inputs(); ++i)
    if (!is_unknown(Kind::kInput, i)) {
      wide.unknowns.push_back({Kind::kInput, i, ac.input(i).name, -inf, inf});
      cols.push_back({ac.input(i).name, 'i', false, "drop --fix " + ac.input(i).name, 0});
    }
  for (int i = 0; i < ac.num_params(); ++i)
    if (!is_unknown(Kind::kParam, i)) {
      wide.unknowns.push_back({Kind::kParam, i, ac.param(i).name, -inf, inf});
      cols.push_back({ac.param(i).name, 'p', false, "--free " + ac.param(i).name, 2});
    }
  std::vector<internal::StructureRow> rows;
  for (const std::string& e : p.EquationNames()) rows.push_back({e, ""});
  for (size_t t = 0; t < p.targets.size(); ++t) {
    bool user = false;
    for (const auto& tg : spec.targets) user |= tg.first == p.targets[t].name;
    if (user) rows[p.rows.size() + t].remove = "drop --target " + p.targets[t].name;
  }
  std::vector<std::string> outputs;
  for (int o = 0; o < ac.num_outputs(); ++o) {
    wide.targets.push_back({false, o, ac.output(o).name, 0.0, 1.0});
    outputs.push_back(ac.output(o).name);
  }
  wide.any_output_target = wide.any_output_target || ac.num_outputs() > 0;

  const int n = wide.num_unknowns(), m = wide.num_equations();
  std::vector<double> y0(n), y(n), res(m), jac(static_cast<size_t>(m) * n);
  for (int k = 0; k < n; ++k) {
    const Unknown& u = wide.unknowns[k];
    y0[k] = std::min(std::max(Problem<Sys>::ValueIn(p.base, u), u.lower), u.upper);
  }
  std::vector<std::vector<char>> nz(m, std::vector<char>(n, 0));
  bool evaluated = false;
  const TrimCost<Sys> cost(wide);
  for (int trial = 0; trial < 3; ++trial) {
    for (int k = 0; k < n; ++k) {
      // Deterministic relative offsets of up to 1e-3 (none on the first trial).
      const double c = trial == 0 ? 0.0 : std::sin(1.0 + 2.3 * k + 0.7 * trial);
      const Unknown& u = wide.unknowns[k];
      y[k] = std::min(std::max(y0[k] + 1e-3 * std::max(1.0, std::abs(y0[k])) * c, u.lower), u.upper);
    }
    if (!cost.Eval(y.data(), res.data(), jac.data())) continue;
    evaluated = true;
    for (int i = 0; i < m; ++i)
      for (int k = 0; k < n; ++k)
        if (jac[static_cast<size_t>(i) * n + k] != 0.0) nz[i][k] = 1;
  }
  if (!evaluated)
    return "(the model could not be evaluated at the initial guess, so which unknowns or "
           "equations are missing is not known)\n";
  std::vector<std::vector<int>> pattern(p.num_equations()), output_pattern(outputs.size());
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < n; ++k)
      if (nz[i][k]) (i < p.num_equations() ? pattern[i] : output_pattern[i - p.num_equations()]).push_back(k);
  return internal::ExplainTrimStructure(rows, cols, pattern, outputs, output_pattern);
}

template <class Sys>
std::string Describe(const Sys& ac, const TrimSpec& spec, const OperatingPoint& start) {
  const Problem<Sys> p = Setup(ac, spec, start, false, /*require_square=*/false);
  std::ostringstream os;
  os << "unknowns (" << p.num_unknowns() << "):";
  for (const auto& u : p.unknowns) os << ' ' << u.name;
  os << "\nequations (" << p.num_equations() << "):";
  for (const auto& e : p.EquationNames()) os << ' ' << e;
  os << "\ngiven:";
  for (int i = 0; i < ac.num_states(); ++i) {
    bool unknown = false;
    for (const auto& u : p.unknowns) unknown |= (u.kind == Kind::kState && u.index == i);
    if (!unknown) os << ' ' << ac.state(i).name << '=' << p.base.x[i];
  }
  os << "\nxdot_trim:";
  const auto& fd = p.free_derivative_states;
  for (int i = 0; i < ac.num_states(); ++i)
    if (p.base.xdot[i] != 0.0 && std::find(fd.begin(), fd.end(), i) == fd.end())
      os << ' ' << ac.state(i).name << '=' << p.base.xdot[i];
  if (!fd.empty()) {
    os << "\nfree derivatives (" << fd.size() << "):";
    for (int i : fd) os << ' ' << ac.state(i).name;
  }
  os << '\n';
  if (p.num_unknowns() != p.num_equations()) os << NotSquare(p) << '\n';
  os << StructureAdvice(p, spec);
  return os.str();
}

// The trim references every block declares (BlockFacts::trim_references, a
// SAS's y_ref) from the trim point; `Sys` names the states of `op`.
template <class Sys>
void StoreSas(const Aircraft& ac, const Sys& sys, OperatingPoint* op) {
  for (int b = 0; b < ac.num_blocks(); ++b)
    for (const auto& [state, param] : ac.block(b).facts().trim_references) {
      const int i = sys.FindState(state);
      if (i >= 0) op->p[ac.ParamIndex(param)] = op->x[i];
    }
}

template <class Sys>
TrimResult TrimImpl(const Sys& sys, const Aircraft& ac, const TrimSpec& spec,
                    const OperatingPoint& start, bool user_guess);

}  // namespace

std::string DescribeTrimProblem(const Aircraft& ac, const TrimSpec& spec) {
  if (!ac.finalized()) throw ConfigError("Trim: the aircraft is not finalized");
  if (!ac.periodic()) return Describe(ac, spec, ac.DefaultOperatingPoint());
  const HarmonicSystem hs(ac, spec.periodic);
  return Describe(hs, spec, hs.Reduce(ac.DefaultOperatingPoint()));
}

void StoreSasReferences(const Aircraft& ac, OperatingPoint* op) { StoreSas(ac, ac, op); }

TrimResult Trim(const Aircraft& ac, const TrimSpec& spec, const OperatingPoint* guess) {
  if (!ac.finalized()) throw ConfigError("Trim: the aircraft is not finalized");
  const OperatingPoint start = guess ? *guess : ac.DefaultOperatingPoint();
  if (!ac.periodic()) return TrimImpl(ac, ac, spec, start, guess != nullptr);
  if (spec.periodic.coordinates != BladeCoordinates::kHarmonics)
    throw ConfigError("Trim: a periodic trim represents blade motion by its harmonics "
                      "(harmonic balance); multiblade coordinates are a linearization option");
  if (start.x.size() != ac.num_states() || start.u.size() != ac.num_inputs() ||
      start.p.size() != ac.num_params())
    throw ConfigError("Trim: the initial guess does not match the aircraft's sizes");
  const HarmonicSystem hs(ac, spec.periodic);
  TrimResult res = TrimImpl(hs, ac, spec, hs.Reduce(start), guess != nullptr);
  // Rotor speeds of the solution, then the aircraft point at the initial azimuths.
  HarmonicWorkspace ws = hs.MakeWorkspace();
  Eigen::VectorXd omega;
  hs.ClockRates(ac.Context(res.op.t), res.op.x.data(), res.op.u.data(), res.op.p.data(), &omega,
                nullptr, ws);
  for (int c = 0; c < hs.num_clocks(); ++c) res.op.xdot[hs.clock_state(c)] = omega[c];
  res.op = hs.Expand(res.op);
  StoreSasReferences(ac, &res.op);
  return res;
}

namespace {

template <class Sys>
TrimResult TrimImpl(const Sys& sys, const Aircraft& ac, const TrimSpec& spec,
                    const OperatingPoint& start, bool user_guess) {
  const auto t0 = std::chrono::steady_clock::now();
  Problem<Sys> p = Setup(sys, spec, start, user_guess);
  // The trim is solved with every feedback term zero (SPEC §4): switch off
  // each block's feedback (BlockFacts::engage_param, a SAS's engage) while
  // solving, then store its references from the solution and restore the
  // engagement, so that the feedback term is zero at the trim point.
  std::vector<std::pair<int, double>> engage;
  for (int b = 0; b < ac.num_blocks(); ++b) {
    const std::string& param = ac.block(b).facts().engage_param;
    if (param.empty()) continue;
    const int i = ac.ParamIndex(param);
    engage.emplace_back(i, p.base.p[i]);
    p.base.p[i] = 0.0;
  }
  std::vector<double> y(p.num_unknowns());
  for (int k = 0; k < p.num_unknowns(); ++k) {
    const Unknown& u = p.unknowns[k];
    // A free derivative starts from the condition's ẋ_trim.
    y[k] = std::min(std::max(p.ValueIn(p.base, u), u.lower), u.upper);
  }
  ceres::Problem problem;
  auto* cost = new TrimCost<Sys>(p);
  problem.AddResidualBlock(cost, nullptr, y.data());
  for (int k = 0; k < p.num_unknowns(); ++k) {
    if (std::isfinite(p.unknowns[k].lower))
      problem.SetParameterLowerBound(y.data(), k, p.unknowns[k].lower);
    if (std::isfinite(p.unknowns[k].upper))
      problem.SetParameterUpperBound(y.data(), k, p.unknowns[k].upper);
  }
  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_QR;
  opt.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  opt.initial_trust_region_radius = 1e6;
  opt.max_num_iterations = spec.max_iterations;
  opt.function_tolerance = 1e-20;
  opt.gradient_tolerance = 1e-20;
  opt.parameter_tolerance = 1e-16;
  opt.logging_type = ceres::SILENT;
  opt.minimizer_progress_to_stdout = false;
  opt.num_threads = 1;
  std::unique_ptr<ProgressReporter<Sys>> reporter;
  if (spec.progress) {
    reporter = std::make_unique<ProgressReporter<Sys>>(spec.progress, *cost, y.data(),
                                                       p.num_equations(), spec.tolerance);
    opt.callbacks.push_back(reporter.get());
    opt.update_state_every_iteration = true;
  }
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);

  TrimResult res;
  res.iterations = static_cast<int>(summary.iterations.size()) - 1;
  res.unknowns = Eigen::Map<Eigen::VectorXd>(y.data(), p.num_unknowns());
  for (const auto& u : p.unknowns) res.unknown_names.push_back(u.name);
  res.equation_names = p.EquationNames();
  res.op = p.base;
  p.Apply(y.data(), &res.op);
  if (p.climb_row >= 0) {
    // The climb rate follows from the solution: ż_d = (R_EB V)_z.
    const int iu = sys.StateIndex(spec.body + ".u");
    const double ph = res.op.x[iu + 6], th = res.op.x[iu + 7];
    res.op.xdot[p.climb_row] = -std::sin(th) * res.op.x[iu] +
                               std::sin(ph) * std::cos(th) * res.op.x[iu + 1] +
                               std::cos(ph) * std::cos(th) * res.op.x[iu + 2];
  }
  for (int i : p.free_derivative_states)
    res.free_derivatives.emplace_back(sys.state(i).name, res.op.xdot[i]);
  res.residuals.resize(p.num_equations());
  const bool ok = cost->Eval(y.data(), res.residuals.data(), nullptr);
  StoreSas(ac, sys, &res.op);
  for (const auto& [i, v] : engage) res.op.p[i] = v;
  res.residual_norm = ok ? res.residuals.lpNorm<Eigen::Infinity>()
                         : std::numeric_limits<double>::infinity();
  res.converged = ok && res.residual_norm < spec.tolerance;
  for (int k = 0; k < p.num_unknowns(); ++k) {
    const Unknown& u = p.unknowns[k];
    auto at = [&](double bound) {
      return std::isfinite(bound) && std::abs(y[k] - bound) <= 1e-9 * std::max(1.0, std::abs(bound));
    };
    if (at(u.lower)) res.active_limits.push_back(u.name + " at lower limit " + std::to_string(u.lower));
    if (at(u.upper)) res.active_limits.push_back(u.name + " at upper limit " + std::to_string(u.upper));
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::ostringstream os;
  if (res.converged) {
    os << "trim converged: |eps|inf = " << res.residual_norm << " after " << res.iterations
       << " iterations";
    if (!res.active_limits.empty()) {
      os << "; limits active:";
      for (const auto& a : res.active_limits) os << ' ' << a;
    }
    if (!res.free_derivatives.empty()) {
      os << "; free derivatives:";
      for (const auto& [name, v] : res.free_derivatives)
        os << ' ' << DerivativeName(name) << " = " << v << ' '
           << RateUnit(sys.state(sys.FindState(name)).unit);
    }
  } else {
    os << "trim did not converge: |eps|inf = " << res.residual_norm << " > tolerance "
       << spec.tolerance << " after " << res.iterations << " iterations (Ceres: "
       << summary.message << ")";
    if (!ok) os << "; the model could not be evaluated at the last point";
    std::vector<int> order(p.num_equations());
    for (int i = 0; i < p.num_equations(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int c) {
      return std::abs(res.residuals[a]) > std::abs(res.residuals[c]);
    });
    os << ". Largest scaled residuals:";
    for (int i = 0; i < std::min(5, p.num_equations()); ++i)
      os << ' ' << res.equation_names[order[i]] << '=' << res.residuals[order[i]];
    if (!res.active_limits.empty()) {
      os << ". Unknowns at their limits (no trim may exist within them):";
      for (const auto& a : res.active_limits) os << ' ' << a << ';';
    }
  }
  res.message = os.str();
  if (spec.progress) {
    std::ostringstream done;
    done << (res.converged ? "converged" : "did not converge") << ", |eps|inf "
         << res.residual_norm << " after " << res.iterations << " iterations";
    spec.progress({Problem<Sys>::kPeriodic ? "periodic trim" : "trim", 1.0, done.str(), true});
  }
  if (!res.converged && spec.throw_on_failure) throw SolverError(res.message);
  return res;
}

}  // namespace

}  // namespace colibri
