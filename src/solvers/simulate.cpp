#include "colibri/solvers/simulate.hpp"

#include <ida/ida_ls.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "colibri/core/errors.hpp"
#include "internal/sundials_compat.hpp"

namespace colibri {
namespace {

struct SimData {
  const Aircraft* ac = nullptr;
  const std::vector<InputSignal>* signals = nullptr;
  std::vector<int> input_of, param_of;  // per signal: target index or -1
  Workspace ws;
  SystemJacobians jac;
  Eigen::VectorXd u0, p0, u, p;
  std::vector<double> rtol, atol;
  double seg_end = 0.0;  // inputs are evaluated as left limits here
  bool seg_end_is_break = false;
  bool saturate = true;
  // Continuation across an input jump (see Initialize in Simulate): the inputs
  // are u_from + blend (u(t) − u_from); blend = 1 is the plain signal.
  double blend = 1.0;
  Eigen::VectorXd u_from, p_from;
  std::string model_error, ida_message;

  void SetInputs(double t) {
    double tq = t;
    if (seg_end_is_break) tq = std::min(t, seg_end - 1e-10 * std::max(1.0, std::abs(seg_end)));
    u = u0;
    p = p0;
    for (size_t k = 0; k < signals->size(); ++k) {
      const double v = (*signals)[k].Value(tq);
      if (input_of[k] >= 0) u[input_of[k]] += v;
      else p[param_of[k]] += v;
    }
    if (blend < 1.0) {
      u = u_from + blend * (u - u_from);
      p = p_from + blend * (p - p_from);
    }
  }
};

int Residual(internal::SunRealType t, N_Vector y, N_Vector yp, N_Vector rr, void* user) {
  auto* d = static_cast<SimData*>(user);
  try {
    d->SetInputs(t);
    d->ac->Residual(d->ac->Context(t, d->saturate), N_VGetArrayPointer(yp), N_VGetArrayPointer(y),
                    d->u.data(), d->p.data(), N_VGetArrayPointer(rr), d->ws);
    return 0;
  } catch (const ModelError& e) {
    d->model_error = e.what();
    return 1;  // recoverable: IDA retries with a smaller step
  } catch (const std::exception& e) {
    d->model_error = e.what();
    return -1;
  }
}

int Jacobian(internal::SunRealType t, internal::SunRealType cj, N_Vector y, N_Vector yp,
             N_Vector, SUNMatrix jm, void* user, N_Vector, N_Vector, N_Vector) {
  auto* d = static_cast<SimData*>(user);
  try {
    d->SetInputs(t);
    d->ac->Jacobians(d->ac->Context(t, d->saturate), N_VGetArrayPointer(yp),
                     N_VGetArrayPointer(y), d->u.data(), d->p.data(), &d->jac, d->ws);
    const long n = d->ac->num_states();
    Eigen::Map<Eigen::MatrixXd> j(SUNDenseMatrix_Data(jm), n, n);
    j = d->jac.dx + cj * d->jac.dxdot;
    return 0;
  } catch (const ModelError& e) {
    d->model_error = e.what();
    return 1;
  } catch (const std::exception& e) {
    d->model_error = e.what();
    return -1;
  }
}

// Error weights: relative + absolute, or absolute only for clock states.
int Weights(N_Vector y, N_Vector ewt, void* user) {
  auto* d = static_cast<SimData*>(user);
  const double* yv = N_VGetArrayPointer(y);
  double* w = N_VGetArrayPointer(ewt);
  for (size_t i = 0; i < d->rtol.size(); ++i) w[i] = 1.0 / (d->rtol[i] * std::abs(yv[i]) + d->atol[i]);
  return 0;
}

void ErrorHandler(int, const char* module, const char* function, char* msg, void* user) {
  auto* d = static_cast<SimData*>(user);
  d->ida_message = std::string(module) + "/" + function + ": " + msg;
}

}  // namespace

Eigen::VectorXd TimeHistory::Series(const std::string& name) const {
  for (size_t i = 0; i < state_names.size(); ++i)
    if (state_names[i] == name) return x.col(static_cast<long>(i));
  for (size_t i = 0; i < input_names.size(); ++i)
    if (input_names[i] == name) return u.col(static_cast<long>(i));
  for (size_t i = 0; i < output_names.size(); ++i)
    if (output_names[i] == name) return y.col(static_cast<long>(i));
  throw ConfigError("time history has no series named '" + name + "'");
}

void TimeHistory::WriteCsv(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw ConfigError("cannot write '" + path + "'");
  out << "time";
  for (const auto& n : state_names) out << ',' << n;
  for (const auto& n : input_names) out << ',' << n;
  for (const auto& n : output_names) out << ',' << n;
  out << "\ns";
  for (const auto& n : state_units) out << ',' << n;
  for (const auto& n : input_units) out << ',' << n;
  for (const auto& n : output_units) out << ',' << n;
  out << '\n' << std::setprecision(17);
  for (size_t k = 0; k < time.size(); ++k) {
    out << time[k];
    for (long i = 0; i < x.cols(); ++i) out << ',' << x(static_cast<long>(k), i);
    for (long i = 0; i < u.cols(); ++i) out << ',' << u(static_cast<long>(k), i);
    for (long i = 0; i < y.cols(); ++i) out << ',' << y(static_cast<long>(k), i);
    out << '\n';
  }
}

TimeHistory Simulate(const Aircraft& ac, const OperatingPoint& initial,
                     const std::vector<InputSignal>& signals, const SimulationOptions& opt) {
  if (!ac.finalized()) throw ConfigError("Simulate: the aircraft is not finalized");
  const long n = ac.num_states();
  if (initial.x.size() != n || initial.xdot.size() != n || initial.u.size() != ac.num_inputs() ||
      initial.p.size() != ac.num_params())
    throw ConfigError("Simulate: the initial point does not match the aircraft's sizes");
  if (!(opt.duration > 0.0) || !(opt.output_interval > 0.0))
    throw ConfigError("Simulate: duration and output interval must be > 0 s");
  if (!(opt.relative_tolerance > 0.0) || !(opt.absolute_tolerance > 0.0))
    throw ConfigError("Simulate: tolerances must be > 0");
  if (!opt.keep_samples && !opt.observer)
    throw ConfigError("Simulate: keep_samples = false needs an observer (SimulationOptions::"
                      "observer): without one the samples would be lost");
  const auto wall0 = std::chrono::steady_clock::now();

  SimData d;
  d.ac = &ac;
  d.signals = &signals;
  d.ws = ac.MakeWorkspace();
  d.u0 = initial.u;
  d.p0 = initial.p;
  d.saturate = opt.saturate_effectors;
  std::vector<double> breaks;
  for (const auto& s : signals) {
    const int i = ac.FindInput(s.channel), q = ac.FindParam(s.channel);
    if (i < 0 && q < 0)
      throw ConfigError("Simulate: signal channel '" + s.channel +
                        "' is neither an input nor a parameter of the aircraft");
    d.input_of.push_back(i);
    d.param_of.push_back(i >= 0 ? -1 : q);
    for (double b : s.Breakpoints())
      if (b > 0.0 && b < opt.duration) breaks.push_back(b);
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end(),
                           [](double a, double b) { return std::abs(a - b) < 1e-12; }),
               breaks.end());
  for (long i = 0; i < n; ++i) {
    const StateSpec& s = ac.state(static_cast<int>(i));
    d.rtol.push_back(s.absolute_tolerance_only ? 0.0 : opt.relative_tolerance);
    d.atol.push_back(opt.absolute_tolerance * s.scale);
  }
  std::vector<int> out_idx;
  for (const auto& name : opt.outputs) out_idx.push_back(ac.OutputIndex(name));

