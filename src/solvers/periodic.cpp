#include "colibri/solvers/periodic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "colibri/core/errors.hpp"

namespace colibri {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// "rotor1.beta_1" -> "rotor1.beta": the quantity a blade state measures.
std::string QuantityName(const std::string& s) {
  const size_t u = s.find_last_of('_');
  if (u == std::string::npos || u + 1 >= s.size()) return s;
  for (size_t k = u + 1; k < s.size(); ++k)
    if (s[k] < '0' || s[k] > '9') return s;
  return s.substr(0, u);
}

}  // namespace

HarmonicSystem::HarmonicSystem(const Aircraft& ac, const PeriodicOptions& opt)
    : ac_(&ac), opt_(opt) {
  if (!ac.finalized()) throw ConfigError("HarmonicSystem: the aircraft is not finalized");
  const int h = opt.harmonics;
  if (h < 0 || h > 32) throw ConfigError("periodic options: harmonics must be in [0, 32]");
  if (opt.azimuth_points <= 2 * h || opt.azimuth_points > 1440)
    throw ConfigError("periodic options: azimuth_points (" + std::to_string(opt.azimuth_points) +
                      ") must exceed 2 x harmonics (" + std::to_string(2 * h) +
                      ") so that the harmonics are resolved, and be at most 1440");
  const int n = ac.num_states();
  full_to_reduced_.assign(n, -1);
  mean_coordinate_.assign(n, -1);
  // Non-periodic states keep their order; the periodic coordinates follow, clock by clock.
  for (int i = 0; i < n; ++i) {
    if (ac.clock_of(i) >= 0) continue;
    full_to_reduced_[i] = static_cast<int>(specs_.size());
    reduced_to_full_.push_back(i);
    specs_.push_back(ac.state(i));
    coord_kind_.push_back(0);
  }
  const bool harmonics = opt.coordinates == BladeCoordinates::kHarmonics;
  for (int ci : ac.clocks()) {
    Clock c;
    c.full = ci;
    c.reduced = full_to_reduced_[ci];
    std::vector<int> blade_states;  // positions in c.periodic
    for (int i = 0; i < n; ++i)
      if (ac.clock_of(i) == ci) {
        const StateSpec& s = ac.state(i);
        if (s.blade >= 0) {
          blade_states.push_back(static_cast<int>(c.periodic.size()));
          c.num_blades = s.num_blades;
        }
        c.periodic.push_back(i);
        c.blade.push_back(s.blade);
      }
    const int np = static_cast<int>(c.periodic.size());
    c.offset.assign(np, 0);
    c.coef0 = num_states();
    // Coordinate `name` of periodic state `full`: the constant one keeps the
    // state's initial value and limits; the others start at zero, unbounded.
    auto add = [&](int full, const std::string& name, bool constant) {
      StateSpec s = ac.state(full);
      const bool rotor_state = s.blade < 0;
      s.name = name;
      s.clock.clear();
      s.blade = -1;
      s.num_blades = 0;
      if (!constant) {
        s.initial = 0.0;
        s.lower = -std::numeric_limits<double>::infinity();
        s.upper = std::numeric_limits<double>::infinity();
      } else if (rotor_state) {
        mean_coordinate_[full] = num_states();
      }
      specs_.push_back(s);
      reduced_to_full_.push_back(-1);
      coord_kind_.push_back(rotor_state ? 2 : 1);
    };
    if (harmonics) {
      for (int k = 0; k < np; ++k) {
        const int i = c.periodic[k];
        c.offset[k] = num_states() - c.coef0;
        add(i, ac.state(i).name + ".h0", true);
        for (int m = 1; m <= h; ++m) {
          add(i, ac.state(i).name + ".c" + std::to_string(m), false);
          add(i, ac.state(i).name + ".s" + std::to_string(m), false);
        }
      }
    } else if (!blade_states.empty()) {
      const int nbs = static_cast<int>(blade_states.size());
      const int nb = c.num_blades;
      const std::string& clock_name = ac.state(ci).name;
      if (nb < 3)
        throw ConfigError("multiblade coordinates need at least three blades, but the rotor of clock '" +
                          clock_name + "' has " + std::to_string(nb) +
                          " (a two-bladed rotor keeps 2/rev-periodic coefficients in multiblade "
                          "coordinates: use the harmonic decomposition)");
      if (nbs % nb != 0) throw ConfigError("clock '" + clock_name + "': blade states are not the same for every blade");
      c.nq = nbs / nb;
      for (int j = 0; j < nbs; ++j) {
        const int k = blade_states[j];
        if (ac.state(c.periodic[k]).num_blades != nb || c.blade[k] != j / c.nq)
          throw ConfigError("clock '" + clock_name +
                            "': multiblade coordinates need the blade states declared blade by "
                            "blade, in the same order for every blade");
        c.offset[k] = (j % c.nq) * nb;
      }
      for (int q = 0; q < c.nq; ++q) {
        const int i = c.periodic[blade_states[q]];
        const std::string base = QuantityName(ac.state(i).name);
        add(i, base + ".0", true);
        for (int m = 1; m <= (nb - 1) / 2; ++m) {
          add(i, base + "." + std::to_string(m) + "c", false);
          add(i, base + "." + std::to_string(m) + "s", false);
        }
        if (nb % 2 == 0) add(i, base + ".d", false);
      }
    }
    if (!harmonics)  // rotor states: their means only
      for (int k = 0; k < np; ++k)
        if (c.blade[k] < 0) {
          c.offset[k] = num_states() - c.coef0;
          add(c.periodic[k], ac.state(c.periodic[k]).name + ".h0", true);
        }
    c.ncoef = num_states() - c.coef0;
    // Mean of B over a revolution: the constant coordinate of each state (for
    // a blade state in multiblade coordinates, the collective one).
    c.mean = Eigen::MatrixXd::Zero(np, c.ncoef);
    for (int k = 0; k < np; ++k) c.mean(k, c.offset[k]) = 1.0;
    clocks_.push_back(std::move(c));
  }
}

