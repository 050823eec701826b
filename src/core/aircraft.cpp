#include "colibri/core/aircraft.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "colibri/core/errors.hpp"
#include "colibri/core/names.hpp"

namespace colibri {
namespace {

// The names of a look-up table, for nearest-name suggestions (names.hpp).
std::vector<std::string> Names(const std::map<std::string, int>& names) {
  std::vector<std::string> out;
  out.reserve(names.size());
  for (const auto& entry : names) out.push_back(entry.first);
  return out;
}

// The end of a look-up error: the nearest names, or where the full list is.
std::string Alternatives(const std::map<std::string, int>& names, const std::string& name) {
  return SuggestNames(name, Names(names), "Aircraft::Describe() and 'colibri info' list them");
}

int Lookup(const std::map<std::string, int>& names, const std::string& name) {
  auto it = names.find(name);
  return it == names.end() ? -1 : it->second;
}

}  // namespace

void Aircraft::RequireFinalized(const char* what) const {
  if (!finalized_)
    throw ConfigError(std::string("Aircraft::") + what + " called before Finalize()");
}

void Aircraft::AddBlock(std::unique_ptr<Block> block) {
  AddBlock(BlockPtr(block.release(), BlockDeleter{}));
}

void Aircraft::AddBlock(BlockPtr block) {
  if (!block) throw ConfigError("AddBlock: null block");
  if (finalized_) throw ConfigError("cannot add block '" + block->name() + "' after Finalize()");
  for (const auto& b : blocks_)
    if (b->name() == block->name())
      throw ConfigError("two blocks are named '" + block->name() + "'");
  blocks_.push_back(std::move(block));
}

void Aircraft::AddInput(InputSpec spec) {
  if (finalized_) throw ConfigError("cannot add input '" + spec.name + "' after Finalize()");
  for (const auto& in : inputs_)
    if (in.name == spec.name) throw ConfigError("two inputs are named '" + spec.name + "'");
  inputs_.push_back(std::move(spec));
}

Environment& Aircraft::environment() { return env_; }

const Block* Aircraft::FindBlock(const std::string& name) const {
  for (const auto& b : blocks_)
    if (b->name() == name) return b.get();
  return nullptr;
}

void Aircraft::Finalize() {
  if (finalized_) return;
  if (!(env_.gravity >= 0.0) || !std::isfinite(env_.gravity))
    throw ConfigError("environment: gravity must be finite and >= 0, got " +
                      std::to_string(env_.gravity));
  std::map<std::string, std::string> owner;  // global name -> what declared it
  auto claim = [&](const std::string& name, const std::string& who) {
    auto [it, fresh] = owner.emplace(name, who);
    if (!fresh)
      throw ConfigError("name '" + name + "' is declared twice: by " + it->second + " and by " +
                        who + " (states, inputs and parameters share one name space)");
  };
  for (size_t i = 0; i < inputs_.size(); ++i) {
    claim(inputs_[i].name, "input");
    input_index_[inputs_[i].name] = static_cast<int>(i);
  }
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const Block& blk = *blocks_[b];
    state_offset_.push_back(num_states());
    param_offset_.push_back(num_params());
    output_offset_.push_back(num_outputs());
    for (const auto& s : blk.states()) {
      claim(s.name, "block '" + blk.name() + "'");
      state_index_[s.name] = num_states();
      state_block_.push_back(static_cast<int>(b));
      state_specs_.push_back(s);
    }
    for (const auto& q : blk.params()) {
      claim(q.name, "block '" + blk.name() + "'");
      param_index_[q.name] = num_params();
      param_specs_.push_back(q);
    }
    for (const auto& o : blk.outputs()) {
      if (output_index_.count(o.name))
        throw ConfigError("output '" + o.name + "' is declared twice (second by block '" +
                          blk.name() + "')");
      output_index_[o.name] = num_outputs();
      output_specs_.push_back(o);
    }
  }
  resolved_.resize(blocks_.size());
  for (size_t b = 0; b < blocks_.size(); ++b) {
    const Block& blk = *blocks_[b];
    for (const auto& ref : blk.refs()) {
      ResolvedRef rr{RefSource::kState, -1};
      if (int i = Lookup(state_index_, ref.name); i >= 0) {
        rr = {ref.kind == RefKind::kDerivative ? RefSource::kStateDerivative : RefSource::kState,
              i};
        if (ref.kind == RefKind::kDerivative && !is_differential(i))
          throw ConfigError("block '" + blk.name() + "' reads the derivative of '" + ref.name +
                            "', which is an algebraic state and has none (a body clamped on a "
                            "test stand has algebraic states: a hinged rotor on it must not read "
                            "body accelerations, DiskRotorConfig::body_accelerations = false)");
      } else if (int j = Lookup(input_index_, ref.name); j >= 0) {
        rr = {RefSource::kInput, j};
      } else if (int k = Lookup(param_index_, ref.name); k >= 0) {
        rr = {RefSource::kParam, k};
      }
      if (rr.index < 0) {
        std::map<std::string, int> all = state_index_;
        all.insert(input_index_.begin(), input_index_.end());
        all.insert(param_index_.begin(), param_index_.end());
        const std::vector<std::string> near = NearestNames(ref.name, Names(all));
        std::string hint = "; no known name is close (Aircraft::Describe() lists them)";
        for (size_t k = 0; k < near.size(); ++k)
          hint = (k ? hint + ", " : std::string("; known names nearest to it: ")) + near[k];
        throw ConfigError("block '" + blk.name() + "' reads '" + ref.name +
                          "', which no block, input or parameter provides" + hint);
      }
      if (ref.kind == RefKind::kDerivative && rr.source != RefSource::kStateDerivative)
        throw ConfigError("block '" + blk.name() + "' reads the derivative of '" + ref.name +
                          "', which is not a state");
      resolved_[b].push_back(rr);
    }
  }
  if (num_states() == 0) throw ConfigError("the aircraft has no states");
  ValidatePeriodicStates();
  finalized_ = true;
}

