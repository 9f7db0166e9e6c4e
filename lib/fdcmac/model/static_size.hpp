// A chain's joint count as a compile-time constant for its small dense kernels (the Cholesky
// factor, solve and inverse of model/rigid_body_chain.cpp, the LDLᵀ solve, the Cholesky test and
// the products A x of control/small_linalg.hpp): with_static_size(n, f) calls
// f(std::integral_constant<int, N>) with N = n for 1 ≤ n ≤ 8, else N = 0 (the kernel then reads n
// at run time). FDCMAC_UNROLL before a loop of such a kernel (at most 16 trips) asks the compiler
// to unroll it fully at a constant N: the same operations in the same order, so the same bits,
// without the loop's bookkeeping (UR5, 6 joints: the inverse of M 1 231 -> 415 instructions a call).
#pragma once

#include <type_traits>
#include <utility>

#define FDCMAC_UNROLL _Pragma("GCC unroll 16")

namespace fdcmac {

template <class F>
decltype(auto) with_static_size(long n, F&& f) {
  switch (n) {
    case 1: return std::forward<F>(f)(std::integral_constant<int, 1>{});
    case 2: return std::forward<F>(f)(std::integral_constant<int, 2>{});
    case 3: return std::forward<F>(f)(std::integral_constant<int, 3>{});
    case 4: return std::forward<F>(f)(std::integral_constant<int, 4>{});
    case 5: return std::forward<F>(f)(std::integral_constant<int, 5>{});
    case 6: return std::forward<F>(f)(std::integral_constant<int, 6>{});
    case 7: return std::forward<F>(f)(std::integral_constant<int, 7>{});
    case 8: return std::forward<F>(f)(std::integral_constant<int, 8>{});
    default: return std::forward<F>(f)(std::integral_constant<int, 0>{});
  }
}

}  // namespace fdcmac
