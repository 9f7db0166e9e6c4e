// Tests for fdcmac::Cmac (lib/fdcmac/cmac/cmac.hpp): the basis against its per-layer definition
// (SPEC §5 [E7], thesis ch. 3 and 7.1), learning by the ch. 3.4 rule, generalisation, hashing
// statistics against brute force, lazy decay against brute force, and validation.
// Tolerances are calibrated: the measured value is in a comment beside each bound.
#include "fdcmac/cmac/cmac.hpp"
#include "fdcmac/model/types.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "fdcmac/cmac/cmac_hash.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using fdcmac::Cmac;
using fdcmac::kPi;
using fdcmac::CmacActivation;
using fdcmac::CmacInputDomain;
using fdcmac::CmacParams;

namespace {


CmacParams make_params(std::vector<CmacInputDomain> inputs, int outputs, int layers,
                       bool hashed = false, std::size_t table = 1u << 12) {
  CmacParams p;
  p.inputs = std::move(inputs);
  p.outputs = outputs;
  p.layers = layers;
  p.hashed = hashed;
  p.table_size = table;
  return p;
}

// The 10 thesis inputs (SPEC §5, ch. 7.1 domains) with `cells` cells each.
std::vector<CmacInputDomain> thesis_inputs(int cells) {
  const double pi = kPi;
  return {{0, pi, cells}, {-pi, 0, cells}, {-1, 1, cells}, {-1, 1, cells}, {0, pi, cells},
          {-pi, 0, cells}, {-1, 1, cells}, {-1, 1, cells}, {-1, 1, cells}, {-1, 1, cells}};
}

// The basis straight from its definition, one floor per layer and input (no shared
// arithmetic with the implementation): layer l shifted down by l/Q of a cell, hat 1 − |2t − 1|.
struct Reference {
  std::vector<std::uint64_t> key;  // mixed-radix lattice key per layer
  std::vector<double> raw;         // Π_i hat
};

Reference reference_basis(const CmacParams& p, const double* x) {
  const int Q = p.layers;
  Reference ref{std::vector<std::uint64_t>(static_cast<std::size_t>(Q)),
                std::vector<double>(static_cast<std::size_t>(Q), 1.0)};
  std::uint64_t layer_stride = 1;
  for (const auto& in : p.inputs) layer_stride *= static_cast<std::uint64_t>(in.cells) + 1;
  for (int l = 0; l < Q; ++l) {
    std::uint64_t key = static_cast<std::uint64_t>(l) * layer_stride, stride = 1;
    for (std::size_t i = 0; i < p.inputs.size(); ++i) {
      const auto& in = p.inputs[i];
      const double xi = std::clamp(std::isnan(x[i]) ? in.lo : x[i], in.lo, in.hi);
      const double w = (in.hi - in.lo) / in.cells;
      const double u = (xi - in.lo) / w + static_cast<double>(l) / Q;
      const double k = std::floor(u);
      const double t = u - k;
      ref.raw[l] *= 1.0 - std::abs(2.0 * t - 1.0);
      key += static_cast<std::uint64_t>(k) * stride;
      stride *= static_cast<std::uint64_t>(in.cells) + 1;
    }
    ref.key[l] = key;
  }
  return ref;
}

std::uint64_t reference_row(const CmacParams& p, std::uint64_t key, const Cmac& net) {
  return p.hashed ? fdcmac::cmac_hashed_row(key, net.rows()) : key;
}

std::vector<double> random_point(const CmacParams& p, std::mt19937_64& rng, double spill = 0.0) {
  std::vector<double> x;
  for (const auto& in : p.inputs) {
    const double span = in.hi - in.lo;
    std::uniform_real_distribution<double> u(in.lo - spill * span, in.hi + spill * span);
    x.push_back(u(rng));
  }
  return x;
}

void randomise_weights(Cmac& net, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t r = 0; r < net.rows(); ++r)
    for (int j = 0; j < net.outputs(); ++j) net.set_weight(r, j, u(rng));
}

// y = Σ_l φ_l W[row_l] recomputed from the public weights.
std::vector<double> brute_output(const Cmac& net, const CmacActivation& a) {
  std::vector<double> y(static_cast<std::size_t>(net.outputs()), 0.0);
  for (int l = 0; l < a.count; ++l)
    for (int j = 0; j < net.outputs(); ++j)
      y[j] += a.phi[l] *
                                        net.weight(a.row[l], j);
  return y;
}

double eval1(Cmac& net, double x, int j = 0) {
  CmacActivation a;
  net.activate(&x, a);
  std::array<double, fdcmac::kCmacMaxOutputs> y{};
  net.evaluate(a, y.data());
  return y[j];
}

// The ch. 3.4 rule: every active weight moves by φ_l·rate·(target − y).
void train_step(Cmac& net, const double* x, const double* target, double rate) {
  CmacActivation a;
  net.activate(x, a);
  std::array<double, fdcmac::kCmacMaxOutputs> y{}, d{};
  net.evaluate(a, y.data());
  for (int j = 0; j < net.outputs(); ++j)
    d[j] = rate * (target[j] - y[j]);
  net.update(a, d.data());
}