int HarmonicSystem::FindState(const std::string& name) const {
  for (int i = 0; i < num_states(); ++i)
    if (specs_[i].name == name) return i;
  const int full = ac_->FindState(name);
  return full >= 0 ? mean_coordinate_[full] : -1;
}

int HarmonicSystem::StateIndex(const std::string& name) const {
  const int i = FindState(name);
  if (i >= 0) return i;
  if (ac_->FindState(name) >= 0)
    throw ConfigError("'" + name +
                      "' is a blade state; in a periodic trim or linearization it is represented "
                      "by its coordinates '" + name + ".h0', '" + name + ".c1', ...");
  return ac_->StateIndex(name);  // throws with the list of names
}

HarmonicWorkspace HarmonicSystem::MakeWorkspace() const {
  HarmonicWorkspace w;
  w.ws = ac_->MakeWorkspace();
  w.x.resize(ac_->num_states());
  w.xdot.resize(ac_->num_states());
  w.f.resize(ac_->num_states());
  w.y.resize(ac_->num_outputs());
  w.x_mean.resize(ac_->num_states());
  w.xdot_mean.resize(ac_->num_states());
  return w;
}

void HarmonicSystem::Basis(const Clock& c, double psi, Eigen::MatrixXd* b, Eigen::MatrixXd* db,
                           Eigen::MatrixXd* ddb, Eigen::MatrixXd* a, Eigen::MatrixXd* da) const {
  const int np = static_cast<int>(c.periodic.size());
  b->setZero(np, c.ncoef);
  db->setZero(np, c.ncoef);
  ddb->setZero(np, c.ncoef);
  a->setZero(c.ncoef, np);
  da->setZero(c.ncoef, np);
  const bool harmonics = opt_.coordinates == BladeCoordinates::kHarmonics;
  // Harmonics: x_k = X₀ + Σ (X_nc cos nψ_k + X_ns sin nψ_k), projected with
  // [1; 2 cos nψ_k; 2 sin nψ_k]. Multiblade coordinates (blade states only):
  // x_{k,q} = X_q0 + Σ (X_qnc cos nψ_k + X_qns sin nψ_k) + X_qd (−1)^k, inverse
  // A = (1/N_b)[1; 2 cos nψ_k; 2 sin nψ_k; (−1)^k]. ψ_k = ψ + 2πk/N_b for a
  // blade state, ψ for a rotor state.
  const int nb = c.num_blades;
  for (int k = 0; k < np; ++k) {
    const int o = c.offset[k];
    const bool blade = c.blade[k] >= 0;
    const double pk = blade ? psi + kTwoPi * c.blade[k] / nb : psi;
    (*b)(k, o) = 1.0;
    if (!harmonics && !blade) {  // a rotor state's mean
      (*a)(o, k) = 1.0;
      continue;
    }
    const int nh = harmonics ? opt_.harmonics : (nb - 1) / 2;
    const double g = harmonics ? 1.0 : 1.0 / nb;  // projection weight
    (*a)(o, k) = g;
    for (int m = 1; m <= nh; ++m) {
      const double cm = std::cos(m * pk), sm = std::sin(m * pk);
      const int ic = o + 2 * m - 1, is = o + 2 * m;
      (*b)(k, ic) = cm;
      (*b)(k, is) = sm;
      (*db)(k, ic) = -m * sm;
      (*db)(k, is) = m * cm;
      (*ddb)(k, ic) = -m * m * cm;
      (*ddb)(k, is) = -m * m * sm;
      (*a)(ic, k) = 2.0 * g * cm;
      (*a)(is, k) = 2.0 * g * sm;
      (*da)(ic, k) = -2.0 * g * m * sm;
      (*da)(is, k) = 2.0 * g * m * cm;
    }
    if (!harmonics && nb % 2 == 0) {
      const double sgn = c.blade[k] % 2 == 0 ? 1.0 : -1.0;
      (*b)(k, o + nb - 1) = sgn;
      (*a)(o + nb - 1, k) = sgn / nb;
    }
  }
}

