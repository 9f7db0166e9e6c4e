// CMAC neural network (thesis ch. 3 and 7.1, SPEC §5 [E7]): n inputs → m outputs, Q layers of
// offset cells, a normalised product-of-hats basis, and a hashed (or dense) weight table.
//
// Basis. Input i has domain [lo_i, hi_i] and r_i cells per layer of width w_i = (hi_i − lo_i)/r_i.
// Layer l ∈ [0, Q) is shifted down by l/Q of a cell: its cell k covers
//   [lo_i + (k − l/Q)·w_i,  lo_i + (k + 1 − l/Q)·w_i),   k = 0 … r_i
// (r_i + 1 cells per layer cover the domain; layer 0's cell r_i is reached only at x_i = hi_i,
// where its hat is 0). Exactly one cell per layer is active. Its raw activation is
//   a_l(x) = Π_i tr(t_{l,i}),   tr(t) = 1 − |2t − 1|   (ch. 7.1 tr_{i,g}: 1 at the centre,
//                                                       0 at the edges)
// with t_{l,i} ∈ [0, 1) the position of x_i in its layer-l cell, and φ_l = a_l / Σ_l' a_l'
// ([E7]: normalised over the Q active cells, so Σφ = 1, φ ≥ 0). Output y_j = Σ_l φ_l W[row_l][j].
// Inputs outside [lo, hi] (and NaN, mapped to lo) are clamped and counted.
// Σ_l a_l = 0 is possible only when ≥ Q inputs lie exactly on cell edges (each input is on an
// edge in at most one layer, because the layers' edges are w/Q apart); then φ is the limit
// approached from x + ε·(w_1, …, w_n)/Q, ε ↓ 0 — see docs/cmac.md. φ is continuous everywhere
// else; at those points no continuous choice exists.
//
// Addressing. A lattice cell (l, k_1 … k_n) has the exact mixed-radix key of cmac_hash.hpp. Dense
// mode uses the key as the row; hashed mode uses cmac_hashed_row(key, table_size).
//
// Decay. Each output column j carries a lazy scale s_j: stored u, value w = s_j·u. Decaying a
// whole column is s_j ← (1 − c)·s_j, O(1); the table is renormalised (u ← s_j·u, s_j ← 1, O(rows))
// only when s_j falls below 2⁻²⁵⁶. evaluate, update and weight() always see decayed values.
// The explicit-Euler step with leakage ŵ ← (1 − c)·ŵ + φ·d (d computed from the OLD outputs,
// SPEC §3, §6) is exactly `decay_column(j, c)` followed by `update(a, d)` (up to rounding).
//
// Cost (n inputs, Q layers, m outputs): activate O(n·Q), evaluate and update O(Q·m), no heap
// allocation; see docs/cmac.md for measured times. Not thread-safe: activate mutates statistics.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace fdcmac {

inline constexpr int kCmacMaxInputs = 16;
// 32: C_M of a 7-joint arm has 7·8/2 = 28 outputs (ForwardCmacT<ArmDynamics>).
inline constexpr int kCmacMaxOutputs = 32;
inline constexpr int kCmacMaxLayers = 64;
inline constexpr int kCmacMaxCells = 1 << 20;  // per layer and input
// Table limit, hashed or dense: rows × row stride (m rounded up to a power of two) doubles,
// 2^27 doubles = 1 GiB; it also keeps row indices within 32 bits.
inline constexpr std::uint64_t kCmacMaxTableWords = std::uint64_t{1} << 27;
// The one limit on the rows of a table (hashed `table_size`, or the dense lattice
// layers × Π(cells + 1)) for `outputs` outputs: kCmacMaxTableWords / (outputs rounded up to a
// power of two); e.g. 2^25 rows for 3 outputs, 2^26 for 2. The constructor and config
// validation both use it.
constexpr std::uint64_t cmac_max_rows(int outputs) {
  std::uint64_t stride = 1;
  while (stride < static_cast<std::uint64_t>(outputs)) stride *= 2;
  return kCmacMaxTableWords / stride;
}

struct CmacInputDomain {
  double lo = 0.0;
  double hi = 1.0;
  int cells = 1;  // r_i: cells per layer across [lo, hi], 1 … kCmacMaxCells
};

struct CmacParams {
  std::vector<CmacInputDomain> inputs;  // n = inputs.size(), 1 … kCmacMaxInputs
  int outputs = 1;                      // m, 1 … kCmacMaxOutputs
  int layers = 16;                      // Q, 1 … kCmacMaxLayers
  std::size_t table_size = 1u << 16;    // rows when hashed (ignored when dense)
  bool hashed = true;                   // false: row = lattice key, Q·Π(r_i+1) rows
};

// True when two networks map every input to the same activation (rows and φ) and count the same
// addressing statistics: equal domains (lo, hi bit for bit, cells), layers and addressing mode, and
// in hashed mode the same table_size. The outputs m may differ (they do not enter addressing).
bool same_addressing(const CmacParams& a, const CmacParams& b);

