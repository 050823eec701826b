#include "colibri/core/block.hpp"

#include <algorithm>
#include <cmath>

#include "colibri/core/errors.hpp"

namespace colibri {

Block::Block(std::string name) : name_(std::move(name)) {
  if (name_.empty()) throw ConfigError("a block needs a non-empty name");
  if (name_.find_first_of(" \t\n") != std::string::npos)
    throw ConfigError("block name '" + name_ + "' contains white space");
}

int Block::DeclareState(StateSpec spec) {
  if (spec.name.empty()) throw ConfigError(name_ + ": a state needs a name");
  if (!(spec.scale > 0.0) || !(spec.residual_scale > 0.0))
    throw ConfigError(name_ + ": state '" + spec.name + "' needs positive scales");
  states_.push_back(std::move(spec));
  return num_states() - 1;
}

int Block::DeclareParam(ParamSpec spec) {
  if (spec.name.empty()) throw ConfigError(name_ + ": a parameter needs a name");
  params_.push_back(std::move(spec));
  return num_params() - 1;
}

int Block::DeclareRef(std::string name, RefKind kind) {
  if (name.empty()) throw ConfigError(name_ + ": a reference needs a name");
  refs_.push_back({std::move(name), kind});
  return num_refs() - 1;
}

int Block::DeclareCommand(CommandSpec spec) {
  const int i = DeclareRef(spec.signal);
  facts_.commands.push_back(std::move(spec));
  return i;
}

int Block::DeclareOutput(OutputSpec spec) {
  outputs_.push_back(std::move(spec));
  return num_outputs() - 1;
}

void LocalScratch::Resize(const Block& block) {
  const size_t nz = block.local_size();
  const size_t nr = std::max(block.num_states(), block.num_outputs());
  z.assign(nz, 0.0);
  r1.assign(nr, 0.0);
  r2.assign(nr, 0.0);
  zj.assign(nz, Jet(0.0));
  rj.assign(nr, Jet(0.0));
}

bool CalcLocalJacobian(const Block& blk, const EvalContext& ctx, const double* z_in, bool outputs,
                       Eigen::Ref<Eigen::MatrixXd> jac, LocalScratch& s) {
  const int nz = blk.local_size();
  const int ns = blk.num_states();
  const int nrows = outputs ? blk.num_outputs() : ns;
  if (jac.rows() != nrows || jac.cols() != nz || static_cast<int>(s.z.size()) != nz)
    throw Error("CalcLocalJacobian: sizes do not match block '" + blk.name() + "'");
  jac.setZero();
  // Columns of ẋ for algebraic own states are zero by definition: skip them.
  auto skip = [&](int col) {
    return col < ns && blk.states()[col].kind == StateKind::kAlgebraic;
  };
  for (int i = 0; i < nz; ++i) s.zj[i] = Jet(z_in[i]);
  bool have_jet = true;
  for (int c0 = 0; c0 < nz && have_jet; c0 += kJetWidth) {
    const int width = std::min(kJetWidth, nz - c0);
    bool any = false;
    for (int k = 0; k < width; ++k) any |= !skip(c0 + k);
    if (!any) continue;
    for (int k = 0; k < width; ++k) s.zj[c0 + k].v[k] = 1.0;
    have_jet = outputs ? blk.CalcOutputs(ctx, s.zj.data(), s.rj.data())
                       : blk.CalcResidual(ctx, s.zj.data(), s.rj.data());
    for (int k = 0; k < width; ++k) s.zj[c0 + k].v[k] = 0.0;
    if (!have_jet) break;
    for (int k = 0; k < width; ++k) {
      if (skip(c0 + k)) continue;
      for (int i = 0; i < nrows; ++i) jac(i, c0 + k) = s.rj[i].v[k];
    }
  }
  if (have_jet) return true;
  // Fallback: central differences with a step scaled to the variable.
  for (int i = 0; i < nz; ++i) s.z[i] = z_in[i];
  for (int c = 0; c < nz; ++c) {
    if (skip(c)) continue;
    const double z0 = s.z[c];
    const double h = 1e-6 * std::max(1.0, std::abs(z0));
    s.z[c] = z0 + h;
    if (outputs) blk.CalcOutputs(ctx, s.z.data(), s.r1.data());
    else blk.CalcResidual(ctx, s.z.data(), s.r1.data());
    s.z[c] = z0 - h;
    if (outputs) blk.CalcOutputs(ctx, s.z.data(), s.r2.data());
    else blk.CalcResidual(ctx, s.z.data(), s.r2.data());
    s.z[c] = z0;
    for (int i = 0; i < nrows; ++i) jac(i, c) = (s.r1[i] - s.r2[i]) / (2.0 * h);
  }
  return false;
}

}  // namespace colibri