HarmonicSystem::SampleSet HarmonicSystem::Samples(const Eigen::VectorXd& rates) const {
  SampleSet s;
  const int m = opt_.azimuth_points;
  if (opt_.averaging == AveragingRule::kOwnRevolution || clocks_.empty()) {
    s.count = m;
    return s;
  }
  const double lo = rates.minCoeff(), hi = rates.maxCoeff();
  if (!(lo > 0.0) || !std::isfinite(hi))
    throw ModelError("periodic averaging (report window): every rotor speed must be > 0, got " +
                     std::to_string(lo) + " rad/s");
  s.window = kTwoPi / lo;
  s.step = kTwoPi / (m * hi);
  s.count = static_cast<int>(std::ceil(m * hi / lo - 1e-9));
  return s;
}

void HarmonicSystem::SamplePhases(const double* ydot, std::vector<double>* w,
                                  Eigen::MatrixXd* phase,
                                  std::vector<Eigen::MatrixXd>* dphase) const {
  const int nc = num_clocks();
  Eigen::VectorXd rates(nc);
  for (int c = 0; c < nc; ++c) rates[c] = ydot[clocks_[c].reduced];
  const SampleSet s = Samples(rates);
  const int nj = std::max(1, s.count);
  w->assign(nj, 1.0 / nj);
  phase->setZero(nc, nj);
  dphase->assign(nc, Eigen::MatrixXd::Zero(nc, nj));
  if (opt_.averaging == AveragingRule::kOwnRevolution || nc == 0) {
    for (int j = 0; j < nj; ++j) phase->col(j).setConstant(kTwoPi * j / nj);
    return;
  }
  int fastest = 0;
  for (int c = 1; c < nc; ++c)
    if (rates[c] > rates[fastest]) fastest = c;
  const double hi = rates[fastest];
  for (int j = 0; j < nj; ++j) {
    const double t = j * s.step;  // t_j = j Δt, Δt = 2π/(M Ω_max)
    for (int c = 0; c < nc; ++c) {
      (*phase)(c, j) = rates[c] * t;
      (*dphase)[c](c, j) += t;                       // ∂(Ω_c t_j)/∂Ω_c
      (*dphase)[fastest](c, j) -= rates[c] * t / hi;  // through Δt(Ω_max)
    }
  }
}

void HarmonicSystem::FillSample(const double* ydot, const double* y, const Eigen::VectorXd& psi,
                                Eigen::VectorXd* xdot, Eigen::VectorXd* x) const {
  const int n = ac_->num_states();
  for (int i = 0; i < n; ++i) {
    const int r = full_to_reduced_[i];
    if (r < 0) continue;
    (*x)[i] = y[r];
    (*xdot)[i] = ydot[r];
  }
  Eigen::MatrixXd b, db, ddb, a, da;
  for (int ci = 0; ci < num_clocks(); ++ci) {
    const Clock& c = clocks_[ci];
    (*x)[c.full] = psi[ci];
    if (c.periodic.empty()) continue;
    Basis(c, psi[ci], &b, &db, &ddb, &a, &da);
    const Eigen::Map<const Eigen::VectorXd> xc(y + c.coef0, c.ncoef), xcd(ydot + c.coef0, c.ncoef);
    const double om = ydot[c.reduced];
    const Eigen::VectorXd v = b * xc, vd = b * xcd + om * (db * xc);
    for (size_t k = 0; k < c.periodic.size(); ++k) {
      (*x)[c.periodic[k]] = v[k];
      (*xdot)[c.periodic[k]] = vd[k];
    }
  }
}