// The Q active (row, φ) pairs of one input. Fixed-size: no allocation, reusable across calls.
struct CmacActivation {
  std::array<std::uint32_t, kCmacMaxLayers> row{};  // row of layer l's active cell, l < count
  std::array<double, kCmacMaxLayers> phi{};         // φ_l ≥ 0, Σ_{l<count} φ_l = 1
  double phi_sq = 0.0;                              // Σ_{l<count} φ_l², summed over l in order
  int count = 0;                                    // = Q
  int clamped = 0;                                  // inputs clamped in this call
  bool shared_rows = false;  // two layers hashed onto the same row (then update adds both)
};

struct CmacStatistics {
  std::uint64_t clamped_inputs = 0;  // input components clamped, summed over activate calls
  std::uint64_t touched_rows = 0;    // distinct rows addressed by activate
  // Distinct lattice cells whose row was already owned by another cell (the first cell to be
  // activated on a row owns it): distinct cells seen = touched_rows + collisions.
  std::uint64_t collisions = 0;
  // The colliding cells are remembered in a set of next_pow2(table_size) slots (≥ 16); beyond
  // 3/4 of that the count stops and is a lower bound.
  bool collisions_saturated = false;
  std::uint64_t renormalisations = 0;  // O(rows) rescalings of a lazily decayed column
};

class Cmac {
 public:
  // Throws std::invalid_argument naming the bad field ("CmacParams.inputs[2].cells: …").
  explicit Cmac(const CmacParams& params);

  // The active cells of x[0 … n−1] and their normalised activations (see header comment).
  // Updates the clamp, touched and collision statistics.
  void activate(const double* x, CmacActivation& a);

  // y[j] = Σ_l φ_l W[row_l][j] for j < m (decayed values).
  void evaluate(const CmacActivation& a, double* y) const;

  // W[row_l][j] += φ_l · delta[j] for every layer l < Q and output j < m. With delta =
  // β·Tc·(ε + γ(g − y)) this is the Euler step of η = φε and the learning term γφ(g − φᵀŵ)
  // (SPEC §6); the ch. 3.4 supervised rule is delta = rate·(target − y).
  void update(const CmacActivation& a, const double* delta);

  // evaluate and update of two networks over one activation (a forward CMAC controller's C_M and
  // C_F when they share it): one pass over the active rows for both tables. Each network's
  // arithmetic is that of its own evaluate / update, in the same order, so the outputs and
  // weights are the same bit for bit; `a` and `b` must be different networks.
  static void evaluate_pair(const Cmac& a, double* ya, const Cmac& b, double* yb, const CmacActivation& act);
  static void update_pair(Cmac& a, const double* delta_a, Cmac& b, const double* delta_b, const CmacActivation& act);

  // w_j ← (1 − c)·w_j for every row, O(1) amortised (lazy scale). Requires 0 ≤ c < 1, else throws
  // std::invalid_argument. Inline: the weight step calls it per leaking column every step.
  void decay_column(int j, double c) {
    if (j < 0 || j >= m_ || !(c >= 0.0 && c < 1.0)) decay_column_fail(j, c);
    decay_column_unchecked(j, c);
  }
  // decay_column for a caller that has proved 0 ≤ j < outputs() and 0 ≤ c < 1 (a network whose
  // constant factors were checked once): the same arithmetic without the per-call check.
  void decay_column_unchecked(int j, double c) {
    const auto jj = static_cast<std::size_t>(j);
    scale_[jj] *= 1.0 - c;
    if (scale_[jj] < kRenormaliseBelow) renormalise(j);
    inv_scale_[jj] = 1.0 / scale_[jj];
  }

  // w_j ← (1 − c)·w_j for the distinct active rows of `a` only (a row shared by two layers is
  // decayed once). Requires 0 ≤ c < 1.
  void decay_active(const CmacActivation& a, int j, double c);

  // w[l] = decayed value of column j at layer l's active row, l < a.count. O(Q).
  void active_weights(const CmacActivation& a, int j, double* w) const;

  // W[row_l][j] += inc[l] for every layer l < a.count (a row shared by layers receives the sum
  // of their increments, as in update). O(Q). Used by the weight smoothing (robust_update.hpp).
  void add_per_layer(const CmacActivation& a, int j, const double* inc);

  // Every row of column j := value, so y_j = value everywhere (Σφ = 1). O(rows).
  void set_constant_output(int j, double value);

  // Σ_l φ_l² — the gain of update(a, δ) on the output at a itself: y ← y + phi_squared_norm(a)·δ.
  // When layers share rows it is Σ_rows (Σ_{l on row} φ_l)², which keeps that prediction exact.
  // Inline: the weight step calls it once per control step. Without shared rows it is the sum
  // activate formed with φ (over l in order).
  double phi_squared_norm(const CmacActivation& a) const {
    if (a.shared_rows) return phi_squared_norm_shared(a);
    return a.phi_sq;
  }