// The thesis arm's M⁻¹(q2) entries m11, m12, m22 (m1 = m2 = 0.6 kg, L1 = L2 = 1 m).
std::array<double, 3> inverse_inertia(double q2) {
  const double m1 = 0.6, m2 = 0.6, l1 = 1.0, l2 = 1.0;
  const double p1 = (m1 + m2) * l1 * l1, p2 = m2 * l2 * l2, p3 = m2 * l1 * l2;
  const double c2 = std::cos(q2);
  const double a = p1 + p2 + 2 * p3 * c2, b = p2 + p3 * c2, d = p2;
  const double det = a * d - b * b;
  return {d / det, -b / det, a / det};
}

// Learning rate for sample s of n: r0 halved every n/6 samples. A fixed rate leaves an LMS
// misadjustment floor proportional to it (each update fits the last sample at the expense of
// its neighbours); the decreasing rate lets the weights settle on the least-squares fit.
double rate_at(int s, int n, double r0) { return r0 * std::ldexp(1.0, -(6 * s / n)); }

// Trains a 1-input network on f over [lo, hi] with uniform random samples; returns the RMS
// error over all outputs on a held-out grid (midpoints of 997 intervals: never a sample point).
template <class F>
double learn_1d(int cells, int layers, double lo, double hi, int outputs, F f, int samples,
                double rate) {
  Cmac net(make_params({{lo, hi, cells}}, outputs, layers));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(lo, hi);
  for (int s = 0; s < samples; ++s) {
    const double x = u(rng);
    const auto t = f(x);
    train_step(net, &x, t.data(), rate_at(s, samples, rate));
  }
  double se = 0.0;
  const int grid = 997;
  for (int g = 0; g < grid; ++g) {
    const double x = lo + (g + 0.5) * (hi - lo) / grid;
    const auto t = f(x);
    for (int j = 0; j < outputs; ++j) {
      const double e = eval1(net, x, j) - t[j];
      se += e * e;
    }
  }
  return std::sqrt(se / (grid * outputs));
}

}  // namespace

TEST_CASE("CMAC basis: partition of unity, non-negative, Q cells, equal to its definition",
          "[cmac]") {
  struct Case {
    CmacParams p;
    const char* name;
  };
  const std::vector<Case> cases{
      {make_params({{-1, 2, 5}}, 1, 1), "1-D Q=1"},
      {make_params({{-1, 2, 5}}, 2, 3), "1-D Q=3"},
      {make_params({{0, 1, 7}, {-3, 3, 2}}, 3, 16), "2-D Q=16"},
      {make_params({{0, 1, 3}, {-3, 3, 4}, {5, 6, 1}}, 1, 64), "3-D Q=64"},
      {make_params(thesis_inputs(8), 3, 8, true, 1u << 16), "thesis Q=8 hashed"},
      {make_params(thesis_inputs(8), 2, 16, true, 1u << 16), "thesis Q=16 hashed"},
      {make_params(thesis_inputs(5), 3, 32, true, 1000), "thesis Q=32 hashed 1000 rows"},
      {make_params(thesis_inputs(8), 1, 12, true, 1u << 12), "thesis Q=12 (generic path)"},
  };
  std::mt19937_64 rng(1);
  for (const auto& c : cases) {
    CAPTURE(c.name);
    Cmac net(c.p);
    CmacActivation a;
    double worst_sum = 0.0, worst_phi = 0.0;
    for (int s = 0; s < 4000; ++s) {
      const auto x = random_point(c.p, rng, 0.1);  // ~1/6 of points have a clamped input
      net.activate(x.data(), a);
      REQUIRE(a.count == c.p.layers);
      const Reference ref = reference_basis(c.p, x.data());
      double sum = 0.0, ref_sum = 0.0;
      for (double r : ref.raw) ref_sum += r;
      for (int l = 0; l < a.count; ++l) {
        const auto ll = static_cast<std::size_t>(l);
        const auto want_row = reference_row(c.p, ref.key[ll], net);
        // The two REQUIREs and their CAPTURE run only if one would fail: formatting the point
        // for every (case, sample, layer) was most of this test's time under the sanitizers.
        if (!(a.phi[ll] >= 0.0) || a.row[ll] != want_row) {
          CAPTURE(s, l, fmt::format("{}", fmt::join(x, ", ")));
          REQUIRE(a.phi[ll] >= 0.0);
          REQUIRE(a.row[ll] == want_row);
        }
        worst_phi = std::max(worst_phi, std::abs(a.phi[ll] - ref.raw[ll] / ref_sum));
        sum += a.phi[ll];
      }
      worst_sum = std::max(worst_sum, std::abs(sum - 1.0));
    }
    const std::string worst_text = fmt::format("sum {:.3e} phi {:.3e}", worst_sum, worst_phi);
    CAPTURE(worst_text);
    // Measured: |Σφ − 1| ≤ 8.9e-16; |φ − φ_ref| ≤ 6.7e-16 for 1-3 inputs, ≤ 1.7e-14 for 10
    // (a product of 10 hats amplifies the last-bit differences of two ways of computing t).
    CHECK(worst_sum <= 1e-14);
    CHECK(worst_phi <= 2e-13);
  }
}