void HarmonicSystem::FillMeans(const double* ydot, const double* y, Eigen::VectorXd* xdot,
                               Eigen::VectorXd* x) const {
  const int n = ac_->num_states();
  for (int i = 0; i < n; ++i) {
    const int r = full_to_reduced_[i];
    (*x)[i] = r >= 0 ? y[r] : 0.0;
    (*xdot)[i] = r >= 0 ? ydot[r] : 0.0;
  }
  // The mean of ẋ_p = B Ẋ + ψ̇ B′ X over a revolution is mean(B) Ẋ: B′ has none.
  for (const Clock& c : clocks_) {
    if (c.periodic.empty()) continue;
    const Eigen::Map<const Eigen::VectorXd> xc(y + c.coef0, c.ncoef), xcd(ydot + c.coef0, c.ncoef);
    const Eigen::VectorXd v = c.mean * xc, vd = c.mean * xcd;
    for (size_t k = 0; k < c.periodic.size(); ++k) {
      (*x)[c.periodic[k]] = v[static_cast<long>(k)];
      (*xdot)[c.periodic[k]] = vd[static_cast<long>(k)];
    }
  }
}

template <bool kOutputs>
void HarmonicSystem::Accumulate(const EvalContext& ctx, const double* ydot, const double* y,
                                const double* u, const double* p, double* r,
                                SystemJacobians* jac, HarmonicWorkspace& ws) const {
  const int nr = num_states();
  const int nrows = kOutputs ? ac_->num_outputs() : nr;
  const int nfull_rows = kOutputs ? ac_->num_outputs() : ac_->num_states();
  std::vector<double> w;
  Eigen::MatrixXd phase;
  std::vector<Eigen::MatrixXd> dphase;
  SamplePhases(ydot, &w, &phase, &dphase);
  const bool window = opt_.averaging == AveragingRule::kReportWindow;
  if (r) std::fill(r, r + nrows, 0.0);
  if (jac) {
    jac->dxdot.setZero(nrows, nr);
    jac->dx.setZero(nrows, nr);
    jac->du.setZero(nrows, ac_->num_inputs());
    jac->dp.setZero(nrows, ac_->num_params());
  }
  const int nc = num_clocks();
  Eigen::VectorXd psi(nc);
  std::vector<Eigen::MatrixXd> b(nc), db(nc), ddb(nc), a(nc), da(nc);
  Eigen::MatrixXd gy, gyd;
  Eigen::VectorXd fv;
  // Cross-rotor reads see the partners' revolution means (periodic.hpp).
  ws.x_mean.resize(ac_->num_states());
  ws.xdot_mean.resize(ac_->num_states());
  FillMeans(ydot, y, &ws.xdot_mean, &ws.x_mean);
  const CrossRotorReads cross{ws.xdot_mean.data(), ws.x_mean.data()};
  for (size_t j = 0; j < w.size(); ++j) {
    for (int c = 0; c < nc; ++c) {
      psi[c] = y[clocks_[c].reduced] + phase(c, static_cast<long>(j));
      Basis(clocks_[c], psi[c], &b[c], &db[c], &ddb[c], &a[c], &da[c]);
    }
    FillSample(ydot, y, psi, &ws.xdot, &ws.x);
    // Values of the full rows at this sample.
    if (kOutputs) {
      ac_->Outputs(ctx, ws.xdot.data(), ws.x.data(), u, p, ws.y.data(), ws.ws, &cross);
      fv = ws.y;
    } else {
      ac_->Residual(ctx, ws.xdot.data(), ws.x.data(), u, p, ws.f.data(), ws.ws, &cross);
      fv = ws.f;
    }
    const double wj = w[j];
    // Row projection: non-periodic rows average, periodic rows project.
    auto project_add = [&](const Eigen::MatrixXd& src, Eigen::MatrixXd& dst) {
      if (kOutputs) {
        dst.noalias() += wj * src;
        return;
      }
      for (int i = 0; i < nfull_rows; ++i)
        if (full_to_reduced_[i] >= 0) dst.row(full_to_reduced_[i]) += wj * src.row(i);
      for (int c = 0; c < nc; ++c) {
        const Clock& ck = clocks_[c];
        if (ck.periodic.empty()) continue;
        dst.middleRows(ck.coef0, ck.ncoef).noalias() += wj * a[c] * src(ck.periodic, Eigen::all);
      }
    };
    if (r) {
      Eigen::Map<Eigen::VectorXd> rv(r, nrows);
      Eigen::MatrixXd col = fv;
      Eigen::MatrixXd acc = Eigen::MatrixXd::Zero(nrows, 1);
      project_add(col, acc);
      rv += acc.col(0);
    }
    if (!jac) continue;
    if (kOutputs)
      ac_->OutputJacobians(ctx, ws.xdot.data(), ws.x.data(), u, p, &ws.jac, ws.ws, &cross);
    else
      ac_->Jacobians(ctx, ws.xdot.data(), ws.x.data(), u, p, &ws.jac, ws.ws, &cross);
    const SystemJacobians& J = ws.jac;
    // Columns: ∂F_j/∂Y (gy) and ∂F_j/∂Ẏ (gyd), rows = full rows.
    gy.setZero(nfull_rows, nr);
    gyd.setZero(nfull_rows, nr);
    for (int i = 0; i < ac_->num_states(); ++i) {
      const int rr = full_to_reduced_[i];
      if (rr < 0) continue;
      gy.col(rr) = J.dx.col(i);
      gyd.col(rr) = J.dxdot.col(i);
    }
    for (int c = 0; c < nc; ++c) {
      const Clock& ck = clocks_[c];
      if (ck.periodic.empty()) continue;
      const Eigen::Map<const Eigen::VectorXd> xc(y + ck.coef0, ck.ncoef),
          xcd(ydot + ck.coef0, ck.ncoef);
      const double om = ydot[ck.reduced];
      const Eigen::MatrixXd jx = J.dx(Eigen::all, ck.periodic);
      const Eigen::MatrixXd jxd = J.dxdot(Eigen::all, ck.periodic);
      gy.col(ck.reduced) += jx * (db[c] * xc) + jxd * (db[c] * xcd + om * (ddb[c] * xc));
      gyd.col(ck.reduced) += jxd * (db[c] * xc);
      gy.middleCols(ck.coef0, ck.ncoef) = jx * b[c] + om * (jxd * db[c]);
      gyd.middleCols(ck.coef0, ck.ncoef) = jxd * b[c];
    }
    for (int c = 0; c < nc; ++c) {  // cross-rotor reads: through the means
      const Clock& ck = clocks_[c];
      if (ck.periodic.empty()) continue;
      gy.middleCols(ck.coef0, ck.ncoef) += J.dx_cross(Eigen::all, ck.periodic) * ck.mean;
      gyd.middleCols(ck.coef0, ck.ncoef) += J.dxdot_cross(Eigen::all, ck.periodic) * ck.mean;
    }
    if (window)  // sample azimuths move with the clock rates
      for (int m = 0; m < nc; ++m)
        for (int c = 0; c < nc; ++c) {
          const double dp = dphase[m](c, static_cast<long>(j));
          if (dp != 0.0) gyd.col(clocks_[m].reduced) += dp * gy.col(clocks_[c].reduced);
        }
    project_add(gy, jac->dx);
    project_add(gyd, jac->dxdot);
    project_add(J.du, jac->du);
    project_add(J.dp, jac->dp);
    if (!kOutputs)  // the projection itself turns with the sample azimuth
      for (int c = 0; c < nc; ++c) {
        const Clock& ck = clocks_[c];
        if (ck.periodic.empty()) continue;
        const Eigen::VectorXd fp = fv(ck.periodic);
        const Eigen::VectorXd t = wj * (da[c] * fp);
        jac->dx.block(ck.coef0, ck.reduced, ck.ncoef, 1) += t;
        if (window)
          for (int m = 0; m < nc; ++m) {
            const double dp = dphase[m](c, static_cast<long>(j));
            if (dp != 0.0) jac->dxdot.block(ck.coef0, clocks_[m].reduced, ck.ncoef, 1) += dp * t;
          }
      }
    if (ws.on_jacobian_sample)
      ws.on_jacobian_sample(static_cast<int>(j) + 1, static_cast<int>(w.size()));
  }
}

