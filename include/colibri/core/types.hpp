#pragma once
/// @file
/// Scalar types used throughout colibri.
///
/// Every block writes its equations once, as a template on the scalar type `T`.
/// `double` evaluates residuals; `colibri::Jet` (a heap-free forward-mode dual
/// number from Ceres) differentiates them. `kJetWidth` local variables are seeded
/// per pass, so the Jacobian of a block with `n` local variables takes
/// ceil(n / kJetWidth) evaluations.

#include <ceres/jet.h>

#include <Eigen/Core>

namespace colibri {

/// Number of directional derivatives carried by one Jet pass.
inline constexpr int kJetWidth = 8;

/// The automatic-differentiation scalar.
using Jet = ceres::Jet<double, kJetWidth>;

template <typename T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

/// Value of a scalar, stripping derivatives (identity for double).
inline double ValueOf(double x) { return x; }
inline double ValueOf(const Jet& x) { return x.a; }

}  // namespace colibri