void Aircraft::ValidatePeriodicStates() {
  clock_of_.assign(num_states(), -1);
  for (int i = 0; i < num_states(); ++i) {
    const StateSpec& s = state_specs_[i];
    const std::string who = "state '" + s.name + "' of block '" + blocks_[state_block_[i]]->name() + "'";
    if (s.azimuth_clock) {
      if (s.kind != StateKind::kDifferential)
        throw ConfigError(who + " is an azimuth clock but algebraic; a clock is differential");
      if (!s.clock.empty())
        throw ConfigError(who + " is an azimuth clock and cannot itself be periodic");
      clocks_.push_back(i);
    }
  }
  block_clock_.assign(blocks_.size(), -1);
  for (int i = 0; i < num_states(); ++i) {
    const StateSpec& s = state_specs_[i];
    if (s.clock.empty()) continue;
    const int b = state_block_[i];
    const std::string who = "state '" + s.name + "' of block '" + blocks_[b]->name() + "'";
    const int c = Lookup(state_index_, s.clock);
    if (c < 0 || !state_specs_[c].azimuth_clock)
      throw ConfigError(who + " is declared periodic in '" + s.clock +
                        "', which is not an azimuth clock state");
    // blade -1: a rotor state (periodic in ψ itself, not one blade's).
    if (s.blade != -1 && (s.num_blades < 1 || s.blade < 0 || s.blade >= s.num_blades))
      throw ConfigError(who + " has blade " + std::to_string(s.blade) + " of " +
                        std::to_string(s.num_blades) +
                        "; need 0 <= blade < num_blades (a blade state) or blade = -1 (a rotor "
                        "state)");
    if (block_clock_[b] >= 0 && block_clock_[b] != c)
      throw ConfigError(who + " is periodic in '" + s.clock + "', but the block's other periodic "
                        "states are periodic in '" + state_specs_[block_clock_[b]].name +
                        "': a block's periodic states share one clock (one rotor per block)");
    block_clock_[b] = c;
    clock_of_[i] = c;
  }
  // Cross-rotor reads (CrossRotorReads): a block of one clock reading a
  // periodic state of another.
  for (size_t b = 0; b < blocks_.size(); ++b)
    for (ResolvedRef& r : resolved_[b])
      r.cross = block_clock_[b] >= 0 &&
                (r.source == RefSource::kState || r.source == RefSource::kStateDerivative) &&
                clock_of_[r.index] >= 0 && clock_of_[r.index] != block_clock_[b];
}

