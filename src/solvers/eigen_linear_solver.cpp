// A SUNDIALS linear solver backed by Eigen's dense LU. Debian's SUNDIALS 6.4
// dense solver has no LAPACK back end and its triangular solves run at about
// 1.5 GFLOP/s; Eigen's blocked LU is roughly ten times faster at n ≈ 100.

#include <Eigen/LU>

#include "internal/sundials_compat.hpp"

namespace colibri::internal {
namespace {

struct EigenContent {
  long n;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::MatrixXd a;
  long last_flag = 0;
};

EigenContent* Content(SUNLinearSolver s) { return static_cast<EigenContent*>(s->content); }

SUNLinearSolver_Type GetType(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID GetId(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int Initialize(SUNLinearSolver) { return 0; }

int Setup(SUNLinearSolver s, SUNMatrix a) {
  EigenContent* c = Content(s);
  c->a = Eigen::Map<const Eigen::MatrixXd>(SUNDenseMatrix_Data(a), c->n, c->n);
  c->lu.compute(c->a);
  // A zero pivot means a singular iteration matrix: recoverable (IDA retries
  // with a smaller step).
  const Eigen::VectorXd diag = c->lu.matrixLU().diagonal();
  for (long i = 0; i < c->n; ++i)
    if (diag[i] == 0.0 || !std::isfinite(diag[i])) {
      c->last_flag = i + 1;
      return static_cast<int>(i + 1);
    }
  c->last_flag = 0;
  return 0;
}

int Solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, SunRealType) {
  EigenContent* c = Content(s);
  Eigen::Map<Eigen::VectorXd> xv(N_VGetArrayPointer(x), c->n);
  Eigen::Map<const Eigen::VectorXd> bv(N_VGetArrayPointer(b), c->n);
  xv = c->lu.solve(bv);
  return xv.allFinite() ? 0 : 1;
}

sunindextype LastFlag(SUNLinearSolver s) { return Content(s)->last_flag; }

int Free(SUNLinearSolver s) {
  if (!s) return 0;
  delete Content(s);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return 0;
}

}  // namespace

SUNLinearSolver NewEigenDenseSolver(long n, SUNContext ctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
  if (!s) throw SolverError("SUNLinSolNewEmpty failed");
  s->ops->gettype = GetType;
  s->ops->getid = GetId;
  s->ops->initialize = Initialize;
  s->ops->setup = Setup;
  s->ops->solve = Solve;
  s->ops->lastflag = LastFlag;
  s->ops->free = Free;
  auto* c = new EigenContent;
  c->n = n;
  s->content = c;
  return s;
}

}  // namespace colibri::internal