TEST_CASE("CMAC basis: inputs on cell edges in every layer give the limit from above",
          "[cmac]") {
  // Q = 4, five inputs of cell width 1 (every edge lo + k − l/4 is exact): input i < 4 sits on
  // an edge of layer i, so every layer has one zero hat and all raw activations are 0. Input 4
  // at 3.1 has hats 0.2, 0.7, 0.8, 0.3 in layers 0-3 (t = 0.1, 0.35, 0.6, 0.85), and the other
  // non-zero hats multiply to 0.25 in every layer, so the limit from x + ε·(w/Q)·(1, …, 1) is
  // φ = (0.2, 0.7, 0.8, 0.3)/2.
  const CmacParams p = make_params(std::vector<CmacInputDomain>(5, {0.0, 8.0, 8}), 1, 4);
  Cmac net(p);
  std::mt19937_64 rng(3);
  randomise_weights(net, rng);
  const std::array<double, 5> x{2.0, 1.75, 1.5, 1.25, 3.1};
  CmacActivation a, b;
  net.activate(x.data(), a);
  REQUIRE(reference_basis(p, x.data()).raw == std::vector<double>(4, 0.0));
  const std::array<double, 4> limit{0.1, 0.35, 0.4, 0.15};
  for (int l = 0; l < 4; ++l)  // measured: |φ − limit| ≤ 1.4e-16
    CHECK_THAT(a.phi[l], WithinAbs(limit[l], 1e-15));
  const double eps = 1e-9;
  std::array<double, 5> xe = x;
  for (double& v : xe) v += eps / 4;
  net.activate(xe.data(), b);
  const std::string phis = fmt::format("{} / {}", fmt::join(a.phi.begin(), a.phi.begin() + 4, " "),
                                       fmt::join(b.phi.begin(), b.phi.begin() + 4, " "));
  CAPTURE(phis);
  for (int l = 0; l < 4; ++l) {
    CHECK(a.row[l] == b.row[l]);
    // Measured: |Δφ| ≤ 2.5e-10 at ε = 1e-9 cells (φ moves like ε, as a limit should).
    CHECK_THAT(a.phi[l], WithinAbs(b.phi[l], 3e-9));
  }
  double y, ye;
  net.evaluate(a, &y);
  net.evaluate(b, &ye);
  CHECK_THAT(y, WithinAbs(ye, 5e-9));

  // Q = 1 (a plain lookup table): on an edge the upper cell carries φ = 1.
  const CmacParams p1 = make_params({{0, 4, 4}}, 1, 1);
  Cmac one(p1);
  const double edge = 2.0;
  one.activate(&edge, a);
  CHECK(a.phi[0] == 1.0);
  CHECK(a.row[0] == 2);

  // Ten inputs, Q = 8, cell width 1 (so every edge lo + k − l/8 is exact): inputs i = 0 … 7
  // each on an edge of layer i (layer l's edges are at lo + (k − l/Q)·w): every raw activation
  // is 0.
  const CmacParams pt =
      make_params(std::vector<CmacInputDomain>(10, {0.0, 8.0, 8}), 1, 8, true, 4096);
  Cmac thesis(pt);
  std::array<double, 10> xt{};
  for (int i = 0; i < 10; ++i) xt[i] = i < 8 ? 2.0 - i / 8.0 : 3.37;
  const Reference ref = reference_basis(pt, xt.data());
  double ref_sum = 0.0;
  for (double r : ref.raw) ref_sum += r;
  REQUIRE(ref_sum == 0.0);
  thesis.activate(xt.data(), a);
  double sum = 0.0;
  for (int l = 0; l < 8; ++l) {
    CHECK(std::isfinite(a.phi[l]));
    sum += a.phi[l];
  }
  CHECK_THAT(sum, WithinAbs(1.0, 1e-15));
}

TEST_CASE("CMAC output is continuous, across cell borders too", "[cmac]") {
  std::mt19937_64 rng(5);
  const std::vector<CmacParams> nets{
      make_params({{0, 1, 6}}, 1, 8),
      make_params({{0, 1, 6}, {-2, 2, 5}}, 2, 16),
      make_params(thesis_inputs(6), 3, 16, true, 1u << 14),
  };
  for (const CmacParams& p : nets) {
    CAPTURE(p.inputs.size(), p.layers);
    Cmac net(p);
    randomise_weights(net, rng);
    CmacActivation a, b;
    std::vector<double> ya(3), yb(3);
    double worst = 0.0, worst_eval = 0.0;
    const double h = 1e-9;  // in cell widths
    for (int s = 0; s < 3000; ++s) {
      auto x = random_point(p, rng);
      // Half the samples straddle a border: move input i onto an edge of a random layer.
      const auto i = static_cast<std::size_t>(s % p.inputs.size());
      const auto& in = p.inputs[i];
      const double w = (in.hi - in.lo) / in.cells;
      if (s % 2 == 0) {
        const int l = static_cast<int>(rng() % static_cast<unsigned>(p.layers));
        const double k = std::floor((x[i] - in.lo) / w + static_cast<double>(l) / p.layers);
        x[i] = std::clamp(in.lo + (k - static_cast<double>(l) / p.layers) * w, in.lo, in.hi);
      }
      auto lo = x, hi = x;
      lo[i] = std::max(in.lo, x[i] - h * w);
      hi[i] = std::min(in.hi, x[i] + h * w);
      net.activate(lo.data(), a);
      net.activate(hi.data(), b);
      net.evaluate(a, ya.data());
      net.evaluate(b, yb.data());
      for (int j = 0; j < p.outputs; ++j)
        worst = std::max(worst, std::abs(ya[j] - yb[j]));
      // evaluate is exactly Σ φ_l W[row_l]: against the public weights.
      const auto yr = brute_output(net, b);
      for (int j = 0; j < p.outputs; ++j)
        worst_eval = std::max(worst_eval, std::abs(yb[j] - yr[j]));
    }
    const std::string worst_text = fmt::format("{:.3e} eval {:.3e}", worst, worst_eval);
    CAPTURE(worst_text);
    // A jump would be O(1) (weights are O(1)); measured max |Δy| over a 2e-9-cell step:
    // 3.2e-9 (1-D), 6.6e-9 (2-D), 2.5e-8 (10 inputs). evaluate vs Σ φ_l·weight: ≤ 3.3e-16.
    CHECK(worst <= 3e-7);
    CHECK(worst_eval <= 4e-15);
  }
}