void HarmonicSystem::Residual(const EvalContext& ctx, const double* ydot, const double* y,
                              const double* u, const double* p, double* r,
                              HarmonicWorkspace& ws) const {
  Accumulate<false>(ctx, ydot, y, u, p, r, nullptr, ws);
}

void HarmonicSystem::Jacobians(const EvalContext& ctx, const double* ydot, const double* y,
                               const double* u, const double* p, SystemJacobians* jac,
                               HarmonicWorkspace& ws) const {
  Accumulate<false>(ctx, ydot, y, u, p, nullptr, jac, ws);
}

void HarmonicSystem::Outputs(const EvalContext& ctx, const double* ydot, const double* y,
                             const double* u, const double* p, double* out,
                             HarmonicWorkspace& ws) const {
  Accumulate<true>(ctx, ydot, y, u, p, out, nullptr, ws);
}

void HarmonicSystem::OutputJacobians(const EvalContext& ctx, const double* ydot, const double* y,
                                     const double* u, const double* p, SystemJacobians* jac,
                                     HarmonicWorkspace& ws) const {
  Accumulate<true>(ctx, ydot, y, u, p, nullptr, jac, ws);
}

void HarmonicSystem::ClockRates(const EvalContext& ctx, const double* y, const double* u,
                                const double* p, Eigen::VectorXd* omega,
                                SystemJacobians* d_omega, HarmonicWorkspace& ws) const {
  const int nc = num_clocks();
  std::vector<double> ydot(num_states(), 0.0);
  Eigen::VectorXd psi(nc);
  for (int c = 0; c < nc; ++c) psi[c] = y[clocks_[c].reduced];
  FillSample(ydot.data(), y, psi, &ws.xdot, &ws.x);
  ac_->Residual(ctx, ws.xdot.data(), ws.x.data(), u, p, ws.f.data(), ws.ws);
  omega->resize(nc);
  for (int c = 0; c < nc; ++c) (*omega)[c] = -ws.f[clocks_[c].full];
  if (!d_omega) return;
  ac_->Jacobians(ctx, ws.xdot.data(), ws.x.data(), u, p, &ws.jac, ws.ws);
  d_omega->dx.setZero(nc, num_states());
  d_omega->dxdot.setZero(nc, num_states());
  d_omega->du.resize(nc, num_inputs());
  d_omega->dp.resize(nc, num_params());
  for (int c = 0; c < nc; ++c) {
    const int row = clocks_[c].full;
    for (int i = 0; i < ac_->num_states(); ++i) {
      const int rr = full_to_reduced_[i];
      if (rr >= 0 && i != row) d_omega->dx(c, rr) = -ws.jac.dx(row, i);
    }
    d_omega->du.row(c) = -ws.jac.du.row(row);
    d_omega->dp.row(c) = -ws.jac.dp.row(row);
  }
}

