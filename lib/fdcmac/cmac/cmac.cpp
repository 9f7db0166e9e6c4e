// CMAC network: see cmac.hpp for the definitions and docs/cmac.md for the design and timings.
#include "fdcmac/cmac/cmac.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "fdcmac/cmac/cmac_hash.hpp"
#include "fdcmac/io/target_clones.hpp"

namespace fdcmac {
namespace {

constexpr std::uint64_t kEmptyRow = ~std::uint64_t{0};  // owner of a never-activated row
constexpr std::uint64_t kMaxLatticeCells = std::uint64_t{1} << 62;  // keys stay < kEmptyRow
// Σ of raw activations below this takes the log-domain fallback (1/Σ must stay finite).
constexpr double kMinActivationSum = 1e-280;
constexpr std::size_t kTableAlignment = 64;  // one cache line; rows of ≤ 8 doubles never straddle (wider rows start on one)

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::invalid_argument("CmacParams." + field + ": " + what);
}

// Unnormalised hat of a cell position D ∈ [0, Q] (D = Q·t): min(D, Q − D) = (Q/2)·tr(t). The
// constant Q/2 per input cancels in the normalisation, so it is never applied.
inline double tent(double d, double q) { return std::min(d, q - d); }

// ---------------------------------------------------------------------------------------------
// Hot kernels. Written with GCC/Clang vector types (4 doubles) so the per-layer and per-row
// arithmetic is explicitly SIMD; on x86-64 Linux each is compiled twice, for AVX2 and for the
// SSE2 baseline, and the loader picks one for the CPU (ifunc). Both clones execute the same IEEE
// operations in the same order (elementwise, no FMA, no reassociation), so results are
// bit-identical whichever runs (io/target_clones.hpp). Vectors never cross a call by value (that
// would change the ABI).
#define FDCMAC_INLINE __attribute__((always_inline)) inline

using v4d = double __attribute__((vector_size(32)));
using v2d = double __attribute__((vector_size(16)));
using v4i = std::int32_t __attribute__((vector_size(16)));
using v4l = std::int64_t __attribute__((vector_size(32)));
// The same, at any address and aliasing any double (update_4_2's rows, read and written in place).
using v4du = double __attribute__((vector_size(32), aligned(8), may_alias));
using v2du = double __attribute__((vector_size(16), aligned(8), may_alias));

template <class T>
FDCMAC_INLINE void load(T& dst, const double* src) {
  std::memcpy(&dst, src, sizeof(T));
}
template <class T>
FDCMAC_INLINE void store(double* dst, const T& src) {
  std::memcpy(dst, &src, sizeof(T));
}

// The input pass, 4 inputs at a time: clamp x_i to [lo_i, hi_i] (NaN → lo_i); u = (x − lo)·r/(hi
// − lo) ∈ [0, r] in layer-0 cells; k = ⌊u⌋; g = Q·(u − k) ∈ [0, Q) (u − k is exact); b =
// min(⌊g⌋, Q − 1) (g may round up to Q, where the hat is 0 either way). One floor per input,
// none per layer. consts = [lo | hi | r/(hi − lo) | r], kCmacMaxInputs each. Returns the number
// of inputs clamped.
FDCMAC_INLINE int input_pass(const double* x, int n, int Q, const double* consts, double* g,
                             std::int32_t* k, std::int32_t* b) {
  const double* lo = consts;
  const double* hi = consts + kCmacMaxInputs;
  const double* per_unit = consts + 2 * kCmacMaxInputs;
  const double* cells = consts + 3 * kCmacMaxInputs;
  // Whole groups of 4 inputs are read in place; a partial last group is copied and padded with
  // 0, which lies inside the padding inputs' [0, 1].
  const int full = n / 4, groups = (n + 3) / 4, rest = n - 4 * full;
  const double* xt = x + 4 * full;
  // Assembled in registers: a vector load of freshly stored scalars would stall on
  // store-to-load forwarding.
  const v4d tail = {rest > 0 ? xt[0] : 0.0, rest > 1 ? xt[1] : 0.0, rest > 2 ? xt[2] : 0.0, 0.0};
  const v4d qv = {double(Q), double(Q), double(Q), double(Q)};
  const v4i qm1 = {Q - 1, Q - 1, Q - 1, Q - 1};
  v4l clamped = {0, 0, 0, 0};
  for (int v = 0; v < groups; ++v) {
    v4d xv, lov, hiv, puv, cev;
    if (v < full)
      load(xv, x + 4 * v);
    else
      xv = tail;
    load(lov, lo + 4 * v);
    load(hiv, hi + 4 * v);
    load(puv, per_unit + 4 * v);
    load(cev, cells + 4 * v);
    v4d c = lov < xv ? xv : lov;  // NaN fails the comparison: lo
    c = hiv < c ? hiv : c;
    clamped -= (c != xv);  // true lanes are −1
    v4d u = (c - lov) * puv;
    u = cev < u ? cev : u;
    const v4i ki = __builtin_convertvector(u, v4i);  // u ≥ 0: truncation is floor
    const v4d gv = (u - __builtin_convertvector(ki, v4d)) * qv;
    v4i bi = __builtin_convertvector(gv, v4i);
    bi = bi > qm1 ? qm1 : bi;
    store(g + 4 * v, gv);
    std::memcpy(k + 4 * v, &ki, sizeof ki);
    std::memcpy(b + 4 * v, &bi, sizeof bi);
  }
  return static_cast<int>((clamped[0] + clamped[1]) + (clamped[2] + clamped[3]));
}

// The per-layer products a_l = Π_i min(D_{l,i}, Q − D_{l,i}), D_{l,i} = g_i + offset[b_i·Q + l]
// (see compute_basis), then φ = a/Σa written to phi when Σa ≥ kMinActivationSum; returns Σa.
// For an even Q each hat is one line in g_i on its whole band [b_i, b_i + 1): with n = b_i +
// offset, D ≤ Q/2 there when n + 1 ≤ Q/2 and D ≥ Q/2 when n ≥ Q/2, so min(D, Q − D) is
// g_i + offset or (Q − offset) − g_i, slope·g_i + intercept with the pair from `line`
// (line[b·2Q + l] = slope ±1, line[b·2Q + Q + l] = intercept): a multiply and an add a layer,
// where the min form takes an add, a subtract and a min. The sum uses four fixed interleaved
// partial sums (lane j adds layers j, j + 4, …).
// Layers 4v … 4v + 3 of one input's hats: slope·g + intercept (the band's line, then Q further
// its intercepts).
template <int Q>
FDCMAC_INLINE void hat_line(const double* band, double g, int v, v4d& hat) {
  const v4d gv = {g, g, g, g};
  v4d s, c;
  load(s, band + 4 * v);
  load(c, band + Q + 4 * v);
  hat = gv * s + c;
}

template <int Q>
FDCMAC_INLINE double layer_products(const double* g, const std::int32_t* b, int n,
                                    const double* line, double* phi, double* phi_sq) {
  static_assert(Q % 4 == 0, "vector kernel needs Q divisible by 4");
  constexpr int V = Q / 4;
  v4d p[V];
  for (int v = 0; v < V; ++v) hat_line<Q>(line + b[0] * 2 * Q, g[0], v, p[v]);
  for (int i = 1; i < n; ++i) {
    for (int v = 0; v < V; ++v) {
      v4d h;
      hat_line<Q>(line + b[i] * 2 * Q, g[i], v, h);
      p[v] *= h;
    }
  }
  v4d acc = {0.0, 0.0, 0.0, 0.0};
  for (int v = 0; v < V; ++v) acc += p[v];
  const double sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  if (sum >= kMinActivationSum) {
    const double inv = 1.0 / sum;
    double sq = 0.0;  // Σφ², layer by layer in order (Cmac::phi_squared_norm's sum)
    for (int v = 0; v < V; ++v) {
      const v4d f = p[v] * inv;
      store(phi + 4 * v, f);
      const v4d f2 = f * f;
      sq += f2[0];
      sq += f2[1];
      sq += f2[2];
      sq += f2[3];
    }
    *phi_sq = sq;
  }
  return sum;
}

// Any Q: the same arithmetic, one layer at a time.
FDCMAC_INLINE double layer_products_any(const double* g, const std::int32_t* b, int n, int Q,
                                        const double* offset, double* phi, double* phi_sq) {
  const double q = Q;
  double p[kCmacMaxLayers];
  for (int l = 0; l < Q; ++l) p[l] = tent(g[0] + offset[b[0] * Q + l], q);
  for (int i = 1; i < n; ++i)
    for (int l = 0; l < Q; ++l) p[l] *= tent(g[i] + offset[b[i] * Q + l], q);
  double acc[4] = {0.0, 0.0, 0.0, 0.0};
  for (int l = 0; l < Q; ++l) acc[l & 3] += p[l];
  const double sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  if (sum >= kMinActivationSum) {
    const double inv = 1.0 / sum;
    double sq = 0.0;
    for (int l = 0; l < Q; ++l) {
      phi[l] = p[l] * inv;
      sq += phi[l] * phi[l];
    }
    *phi_sq = sq;
  }
  return sum;
}

struct BasisOut {
  double* g;
  std::int32_t* k;
  std::int32_t* b;
  double* phi;
  double* phi_sq;
  int clamped;
};

#define FDCMAC_BASIS_KERNEL(name, products_call)                                           \
  FDCMAC_INLINE double name(const double* x, int n, int Q, const double* consts,      \
                                 const double* offset, const double* line, BasisOut& o) {  \
    o.clamped = input_pass(x, n, Q, consts, o.g, o.k, o.b);                                \
    (void)offset;                                                                          \
    (void)line;                                                                            \
    return products_call;                                                                  \
  }
FDCMAC_BASIS_KERNEL(basis8, layer_products<8>(o.g, o.b, n, line, o.phi, o.phi_sq))
FDCMAC_BASIS_KERNEL(basis16, layer_products<16>(o.g, o.b, n, line, o.phi, o.phi_sq))
FDCMAC_BASIS_KERNEL(basis32, layer_products<32>(o.g, o.b, n, line, o.phi, o.phi_sq))
FDCMAC_BASIS_KERNEL(basis_any, layer_products_any(o.g, o.b, n, Q, offset, o.phi, o.phi_sq))
#undef FDCMAC_BASIS_KERNEL

// Rows of W = 2^row_shift_ doubles (w_0 … w_{m−1}, then zeros), as 4-, 2- or 1-double vectors.
// evaluate: y_j = s_j·Σ_l φ_l·w_{row_l, j}, two accumulators (even and odd layers, added at the
// end) to halve the dependency chain; update: w_{row_l, j} += φ_l·δ_j, layer by layer.
template <int W>
using RowVec = std::conditional_t<(W >= 4), v4d, std::conditional_t<W == 2, v2d, double>>;

template <int W>
FDCMAC_INLINE double lane(const RowVec<W>& v, int i) {
  if constexpr (W == 1)
    return v;
  else
    return v[i];
}

// One active row into evaluate's accumulators: acc += φ·w (W doubles as RowVec<W>s).
template <int W>
FDCMAC_INLINE void accumulate_row(const double* w, double p, RowVec<W>* acc) {
  using Vec = RowVec<W>;
  constexpr int L = sizeof(Vec) / sizeof(double), V = W / L;
  for (int v = 0; v < V; ++v) {
    Vec r;
    load(r, w + L * v);
    acc[v] += p * r;
  }
}

// One active row's update: w += φ·δ.
template <int W>
FDCMAC_INLINE void add_to_row(double* w, double p, const RowVec<W>* dv) {
  using Vec = RowVec<W>;
  constexpr int L = sizeof(Vec) / sizeof(double), V = W / L;
  for (int v = 0; v < V; ++v) {
    Vec r;
    load(r, w + L * v);
    r += p * dv[v];
    store(w + L * v, r);
  }
}

// δ padded with zeros (padding lanes stay exactly 0), assembled in registers: a vector load of
// freshly stored scalars would stall on store-to-load forwarding.
template <int W>
FDCMAC_INLINE void padded_increments(RowVec<W>* dv, int m, const double* d) {
  using Vec = RowVec<W>;
  constexpr int L = sizeof(Vec) / sizeof(double), V = W / L;
  for (int v = 0; v < V; ++v) {
    const auto dj = [&](int j) { return j < m ? d[j] : 0.0; };
    if constexpr (L == 4)
      dv[v] = Vec{dj(4 * v), dj(4 * v + 1), dj(4 * v + 2), dj(4 * v + 3)};
    else if constexpr (L == 2)
      dv[v] = Vec{dj(2 * v), dj(2 * v + 1)};
    else
      dv[v] = dj(v);
  }
}

template <int W>
FDCMAC_INLINE void evaluate_rows(const double* table, const CmacActivation& a, int m,
                                 const double* scale, double* y) {
  using Vec = RowVec<W>;
  constexpr int L = sizeof(Vec) / sizeof(double), V = W / L;
  Vec even[V], odd[V];
  for (int v = 0; v < V; ++v) even[v] = odd[v] = Vec{};
  const int count = a.count;
  const auto add_row = [&](int l, Vec* acc) {
    const double* w = table + static_cast<std::size_t>(a.row[static_cast<std::size_t>(l)]) * W;
    accumulate_row<W>(w, a.phi[static_cast<std::size_t>(l)], acc);
  };
  int l = 0;
  for (; l + 1 < count; l += 2) {
    add_row(l, even);
    add_row(l + 1, odd);
  }
  if (l < count) add_row(l, even);
  for (int v = 0; v < V; ++v) even[v] += odd[v];
  for (int j = 0; j < W; ++j)  // unrolled: constant lane indices
    if (j < m) y[j] = lane<W>(even[j / L], j % L) * scale[j];
}

template <int W>
FDCMAC_INLINE void update_rows(double* table, const CmacActivation& a, int m, const double* d) {
  using Vec = RowVec<W>;
  constexpr int L = sizeof(Vec) / sizeof(double), V = W / L;
  Vec dv[V];
  padded_increments<W>(dv, m, d);
  const int count = a.count;
  for (int l = 0; l < count; ++l) {
    double* w = table + static_cast<std::size_t>(a.row[static_cast<std::size_t>(l)]) * W;
    add_to_row<W>(w, a.phi[static_cast<std::size_t>(l)], dv);
  }
}

// The same two loops for the forward controller's pair on two joints over one activation: per
// layer, C_M's row of 4 (3 outputs) then C_F's of 2, each with its own accumulators (evaluate)
// and increments (update), the same operations in the same order as evaluate_rows and
// update_rows, written for fewer instructions a layer: one shift gives the index of both rows
// (C_M's row r at byte 8·(4r), C_F's at 4·(4r): x86 scaled addressing), and one broadcast of
// φ_l serves both widths (C_F's two lanes are the broadcast's low half).
FDCMAC_INLINE std::size_t row_times_4(const CmacActivation& a, int l) {
  std::size_t r4 = static_cast<std::size_t>(a.row[static_cast<std::size_t>(l)]) << 2;
  asm("" : "+r"(r4));  // opaque: the compiler would otherwise fold the shift into two (shl, add)s
  return r4;
}
FDCMAC_INLINE const double* half_row(const double* tb, std::size_t r4) {  // tb + 2r
  return reinterpret_cast<const double*>(reinterpret_cast<const char*>(tb) + 4 * r4);
}
FDCMAC_INLINE double* half_row(double* tb, std::size_t r4) {
  return reinterpret_cast<double*>(reinterpret_cast<char*>(tb) + 4 * r4);
}
FDCMAC_INLINE v2d low_half(const v4d& v) { return __builtin_shufflevector(v, v, 0, 1); }

FDCMAC_INLINE void evaluate_4_2(const double* ta, int ma, const double* sa, double* ya, const double* tb, int mb,
                              const double* sb, double* yb, const CmacActivation& a) {
  v4d even_a = {0.0, 0.0, 0.0, 0.0}, odd_a = even_a;
  v2d even_b = {0.0, 0.0}, odd_b = even_b;
  const auto add_row = [&](int l, v4d& acc_a, v2d& acc_b) {
    const std::size_t r4 = row_times_4(a, l);
    const double p = a.phi[static_cast<std::size_t>(l)];
    const v4d p4 = {p, p, p, p};
    v4d wa;
    v2d wb;
    load(wa, ta + r4);
    load(wb, half_row(tb, r4));
    acc_a += p4 * wa;
    acc_b += low_half(p4) * wb;
  };
  const int count = a.count;
  int l = 0;
  for (; l + 1 < count; l += 2) {
    add_row(l, even_a, even_b);
    add_row(l + 1, odd_a, odd_b);
  }
  if (l < count) add_row(l, even_a, even_b);
  even_a += odd_a;
  even_b += odd_b;
  for (int j = 0; j < 4; ++j)
    if (j < ma) ya[j] = even_a[j] * sa[j];
  for (int j = 0; j < 2; ++j)
    if (j < mb) yb[j] = even_b[j] * sb[j];
}

// δ_j/s_j (update's increments of u = w/s_j) from δ and 1/s_j, lane by lane: the same products.
template <int kCount>
FDCMAC_INLINE void update_4_2_rows(double* ta, int ma, const double* da, const double* inv_a, double* tb, int mb,
                                   const double* db, const double* inv_b, const CmacActivation& a) {
  v4d dva[1], sva[1];
  v2d dvb[1], svb[1];
  padded_increments<4>(dva, ma, da);
  padded_increments<4>(sva, ma, inv_a);
  padded_increments<2>(dvb, mb, db);
  padded_increments<2>(svb, mb, inv_b);
  dva[0] *= sva[0];
  dvb[0] *= svb[0];
  const int count = kCount > 0 ? kCount : a.count;
#pragma GCC unroll 16
  for (int l = 0; l < count; ++l) {
    const std::size_t r4 = row_times_4(a, l);
    const double p = a.phi[static_cast<std::size_t>(l)];
    const v4d p4 = {p, p, p, p};
    // In place through an unaligned, aliasing vector type: the compiler then addresses the load
    // and the store of each row by the scaled index instead of computing the address.
    *reinterpret_cast<v4du*>(ta + r4) += p4 * dva[0];
    *reinterpret_cast<v2du*>(half_row(tb, r4)) += low_half(p4) * dvb[0];
  }
}
FDCMAC_INLINE void update_4_2(double* ta, int ma, const double* da, const double* inv_a, double* tb, int mb,
                            const double* db, const double* inv_b, const CmacActivation& a) {
  if (a.count == 16)  // the default Q
    update_4_2_rows<16>(ta, ma, da, inv_a, tb, mb, db, inv_b, a);
  else
    update_4_2_rows<0>(ta, ma, da, inv_a, tb, mb, db, inv_b, a);
}

#define FDCMAC_ROW_KERNELS(W)                                                                \
  FDCMAC_TARGET_CLONES void evaluate##W(const double* t, const CmacActivation& a, int m,      \
                                      const double* s, double* y) {                         \
    evaluate_rows<W>(t, a, m, s, y);                                                         \
  }                                                                                          \
  FDCMAC_TARGET_CLONES void update##W(double* t, const CmacActivation& a, int m,              \
                                    const double* d) {                                      \
    update_rows<W>(t, a, m, d);                                                              \
  }