  CmacStatistics statistics() const { return stats_; }
  // For a network that uses the activations of `twin` instead of its own (same_addressing, and
  // every activation since construction or reset computed by twin): its addressing counters
  // (clamped, touched, collisions) are then twin's; renormalisations stay its own. O(1).
  // Inline: a network sharing its twin's activation calls it every step.
  void adopt_addressing_statistics(const Cmac& twin) {
    stats_.clamped_inputs = twin.stats_.clamped_inputs;
    stats_.touched_rows = twin.stats_.touched_rows;
    stats_.collisions = twin.stats_.collisions;
    stats_.collisions_saturated = twin.stats_.collisions_saturated;
  }
  // Zeroes the counters and forgets which rows are owned (O(rows)); weights are kept.
  void reset_statistics();

  const CmacParams& params() const { return params_; }
  int inputs() const { return n_; }
  int outputs() const { return m_; }
  int layers() const { return q_; }
  std::size_t rows() const { return rows_; }                   // table rows (dense: lattice size)

  // Decayed value of row r, column j (tests, snapshots). Not for the hot path.
  double weight(std::size_t row, int j) const;
  void set_weight(std::size_t row, int j, double value);

 private:
  struct AlignedFree {
    std::size_t offset;  // from the allocated block to the aligned table
    void operator()(double* p) const;
  };
  // Lazy column scale floor: far above the smallest normal double (2^-1022), so s·u and u = w/s
  // neither underflow nor overflow for any weight of magnitude < 2^700.
  static constexpr double kRenormaliseBelow = 0x1p-256;

  [[noreturn]] void decay_column_fail(int j, double c) const;  // throws the message for a bad j or c
  static double phi_squared_norm_shared(const CmacActivation& a);  // some layers share a row

  template <int kLayers>
  void compute_basis(const double* x, CmacActivation& a);
  void fallback_basis(const double* g, const std::int32_t* b, CmacActivation& a) const;
  void assign_rows(const std::uint64_t* keys, std::uint64_t miss, CmacActivation& a);
  void note_foreign(std::uint64_t key);
  void clear_memo();
  void renormalise(int j);
  void check_column(const char* function, int j) const;
  std::size_t index(std::size_t row, int j) const {
    return (row << row_shift_) + static_cast<std::size_t>(j);
  }

  CmacParams params_;
  int n_ = 0, m_ = 0, q_ = 0;
  bool hashed_ = true;
  std::size_t rows_ = 0;
  std::uint64_t lattice_ = 0;
  std::uint64_t layer_stride_ = 0;  // Π_i(r_i + 1)
  int row_shift_ = 0;  // a row is 2^row_shift_ ≥ m doubles: w_0 … w_{m−1}, then zero padding
  // Per-input constants [lo | hi | r/(hi − lo) | r], kCmacMaxInputs each, padded past n with a
  // harmless [0, 1] 1-cell input so the input pass can work on 4 inputs at a time.
  alignas(32) std::array<double, 4 * kCmacMaxInputs> input_consts_{};
  std::array<std::uint64_t, kCmacMaxInputs> stride_{};  // Π_{j<i}(r_j + 1)
  // layer_offset_[b·Q + l] = l − Q·[l ≥ Q − b]: position of layer l relative to layer 0, wrapped.
  std::vector<double> layer_offset_;
  // Even Q: hat_line_[b·2Q + l] and [b·2Q + Q + l], the slope and intercept of layer l's hat as a
  // function of g on band b (layer_products in cmac.cpp).
  std::vector<double> hat_line_;
  std::unique_ptr<double[], AlignedFree> table_;  // rows_ × 2^row_shift_ weights
  std::vector<std::uint64_t> owner_;              // per row: key of its first cell, or empty
  std::array<double, kCmacMaxOutputs> scale_{};
  std::array<double, kCmacMaxOutputs> inv_scale_{};
  // The previous activation's key, row and foreign bit (row owned by another key) per layer,
  // and whether two of its layers shared a row.
  std::array<std::uint64_t, kCmacMaxLayers> memo_key_{};
  std::array<std::uint32_t, kCmacMaxLayers> memo_row_{};
  std::uint64_t memo_foreign_ = 0;
  bool memo_shared_ = false;  // its CmacActivation::shared_rows
  // The previous activation's cell k_i and layer band b_i per input (the keys' only inputs).
  std::array<std::int32_t, kCmacMaxInputs> memo_k_{}, memo_b_{};
  bool memo_kb_valid_ = false;
  std::vector<std::uint64_t> foreign_;  // open-addressing set of colliding keys
  std::uint64_t foreign_count_ = 0;
  CmacStatistics stats_;
};

}  // namespace fdcmac