OperatingPoint HarmonicSystem::Reduce(const OperatingPoint& full) const {
  const int n = ac_->num_states();
  if (full.x.size() != n || full.u.size() != ac_->num_inputs() ||
      full.p.size() != ac_->num_params())
    throw ConfigError("HarmonicSystem::Reduce: the point does not match the aircraft's sizes");
  OperatingPoint r;
  r.t = full.t;
  r.u = full.u;
  r.p = full.p;
  r.x = Eigen::VectorXd::Zero(num_states());
  r.xdot = Eigen::VectorXd::Zero(num_states());
  const Eigen::VectorXd xd = full.xdot.size() == n ? full.xdot : Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i)
    if (full_to_reduced_[i] >= 0) {
      r.x[full_to_reduced_[i]] = full.x[i];
      r.xdot[full_to_reduced_[i]] = xd[i];
    }
  // Harmonics of the orbit: from `full.periodic` (any H), else constant.
  const int h_in = full.periodic_harmonics;
  const int w_in = 2 * h_in + 1;
  size_t need = 0;
  for (const Clock& c : clocks_) need += c.periodic.size() * w_in;
  const bool have = full.periodic.size() > 0 && static_cast<size_t>(full.periodic.size()) == need;
  // harmonic coefficient (in the input layout) of periodic state k of clock c
  auto coef = [&](int c, int k, int idx) -> double {
    size_t o = 0;
    for (int q = 0; q < c; ++q) o += clocks_[q].periodic.size() * w_in;
    return full.periodic[static_cast<long>(o + k * w_in + idx)];
  };
  for (int ci = 0; ci < num_clocks(); ++ci) {
    const Clock& c = clocks_[ci];
    const int np = static_cast<int>(c.periodic.size());
    if (opt_.coordinates == BladeCoordinates::kHarmonics) {
      const int w = 2 * opt_.harmonics + 1;
      for (int k = 0; k < np; ++k) {
        double* dst = r.x.data() + c.coef0 + c.offset[k];
        if (!have) {
          dst[0] = full.x[c.periodic[k]];
          continue;
        }
        for (int m = 0; m < w && m < w_in; ++m) dst[m] = coef(ci, k, m);
      }
      continue;
    }
    // Multiblade coordinates of the orbit (and rotor states' means),
    // averaged over a revolution.
    Eigen::MatrixXd b, db, ddb, a, da;
    const int m = opt_.azimuth_points;
    Eigen::VectorXd acc = Eigen::VectorXd::Zero(c.ncoef);
    for (int j = 0; j < m; ++j) {
      const double psi = full.x[c.full] + kTwoPi * j / m;
      Basis(c, psi, &b, &db, &ddb, &a, &da);
      Eigen::VectorXd xp(np);
      for (int k = 0; k < np; ++k) {
        if (!have) {
          xp[k] = full.x[c.periodic[k]];
          continue;
        }
        const double pk = c.blade[k] >= 0 ? psi + kTwoPi * c.blade[k] / c.num_blades : psi;
        double v = coef(ci, k, 0);
        for (int q = 1; q <= h_in; ++q)
          v += coef(ci, k, 2 * q - 1) * std::cos(q * pk) + coef(ci, k, 2 * q) * std::sin(q * pk);
        xp[k] = v;
      }
      acc += a * xp / m;
    }
    r.x.segment(c.coef0, c.ncoef) = acc;
  }
  return r;
}