  internal::Context sc;
  internal::Vector y(n, sc.ctx), yp(n, sc.ctx), id(n, sc.ctx);
  for (long i = 0; i < n; ++i) {
    y.data()[i] = initial.x[i];
    yp.data()[i] = initial.xdot[i];
    id.data()[i] = ac.is_differential(static_cast<int>(i)) ? 1.0 : 0.0;
  }
  internal::IdaMemory ida(sc.ctx);
  void* mem = ida.mem;
  auto check = [&](int flag, const char* what) {
    if (flag < 0)
      throw SolverError(std::string("IDA setup failed in ") + what + ": " + d.ida_message);
  };
  check(IDAInit(mem, Residual, 0.0, y.v, yp.v), "IDAInit");
  check(IDASetUserData(mem, &d), "IDASetUserData");
  check(IDASetErrHandlerFn(mem, ErrorHandler, &d), "IDASetErrHandlerFn");
  check(IDAWFtolerances(mem, Weights), "IDAWFtolerances");
  check(IDASetId(mem, id.v), "IDASetId");
  internal::Matrix jm(n, sc.ctx);
  internal::LinearSolver ls;
  ls.s = opt.linear_solver == LinearSolverKind::kEigenDense
             ? internal::NewEigenDenseSolver(n, sc.ctx)
             : SUNLinSol_Dense(y.v, jm.m, sc.ctx);
  check(IDASetLinearSolver(mem, ls.s, jm.m), "IDASetLinearSolver");
  check(IDASetJacFn(mem, Jacobian), "IDASetJacFn");
  check(IDASetMaxNumSteps(mem, opt.max_steps_per_output), "IDASetMaxNumSteps");
  if (opt.max_step > 0.0) check(IDASetMaxStep(mem, opt.max_step), "IDASetMaxStep");
  if (!(opt.max_azimuth_step > 0.0))
    throw ConfigError("Simulate: max_azimuth_step must be > 0 rad");
  // Individual-blade rotors (SPEC §6.2): the step may not exceed an azimuth
  // increment of the fastest rotor at its current speed (ψ̇ of its clock).
  auto limit_step = [&]() {
    double fastest = 0.0;
    for (int c : ac.clocks()) fastest = std::max(fastest, std::abs(yp.data()[c]));
    if (fastest <= 0.0) return;
    double h = opt.max_azimuth_step / fastest;
    if (opt.max_step > 0.0) h = std::min(h, opt.max_step);
    check(IDASetMaxStep(mem, h), "IDASetMaxStep");
  };

