#include "colibri/solvers/linearize.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <type_traits>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "colibri/core/errors.hpp"
#include "colibri/solvers/periodic.hpp"

namespace colibri {

std::vector<Mode> ComputeModes(const Eigen::MatrixXd& a, const std::vector<std::string>& names,
                               const Eigen::VectorXd& scales) {
  std::vector<Mode> modes;
  const long n = a.rows();
  if (n == 0) return modes;
  if (a.cols() != n || static_cast<long>(names.size()) != n || scales.size() != n)
    throw ConfigError("ComputeModes: A must be square with one name and one scale per state");
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, true);
  if (es.info() != Eigen::Success) throw SolverError("eigenvalue decomposition of A failed");
  // eigenvectors() assembles a complex matrix on every call: once only.
  const Eigen::MatrixXcd v = es.eigenvectors();
  // Left eigenvectors normalized against the right ones, W = V⁻¹ (row i is
  // w_iᵀ, w_iᵀ v_i = 1). Participation factor of state k in mode i:
  // p_ki = w_ik v_ki (Pérez-Arriaga, Verghese & Schweppe 1982), = ∂λ_i/∂a_kk,
  // Σ_k p_ki = 1, and unchanged by any diagonal rescaling of the states (their
  // units). A defective (non-diagonalizable) A has no such W: when the
  // eigenvector matrix is that close to singular (reciprocal condition number
  // below 1e-12), the ranking falls back to the scaled eigenvector
  // |v_ki| / scale_k, with no factors reported.
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(v);
  const double rcond = lu.rcond();
  const bool participation = std::isfinite(rcond) && rcond >= 1e-12;
  Eigen::MatrixXcd w;
  if (participation) w = lu.inverse();
  for (long k = 0; k < n; ++k) {
    Mode m;
    m.eigenvalue = es.eigenvalues()[k];
    m.frequency = std::abs(m.eigenvalue);
    m.damping = m.frequency > 0.0 ? -m.eigenvalue.real() / m.frequency : 1.0;
    Eigen::VectorXd weight(n);
    for (long i = 0; i < n; ++i)
      weight[i] = participation ? std::abs(w(k, i) * v(i, k)) : std::abs(v(i, k)) / scales[i];
    std::vector<long> order(n);
    for (long i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](long x, long y) { return weight[x] > weight[y]; });
    for (long i = 0; i < std::min<long>(kMaxDominantStates, n); ++i) {
      if (!(weight[order[i]] >= kDominantFraction * weight[order[0]])) break;
      m.dominant_states.push_back(names[order[i]]);
      if (participation) m.dominant_participation.push_back(weight[order[i]]);
    }
    modes.push_back(m);
  }
  std::stable_sort(modes.begin(), modes.end(), [](const Mode& x, const Mode& y) {
    if (x.frequency != y.frequency) return x.frequency < y.frequency;
    return x.eigenvalue.imag() > y.eigenvalue.imag();
  });
  return modes;
}