TEST_CASE("CMAC learns smooth functions by the ch. 3.4 rule", "[cmac][slow]") {
  // delta = rate·(target − y) (update adds φ_l·delta to each active weight), rate halved six
  // times over the run. Accuracy is the RMS error on held-out points.
  SECTION("1-D sine, accuracy improving with cells (Lemma 7.1.0.2)") {
    const auto f = [](double x) { return std::array<double, 1>{std::sin(x)}; };
    std::vector<double> rms;
    for (int cells : {2, 4, 8, 16}) {
      rms.push_back(learn_1d(cells, 8, 0.0, 2 * kPi, 1, f, 400000, 4.0));
      CAPTURE(cells, rms.back());
    }
    CAPTURE(rms);
    // Measured: 4.15e-3, 1.05e-3, 2.84e-4, 1.02e-4 for 2, 4, 8, 16 cells (second order in w).
    CHECK(rms[2] <= 1e-3);
    for (std::size_t i = 1; i < rms.size(); ++i) CHECK(rms[i] < 0.5 * rms[i - 1]);
  }
  SECTION("the thesis arm's M⁻¹ entries m11, m12, m22 as functions of q2 ∈ [−π, 0]") {
    const auto f = [](double q2) { return inverse_inertia(q2); };
    std::vector<double> rms;
    for (int cells : {2, 4, 8}) rms.push_back(learn_1d(cells, 8, -kPi, 0.0, 3, f, 2000000, 4.0));
    CAPTURE(rms);
    // Measured: 5.58e-3, 1.38e-3, 5.77e-4 for 2, 4, 8 cells (values up to m22 = 8.3). Slower
    // than the sine at 8 cells: the cells overhanging q2 = 0, where M⁻¹ is largest, see few
    // samples and converge last.
    CHECK(rms[2] <= 2e-3);
    for (std::size_t i = 1; i < rms.size(); ++i) CHECK(rms[i] < 0.6 * rms[i - 1]);
  }
  SECTION("2-D function, accuracy improving with cells") {
    const auto f = [](double x, double y) { return std::sin(x) * std::cos(y) + 0.3 * x; };
    std::vector<double> rms;
    for (int cells : {4, 8, 16}) {
      const CmacParams p = make_params({{0, kPi, cells}, {0, kPi, cells}}, 1, 8);
      Cmac net(p);
      std::mt19937_64 rng(13);
      const int samples = 400000;
      for (int s = 0; s < samples; ++s) {
        const auto x = random_point(p, rng);
        const double t = f(x[0], x[1]);
        train_step(net, x.data(), &t, rate_at(s, samples, 4.0));
      }
      double se = 0.0;
      const int grid = 61;
      for (int gx = 0; gx < grid; ++gx)
        for (int gy = 0; gy < grid; ++gy) {
          const std::array<double, 2> x{(gx + 0.5) * kPi / grid, (gy + 0.5) * kPi / grid};
          CmacActivation a;
          net.activate(x.data(), a);
          double y;
          net.evaluate(a, &y);
          se += std::pow(y - f(x[0], x[1]), 2);
        }
      rms.push_back(std::sqrt(se / (grid * grid)));
    }
    CAPTURE(rms);
    // Measured: 5.6e-2, 2.8e-2, 1.4e-2 — first order in w: with the same offset l/Q in every
    // input the layers' cells move along the diagonal only, so variation across it is resolved
    // at the cell width, not w/Q (docs/cmac.md).
    CHECK(rms[2] <= 4e-2);
    for (std::size_t i = 1; i < rms.size(); ++i) CHECK(rms[i] < 0.7 * rms[i - 1]);
  }
}

TEST_CASE("CMAC generalises locally: nearby outputs move, far ones do not", "[cmac]") {
  // 1-D, cell width 1, Q = 8: a point's cells span at most ±1 cell width around it.
  const CmacParams p = make_params({{0, 20, 20}}, 2, 8);
  Cmac net(p);
  std::mt19937_64 rng(7);
  randomise_weights(net, rng);
  std::vector<double> grid, before;
  for (double x = 0.0; x <= 20.0; x += 0.01) {
    grid.push_back(x);
    before.push_back(eval1(net, x, 1));
  }
  const double x0 = 7.3;
  CmacActivation a;
  net.activate(&x0, a);
  const std::array<double, 2> delta{0.0, 1.0};
  net.update(a, delta.data());
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const double after = eval1(net, grid[g], 1);
    CAPTURE(grid[g]);
    const double dist = std::abs(grid[g] - x0);
    if (dist >= 1.0)
      REQUIRE(after == before[g]);  // no shared cell: bit-identical
    else if (dist <= 0.5)
      REQUIRE(after - before[g] > 0.0);  // shares cells with x0, all moved up
    if (dist < 1e-9) CHECK_THAT(after - before[g], WithinRel(net.phi_squared_norm(a), 1e-12));
  }
}

