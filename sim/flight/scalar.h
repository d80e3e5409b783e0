// The reduced model, its controllers and the delay buffer are templates on the scalar type T
// (double, or an automatic-differentiation type such as ceres::Jet) so that a fitter can
// differentiate a whole simulation with respect to gains, latencies and the perturbation. Where
// the code must branch (which interval of the history a delayed time falls in, whether a run has
// diverged) it looks at the plain value of a scalar, never at its derivative part.
#pragma once

#include <type_traits>

namespace hoverlab {

template <typename T>
double ValueOf(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else if constexpr (requires { x.a; }) {
    return ValueOf(x.a);  // ceres::Jet
  } else {
    return ValueOf(x.value());  // Eigen::AutoDiffScalar
  }
}

}  // namespace hoverlab
