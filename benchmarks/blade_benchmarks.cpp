// Cost of individual-blade rotors and of the periodic solvers on the TRV-80
// (examples/trv80/trv80.urdf: eight two-bladed rotors with flap states and
// azimuth clocks, eight DC motors, mixer and SAS): one BladeElementRotor
// residual and Jacobian, the aircraft's residual and exact Jacobian, the
// periodic trim (harmonic balance over each rotor's own revolution), the
// high-order linearization (harmonic decomposition), and simulated seconds per
// wall-clock second of time marching (counter "sim_s_per_wall_s").
//
//   build/bin/colibri_blade_benchmarks [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include <string>

#include "colibri/colibri.hpp"

namespace {

struct Trv80 {
  std::unique_ptr<colibri::Aircraft> ac;
  colibri::TrimResult trim;
  Trv80() {
    ac = colibri::LoadAircraft(std::string(COLIBRI_SOURCE_DIR) + "/examples/trv80/trv80.urdf");
    trim = colibri::Trim(*ac, colibri::TrimSpec{});
  }
};

const Trv80& Aircraft() {
  static const Trv80 f;
  return f;
}

int FirstBlade(const colibri::Aircraft& ac) {
  for (int b = 0; b < ac.num_blocks(); ++b)
    if (ac.block(b).type_name() == "BladeElementRotor") return b;
  return 0;
}

void BM_BladeRotorResidual(benchmark::State& state) {
  const colibri::Aircraft& ac = *Aircraft().ac;
  const colibri::OperatingPoint& op = Aircraft().trim.op;
  colibri::Workspace ws = ac.MakeWorkspace();
  Eigen::VectorXd full(ac.num_states());
  const colibri::EvalContext ctx = ac.Context(0.0);
  ac.Residual(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), full.data(), ws);
  const int b = FirstBlade(ac);
  const colibri::Block& blk = ac.block(b);
  Eigen::VectorXd r(blk.num_states());
  for (auto _ : state) {
    blk.CalcResidual(ctx, ws.z[b].data(), r.data());
    benchmark::DoNotOptimize(r.data());
  }
  state.SetLabel(blk.name() + ": " + std::to_string(blk.num_states()) + " rows");
}
BENCHMARK(BM_BladeRotorResidual);

void BM_BladeRotorJacobian(benchmark::State& state) {
  const colibri::Aircraft& ac = *Aircraft().ac;
  const colibri::OperatingPoint& op = Aircraft().trim.op;
  colibri::Workspace ws = ac.MakeWorkspace();
  Eigen::VectorXd full(ac.num_states());
  const colibri::EvalContext ctx = ac.Context(0.0);
  ac.Residual(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), full.data(), ws);
  const int b = FirstBlade(ac);
  const colibri::Block& blk = ac.block(b);
  colibri::LocalScratch scratch;
  scratch.Resize(blk);
  Eigen::MatrixXd jac(blk.num_states(), blk.local_size());
  for (auto _ : state) {
    colibri::CalcLocalJacobian(blk, ctx, ws.z[b].data(), false, jac, scratch);
    benchmark::DoNotOptimize(jac.data());
  }
  state.SetLabel("local size " + std::to_string(blk.local_size()) + ", exact (Jet)");
}
BENCHMARK(BM_BladeRotorJacobian);

void BM_Trv80Residual(benchmark::State& state) {
  const colibri::Aircraft& ac = *Aircraft().ac;
  const colibri::OperatingPoint& op = Aircraft().trim.op;
  colibri::Workspace ws = ac.MakeWorkspace();
  Eigen::VectorXd r(ac.num_states());
  const colibri::EvalContext ctx = ac.Context(0.0);
  for (auto _ : state) {
    ac.Residual(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), r.data(), ws);
    benchmark::DoNotOptimize(r.data());
  }
  state.SetLabel("n = " + std::to_string(ac.num_states()));
}
BENCHMARK(BM_Trv80Residual);

void BM_Trv80Jacobian(benchmark::State& state) {
  const colibri::Aircraft& ac = *Aircraft().ac;
  const colibri::OperatingPoint& op = Aircraft().trim.op;
  colibri::Workspace ws = ac.MakeWorkspace();
  colibri::SystemJacobians j;
  const colibri::EvalContext ctx = ac.Context(0.0);
  for (auto _ : state) {
    ac.Jacobians(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), &j, ws);
    benchmark::DoNotOptimize(j.dx.data());
  }
  state.SetLabel("exact (Jet)");
}
BENCHMARK(BM_Trv80Jacobian)->Unit(benchmark::kMicrosecond);

void BM_Trv80PeriodicTrim(benchmark::State& state) {
  const colibri::Aircraft& ac = *Aircraft().ac;
  int iterations = 0;
  for (auto _ : state) {
    const colibri::TrimResult t = colibri::Trim(ac, colibri::TrimSpec{});
    iterations = t.iterations;
    benchmark::DoNotOptimize(t.residual_norm);
  }
  state.counters["iterations"] = iterations;
  state.SetLabel("hover, H = 4, 24 samples per revolution, from the default guess");
}
BENCHMARK(BM_Trv80PeriodicTrim)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Trv80Linearize(benchmark::State& state) {
  const colibri::Aircraft& ac = *Aircraft().ac;
  colibri::LinearizeOptions lo;
  lo.quasi_static_rotors = state.range(0) != 0;
  size_t n = 0;
  for (auto _ : state) {
    const colibri::LinearModel lm = colibri::Linearize(ac, Aircraft().trim.op, lo);
    n = lm.states.size();
    benchmark::DoNotOptimize(lm.A.data());
  }
  state.SetLabel(std::string(lo.quasi_static_rotors ? "quasi-static rotors" : "harmonic decomposition") +
                 ", " + std::to_string(n) + " states, with eigenvalues");
}
BENCHMARK(BM_Trv80Linearize)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// 2 s from the hover trim with a lateral doublet, SAS on, 10 deg azimuth steps.
void BM_Trv80Simulate(benchmark::State& state) {
  const colibri::Aircraft& ac = *Aircraft().ac;
  colibri::SimulationOptions so;
  so.duration = 2.0;
  so.output_interval = 0.01;
  const std::vector<colibri::InputSignal> in = {colibri::InputSignal::Parse("lat:doublet:0.05:0.2:0.3")};
  double wall = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const colibri::TimeHistory th = colibri::Simulate(ac, Aircraft().trim.op, in, so);
    wall += th.stats.wall_seconds;
    steps = th.stats.steps;
  }
  state.counters["sim_s_per_wall_s"] = so.duration * static_cast<double>(state.iterations()) / wall;
  state.counters["steps"] = static_cast<double>(steps);
  state.SetLabel("SAS on, Eigen LU");
}
BENCHMARK(BM_Trv80Simulate)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