int Aircraft::FindState(const std::string& n) const { return Lookup(state_index_, n); }
int Aircraft::FindInput(const std::string& n) const { return Lookup(input_index_, n); }
int Aircraft::FindParam(const std::string& n) const { return Lookup(param_index_, n); }
int Aircraft::FindOutput(const std::string& n) const { return Lookup(output_index_, n); }

int Aircraft::StateIndex(const std::string& n) const {
  int i = FindState(n);
  if (i < 0)
    throw ConfigError("no state named '" + n + "'" + Alternatives(state_index_, n));
  return i;
}
int Aircraft::InputIndex(const std::string& n) const {
  int i = FindInput(n);
  if (i < 0)
    throw ConfigError("no input named '" + n + "'" + Alternatives(input_index_, n));
  return i;
}
int Aircraft::ParamIndex(const std::string& n) const {
  int i = FindParam(n);
  if (i < 0)
    throw ConfigError("no parameter named '" + n + "'" + Alternatives(param_index_, n));
  return i;
}
int Aircraft::OutputIndex(const std::string& n) const {
  int i = FindOutput(n);
  if (i < 0)
    throw ConfigError("no output named '" + n + "'" + Alternatives(output_index_, n));
  return i;
}

Eigen::VectorXd Aircraft::DefaultStates() const {
  RequireFinalized("DefaultStates");
  Eigen::VectorXd x(num_states());
  for (int i = 0; i < num_states(); ++i) x[i] = state_specs_[i].initial;
  return x;
}
Eigen::VectorXd Aircraft::DefaultInputs() const {
  Eigen::VectorXd u(num_inputs());
  for (int i = 0; i < num_inputs(); ++i) u[i] = inputs_[i].value;
  return u;
}
Eigen::VectorXd Aircraft::DefaultParams() const {
  RequireFinalized("DefaultParams");
  Eigen::VectorXd p(num_params());
  for (int i = 0; i < num_params(); ++i) p[i] = param_specs_[i].value;
  return p;
}
OperatingPoint Aircraft::DefaultOperatingPoint() const {
  OperatingPoint op;
  op.x = DefaultStates();
  op.xdot = Eigen::VectorXd::Zero(num_states());
  op.u = DefaultInputs();
  op.p = DefaultParams();
  return op;
}

Workspace Aircraft::MakeWorkspace() const {
  RequireFinalized("MakeWorkspace");
  Workspace ws;
  for (const auto& b : blocks_) {
    ws.z.emplace_back(b->local_size(), 0.0);
    ws.scratch.emplace_back();
    ws.scratch.back().Resize(*b);
    ws.local_jac.emplace_back(Eigen::MatrixXd::Zero(b->num_states(), b->local_size()));
    ws.local_out.emplace_back(Eigen::MatrixXd::Zero(b->num_outputs(), b->local_size()));
  }
  return ws;
}

void Aircraft::Gather(int b, const double* xdot, const double* x, const double* u,
                      const double* p, double* z, const CrossRotorReads* cross) const {
  const Block& blk = *blocks_[b];
  const int ns = blk.num_states(), np = blk.num_params();
  const int so = state_offset_[b], po = param_offset_[b];
  for (int i = 0; i < ns; ++i) z[i] = xdot[so + i];
  for (int i = 0; i < ns; ++i) z[ns + i] = x[so + i];
  for (int i = 0; i < np; ++i) z[2 * ns + i] = p[po + i];
  double* zr = z + 2 * ns + np;
  const auto& rr = resolved_[b];
  for (size_t k = 0; k < rr.size(); ++k) {
    const bool c = cross && rr[k].cross;
    switch (rr[k].source) {
      case RefSource::kState: zr[k] = (c ? cross->x : x)[rr[k].index]; break;
      case RefSource::kStateDerivative: zr[k] = (c ? cross->xdot : xdot)[rr[k].index]; break;
      case RefSource::kInput: zr[k] = u[rr[k].index]; break;
      case RefSource::kParam: zr[k] = p[rr[k].index]; break;
    }
  }
}