  std::string ic_note;  // how far a continuation across an input jump got
  auto fail = [&](double t, int flag) {
    std::ostringstream os;
    // IDAGetReturnFlagName returns a malloc'd string that the caller frees.
    char* flag_name = IDAGetReturnFlagName(flag);
    os << "time marching failed at t = " << t << " s (" << (flag_name ? flag_name : "?") << ")";
    std::free(flag_name);
    if (!d.ida_message.empty()) os << ": " << d.ida_message;
    if (!d.model_error.empty()) os << "; last model error: " << d.model_error;
    if (!ic_note.empty()) os << "; " << ic_note;
    internal::Vector ewt(n, sc.ctx), ele(n, sc.ctx);
    if (IDAGetErrWeights(mem, ewt.v) == 0 && IDAGetEstLocalErrors(mem, ele.v) == 0) {
      long worst = 0;
      double wmax = -1.0;
      for (long i = 0; i < n; ++i) {
        const double w = std::abs(ewt.data()[i] * ele.data()[i]);
        if (w > wmax) wmax = w, worst = i;
      }
      if (wmax > 0.0)
        os << "; the state with the largest weighted local error is '"
           << ac.state(static_cast<int>(worst)).name << "'";
    }
    if (opt.progress) {  // end the progress display; the error says the rest
      char line[80];
      std::snprintf(line, sizeof(line), "failed at %.4g of %.4g s", t, opt.duration);
      opt.progress({"simulate", std::max(0.0, t / opt.duration), line, true});
    }
    throw SolverError(os.str());
  };

