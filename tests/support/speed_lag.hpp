#pragma once
// A minimal propulsion state for tests of speed mode `state`, written against
// the public Block API: τ Ω̇ = Ω_cmd − Ω, with Ω_cmd read by name (an input or
// a mixer effector). Owns "<name>.omega" (differential).

#include <string>

#include "colibri/core/block.hpp"

namespace colibri::testing {

class SpeedLag final : public Block {
 public:
  SpeedLag(const std::string& name, std::string command, double tau, double omega0)
      : Block(name), tau_(tau) {
    StateSpec s;
    s.name = name + ".omega";
    s.unit = "rad/s";
    s.initial = omega0;
    s.scale = omega0;
    s.residual_scale = omega0;
    DeclareState(s);
    DeclareRef(std::move(command));
  }
  std::string type_name() const override { return "SpeedLag"; }
  template <typename T>
  void Residual(const EvalContext&, const LocalView<T>& in, T* r) const {
    r[0] = tau_ * in.xdot(0) - (in.ref(0) - in.x(0));
  }
  template <typename T>
  void Outputs(const EvalContext&, const LocalView<T>&, T*) const {}

 protected:
  void DoCalcResidual(const EvalContext& ctx, const LocalView<double>& in,
                      double* r) const override {
    Residual<double>(ctx, in, r);
  }
  bool DoCalcResidualJet(const EvalContext& ctx, const LocalView<Jet>& in, Jet* r) const override {
    Residual<Jet>(ctx, in, r);
    return true;
  }

 private:
  double tau_;
};

}  // namespace colibri::testing