void Aircraft::Residual(const EvalContext& ctx, const double* xdot, const double* x,
                        const double* u, const double* p, double* residual,
                        Workspace& ws, const CrossRotorReads* cross) const {
  for (int b = 0; b < num_blocks(); ++b) {
    double* z = ws.z[b].data();
    Gather(b, xdot, x, u, p, z, cross);
    const Block& blk = *blocks_[b];
    double* r = residual + state_offset_[b];
    blk.CalcResidual(ctx, z, r);
    for (int i = 0; i < blk.num_states(); ++i)
      if (!std::isfinite(r[i]))
        throw ModelError("residual of '" + blk.states()[i].name + "' (block '" + blk.name() +
                         "') is not finite at t = " + std::to_string(ctx.t));
  }
}

Eigen::VectorXd Aircraft::Residual(const OperatingPoint& op, bool saturate) const {
  RequireFinalized("Residual");
  Workspace ws = MakeWorkspace();
  Eigen::VectorXd f(num_states());
  Residual(Context(op.t, saturate), op.xdot.data(), op.x.data(), op.u.data(), op.p.data(),
           f.data(), ws);
  return f;
}

void Aircraft::Outputs(const EvalContext& ctx, const double* xdot, const double* x,
                       const double* u, const double* p, double* y, Workspace& ws,
                       const CrossRotorReads* cross) const {
  for (int b = 0; b < num_blocks(); ++b) {
    const Block& blk = *blocks_[b];
    if (blk.num_outputs() == 0) continue;
    double* z = ws.z[b].data();
    Gather(b, xdot, x, u, p, z, cross);
    blk.CalcOutputs(ctx, z, y + output_offset_[b]);
  }
}

Eigen::VectorXd Aircraft::Outputs(const OperatingPoint& op) const {
  RequireFinalized("Outputs");
  Workspace ws = MakeWorkspace();
  Eigen::VectorXd y(num_outputs());
  Outputs(Context(op.t), op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), y.data(), ws);
  return y;
}

// Adds block b's local Jacobian (rows starting at row0 of the global matrices)
// into the global ∂/∂ẋ, ∂/∂x, ∂/∂u, ∂/∂p.
void Aircraft::Scatter(int b, const Eigen::MatrixXd& local, int row0,
                       SystemJacobians* jac, bool cross) const {
  const Block& blk = *blocks_[b];
  const int ns = blk.num_states(), np = blk.num_params();
  const int so = state_offset_[b], po = param_offset_[b];
  const int nrow = static_cast<int>(local.rows());
  const auto& rr = resolved_[b];
  for (int c = 0; c < blk.local_size(); ++c) {
    auto v = local.col(c);
    if (c < ns) {
      jac->dxdot.block(row0, so + c, nrow, 1) += v;
    } else if (c < 2 * ns) {
      jac->dx.block(row0, so + c - ns, nrow, 1) += v;
    } else if (c < 2 * ns + np) {
      jac->dp.block(row0, po + c - 2 * ns, nrow, 1) += v;
    } else {
      const ResolvedRef& r = rr[c - 2 * ns - np];
      const bool x = cross && r.cross;
      switch (r.source) {
        case RefSource::kState: (x ? jac->dx_cross : jac->dx).block(row0, r.index, nrow, 1) += v; break;
        case RefSource::kStateDerivative:
          (x ? jac->dxdot_cross : jac->dxdot).block(row0, r.index, nrow, 1) += v;
          break;
        case RefSource::kInput: jac->du.block(row0, r.index, nrow, 1) += v; break;
        case RefSource::kParam: jac->dp.block(row0, r.index, nrow, 1) += v; break;
      }
    }
  }
}