  const long nsamples = static_cast<long>(std::floor(opt.duration / opt.output_interval + 1e-9)) + 1;
  TimeHistory th;
  for (int i = 0; i < n; ++i) {
    th.state_names.push_back(ac.state(i).name);
    th.state_units.push_back(ac.state(i).unit);
  }
  for (int i = 0; i < ac.num_inputs(); ++i) {
    th.input_names.push_back(ac.input(i).name);
    th.input_units.push_back(ac.input(i).unit);
  }
  for (int o : out_idx) {
    th.output_names.push_back(ac.output(o).name);
    th.output_units.push_back(ac.output(o).unit);
  }
  // The observer's header: names and units, no rows.
  if (opt.observer) {
    TimeHistory header = th;
    header.x.resize(0, n);
    header.xdot.resize(0, n);
    header.u.resize(0, ac.num_inputs());
    header.y.resize(0, static_cast<long>(out_idx.size()));
    opt.observer->Begin(header);
  }
  // Without keep_samples the history holds no rows (and nothing per sample is
  // allocated): the observer has them.
  const long rows = opt.keep_samples ? nsamples : 0;
  th.x.resize(rows, n);
  th.xdot.resize(rows, n);
  th.u.resize(rows, ac.num_inputs());
  th.y.resize(rows, static_cast<long>(out_idx.size()));
  if (opt.keep_samples) th.time.reserve(static_cast<size_t>(nsamples));
  // One sample's values, handed to the observer and copied into the rows.
  Eigen::VectorXd yall(ac.num_outputs()), sx(n), sxdot(n), su(ac.num_inputs()),
      sy(static_cast<long>(out_idx.size()));
  long recorded = 0;
  auto record = [&](double t) {
    if (recorded >= nsamples) return;
    d.SetInputs(t);
    sx = Eigen::Map<Eigen::VectorXd>(y.data(), n);
    sxdot = Eigen::Map<Eigen::VectorXd>(yp.data(), n);
    su = d.u;
    if (!out_idx.empty()) {
      ac.Outputs(ac.Context(t), yp.data(), y.data(), d.u.data(), d.p.data(), yall.data(), d.ws);
      for (size_t j = 0; j < out_idx.size(); ++j) sy[static_cast<long>(j)] = yall[out_idx[j]];
    }
    if (opt.observer) opt.observer->Sample(t, sx, sxdot, su, sy);
    if (opt.keep_samples) {
      th.time.push_back(t);
      th.x.row(recorded) = sx.transpose();
      th.xdot.row(recorded) = sxdot.transpose();
      th.u.row(recorded) = su.transpose();
      th.y.row(recorded) = sy.transpose();
    }
    ++recorded;
  };

