#pragma once
/// @file
/// Lets Eigen's fixed-size matrices hold Jets (models/math/jet.h), so a model written with
/// Eigen::Matrix<T, ...> runs unchanged on doubles and on Taylor jets. Only the arithmetic
/// the models use is supported (sums, products, transposes, cross/dot products); solves are
/// done by the models' own generic elimination, not by Eigen's decompositions.

#include <Eigen/Core>

#include "models/math/jet.h"

namespace Eigen {

template <int N>
struct NumTraits<aerocosim::Jet<N>> : NumTraits<double> {
  using Real = aerocosim::Jet<N>;
  using NonInteger = aerocosim::Jet<N>;
  using Nested = aerocosim::Jet<N>;
  using Literal = aerocosim::Jet<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = N + 1,
    AddCost = N + 1,
    MulCost = (N + 1) * (N + 2) / 2
  };
};

}  // namespace Eigen