FDCMAC_ROW_KERNELS(1)
FDCMAC_ROW_KERNELS(2)
FDCMAC_ROW_KERNELS(4)
FDCMAC_ROW_KERNELS(8)
FDCMAC_ROW_KERNELS(16)
FDCMAC_ROW_KERNELS(32)
#undef FDCMAC_ROW_KERNELS

// Whether some layer in the bit set `foreign` shares its row with another layer. Each test is
// a count of equal rows, a loop the compiler vectorises (8 rows per AVX2 compare).
FDCMAC_TARGET_CLONES bool any_shared(const std::uint32_t* rows, int Q, std::uint64_t foreign) {
  for (; foreign != 0; foreign &= foreign - 1) {
    const std::uint32_t r = rows[__builtin_ctzll(foreign)];
    int equal = 0;
    for (int e = 0; e < Q; ++e) equal += rows[e] == r;
    if (equal > 1) return true;
  }
  return false;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

void Cmac::AlignedFree::operator()(double* p) const {
  std::free(reinterpret_cast<char*>(p) - offset);
}

Cmac::Cmac(const CmacParams& params) : params_(params) {
  const auto n = params.inputs.size();
  if (n < 1 || n > static_cast<std::size_t>(kCmacMaxInputs))
    fail("inputs", "need 1 to " + std::to_string(kCmacMaxInputs) + " input domains, got " +
                       std::to_string(n));
  if (params.outputs < 1 || params.outputs > kCmacMaxOutputs)
    fail("outputs", "must be in 1.." + std::to_string(kCmacMaxOutputs) + ", got " +
                        std::to_string(params.outputs));
  if (params.layers < 1 || params.layers > kCmacMaxLayers)
    fail("layers", "must be in 1.." + std::to_string(kCmacMaxLayers) + ", got " +
                       std::to_string(params.layers));
  n_ = static_cast<int>(n);
  m_ = params.outputs;
  q_ = params.layers;
  hashed_ = params.hashed;

  double* lo = input_consts_.data();
  double* hi = lo + kCmacMaxInputs;
  double* per_unit = lo + 2 * kCmacMaxInputs;
  double* cells = lo + 3 * kCmacMaxInputs;
  std::fill(hi, hi + kCmacMaxInputs, 1.0);
  std::fill(per_unit, per_unit + kCmacMaxInputs, 1.0);
  std::fill(cells, cells + kCmacMaxInputs, 1.0);
  std::uint64_t stride = 1;
  for (int i = 0; i < n_; ++i) {
    const CmacInputDomain& in = params.inputs[static_cast<std::size_t>(i)];
    const std::string field = "inputs[" + std::to_string(i) + "]";
    if (!std::isfinite(in.lo) || !std::isfinite(in.hi) || !(in.lo < in.hi))
      fail(field, "need finite lo < hi, got [" + std::to_string(in.lo) + ", " +
                      std::to_string(in.hi) + "]");
    if (in.cells < 1 || in.cells > kCmacMaxCells)
      fail(field + ".cells", "must be in 1.." + std::to_string(kCmacMaxCells) + ", got " +
                                 std::to_string(in.cells));
    const double cells_per_unit = in.cells / (in.hi - in.lo);
    if (!std::isfinite(cells_per_unit)) fail(field, "domain too narrow for its cells");
    lo[i] = in.lo;
    hi[i] = in.hi;
    per_unit[i] = cells_per_unit;
    cells[i] = in.cells;
    stride_[static_cast<std::size_t>(i)] = stride;
    const auto radix = static_cast<std::uint64_t>(in.cells) + 1;
    if (stride > kMaxLatticeCells / radix / static_cast<std::uint64_t>(q_))
      fail(field + ".cells", "the lattice of layers × Π(cells + 1) cells exceeds 2^62");
    stride *= radix;
  }
  layer_stride_ = stride;
  lattice_ = stride * static_cast<std::uint64_t>(q_);

  while ((1 << row_shift_) < m_) ++row_shift_;
  const std::uint64_t max_rows = cmac_max_rows(m_);
  if (hashed_) {
    if (params.table_size < 1 || params.table_size > max_rows)
      fail("table_size", "must be in 1.." + std::to_string(max_rows) + " for " +
                             std::to_string(m_) + " outputs, got " +
                             std::to_string(params.table_size));
    rows_ = params.table_size;
  } else {
    if (lattice_ > max_rows)
      fail("hashed", "dense addressing needs " + std::to_string(lattice_) +
                         " rows (layers × Π(cells + 1)), more than the limit " +
                         std::to_string(max_rows) + "; use hashing or fewer cells");
    rows_ = static_cast<std::size_t>(lattice_);
  }

  layer_offset_.resize(static_cast<std::size_t>(q_) * static_cast<std::size_t>(q_));
  for (int b = 0; b < q_; ++b)
    for (int l = 0; l < q_; ++l)
      layer_offset_[static_cast<std::size_t>(b * q_ + l)] = l - (l >= q_ - b ? q_ : 0);
  if (q_ % 2 == 0) {  // layer_products' lines: slope, intercept of min(D, Q − D) on band b
    hat_line_.resize(2 * layer_offset_.size());
    for (int b = 0; b < q_; ++b)
      for (int l = 0; l < q_; ++l) {
        const double o = layer_offset_[static_cast<std::size_t>(b * q_ + l)];
        const bool rising = 2 * (b + o) < q_;  // then b + o + 1 ≤ Q/2: D ≤ Q/2 on the band
        hat_line_[static_cast<std::size_t>(2 * b * q_ + l)] = rising ? 1.0 : -1.0;
        hat_line_[static_cast<std::size_t>(2 * b * q_ + q_ + l)] = rising ? o : q_ - o;
      }
  }

  const std::size_t words = rows_ << row_shift_;
  // Zeroed by the allocator (calloc: a large table comes as fresh pages, with no clearing pass),
  // aligned within kTableAlignment bytes of slack.
  char* const block = static_cast<char*>(std::calloc(words * sizeof(double) + kTableAlignment, 1));
  if (!block) throw std::bad_alloc();
  const std::size_t misalignment = reinterpret_cast<std::uintptr_t>(block) % kTableAlignment;
  const std::size_t offset = misalignment ? kTableAlignment - misalignment : 0;
  table_ = std::unique_ptr<double[], AlignedFree>(reinterpret_cast<double*>(block + offset), AlignedFree{offset});
  owner_.assign(rows_, kEmptyRow);
  scale_.fill(1.0);
  inv_scale_.fill(1.0);
  clear_memo();
  if (hashed_) {
    std::size_t capacity = 16;
    while (capacity < rows_) capacity *= 2;
    foreign_.assign(capacity, kEmptyRow);
  }
}

// The clone is activate itself, with compute_basis and its kernel inlined (flatten): no call
// into a cloned kernel with seven arguments, and the key pass in the clone's instructions too.
__attribute__((flatten)) FDCMAC_TARGET_CLONES void Cmac::activate(const double* x, CmacActivation& a) {
  // Specialised for the common layer counts: the Q activations then live in vector registers.
  switch (q_) {
    case 8: compute_basis<8>(x, a); break;
    case 16: compute_basis<16>(x, a); break;
    case 32: compute_basis<32>(x, a); break;
    default: compute_basis<0>(x, a); break;
  }
}

// For input i, u = (x − lo)/w is the position in layer-0 cells; with k = ⌊u⌋, g = Q·(u − k) ∈
// [0, Q) and b = ⌊g⌋, layer l's cell is k + [l ≥ Q − b] and its position in that cell is
// D = g + l − Q·[l ≥ Q − b] ∈ [0, Q] (t = D/Q, since layer l is shifted down by l/Q of a cell).
// One floor per input, not per layer; the wrap comes from a table (layer_offset_) indexed by
// the integer b, so a layer's cell index and its hat can never disagree.
template <int kLayers>
void Cmac::compute_basis(const double* x, CmacActivation& a) {
  const int Q = kLayers > 0 ? kLayers : q_;
  alignas(32) double gs[kCmacMaxInputs];
  alignas(16) std::int32_t ks[kCmacMaxInputs], bs[kCmacMaxInputs];
  BasisOut out{gs, ks, bs, a.phi.data(), &a.phi_sq, 0};
  const double* consts = input_consts_.data();
  const double* offset = layer_offset_.data();
  double sum;
  if constexpr (kLayers == 8)
    sum = basis8(x, n_, Q, consts, nullptr, hat_line_.data(), out);
  else if constexpr (kLayers == 16)
    sum = basis16(x, n_, Q, consts, nullptr, hat_line_.data(), out);
  else if constexpr (kLayers == 32)
    sum = basis32(x, n_, Q, consts, nullptr, hat_line_.data(), out);
  else
    sum = basis_any(x, n_, Q, consts, offset, nullptr, out);
  a.count = Q;
  a.clamped = out.clamped;
  stats_.clamped_inputs += static_cast<std::uint64_t>(out.clamped);
  if (!(sum >= kMinActivationSum)) fallback_basis(gs, bs, a);

  // The layer keys are a function of (k_i, b_i) alone: when no input has changed its cell or
  // its layer band since the previous activation, every key, row and foreign bit is the
  // previous one (what the key memo below would find, layer by layer), so skip to the rows.
  std::int32_t changed = memo_kb_valid_ ? 0 : 1;
  for (int i = 0; i < n_; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    changed |= (ks[i] ^ memo_k_[ii]) | (bs[i] ^ memo_b_[ii]);
  }
  if (changed == 0) {
    for (int l = 0; l < Q; ++l) a.row[static_cast<std::size_t>(l)] = memo_row_[static_cast<std::size_t>(l)];
    a.shared_rows = memo_shared_;
    return;
  }
  for (int i = 0; i < n_; ++i) {
    memo_k_[static_cast<std::size_t>(i)] = ks[i];
    memo_b_[static_cast<std::size_t>(i)] = bs[i];
  }
  memo_kb_valid_ = true;

  // Layer l's key is layer 0's plus l·Π(r_i + 1) plus the strides of the inputs whose cell has
  // moved up by then (from l = Q − b_i on); inc[Q] absorbs b_i = 0 (no move).
  std::uint64_t inc[kCmacMaxLayers + 1];
  for (int l = 0; l <= Q; ++l) inc[l] = layer_stride_;
  std::uint64_t key = 0;
  for (int i = 0; i < n_; ++i) {
    const std::uint64_t stride = stride_[static_cast<std::size_t>(i)];
    key += static_cast<std::uint64_t>(ks[i]) * stride;
    inc[Q - bs[i]] += stride;
  }
  // Layer keys, compared on the fly with the previous activation's (see assign_rows).
  std::uint64_t keys[kCmacMaxLayers];
  std::uint64_t miss = 0;
  inc[0] = 0;
  for (int l = 0; l < Q; ++l) {
    const auto ll = static_cast<std::size_t>(l);
    keys[l] = key += inc[l];
    a.row[ll] = memo_row_[ll];
    miss |= static_cast<std::uint64_t>(key != memo_key_[ll]) << l;
  }
  assign_rows(keys, miss, a);
}

// Σ a_l = 0 (or too small to invert): ≥ Q inputs sit exactly on cell edges (each input is on an
// edge in at most one layer), or the product underflowed. Count each layer's zero hats z_l and
// sum the logs of its non-zero hats; keep the layers with the fewest zeros, weighted by the
// product of their non-zero hats. That is the limit of φ at x + ε·(w_1, …, w_n)/Q as ε ↓ 0 (each
// zero hat then grows like ε with the same slope, positions being measured in cells), and it
// equals the ordinary formula whenever some layer has no zero hat.
void Cmac::fallback_basis(const double* g, const std::int32_t* b, CmacActivation& a) const {
  const double q = q_;
  int zeros[kCmacMaxLayers];
  double logp[kCmacMaxLayers];
  int zmin = n_ + 1;
  for (int l = 0; l < q_; ++l) {
    zeros[l] = 0;
    logp[l] = 0.0;
    for (int i = 0; i < n_; ++i) {
      const double t = tent(g[i] + layer_offset_[static_cast<std::size_t>(b[i] * q_ + l)], q);
      if (t > 0.0)
        logp[l] += std::log(t);
      else
        ++zeros[l];
    }
    zmin = std::min(zmin, zeros[l]);
  }
  double top = -std::numeric_limits<double>::infinity();
  for (int l = 0; l < q_; ++l)
    if (zeros[l] == zmin) top = std::max(top, logp[l]);
  double sum = 0.0;
  for (int l = 0; l < q_; ++l) {
    const double v = zeros[l] == zmin ? std::exp(logp[l] - top) : 0.0;
    a.phi[static_cast<std::size_t>(l)] = v;
    sum += v;  // ≥ 1: the best layer contributes exp(0)
  }
  double sq = 0.0;
  for (int l = 0; l < q_; ++l) {
    const auto ll = static_cast<std::size_t>(l);
    a.phi[ll] /= sum;
    sq += a.phi[ll] * a.phi[ll];
  }
  a.phi_sq = sq;
}

// Keys → rows, and the touched/collision bookkeeping. Consecutive control steps mostly activate
// the same cells (a smooth input crosses a layer's cell edge only every few tens of steps), so
// the previous activation's (key, row, foreign) per layer is kept: an unchanged key skips the
// hash and the owner check. The memo is exact, not a heuristic: a key's row is a pure function
// of the key, and whether a key owns its row cannot change until reset_statistics() clears both.
// compute_basis has copied the memoised rows into `a` and set bit l of `miss` for each layer
// whose key changed; only those are resolved here.
void Cmac::assign_rows(const std::uint64_t* keys, std::uint64_t miss, CmacActivation& a) {
  if (miss == 0) {  // the same rows as last time
    a.shared_rows = memo_shared_;
    return;
  }
  const int Q = q_;
  std::uint64_t foreign = memo_foreign_;
  for (; miss != 0; miss &= miss - 1) {
    const int l = __builtin_ctzll(miss);
    const auto ll = static_cast<std::size_t>(l);
    const std::uint64_t key = keys[l];
    const std::uint64_t row = hashed_ ? cmac_hashed_row(key, rows_) : key;
    a.row[ll] = memo_row_[ll] = static_cast<std::uint32_t>(row);
    memo_key_[ll] = key;
    const std::uint64_t bit = std::uint64_t{1} << l;
    std::uint64_t& owner = owner_[static_cast<std::size_t>(row)];
    if (owner == key) {
      foreign &= ~bit;
    } else if (owner == kEmptyRow) {
      owner = key;
      ++stats_.touched_rows;
      foreign &= ~bit;
    } else {
      note_foreign(key);
      foreign |= bit;
    }
  }
  memo_foreign_ = foreign;
  // Two layers on one row have different keys, so at least one of them does not own the row:
  // only layers on a foreign row need the scan.
  a.shared_rows = memo_shared_ = foreign != 0 && any_shared(a.row.data(), Q, foreign);
}

// Cell `key` landed on a row owned by another cell (only possible when hashed): count it once.
void Cmac::note_foreign(std::uint64_t key) {
  if (stats_.collisions_saturated) return;  // no longer counting: skip the probe
  const std::size_t mask = foreign_.size() - 1;
  for (std::size_t slot = cmac_mix(key) & mask;; slot = (slot + 1) & mask) {
    const std::uint64_t k = foreign_[slot];
    if (k == key) return;  // already counted
    if (k == kEmptyRow) {
      if (4 * (foreign_count_ + 1) > 3 * foreign_.size()) {
        stats_.collisions_saturated = true;  // keep probes short; the count is a lower bound
        return;
      }
      foreign_[slot] = key;
      ++foreign_count_;
      ++stats_.collisions;
      return;
    }
  }
}

void Cmac::clear_memo() {
  memo_kb_valid_ = false;
  memo_key_.fill(kEmptyRow);  // never equal to a key (keys < 2^62)
  memo_row_.fill(0);
  memo_foreign_ = 0;
  memo_shared_ = false;
}

void Cmac::evaluate(const CmacActivation& a, double* y) const {
  const double* t = table_.get();
  switch (row_shift_) {
    case 0: evaluate1(t, a, m_, scale_.data(), y); break;
    case 1: evaluate2(t, a, m_, scale_.data(), y); break;
    case 2: evaluate4(t, a, m_, scale_.data(), y); break;
    case 3: evaluate8(t, a, m_, scale_.data(), y); break;
    case 4: evaluate16(t, a, m_, scale_.data(), y); break;
    default: evaluate32(t, a, m_, scale_.data(), y); break;
  }
}

void Cmac::update(const CmacActivation& a, const double* delta) {
  // Stored u = w/s_j, so a change δ of w is a change δ/s_j of u.
  double d[kCmacMaxOutputs];
  for (int j = 0; j < m_; ++j) d[j] = delta[j] * inv_scale_[static_cast<std::size_t>(j)];
  double* t = table_.get();
  switch (row_shift_) {
    case 0: update1(t, a, m_, d); break;
    case 1: update2(t, a, m_, d); break;
    case 2: update4(t, a, m_, d); break;
    case 3: update8(t, a, m_, d); break;
    case 4: update16(t, a, m_, d); break;
    default: update32(t, a, m_, d); break;
  }
}

// The pair kernels are the clones themselves (no wrapper marshalling nine arguments per call).
FDCMAC_TARGET_CLONES void Cmac::evaluate_pair(const Cmac& a, double* ya, const Cmac& b, double* yb, const CmacActivation& act) {
  if (a.row_shift_ == 2 && b.row_shift_ == 1) {
    evaluate_4_2(a.table_.get(), a.m_, a.scale_.data(), ya, b.table_.get(), b.m_, b.scale_.data(), yb, act);
    return;
  }
  a.evaluate(act, ya);
  b.evaluate(act, yb);
}

FDCMAC_TARGET_CLONES void Cmac::update_pair(Cmac& a, const double* delta_a, Cmac& b, const double* delta_b,
                                            const CmacActivation& act) {
  if (a.row_shift_ == 2 && b.row_shift_ == 1) {  // as in update: increments δ/s_j
    update_4_2(a.table_.get(), a.m_, delta_a, a.inv_scale_.data(), b.table_.get(), b.m_, delta_b, b.inv_scale_.data(), act);
    return;
  }
  a.update(act, delta_a);
  b.update(act, delta_b);
}

void Cmac::check_column(const char* function, int j) const {
  if (j < 0 || j >= m_)
    throw std::invalid_argument(std::string("Cmac::") + function + ": column " +
                                std::to_string(j) + " out of range 0.." + std::to_string(m_ - 1));
}

static void check_decay(const char* function, double c) {
  if (!(c >= 0.0 && c < 1.0))
    throw std::invalid_argument(std::string("Cmac::") + function +
                                ": decay factor c must satisfy 0 <= c < 1, got " +
                                std::to_string(c));
}

void Cmac::decay_column_fail(int j, double c) const {
  check_column("decay_column", j);
  check_decay("decay_column", c);
  throw std::logic_error("Cmac::decay_column: called with a valid column and factor");  // unreachable
}

void Cmac::renormalise(int j) {
  const auto jj = static_cast<std::size_t>(j);
  const double s = scale_[jj];
  double* t = table_.get();
  for (std::size_t r = 0; r < rows_; ++r) t[index(r, j)] *= s;
  scale_[jj] = 1.0;
  inv_scale_[jj] = 1.0;
  ++stats_.renormalisations;
}

void Cmac::decay_active(const CmacActivation& a, int j, double c) {
  check_column("decay_active", j);
  check_decay("decay_active", c);
  const double f = 1.0 - c;
  double* t = table_.get();
  for (int l = 0; l < a.count; ++l) {
    const std::uint32_t row = a.row[static_cast<std::size_t>(l)];
    if (a.shared_rows) {  // decay a row once, however many layers share it
      bool seen = false;
      for (int e = 0; e < l; ++e) seen = seen || a.row[static_cast<std::size_t>(e)] == row;
      if (seen) continue;
    }
    t[index(row, j)] *= f;
  }
}

void Cmac::active_weights(const CmacActivation& a, int j, double* w) const {
  check_column("active_weights", j);
  const double s = scale_[static_cast<std::size_t>(j)];
  const double* t = table_.get();
  for (int l = 0; l < a.count; ++l) w[l] = s * t[index(a.row[static_cast<std::size_t>(l)], j)];
}

void Cmac::add_per_layer(const CmacActivation& a, int j, const double* inc) {
  check_column("add_per_layer", j);
  const double inv = inv_scale_[static_cast<std::size_t>(j)];  // stored u = w/s_j
  double* t = table_.get();
  for (int l = 0; l < a.count; ++l) t[index(a.row[static_cast<std::size_t>(l)], j)] += inc[l] * inv;
}

void Cmac::set_constant_output(int j, double value) {
  check_column("set_constant_output", j);
  // Column j of every row: index(r, j) for r = 0 … rows_ − 1, one row's stride apart.
  const std::size_t stride = std::size_t{1} << row_shift_;
  double* const end = table_.get() + (rows_ << row_shift_);
  for (double* w = table_.get() + j; w < end; w += stride) *w = value;
  scale_[static_cast<std::size_t>(j)] = 1.0;
  inv_scale_[static_cast<std::size_t>(j)] = 1.0;
}

double Cmac::phi_squared_norm_shared(const CmacActivation& a) {
  const auto phi = [&](int l) { return a.phi[static_cast<std::size_t>(l)]; };
  const auto row = [&](int l) { return a.row[static_cast<std::size_t>(l)]; };
  double s = 0.0;
  // An update adds (Σ_{l on r} φ_l)·δ to row r, which the output sees with weight Σ_{l on r} φ_l.
  for (int l = 0; l < a.count; ++l) {
    bool seen = false;
    for (int e = 0; e < l; ++e) seen = seen || row(e) == row(l);
    if (seen) continue;
    double on_row = 0.0;
    for (int e = l; e < a.count; ++e)
      if (row(e) == row(l)) on_row += phi(e);
    s += on_row * on_row;
  }
  return s;
}

bool same_addressing(const CmacParams& a, const CmacParams& b) {
  if (a.inputs.size() != b.inputs.size() || a.layers != b.layers || a.hashed != b.hashed) return false;
  if (a.hashed && a.table_size != b.table_size) return false;
  for (std::size_t i = 0; i < a.inputs.size(); ++i) {
    const CmacInputDomain &x = a.inputs[i], &y = b.inputs[i];
    // Bitwise, not ==: a domain end of −0 and one of +0 clamp −0 inputs differently.
    if (std::memcmp(&x.lo, &y.lo, sizeof x.lo) != 0 || std::memcmp(&x.hi, &y.hi, sizeof x.hi) != 0 ||
        x.cells != y.cells)
      return false;
  }
  return true;
}

void Cmac::reset_statistics() {
  stats_ = CmacStatistics{};
  std::fill(owner_.begin(), owner_.end(), kEmptyRow);
  std::fill(foreign_.begin(), foreign_.end(), kEmptyRow);
  foreign_count_ = 0;
  clear_memo();
}

double Cmac::weight(std::size_t row, int j) const {
  check_column("weight", j);
  if (row >= rows_)
    throw std::invalid_argument("Cmac::weight: row " + std::to_string(row) + " out of range");
  return scale_[static_cast<std::size_t>(j)] * table_[index(row, j)];
}

void Cmac::set_weight(std::size_t row, int j, double value) {
  check_column("set_weight", j);
  if (row >= rows_)
    throw std::invalid_argument("Cmac::set_weight: row " + std::to_string(row) +
                                " out of range");
  table_[index(row, j)] = value / scale_[static_cast<std::size_t>(j)];
}

}  // namespace fdcmac
