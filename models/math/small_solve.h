#pragma once
#include <type_traits>

#include "models/math/jet.h"
/// @file
/// In-place solve of A x = b for a small symmetric positive definite A (n <= 6),
/// generic in the scalar (double or Jet), without allocation. Gaussian elimination
/// without pivoting is stable for SPD matrices such as a mass matrix.

namespace aerocosim {

namespace detail {

/// The elimination. `size` is an int, or std::integral_constant<int, N> for a size the compiler
/// knows (its loops unrolled): the same operations in the same order either way, so the same bits.
template <typename Size, typename T, int MaxN>
void solveSpd(T (&A)[MaxN][MaxN], T (&b)[MaxN], Size size) {
  const int n = size;
  for (int k = 0; k < n; ++k) {
    for (int i = k + 1; i < n; ++i) {
      if (isExactlyZero(A[i][k])) continue;  // exploit the mass matrix's zero blocks
      const T f = A[i][k] / A[k][k];
      for (int j = k + 1; j < n; ++j) A[i][j] -= f * A[k][j];
      b[i] -= f * b[k];
    }
  }
  for (int i = n - 1; i >= 0; --i) {
    T acc = b[i];
    for (int j = i + 1; j < n; ++j) acc -= A[i][j] * b[j];
    b[i] = acc / A[i][i];
  }
}

}  // namespace detail

template <typename T, int MaxN>
void solveSpdInPlace(T (&A)[MaxN][MaxN], T (&b)[MaxN], int n) {
  // The PVTOL mass matrices are 4x4 (rigid joint) and 5x5 (elastic) in arrays of 5.
  if constexpr (MaxN >= 4) {
    if (n == 4) return detail::solveSpd(A, b, std::integral_constant<int, 4>{});
  }
  if constexpr (MaxN >= 5) {
    if (n == 5) return detail::solveSpd(A, b, std::integral_constant<int, 5>{});
  }
  detail::solveSpd(A, b, n);
}

}  // namespace aerocosim