TEST_CASE("CMAC hashing: a large lattice in a small table still learns", "[cmac]") {
  // f on a 2-D domain of 64 × 64 cells per layer, Q = 8: 8·65² = 33 800 lattice cells. Trained
  // along a closed curve (the way a control task visits its input space), which touches a few
  // thousand of them; hashed into 4096 rows, versus the dense table.
  const auto f = [](double x, double y) { return std::sin(2 * x) * std::cos(y); };
  const auto curve = [](double s) {
    return std::array<double, 2>{kPi / 2 + 1.2 * std::cos(s), kPi / 2 + 1.0 * std::sin(2 * s)};
  };
  const auto run = [&](bool hashed, fdcmac::CmacStatistics& stats) {
    const CmacParams p = make_params({{0, kPi, 64}, {0, kPi, 64}}, 1, 8, hashed, 4096);
    Cmac net(p);
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(0.0, 2 * kPi);
    const int samples = 400000;
    for (int s = 0; s < samples; ++s) {
      const auto x = curve(u(rng));
      const double t = f(x[0], x[1]);
      train_step(net, x.data(), &t, rate_at(s, samples, 4.0));
    }
    stats = net.statistics();
    double se = 0.0;
    const int n = 2000;
    for (int k = 0; k < n; ++k) {
      const auto x = curve(2 * kPi * (k + 0.5) / n);
      CmacActivation a;
      net.activate(x.data(), a);
      double y;
      net.evaluate(a, &y);
      se += std::pow(y - f(x[0], x[1]), 2);
    }
    return std::sqrt(se / n);
  };
  fdcmac::CmacStatistics dense_stats, hashed_stats;
  const double dense = run(false, dense_stats), hashed = run(true, hashed_stats);
  CAPTURE(dense, hashed, hashed_stats.touched_rows, hashed_stats.collisions);
  // Measured: dense RMS 3.16e-3; hashed 1.12e-2 (3.5× worse) with 1646 rows touched and 414
  // colliding cells.
  CHECK(dense_stats.collisions == 0);
  CHECK(hashed_stats.collisions > 0);
  CHECK(hashed <= 4e-2);
  CHECK(hashed > dense);
}

TEST_CASE("CMAC touched and collision counts agree with brute force", "[cmac]") {
  // 2 inputs × 6 cells, Q = 4: 4·7² = 196 lattice cells in 131 rows (fewer than 192 = 3/4·256
  // colliding cells, where the collision set would saturate).
  const CmacParams p = make_params({{0, 1, 6}, {-1, 1, 6}}, 2, 4, true, 131);
  Cmac net(p);
  std::mt19937_64 rng(19);
  std::map<std::uint64_t, std::uint64_t> owner;  // row → first cell to land on it
  std::set<std::uint64_t> cells;
  std::uint64_t collisions = 0;
  CmacActivation a;
  int shared = 0;
  for (int s = 0; s < 3000; ++s) {
    const auto x = random_point(p, rng, 0.05);
    net.activate(x.data(), a);
    const Reference ref = reference_basis(p, x.data());
    std::map<std::uint64_t, double> on_row;  // row → Σ φ of its layers
    for (int l = 0; l < p.layers; ++l) {
      const std::uint64_t key = ref.key[l];
      const std::uint64_t row = fdcmac::cmac_hashed_row(key, 131);
      REQUIRE(a.row[l] == row);
      on_row[row] += a.phi[l];
      if (cells.insert(key).second) {
        const auto it = owner.find(row);
        if (it == owner.end())
          owner.emplace(row, key);
        else
          ++collisions;
      }
    }
    const bool brute_shared = on_row.size() < static_cast<std::size_t>(p.layers);
    REQUIRE(a.shared_rows == brute_shared);
    if (s % 2 == 0) {  // the same input again: every layer served by the activation memo
      CmacActivation again;
      net.activate(x.data(), again);
      REQUIRE(again.row == a.row);
      REQUIRE(again.phi == a.phi);
      REQUIRE(again.shared_rows == brute_shared);
    }
    shared += brute_shared;
    double gain = 0.0;
    for (const auto& [row, phi] : on_row) gain += phi * phi;
    REQUIRE_THAT(net.phi_squared_norm(a), WithinAbs(gain, 1e-15));
    const auto st = net.statistics();
    REQUIRE(st.touched_rows == owner.size());
    REQUIRE(st.collisions == collisions);
  }
  CHECK(shared > 0);  // the case exercised shared rows (measured: 67 of 3000 activations)
  CHECK(collisions == cells.size() - owner.size());  // every distinct cell owns a row or collides
  CHECK(collisions > 50);                             // measured: 94 (102 of 131 rows touched)

  net.reset_statistics();
  CHECK(net.statistics().touched_rows == 0);
  CHECK(net.statistics().collisions == 0);
  const std::array<double, 2> x{0.5, 0.0};
  net.activate(x.data(), a);
  std::set<std::uint32_t> rows(a.row.begin(), a.row.begin() + a.count);
  CHECK(net.statistics().touched_rows == rows.size());
  CHECK(net.statistics().collisions == static_cast<std::uint64_t>(a.count) - rows.size());

  // Dense addressing never collides; a 1-row table saturates the collision set (capacity 16,
  // 12 colliding cells recorded) and says so.
  Cmac dense(make_params({{0, 1, 6}, {-1, 1, 6}}, 1, 4));
  Cmac tiny(make_params({{0, 1, 6}, {-1, 1, 6}}, 1, 4, true, 1));
  for (int s = 0; s < 2000; ++s) {
    const auto xs = random_point(p, rng);
    dense.activate(xs.data(), a);
    tiny.activate(xs.data(), a);
  }
  CHECK(dense.statistics().collisions == 0);
  // Layer 0's cells with an index r_i are reached only at x_i = hi_i exactly: 196 − 13.
  CHECK(dense.statistics().touched_rows == 183);
  CHECK(tiny.statistics().touched_rows == 1);
  CHECK(tiny.statistics().collisions == 12);
  CHECK(tiny.statistics().collisions_saturated);
  CHECK_FALSE(net.statistics().collisions_saturated);
}