OperatingPoint HarmonicSystem::Expand(const OperatingPoint& red) const {
  if (red.x.size() != num_states())
    throw ConfigError("HarmonicSystem::Expand: the point does not match the reduced layout");
  OperatingPoint f;
  f.t = red.t;
  f.u = red.u;
  f.p = red.p;
  f.x.resize(ac_->num_states());
  f.xdot.resize(ac_->num_states());
  Eigen::VectorXd psi(num_clocks());
  for (int c = 0; c < num_clocks(); ++c) psi[c] = red.x[clocks_[c].reduced];
  const Eigen::VectorXd yd = red.xdot.size() == num_states() ? red.xdot
                                                             : Eigen::VectorXd::Zero(num_states());
  FillSample(yd.data(), red.x.data(), psi, &f.xdot, &f.x);
  if (opt_.coordinates == BladeCoordinates::kHarmonics) {
    f.periodic_harmonics = opt_.harmonics;
    const long first = clocks_.empty() ? num_states() : clocks_.front().coef0;
    f.periodic = red.x.tail(num_states() - first);
  }
  return f;
}

Eigen::VectorXd RevolutionAveragedOutputs(const Aircraft& ac, const OperatingPoint& op,
                                          const PeriodicOptions& options) {
  if (!ac.periodic()) return ac.Outputs(op);
  PeriodicOptions o = options;
  o.coordinates = BladeCoordinates::kHarmonics;
  if (op.periodic.size() > 0) {
    o.harmonics = op.periodic_harmonics;
    o.azimuth_points = std::max(o.azimuth_points, 2 * o.harmonics + 1);
  }
  const HarmonicSystem hs(ac, o);
  const OperatingPoint r = hs.Reduce(op);
  HarmonicWorkspace ws = hs.MakeWorkspace();
  Eigen::VectorXd y(ac.num_outputs());
  hs.Outputs(ac.Context(op.t), r.xdot.data(), r.x.data(), r.u.data(), r.p.data(), y.data(), ws);
  return y;
}

std::vector<std::string> PeriodicCoefficientNames(const Aircraft& ac, int harmonics) {
  std::vector<std::string> names;
  for (int c : ac.clocks())
    for (int i = 0; i < ac.num_states(); ++i) {
      if (ac.clock_of(i) != c) continue;
      names.push_back(ac.state(i).name + ".h0");
      for (int k = 1; k <= harmonics; ++k) {
        names.push_back(ac.state(i).name + ".c" + std::to_string(k));
        names.push_back(ac.state(i).name + ".s" + std::to_string(k));
      }
    }
  return names;
}

}  // namespace colibri