namespace {
void ResizeZero(SystemJacobians* jac, int rows, int n, int m, int np, bool cross) {
  jac->dxdot.setZero(rows, n);
  jac->dx.setZero(rows, n);
  jac->du.setZero(rows, m);
  jac->dp.setZero(rows, np);
  jac->dxdot_cross.setZero(cross ? rows : 0, cross ? n : 0);
  jac->dx_cross.setZero(cross ? rows : 0, cross ? n : 0);
}
}  // namespace

void Aircraft::Jacobians(const EvalContext& ctx, const double* xdot, const double* x,
                         const double* u, const double* p, SystemJacobians* jac,
                         Workspace& ws, const CrossRotorReads* cross) const {
  RequireFinalized("Jacobians");
  ResizeZero(jac, num_states(), num_states(), num_inputs(), num_params(), cross != nullptr);
  for (int b = 0; b < num_blocks(); ++b) {
    double* z = ws.z[b].data();
    Gather(b, xdot, x, u, p, z, cross);
    CalcLocalJacobian(*blocks_[b], ctx, z, false, ws.local_jac[b], ws.scratch[b]);
    Scatter(b, ws.local_jac[b], state_offset_[b], jac, cross != nullptr);
  }
}

SystemJacobians Aircraft::Jacobians(const OperatingPoint& op, bool saturate) const {
  RequireFinalized("Jacobians");
  Workspace ws = MakeWorkspace();
  SystemJacobians jac;
  Jacobians(Context(op.t, saturate), op.xdot.data(), op.x.data(), op.u.data(), op.p.data(),
            &jac, ws);
  return jac;
}

void Aircraft::OutputJacobians(const EvalContext& ctx, const double* xdot, const double* x,
                               const double* u, const double* p, SystemJacobians* jac,
                               Workspace& ws, const CrossRotorReads* cross) const {
  RequireFinalized("OutputJacobians");
  ResizeZero(jac, num_outputs(), num_states(), num_inputs(), num_params(), cross != nullptr);
  for (int b = 0; b < num_blocks(); ++b) {
    if (blocks_[b]->num_outputs() == 0) continue;
    double* z = ws.z[b].data();
    Gather(b, xdot, x, u, p, z, cross);
    CalcLocalJacobian(*blocks_[b], ctx, z, true, ws.local_out[b], ws.scratch[b]);
    Scatter(b, ws.local_out[b], output_offset_[b], jac, cross != nullptr);
  }
}

std::string Aircraft::Describe() const {
  RequireFinalized("Describe");
  std::ostringstream os;
  os << "blocks (" << num_blocks() << "):\n";
  for (int b = 0; b < num_blocks(); ++b) {
    const Block& blk = *blocks_[b];
    os << "  " << blk.name() << " [" << blk.type_name() << "]: " << blk.num_states()
       << " states, " << blk.num_params() << " parameters, " << blk.num_outputs()
       << " outputs\n";
    if (blk.num_refs() > 0) {
      os << "    reads:";
      for (const auto& r : blk.refs())
        os << ' ' << (r.kind == RefKind::kDerivative ? "d/dt " : "") << r.name;
      os << '\n';
    }
  }
  os << "states (" << num_states() << "):\n";
  for (int i = 0; i < num_states(); ++i)
    os << "  " << i << ' ' << state_specs_[i].name << " [" << state_specs_[i].unit << "] "
       << (is_differential(i) ? "differential" : "algebraic") << '\n';
  os << "inputs (" << num_inputs() << "):";
  // Units in brackets, as for the states: a throttle reads [-], a voltage [V].
  auto unit = [](const std::string& u) { return " [" + (u.empty() ? std::string("-") : u) + "]"; };
  for (const auto& in : inputs_) os << ' ' << in.name << unit(in.unit);
  os << "\nparameters (" << num_params() << "):";
  for (const auto& q : param_specs_) os << ' ' << q.name << '=' << q.value << unit(q.unit);
  os << "\noutputs (" << num_outputs() << "):";
  for (const auto& o : output_specs_) os << ' ' << o.name << unit(o.unit);
  os << '\n';
  return os.str();
}

}  // namespace colibri