TEST_CASE("CMAC activation along a smooth walk: rows, shared rows and counts as from scratch", "[cmac]") {
  // Small steps, so most activations keep every input's cell and layer band (the rows are then
  // taken from the previous activation without recomputing any key) and some cross one; a
  // 3-input, Q = 16 net in a 97-row table, so layers share rows often. Each activation is
  // checked against the definition (reference_basis, cmac_hashed_row), and the touched and
  // collision counts against brute force, as in the random-point test above.
  const CmacParams p = make_params({{0, 1, 5}, {-1, 1, 4}, {0, 2, 3}}, 2, 16, true, 97);
  Cmac net(p);
  std::map<std::uint64_t, std::uint64_t> owner;
  std::set<std::uint64_t> cells;
  std::uint64_t collisions = 0;
  CmacActivation a;
  int unchanged = 0, shared = 0;
  std::vector<std::uint64_t> previous_keys;
  for (int s = 0; s < 4000; ++s) {
    if (s == 2500) {  // forgets the owners and the memo: the counts start again
      net.reset_statistics();
      owner.clear();
      cells.clear();
      collisions = 0;
    }
    const double t = 1e-3 * s;
    const std::array<double, 3> x{0.5 + 0.45 * std::sin(3.0 * t), 0.9 * std::cos(2.0 * t), 1.0 + 0.8 * std::sin(t + 1.0)};
    net.activate(x.data(), a);
    const Reference ref = reference_basis(p, x.data());
    std::set<std::uint64_t> rows;
    for (int l = 0; l < p.layers; ++l) {
      const std::uint64_t key = ref.key[l];
      const std::uint64_t row = fdcmac::cmac_hashed_row(key, 97);
      REQUIRE(a.row[l] == row);
      rows.insert(row);
      if (cells.insert(key).second) {
        if (owner.find(row) == owner.end())
          owner.emplace(row, key);
        else
          ++collisions;
      }
    }
    REQUIRE(a.shared_rows == (rows.size() < 16u));
    shared += a.shared_rows;
    unchanged += ref.key == previous_keys;
    previous_keys = ref.key;
    const auto st = net.statistics();
    REQUIRE(st.touched_rows == owner.size());
    // 97 rows: the collision set (128 slots) saturates at 96, and the count is then a lower bound.
    if (st.collisions_saturated)
      REQUIRE(st.collisions <= collisions);
    else
      REQUIRE(st.collisions == collisions);
  }
  // The walk exercised unchanged activations and changed ones, and shared rows (an independent
  // recomputation of the keys and hashed rows of this walk gives 3565 unchanged, 2702 shared).
  CHECK(unchanged > 3000);
  CHECK(unchanged < 3990);
  CHECK(shared > 100);
}

TEST_CASE("CMAC clamps out-of-domain inputs and counts them", "[cmac]") {
  const CmacParams p = make_params({{0, 1, 4}, {-2, 2, 3}, {5, 6, 2}}, 1, 8);
  Cmac net(p);
  std::mt19937_64 rng(23);
  randomise_weights(net, rng);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::array<double, 3> x, clamped;
    int count;
  };
  const std::vector<Case> cases{
      {{0.5, 0.0, 5.5}, {0.5, 0.0, 5.5}, 0}, {{-0.1, 0.0, 5.5}, {0.0, 0.0, 5.5}, 1},
      {{1.5, 3.0, 5.5}, {1.0, 2.0, 5.5}, 2}, {{-inf, inf, 4.0}, {0.0, 2.0, 5.0}, 3},
      {{nan, 0.0, 6.0}, {0.0, 0.0, 6.0}, 1}, {{1.0, -2.0, 5.0}, {1.0, -2.0, 5.0}, 0},
  };
  CmacActivation a, b;
  std::uint64_t total = 0;
  for (const Case& c : cases) {
    CAPTURE(c.x[0], c.x[1], c.x[2]);
    net.activate(c.x.data(), a);
    net.activate(c.clamped.data(), b);
    CHECK(a.clamped == c.count);
    total += static_cast<std::uint64_t>(c.count);
    double ya, yb;
    net.evaluate(a, &ya);
    net.evaluate(b, &yb);
    CHECK(ya == yb);  // clamped input = the boundary value, bit for bit
  }
  CHECK(net.statistics().clamped_inputs == total);  // the clamped calls themselves count 0
}