  // IDAReInit resets IDA's counters: add them up segment by segment.
  auto accumulate = [&]() {
    long nst = 0, nre = 0, nje = 0;
    IDAGetNumSteps(mem, &nst);
    IDAGetNumResEvals(mem, &nre);
    IDAGetNumJacEvals(mem, &nje);
    th.stats.steps += nst;
    th.stats.residual_evaluations += nre;
    th.stats.jacobian_evaluations += nje;
  };
  // Consistent algebraic states and derivatives at t0 for the inputs that hold
  // from t0 on. IDACalcIC takes full Newton steps from the left-limit point; after
  // a large input jump such a step can overshoot a kink of the model (an
  // effector reaching its limit, where the linearization still says "not
  // saturated") into a region where a block refuses to evaluate (a rotor below
  // its minimum speed), and IDACalcIC cannot recover from a failed residual in
  // its line search. Then the jump is approached by continuation: the inputs
  // move from their left limits to their new values in steps (halved on each
  // failure, down to 1/256 of the jump), each step starting from the
  // consistent point of the previous one.
  auto initialize = [&](double t0, double tout1) {
    const int flag0 = IDACalcIC(mem, IDA_YA_YDP_INIT, tout1);
    if (flag0 >= 0) return;
    const bool retry = flag0 == IDA_NO_RECOVERY || flag0 == IDA_FIRST_RES_FAIL ||
                       flag0 == IDA_CONV_FAIL || flag0 == IDA_LINESEARCH_FAIL;
    if (!retry) fail(t0, flag0);
    // Inputs at t0 (right limit) and just before t0 (left limit).
    const bool is_break = d.seg_end_is_break;
    d.SetInputs(t0);
    const Eigen::VectorXd u_to = d.u, p_to = d.p;
    d.seg_end_is_break = false;
    d.SetInputs(t0 - 1e-10 * std::max(1.0, std::abs(t0)));
    d.seg_end_is_break = is_break;
    if (d.u == u_to && d.p == p_to) fail(t0, flag0);  // no jump: nothing to approach
    d.u_from = d.u;
    d.p_from = d.p;
    internal::Vector y0(n, sc.ctx), yp0(n, sc.ctx);
    for (long i = 0; i < n; ++i) {
      y0.data()[i] = y.data()[i];
      yp0.data()[i] = yp.data()[i];
    }
    double done = 0.0, step = 0.5;
    while (done < 1.0) {
      const double target = std::min(1.0, done + step);
      d.blend = target;
      accumulate();
      check(IDAReInit(mem, t0, y0.v, yp0.v), "IDAReInit");
      const int flag = IDACalcIC(mem, IDA_YA_YDP_INIT, tout1);
      if (flag >= 0) {
        check(IDAGetConsistentIC(mem, y0.v, yp0.v), "IDAGetConsistentIC");
        done = target;
        continue;
      }
      step *= 0.5;
      if (step < 1.0 / 256.0) {
        d.blend = 1.0;
        std::ostringstream note;
        note << "no consistent initial point beyond " << 100.0 * done
             << " % of the input jump (approached by continuation)";
        ic_note = note.str();
        fail(t0, flag);
      }
    }
    d.blend = 1.0;  // IDA now holds the consistent point for the new inputs
  };

  // Segments between input discontinuities.
  std::vector<double> ends = breaks;
  ends.push_back(opt.duration);
  double t0 = 0.0;
  long next = 0;  // index of the next output sample
  for (size_t s = 0; s < ends.size(); ++s) {
    const double t1 = ends[s];
    d.seg_end = t1;
    d.seg_end_is_break = s + 1 < ends.size();
    // Consistent algebraic states and derivatives for the inputs of this segment.
    if (s > 0) {
      accumulate();
      check(IDAReInit(mem, t0, y.v, yp.v), "IDAReInit");
      ++th.stats.reinitializations;
    }
    const double h = std::min(t1 - t0, opt.output_interval);
    initialize(t0, t0 + h);
    check(IDAGetConsistentIC(mem, y.v, yp.v), "IDAGetConsistentIC");
    limit_step();
    int flag = 0;
    if (s == 0) {
      record(0.0);
      next = 1;
    }
    check(IDASetStopTime(mem, t1), "IDASetStopTime");
    double tret = t0;
    while (next < nsamples && next * opt.output_interval <= t1 + 1e-12 * std::max(1.0, t1)) {
      const double tout = std::min(next * opt.output_interval, t1);
      flag = IDASolve(mem, tout, &tret, y.v, yp.v, IDA_NORMAL);
      if (flag < 0) fail(tret, flag);
      record(next * opt.output_interval);
      ++next;
      limit_step();
      if (opt.progress && next % std::max<long>(1, nsamples / 20) == 0) {
        char line[80];
        std::snprintf(line, sizeof(line), "%.2f of %.2f s", tret, opt.duration);
        opt.progress({"simulate", tret / opt.duration, line, false});
      }
    }
    if (tret < t1 - 1e-12 * std::max(1.0, t1)) {
      flag = IDASolve(mem, t1, &tret, y.v, yp.v, IDA_NORMAL);
      if (flag < 0) fail(tret, flag);
    }
    t0 = t1;
  }
  accumulate();
  th.stats.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (opt.observer) opt.observer->End(th.stats);
  if (opt.progress) opt.progress({"simulate", 1.0, "done", true});
  return th;
}

}  // namespace colibri