namespace {

int SysIndex(const Aircraft&, int i) { return i; }
int SysIndex(const HarmonicSystem& hs, int i) { return hs.ReducedIndex(i); }

// Written once for the aircraft's own system and for its reduced (harmonic)
// system; `op` is in the coordinates of `sys`, `ac` is the aircraft.
template <class Sys>
LinearModel LinearizeImpl(const Sys& sys, const Aircraft& ac, const OperatingPoint& op,
                          const LinearizeOptions& options) {
  auto ws = sys.MakeWorkspace();
  constexpr bool kPeriodic = std::is_same_v<Sys, HarmonicSystem>;
  const ProgressCallback& progress = options.progress;
  if constexpr (kPeriodic)
    if (progress)
      ws.on_jacobian_sample = [&progress](int done, int total) {
        // Report about every 5 % of the samples (and the last one).
        const int every = std::max(1, total / 20);
        if (done % every != 0 && done != total) return;
        char line[80];
        std::snprintf(line, sizeof(line), "Jacobian: azimuth sample %d of %d", done, total);
        progress({"linearize", 0.8 * done / total, line, false});
      };
  SystemJacobians j;
  sys.Jacobians(sys.Context(op.t), op.xdot.data(), op.x.data(), op.u.data(), op.p.data(), &j, ws);
  if constexpr (kPeriodic) ws.on_jacobian_sample = nullptr;  // the output Jacobian is not reported
  const int n = sys.num_states();
  // Quasi-static states: their ẋ columns are dropped and they are eliminated
  // like algebraic states (a residualized, reduced-order model).
  std::vector<char> quasi(n, 0);
  for (const auto& name : options.quasi_static) {
    bool any = false;
    for (int i = 0; i < n; ++i) {
      const std::string& sn = sys.state(i).name;
      if (sn == name || (name.back() == '.' && sn.rfind(name, 0) == 0)) {
        if (!sys.is_differential(i)) continue;
        quasi[i] = 1;
        any = true;
      }
    }
    if (!any)
      throw ConfigError("Linearize: quasi-static '" + name +
                        "' names no differential state (a name, or a prefix ending in '.')");
  }
  if (options.quasi_static_rotors) {
    if constexpr (std::is_same_v<Sys, HarmonicSystem>)
      for (int i = 0; i < n; ++i) quasi[i] |= sys.is_blade_coordinate(i) ? 1 : 0;
  }
  auto differential = [&](int i) { return sys.is_differential(i) && !quasi[i]; };

  // Effector states (StateSpec::effector, a mixer's) promoted to inputs, their
  // defining rows removed.
  std::vector<char> promoted(n, 0);
  std::vector<int> eff;
  if (options.inputs == LinearizeOptions::Inputs::kEffectors) {
    for (int i = 0; i < ac.num_states(); ++i)
      if (ac.state(i).effector) {
        const int si = SysIndex(sys, i);
        promoted[si] = 1;
        eff.push_back(si);
      }
    if (eff.empty())
      throw ConfigError("Linearize: effector inputs asked for, but no block declares effector "
                        "states (no mixer exists)");
  }
  std::vector<int> d, z, rows;
  for (int i = 0; i < n; ++i) {
    if (promoted[i]) continue;
    rows.push_back(i);
    (differential(i) ? d : z).push_back(i);
  }
  const int nd = static_cast<int>(d.size()), nz = static_cast<int>(z.size());
  const int nr = static_cast<int>(rows.size());
  const int m = options.inputs == LinearizeOptions::Inputs::kPilot ? ac.num_inputs()
                                                                   : static_cast<int>(eff.size());
  Eigen::MatrixXd mm(nr, nd + nz), fx(nr, nd), fu(nr, m);
  for (int r = 0; r < nr; ++r) {
    for (int c = 0; c < nd; ++c) mm(r, c) = j.dxdot(rows[r], d[c]);
    for (int c = 0; c < nz; ++c) mm(r, nd + c) = j.dx(rows[r], z[c]);
    for (int c = 0; c < nd; ++c) fx(r, c) = j.dx(rows[r], d[c]);
    for (int c = 0; c < m; ++c)
      fu(r, c) = options.inputs == LinearizeOptions::Inputs::kPilot ? j.du(rows[r], c)
                                                                    : j.dx(rows[r], eff[c]);
  }
  Eigen::FullPivLU<Eigen::MatrixXd> lu(mm);
  lu.setThreshold(1e-12);
  if (!lu.isInvertible()) {
    const Eigen::MatrixXd ker = lu.kernel();
    std::ostringstream os;
    os << "Linearize: the system is not index 1: [dF/dxdot_d | dF/dz] is singular (rank "
       << lu.rank() << " of " << nr << "). Unknowns in its null space:";
    for (int c = 0; c < nd + nz; ++c)
      if (std::abs(ker(c, 0)) > 1e-6 * ker.col(0).cwiseAbs().maxCoeff())
        os << ' ' << (c < nd ? "d/dt " + sys.state(d[c]).name : sys.state(z[c - nd]).name);
    throw SolverError(os.str());
  }
  // (Solving for an empty right-hand side would bind Eigen's triangular solve
  // to a null block: an aircraft without inputs, or with no differential state.)
  const Eigen::MatrixXd nx = fx.cols() > 0 ? Eigen::MatrixXd(-lu.solve(fx))
                                           : Eigen::MatrixXd(nd + nz, 0);
  const Eigen::MatrixXd nu = fu.cols() > 0 ? Eigen::MatrixXd(-lu.solve(fu))
                                           : Eigen::MatrixXd(nd + nz, 0);

  LinearModel lm;
  lm.A = nx.topRows(nd);
  lm.B = nu.topRows(nd);
  const Eigen::MatrixXd zx = nx.bottomRows(nz), zu = nu.bottomRows(nz);
  Eigen::VectorXd scales(nd);
  for (int c = 0; c < nd; ++c) {
    lm.states.push_back(sys.state(d[c]).name);
    scales[c] = sys.state(d[c]).scale;
  }
  if (options.inputs == LinearizeOptions::Inputs::kPilot)
    for (int c = 0; c < m; ++c) lm.inputs.push_back(ac.input(c).name);
  else
    for (int c = 0; c < m; ++c) lm.inputs.push_back(sys.state(eff[c]).name);

  // Outputs.
  const int ny = static_cast<int>(options.outputs.size());
  lm.C = Eigen::MatrixXd::Zero(ny, nd);
  lm.D = Eigen::MatrixXd::Zero(ny, m);
  SystemJacobians h;
  bool have_h = false;
  auto pos = [](const std::vector<int>& v, int i) {
    auto it = std::find(v.begin(), v.end(), i);
    return it == v.end() ? -1 : static_cast<int>(it - v.begin());
  };
  for (int k = 0; k < ny; ++k) {
    const std::string& name = options.outputs[k];
    lm.outputs.push_back(name);
    const int s = sys.FindState(name);
    if (s >= 0) {
      if (int c = pos(d, s); c >= 0) {
        lm.C(k, c) = 1.0;
      } else if (int c2 = pos(z, s); c2 >= 0) {
        lm.C.row(k) = zx.row(c2);
        lm.D.row(k) = zu.row(c2);
      } else {
        lm.D(k, pos(eff, s)) = 1.0;
      }
      continue;
    }
    const int o = sys.OutputIndex(name);
    if (!have_h) {
      sys.OutputJacobians(sys.Context(op.t), op.xdot.data(), op.x.data(), op.u.data(),
                          op.p.data(), &h, ws);
      have_h = true;
    }
    for (int c = 0; c < nd; ++c) {
      lm.C.row(k) += h.dxdot(o, d[c]) * lm.A.row(c);
      lm.D.row(k) += h.dxdot(o, d[c]) * lm.B.row(c);
      lm.C(k, c) += h.dx(o, d[c]);
    }
    for (int c = 0; c < nz; ++c) {
      lm.C.row(k) += h.dx(o, z[c]) * zx.row(c);
      lm.D.row(k) += h.dx(o, z[c]) * zu.row(c);
    }
    for (int c = 0; c < m; ++c)
      lm.D(k, c) += options.inputs == LinearizeOptions::Inputs::kPilot ? h.du(o, c)
                                                                       : h.dx(o, eff[c]);
  }
  // Neutral states: a set S that no kept state and no output depends on
  // (A[K, S] = 0, C[:, S] = 0). Removing S leaves every other entry exact.
  // Zero means zero to round-off: an entry below 1e-11 of its row's largest
  // scaled entry |A(r, j)| s_j / s_c counts as zero. That admits the azimuth
  // clocks of a periodic model, whose columns vanish analytically (a rotor's
  // revolution means do not depend on its phase) but carry the rounding of
  // the sums over samples; exactly neutral states are unaffected.
  auto zero_entry = [&](const Eigen::MatrixXd& m, int r, int c) {
    double row = 0.0;
    for (long j = 0; j < m.cols(); ++j) row = std::max(row, std::abs(m(r, j)) * scales[j]);
    return std::abs(m(r, c)) * scales[c] <= 1e-11 * row;
  };
  if (options.drop_neutral || !options.drop_states.empty()) {
    std::vector<char> drop(nd, 0);
    for (const auto& s : options.drop_states) {
      auto it = std::find(lm.states.begin(), lm.states.end(), s);
      if (it == lm.states.end())
        throw ConfigError("Linearize: cannot drop '" + s + "': it is not a differential state");
      drop[it - lm.states.begin()] = 1;
    }
    auto feeds_kept = [&](int c) {  // kept states (other than c) or outputs depend on c
      for (int r = 0; r < nd; ++r)
        if (r != c && !drop[r] && !zero_entry(lm.A, r, c)) return true;
      for (long r = 0; r < lm.C.rows(); ++r)
        if (!zero_entry(lm.C, static_cast<int>(r), c)) return true;
      return false;
    };
    // Grow S with neutral states: pure integrators (zero diagonal, e.g. x, y,
    // heading, azimuth clocks) that only S depends on. A state with dynamics of
    // its own (yaw rate, a motor speed) stays even if nothing else reads it.
    if (options.drop_neutral)
      for (bool grew = true; grew;) {
        grew = false;
        for (int c = 0; c < nd; ++c)
          if (!drop[c] && zero_entry(lm.A, c, c) && !feeds_kept(c)) drop[c] = 1, grew = true;
      }
    for (int c = 0; c < nd; ++c) {
      if (!drop[c] || !feeds_kept(c)) continue;
      std::ostringstream os;
      os << "Linearize: cannot drop '" << lm.states[c] << "': it is not neutral (";
      for (int r = 0; r < nd; ++r)
        if (r != c && !drop[r] && !zero_entry(lm.A, r, c)) os << "d/dt " << lm.states[r] << ' ';
      for (long r = 0; r < lm.C.rows(); ++r)
        if (!zero_entry(lm.C, static_cast<int>(r), c)) os << "output " << lm.outputs[r] << ' ';
      os << "depends on it; drop those too if they are neutral)";
      throw ConfigError(os.str());
    }
    std::vector<int> keep;
    for (int c = 0; c < nd; ++c)
      if (!drop[c]) keep.push_back(c);
    const int nk = static_cast<int>(keep.size());
    Eigen::MatrixXd a(nk, nk), b(nk, lm.B.cols()), c(lm.C.rows(), nk);
    std::vector<std::string> names;
    Eigen::VectorXd sc(nk);
    for (int i = 0; i < nk; ++i) {
      for (int j = 0; j < nk; ++j) a(i, j) = lm.A(keep[i], keep[j]);
      b.row(i) = lm.B.row(keep[i]);
      c.col(i) = lm.C.col(keep[i]);
      names.push_back(lm.states[keep[i]]);
      sc[i] = scales[keep[i]];
    }
    lm.A = a;
    lm.B = b;
    lm.C = c;
    lm.states = names;
    scales = sc;
  }
  if (kPeriodic && progress) {
    char line[80];
    std::snprintf(line, sizeof(line), "eigenvalues of A (%d states)", static_cast<int>(lm.A.rows()));
    progress({"linearize", 0.9, line, false});
  }
  lm.modes = ComputeModes(lm.A, lm.states, scales);
  if (kPeriodic && progress) progress({"linearize", 1.0, "done", true});
  return lm;
}

}  // namespace

LinearModel Linearize(const Aircraft& ac, const OperatingPoint& op_in,
                      const LinearizeOptions& options) {
  if (!ac.finalized()) throw ConfigError("Linearize: the aircraft is not finalized");
  OperatingPoint op = op_in;
  // Bare airframe: every block's feedback switched off (BlockFacts::engage_param).
  if (options.bare_airframe)
    for (int b = 0; b < ac.num_blocks(); ++b)
      if (const std::string& param = ac.block(b).facts().engage_param; !param.empty())
        op.p[ac.ParamIndex(param)] = 0.0;
  if (!ac.periodic()) {
    LinearModel lm = LinearizeImpl(ac, ac, op, options);
    lm.op = op;
    return lm;
  }
  // Periodic system (SPEC §6.3): the time-invariant model of the reduced
  // system about the periodic orbit the trim found (op.periodic).
  const HarmonicSystem hs(ac, options.periodic);
  LinearModel lm = LinearizeImpl(hs, ac, hs.Reduce(op), options);
  lm.op = op;
  return lm;
}

}  // namespace colibri