TEST_CASE("CMAC is deterministic: same sequence, bit-identical weights", "[cmac]") {
  const CmacParams p = make_params(thesis_inputs(6), 3, 16, true, 1u << 12);
  Cmac one(p), two(p);
  const auto drive = [&](Cmac& net) {
    std::mt19937_64 rng(29);
    CmacActivation a;
    std::array<double, 3> y{}, d{};
    net.set_constant_output(0, 1.0);
    for (int s = 0; s < 3000; ++s) {
      const auto x = random_point(p, rng, 0.05);
      net.activate(x.data(), a);
      net.evaluate(a, y.data());
      for (int j = 0; j < 3; ++j) d[j] = 0.3 * (std::sin(x[0] + j) - y[j]);
      net.decay_column(s % 3, 1e-3);
      net.update(a, d.data());
      if (s % 7 == 0) net.decay_active(a, 2, 0.01);
    }
  };
  drive(one);
  drive(two);
  for (std::size_t r = 0; r < one.rows(); ++r)
    for (int j = 0; j < 3; ++j) {
      const double u = one.weight(r, j), v = two.weight(r, j);
      REQUIRE(std::memcmp(&u, &v, sizeof u) == 0);
    }
  CHECK(one.statistics().touched_rows == two.statistics().touched_rows);
  CHECK(one.statistics().collisions == two.statistics().collisions);
}

TEST_CASE("CMAC decay_column and decay_active match brute force", "[cmac]") {
  // Dense, 2 inputs × 3 cells, Q = 4, 2 outputs: 4·4² = 64 rows, all mirrored in `ref`.
  const CmacParams p = make_params({{0, 1, 3}, {0, 1, 3}}, 2, 4);
  Cmac net(p);
  REQUIRE(net.rows() == 64);
  // ref: brute-force weights; env: the same recursion on |terms|, the scale of the rounding.
  std::vector<std::array<double, 2>> ref(64, {0.0, 0.0}), env(64, {0.0, 0.0});
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  CmacActivation a;
  double worst = 0.0;
  const auto decay_all = [&](int j, double c) {
    for (std::size_t r = 0; r < 64; ++r) {
      ref[r][j] *= 1.0 - c;
      env[r][j] *= 1.0 - c;
    }
  };
  for (int s = 0; s < 5000; ++s) {
    const auto x = random_point(p, rng);
    net.activate(x.data(), a);
    const int j = static_cast<int>(rng() % 2);
    const double pick = unit(rng);
    if (pick < 0.3) {
      // Gentle leakage, or (one time in two) a decay by 0.9: the lazy scale passes 2^-256
      // after ~77 of those, forcing renormalisation several times per column.
      const double c = unit(rng) < 0.5 ? 0.9 : 0.05 * unit(rng);
      net.decay_column(j, c);
      decay_all(j, c);
    } else if (pick < 0.4) {
      const double c = 0.2 * unit(rng);
      net.decay_active(a, j, c);
      std::set<std::uint32_t> rows(a.row.begin(), a.row.begin() + a.count);
      for (std::uint32_t r : rows) {
        ref[r][j] *= 1.0 - c;
        env[r][j] *= 1.0 - c;
      }
    } else if (s == 2500) {
      net.set_constant_output(j, 0.375);
      for (std::size_t r = 0; r < 64; ++r) {
        ref[r][j] = 0.375;
        env[r][j] = 0.375;
      }
    } else {
      // The explicit-Euler step of SPEC §3/§6: ŵ ← (1 − c)ŵ + φ·d, d from the OLD output.
      std::array<double, 2> y{}, d{u(rng), u(rng)};
      net.evaluate(a, y.data());
      const double c = 1e-3;
      for (int k = 0; k < 2; ++k) d[k] -= 0.5 * y[k];
      net.decay_column(0, c);
      net.decay_column(1, c);
      net.update(a, d.data());
      decay_all(0, c);
      decay_all(1, c);
      for (int l = 0; l < a.count; ++l)
        for (int k = 0; k < 2; ++k) {
          const double t = a.phi[l] * d[k];
          ref[a.row[l]][k] += t;
          env[a.row[l]][k] += std::abs(t);
        }
    }
    for (std::size_t r = 0; r < 64; ++r)
      for (int k = 0; k < 2; ++k) {
        const double want = ref[r][k];
        const double scale = env[r][k];
        const double got = net.weight(r, k);
        // CAPTURE only where it is read: stringifying six values for all 640 000 (s, r, k) was
        // most of this test's time, under the sanitizers over 20 s.
        if (scale == 0.0) {
          CAPTURE(s, r, k, want, got, scale);
          REQUIRE(got == 0.0);
        } else {
          worst = std::max(worst, std::abs(got - want) / scale);
        }
      }
  }
  const std::string worst_text = fmt::format("{:.3e}", worst);
  CAPTURE(net.statistics().renormalisations, worst_text);
  CHECK(net.statistics().renormalisations >= 6);  // measured: 8
  // |lazy − brute force| relative to the decayed sum of |terms| that built the weight;
  // measured worst: 3.0e-15.
  CHECK(worst <= 3e-14);

  // decay_active on rows shared by two layers decays them once: a 1-row hashed table makes
  // every layer share it.
  Cmac one_row(make_params({{0, 1, 3}}, 1, 4, true, 1));
  one_row.set_weight(0, 0, 2.0);
  const double x = 0.4;
  one_row.activate(&x, a);
  REQUIRE(a.shared_rows);
  one_row.decay_active(a, 0, 0.25);
  CHECK(one_row.weight(0, 0) == 1.5);
}

