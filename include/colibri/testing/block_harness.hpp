#pragma once
/// @file
/// `BlockHarness`: evaluates one block on its own — no aircraft, no solver —
/// for unit tests of blocks (colibri's and plugin authors'). The test sets the
/// block's own states, their derivatives, its parameters and the values of
/// everything it references, by name, then evaluates residuals, outputs and
/// Jacobians (exact, and by central finite differences for comparison).

#include <stdexcept>
#include <string>
#include <vector>

#include "colibri/core/block.hpp"
#include "colibri/core/environment.hpp"

namespace colibri::testing {

class BlockHarness {
 public:
  explicit BlockHarness(const Block& block, Environment env = {})
      : block_(block), env_(std::move(env)), z_(block.local_size(), 0.0) {
    for (int i = 0; i < block.num_states(); ++i) z_[ns() + i] = block.states()[i].initial;
    for (int i = 0; i < block.num_params(); ++i) z_[2 * ns() + i] = block.params()[i].value;
    scratch_.Resize(block);
  }

  Environment& environment() { return env_; }
  EvalContext context() const {
    EvalContext c;
    c.t = t_;
    c.env = &env_;
    c.saturate_effectors = saturate_;
    return c;
  }
  void set_time(double t) { t_ = t; }
  void set_saturate(bool s) { saturate_ = s; }

  int StateIndex(const std::string& name) const {
    for (int i = 0; i < block_.num_states(); ++i)
      if (block_.states()[i].name == name) return i;
    throw std::invalid_argument("block '" + block_.name() + "' owns no state '" + name + "'");
  }
  int ParamIndex(const std::string& name) const {
    for (int i = 0; i < block_.num_params(); ++i)
      if (block_.params()[i].name == name) return i;
    throw std::invalid_argument("block '" + block_.name() + "' owns no parameter '" + name + "'");
  }
  int RefIndex(const std::string& name, RefKind kind = RefKind::kValue) const {
    for (int i = 0; i < block_.num_refs(); ++i)
      if (block_.refs()[i].name == name && block_.refs()[i].kind == kind) return i;
    throw std::invalid_argument("block '" + block_.name() + "' reads no '" + name + "'");
  }

  void SetState(const std::string& n, double v) { z_[ns() + StateIndex(n)] = v; }
  void SetStateDot(const std::string& n, double v) { z_[StateIndex(n)] = v; }
  void SetParam(const std::string& n, double v) { z_[2 * ns() + ParamIndex(n)] = v; }
  void SetRef(const std::string& n, double v, RefKind k = RefKind::kValue) {
    z_[2 * ns() + np() + RefIndex(n, k)] = v;
  }
  double State(const std::string& n) const { return z_[ns() + StateIndex(n)]; }
  /// Direct access to the local vector [ẋ_own | x_own | p_own | refs].
  std::vector<double>& local() { return z_; }

  Eigen::VectorXd Residual() const {
    Eigen::VectorXd r(block_.num_states());
    block_.CalcResidual(context(), z_.data(), r.data());
    return r;
  }
  /// Residual in place (no allocation), for allocation tests.
  void ResidualInto(double* r) const { block_.CalcResidual(context(), z_.data(), r); }
  Eigen::VectorXd Outputs() const {
    Eigen::VectorXd y(block_.num_outputs());
    block_.CalcOutputs(context(), z_.data(), y.data());
    return y;
  }
  double Output(const std::string& name) const {
    for (int i = 0; i < block_.num_outputs(); ++i)
      if (block_.outputs()[i].name == name) return Outputs()[i];
    throw std::invalid_argument("block '" + block_.name() + "' has no output '" + name + "'");
  }
  /// The Jacobian colibri uses (Jet, or FD for double-only blocks).
  Eigen::MatrixXd Jacobian(bool outputs = false) {
    Eigen::MatrixXd j(outputs ? block_.num_outputs() : block_.num_states(), block_.local_size());
    CalcLocalJacobian(block_, context(), z_.data(), outputs, j, scratch_);
    return j;
  }
  /// Central finite differences with relative step h (for comparison).
  Eigen::MatrixXd FiniteDifferenceJacobian(double h = 1e-6, bool outputs = false) const {
    const int rows = outputs ? block_.num_outputs() : block_.num_states();
    Eigen::MatrixXd j(rows, block_.local_size());
    std::vector<double> z = z_;
    Eigen::VectorXd rp(rows), rm(rows);
    for (int c = 0; c < block_.local_size(); ++c) {
      const double z0 = z[c];
      const double step = h * std::max(1.0, std::abs(z0));
      z[c] = z0 + step;
      Eval(z, outputs, rp.data());
      z[c] = z0 - step;
      Eval(z, outputs, rm.data());
      z[c] = z0;
      j.col(c) = (rp - rm) / (2.0 * step);
    }
    // ẋ of algebraic states does not enter by definition.
    for (int i = 0; i < ns(); ++i)
      if (block_.states()[i].kind == StateKind::kAlgebraic) j.col(i).setZero();
    return j;
  }

 private:
  int ns() const { return block_.num_states(); }
  int np() const { return block_.num_params(); }
  void Eval(const std::vector<double>& z, bool outputs, double* out) const {
    if (outputs) block_.CalcOutputs(context(), z.data(), out);
    else block_.CalcResidual(context(), z.data(), out);
  }
  const Block& block_;
  Environment env_;
  std::vector<double> z_;
  LocalScratch scratch_;
  double t_ = 0.0;
  bool saturate_ = false;
};

}  // namespace colibri::testing
