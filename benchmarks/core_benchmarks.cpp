// Cost of the core operations on the example quadrotor (examples/host_app):
// one residual evaluation per block and for the whole aircraft, one exact
// Jacobian, a trim, a linearization, and simulated seconds per wall-clock
// second of time marching (counter "sim_s_per_wall_s").
//
//   build/bin/colibri_benchmarks [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include "colibri/colibri.hpp"
#include "quadrotor.hpp"

namespace {

struct Fixture {
  std::unique_ptr<colibri::Aircraft> ac;
  colibri::TrimResult trim;
  explicit Fixture(bool hinged = false) {
    quadrotor::Options o;
    o.hinged = hinged;
    ac = quadrotor::Build(o);
    trim = colibri::Trim(*ac, colibri::TrimSpec{});
  }
};

const Fixture& Rigid() {
  static const Fixture f(false);
  return f;
}
const Fixture& Hinged() {
  static const Fixture f(true);
  return f;
}

void BlockResidual(benchmark::State& state, const Fixture& f, int block) {
  const colibri::Aircraft& ac = *f.ac;
  colibri::Workspace ws = ac.MakeWorkspace();
  Eigen::VectorXd r(ac.num_states());
  const colibri::OperatingPoint& op = f.trim.op;
  const colibri::EvalContext ctx = ac.Context(0.0);
  // Gather the block's local vector as the aircraft does, then time the block.
  Eigen::VectorXd full(ac.num_states());
  ac.Residual(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), full.data(), ws);
  const colibri::Block& b = ac.block(block);
  const double* z = ws.z[block].data();
  for (auto _ : state) {
    b.CalcResidual(ctx, z, r.data());
    benchmark::DoNotOptimize(r.data());
  }
  state.SetLabel(b.name() + " [" + b.type_name() + "]");
}

void BM_ResidualPerBlock(benchmark::State& state) {
  BlockResidual(state, Rigid(), static_cast<int>(state.range(0)));
}
BENCHMARK(BM_ResidualPerBlock)->DenseRange(0, 6);

void BM_ResidualHingedRotor(benchmark::State& state) { BlockResidual(state, Hinged(), 1); }
BENCHMARK(BM_ResidualHingedRotor);

void BM_AircraftResidual(benchmark::State& state) {
  const Fixture& f = state.range(0) ? Hinged() : Rigid();
  const colibri::Aircraft& ac = *f.ac;
  colibri::Workspace ws = ac.MakeWorkspace();
  Eigen::VectorXd r(ac.num_states());
  const colibri::OperatingPoint& op = f.trim.op;
  const colibri::EvalContext ctx = ac.Context(0.0);
  for (auto _ : state) {
    ac.Residual(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), r.data(), ws);
    benchmark::DoNotOptimize(r.data());
  }
  state.SetLabel(std::string(state.range(0) ? "hinged" : "rigid") + " rotors, n = " +
                 std::to_string(ac.num_states()));
}
BENCHMARK(BM_AircraftResidual)->Arg(0)->Arg(1);

void BM_AircraftJacobian(benchmark::State& state) {
  const Fixture& f = state.range(0) ? Hinged() : Rigid();
  const colibri::Aircraft& ac = *f.ac;
  colibri::Workspace ws = ac.MakeWorkspace();
  colibri::SystemJacobians j;
  const colibri::OperatingPoint& op = f.trim.op;
  const colibri::EvalContext ctx = ac.Context(0.0);
  for (auto _ : state) {
    ac.Jacobians(ctx, op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), &j, ws);
    benchmark::DoNotOptimize(j.dx.data());
  }
  state.SetLabel(std::string(state.range(0) ? "hinged" : "rigid") + " rotors, exact (Jet)");
}
BENCHMARK(BM_AircraftJacobian)->Arg(0)->Arg(1);

void BM_TrimHover(benchmark::State& state) {
  const Fixture& f = Rigid();
  for (auto _ : state) benchmark::DoNotOptimize(colibri::Trim(*f.ac, colibri::TrimSpec{}));
}
BENCHMARK(BM_TrimHover)->Unit(benchmark::kMillisecond);

void BM_Linearize(benchmark::State& state) {
  const Fixture& f = Rigid();
  for (auto _ : state) benchmark::DoNotOptimize(colibri::Linearize(*f.ac, f.trim.op));
}
BENCHMARK(BM_Linearize)->Unit(benchmark::kMillisecond);

// 10 s of flight with a lateral 3-2-1-1 and a longitudinal doublet, SAS on.
void BM_Simulate(benchmark::State& state) {
  const Fixture& f = state.range(1) ? Hinged() : Rigid();
  colibri::SimulationOptions so;
  so.duration = 10.0;
  so.output_interval = 0.01;
  so.linear_solver = state.range(0) ? colibri::LinearSolverKind::kSundialsDense
                                    : colibri::LinearSolverKind::kEigenDense;
  const std::vector<colibri::InputSignal> in = {
      colibri::InputSignal::Parse("lat:3211:0.02:1:0.3"),
      colibri::InputSignal::Parse("lon:doublet:0.03:5:0.5")};
  double wall = 0.0;
  long steps = 0;
  for (auto _ : state) {
    const colibri::TimeHistory th = colibri::Simulate(*f.ac, f.trim.op, in, so);
    wall += th.stats.wall_seconds;
    steps = th.stats.steps;
  }
  state.counters["sim_s_per_wall_s"] = so.duration * static_cast<double>(state.iterations()) / wall;
  state.counters["steps"] = static_cast<double>(steps);
  state.SetLabel(std::string(state.range(0) ? "SUNDIALS dense" : "Eigen LU") +
                 (state.range(1) ? ", hinged rotors" : ", rigid rotors"));
}
BENCHMARK(BM_Simulate)->Args({0, 0})->Args({1, 0})->Args({0, 1})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
