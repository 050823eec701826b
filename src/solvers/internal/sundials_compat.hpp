#pragma once
// Private: every SUNDIALS call whose form depends on the SUNDIALS version lives
// here (SUNDIALS 6 needs a SUNContext for every object; SUNDIALS 7 changed
// error handling and the context constructor). RAII owners for each object.

#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_version.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <string>

#include "colibri/core/errors.hpp"

namespace colibri::internal {

#if SUNDIALS_VERSION_MAJOR >= 7
using SunRealType = sunrealtype;
inline SUNContext NewContext() {
  SUNContext ctx = nullptr;
  if (SUNContext_Create(SUN_COMM_NULL, &ctx) != 0) throw SolverError("SUNContext_Create failed");
  return ctx;
}
#else
using SunRealType = realtype;
inline SUNContext NewContext() {
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) throw SolverError("SUNContext_Create failed");
  return ctx;
}
#endif

struct Context {
  SUNContext ctx = NewContext();
  Context() = default;
  Context(const Context&) = delete;
  ~Context() { SUNContext_Free(&ctx); }
};
struct Vector {
  N_Vector v;
  Vector(long n, SUNContext ctx) : v(N_VNew_Serial(n, ctx)) {
    if (!v) throw SolverError("N_VNew_Serial failed");
  }
  Vector(const Vector&) = delete;
  ~Vector() { N_VDestroy(v); }
  double* data() { return N_VGetArrayPointer(v); }
};
struct Matrix {
  SUNMatrix m;
  Matrix(long n, SUNContext ctx) : m(SUNDenseMatrix(n, n, ctx)) {
    if (!m) throw SolverError("SUNDenseMatrix failed");
  }
  Matrix(const Matrix&) = delete;
  ~Matrix() { SUNMatDestroy(m); }
};
struct LinearSolver {
  SUNLinearSolver s = nullptr;
  LinearSolver() = default;
  LinearSolver(const LinearSolver&) = delete;
  ~LinearSolver() {
    if (s) SUNLinSolFree(s);
  }
};
struct IdaMemory {
  void* mem;
  explicit IdaMemory(SUNContext ctx) : mem(IDACreate(ctx)) {
    if (!mem) throw SolverError("IDACreate failed");
  }
  IdaMemory(const IdaMemory&) = delete;
  ~IdaMemory() { IDAFree(&mem); }
};

/// A SUNLinearSolver whose setup factors the dense matrix with Eigen's
/// partial-pivoting LU (defined in eigen_linear_solver.cpp).
SUNLinearSolver NewEigenDenseSolver(long n, SUNContext ctx);

}  // namespace colibri::internal