TEST_CASE("CMAC set_constant_output gives that output everywhere", "[cmac]") {
  const CmacParams p = make_params(thesis_inputs(7), 3, 16, true, 1u << 12);
  Cmac net(p);
  std::mt19937_64 rng(37);
  randomise_weights(net, rng);
  net.decay_column(2, 0.5);  // the scale must be reset too
  net.set_constant_output(0, 1.0);
  net.set_constant_output(2, -0.25);
  CmacActivation a;
  std::array<double, 3> y{};
  double worst = 0.0;
  for (int s = 0; s < 2000; ++s) {
    const auto x = random_point(p, rng, 0.1);
    net.activate(x.data(), a);
    net.evaluate(a, y.data());
    worst = std::max({worst, std::abs(y[0] - 1.0), std::abs(y[2] + 0.25) * 4.0});
  }
  const std::string worst_text = fmt::format("{:.3e}", worst);
  CAPTURE(worst_text);
  // Σφ = 1 to a few ulps, so y = value·Σφ; measured relative |y − value|: 4.4e-16.
  CHECK(worst <= 5e-15);
}

TEST_CASE("CMAC phi_squared_norm predicts the output after an update", "[cmac]") {
  for (std::size_t table : {std::size_t{1} << 14, std::size_t{5}}) {  // few rows: shared rows
    CAPTURE(table);
    const CmacParams p = make_params(thesis_inputs(6), 2, 16, true, table);
    Cmac net(p);
    std::mt19937_64 rng(41);
    randomise_weights(net, rng);
    CmacActivation a;
    std::array<double, 2> y0{}, y1{};
    const std::array<double, 2> delta{0.7, -1.3};
    double worst = 0.0;
    for (int s = 0; s < 500; ++s) {
      const auto x = random_point(p, rng);
      net.activate(x.data(), a);
      net.evaluate(a, y0.data());
      const double gain = net.phi_squared_norm(a);
      CHECK(gain >= 1.0 / p.layers - 1e-15);  // Σφ² ≥ (Σφ)²/Q
      CHECK(gain <= 1.0 + 1e-15);
      net.update(a, delta.data());
      net.evaluate(a, y1.data());
      for (int j = 0; j < 2; ++j)
        worst = std::max(worst, std::abs(y1[j] - y0[j] - gain * delta[j]));
    }
    const std::string worst_text = fmt::format("{:.3e}", worst);
    CAPTURE(worst_text);
    // Measured: 3.3e-16 (2^14 rows); 4.5e-14 with 5 rows, where every update lands on the
    // same rows and the outputs grow to O(100).
    CHECK(worst <= 5e-13);
  }
}

TEST_CASE("CMAC validates its parameters and arguments", "[cmac]") {
  const auto throws_naming = [](const CmacParams& p, const std::string& field) {
    CAPTURE(field);
    std::string what;
    try {
      Cmac net(p);
    } catch (const std::invalid_argument& e) {
      what = e.what();
    }
    CAPTURE(what);
    CHECK_THAT(what, Contains(field));
  };
  const CmacParams ok = make_params({{0, 1, 4}, {0, 1, 4}}, 2, 8);
  REQUIRE_NOTHROW(Cmac(ok));
  CmacParams p = ok;
  p.inputs.clear();
  throws_naming(p, "CmacParams.inputs");
  p.inputs = std::vector<CmacInputDomain>(17, {0, 1, 2});
  throws_naming(p, "CmacParams.inputs");
  p = ok;
  p.inputs[1].cells = 0;
  throws_naming(p, "CmacParams.inputs[1].cells");
  p = ok;
  p.inputs[0].lo = 2.0;
  throws_naming(p, "CmacParams.inputs[0]");
  p = ok;
  p.inputs[1].hi = std::numeric_limits<double>::quiet_NaN();
  throws_naming(p, "CmacParams.inputs[1]");
  p = ok;
  p.outputs = 0;
  throws_naming(p, "CmacParams.outputs");
  p.outputs = fdcmac::kCmacMaxOutputs + 1;
  throws_naming(p, "CmacParams.outputs");
  p = ok;
  p.layers = 0;
  throws_naming(p, "CmacParams.layers");
  p.layers = 65;
  throws_naming(p, "CmacParams.layers");
  p = ok;
  p.hashed = true;
  p.table_size = 0;
  throws_naming(p, "CmacParams.table_size");
  p = make_params(thesis_inputs(8), 3, 16);  // dense: 16·9¹⁰ rows
  throws_naming(p, "CmacParams.hashed");
  p = make_params(std::vector<CmacInputDomain>(16, {0, 1, 1 << 20}), 1, 16, true);
  throws_naming(p, "cells");  // the lattice key would not fit 62 bits

  Cmac net(ok);
  CHECK_THROWS_AS(net.decay_column(0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(net.decay_column(0, -0.1), std::invalid_argument);
  CHECK_THROWS_AS(net.decay_active(CmacActivation{}, 0, std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(net.decay_column(2, 0.1), std::invalid_argument);
  CHECK_THROWS_AS(net.set_constant_output(-1, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(net.weight(net.rows(), 0), std::invalid_argument);
  CHECK_NOTHROW(net.decay_column(1, 0.0));
}
