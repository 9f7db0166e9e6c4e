// Robust weight-update modifications of forward_cmac (lib/fdcmac/cmac/robust_update.hpp): each
// against hand computations or an independent brute-force replay of the update on plain tables.
#include "fdcmac/cmac/robust_update.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "controller_columns.hpp"

#include "arm_table_4_2.hpp"
#include "forward_cmac_fixture.hpp"

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/control/forward_cmac_config.hpp"

using namespace fdcmac;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

using test::kArm;

using test::input_at;
using test::small_network;
using test::small_params;

// ‖z‖ from the input itself, not from the controller.
double z_norm(const ControlInput& in) {
  const Vec2 e1 = in.q - in.ref.q, e2 = in.dq - in.ref.dq;
  return std::sqrt(e1.squaredNorm() + e2.squaredNorm());
}

std::vector<double> snapshot(const Cmac& net) {
  std::vector<double> w;
  for (std::size_t r = 0; r < net.rows(); ++r) {
    for (int j = 0; j < net.outputs(); ++j) w.push_back(net.weight(r, j));
  }
  return w;
}

// The whole forward_cmac weight update with all three modifications, replayed on plain tables
// from the SPEC §6 equations (robust_update.hpp header), one network at a time.
struct BruteNetwork {
  std::vector<std::vector<double>> w;  // [row][output]
  RobustUpdateParams robust;
  BruteNetwork(std::size_t rows, const std::vector<double>& init, const RobustUpdateParams& r) : w(rows, init), robust(r) {}
  double output(const CmacActivation& a, int j) const {
    double y = 0.0;
    for (int l = 0; l < a.count; ++l) y += a.phi[static_cast<std::size_t>(l)] * w[a.row[static_cast<std::size_t>(l)]][static_cast<std::size_t>(j)];
    return y;
  }
  // Column j: ŵ ← (1 − sβ(ν + ν_e‖z‖)) ŵ + φ sβ(ε + γ(g − y)) − sβ ν_s (ŵ − w̄) on the active rows.
  void step(const CmacActivation& a, int j, double tcb, double nu, double gamma, double eps, double g, double y,
            double zn, bool active_only) {
    const auto jj = static_cast<std::size_t>(j);
    const bool quiet = zn < robust.deadzone;
    const double leak = nu + (quiet ? 0.0 : robust.e_modification * zn);
    const int Q = a.count;
    std::vector<double> old(static_cast<std::size_t>(Q));
    for (int l = 0; l < Q; ++l) old[static_cast<std::size_t>(l)] = w[a.row[static_cast<std::size_t>(l)]][jj];
    if (active_only) {
      for (int l = 0; l < Q; ++l) w[a.row[static_cast<std::size_t>(l)]][jj] *= 1.0 - tcb * leak;  // dense: distinct rows
    } else {
      for (auto& row : w) row[jj] *= 1.0 - tcb * leak;
    }
    const double delta = tcb * ((quiet ? 0.0 : eps) + gamma * (g - y));
    for (int l = 0; l < Q; ++l) {
      const auto ll = static_cast<std::size_t>(l);
      const double mean = 0.5 * (old[static_cast<std::size_t>((l + Q - 1) % Q)] + old[static_cast<std::size_t>((l + 1) % Q)]);
      w[a.row[ll]][jj] += a.phi[ll] * delta - tcb * robust.smoothing * (old[ll] - mean);
    }
  }
};

struct ReplayResult {
  double worst = 0.0;     // largest |controller weight − brute-force weight|
  int rejected = 0;
  int quiet_m = 0, quiet_f = 0;
  double worst_y = 0.0;   // largest |controller output − brute-force output| before each step
  double min_eig_after = 1e300;  // least eigenvalue of the brute-force Ĉ_M right after accepted steps
};

ReplayResult replay(const ForwardCmacParams& p, int steps, double q_noise, double dq_noise) {
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmac c(Arm(kArm), p);
  CmacParams mp = p.cmac_m.cmac, fp = p.cmac_f.cmac;
  mp.outputs = 3;
  fp.outputs = 2;
  Cmac am(mp), af(fp);  // the same deterministic activations as the controller's networks
  BruteNetwork bm(am.rows(), {1.0, 0.0, 1.0}, p.cmac_m.robust), bf(af.rows(), {0.0, 0.0}, p.cmac_f.robust);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double tc = p.control_period;
  ReplayResult r;
  for (int k = 0; k < steps; ++k) {
    // Errors of varying size, so the run crosses the deadzone both ways.
    const double size = 0.5 * (1.0 + std::sin(0.01 * k));
    const ControlInput in = input_at(task, 0.004 * k, Vec2(u(rng), u(rng)) * dq_noise * size, Vec2(u(rng), u(rng)) * q_noise * size);
    c.compute(in);
    REQUIRE_FALSE(c.fault());
    const auto& t = c.last_step();
    CmacActivation a_m, a_f;
    const double x[2] = {in.q(0), in.q(1)};
    am.activate(x, a_m);
    af.activate(x, a_f);
    const double zn = z_norm(in);
    r.quiet_m += zn < p.cmac_m.robust.deadzone ? 1 : 0;
    r.quiet_f += zn < p.cmac_f.robust.deadzone ? 1 : 0;
    for (int i = 0; i < 5; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      const bool m = i < 3;
      const double y = m ? bm.output(a_m, i) : bf.output(a_f, i - 3);
      r.worst_y = std::max(r.worst_y, std::abs(y - t.y[ii]));
      const double tcb = tc * p.gains.beta[ii];
      if (m && t.rejected) continue;
      if (m) bm.step(a_m, i, tcb, p.gains.nu[ii], p.gains.gamma[ii], t.epsilon[ii], t.g[ii], y, zn, p.leakage_active_only);
      else bf.step(a_f, i - 3, tcb, p.gains.nu[ii], p.gains.gamma[ii], t.epsilon[ii], t.g[ii], y, zn, p.leakage_active_only);
    }
    if (!t.rejected) {
      const double m11 = bm.output(a_m, 0), m12 = bm.output(a_m, 1), m22 = bm.output(a_m, 2);
      r.min_eig_after = std::min(r.min_eig_after, 0.5 * (m11 + m22) - std::sqrt(0.25 * (m11 - m22) * (m11 - m22) + m12 * m12));
    }
    r.rejected += t.rejected ? 1 : 0;
  }
  for (std::size_t row = 0; row < am.rows(); ++row) {
    for (int j = 0; j < 3; ++j) r.worst = std::max(r.worst, std::abs(c.cmac_m().weight(row, j) - bm.w[row][static_cast<std::size_t>(j)]));
    for (int j = 0; j < 2; ++j) r.worst = std::max(r.worst, std::abs(c.cmac_f().weight(row, j) - bf.w[row][static_cast<std::size_t>(j)]));
  }
  return r;
}

}  // namespace

TEST_CASE("robust update: e-modification over many steps equals the product of its decay factors on every row", "[robust]") {
  // γ = 0 and ν = 0, so a row the path never activates only ever decays: after K steps its
  // weight is w0·Π_k(1 − Tcβν_e‖z_k‖), ‖z_k‖ from the inputs. Whole-table leakage: every such
  // row of C_M's diagonal columns (w0 = 1) must match; active-only: they must stay exactly 1.
  for (const bool active_only : {false, true}) {
    const SquareTask task(SquareTaskParams{}, kArm);
    ForwardCmacParams p = small_params(1);
    std::fill(p.gains.nu.begin(), p.gains.nu.end(), 0.0);
    p.leakage_active_only = active_only;
    p.pd_floor = 1e-6;
    p.cmac_m.robust.e_modification = 2.0;
    p.cmac_f.robust.e_modification = 0.7;
    ForwardCmac c(Arm(kArm), p);
    CmacParams mp = p.cmac_m.cmac;
    mp.outputs = 3;
    Cmac am(mp);
    std::vector<bool> visited(am.rows(), false);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double product = 1.0;  // Π(1 − Tc·β1·ν_e‖z‖) over the accepted C_M steps
    int rejected = 0;
    for (int k = 0; k < 400; ++k) {
      const ControlInput in = input_at(task, 0.002 * k, Vec2(u(rng), u(rng)) * 0.05, Vec2(u(rng), u(rng)) * 0.05);
      c.compute(in);
      REQUIRE_FALSE(c.fault());
      const auto& t = c.last_step();
      CHECK_THAT(t.emod_nu[0], WithinRel(2.0 * z_norm(in), 1e-12));
      CmacActivation a;
      const double x[2] = {in.q(0), in.q(1)};
      am.activate(x, a);
      for (int l = 0; l < a.count; ++l) visited[a.row[static_cast<std::size_t>(l)]] = true;
      if (t.rejected) {
        ++rejected;
        continue;
      }
      product *= 1.0 - p.control_period * p.gains.beta[0] * 2.0 * z_norm(in);
    }
    REQUIRE(product < 0.99);  // the decay is large enough to see
    int unvisited = 0;
    double worst = 0.0;
    for (std::size_t r = 0; r < am.rows(); ++r) {
      if (visited[r]) continue;
      ++unvisited;
      for (int j : {0, 2}) worst = std::max(worst, std::abs(c.cmac_m().weight(r, j) - (active_only ? 1.0 : product)));
      CHECK(c.cmac_m().weight(r, 1) == 0.0);
    }
    CAPTURE(active_only, product, unvisited, rejected, worst);
    REQUIRE(unvisited > 50);
    CHECK(worst < 1e-13);  // rounding of 400 products
  }
}

TEST_CASE("robust update: all three modifications together equal a brute-force replay of every weight", "[robust]") {
  // e-modification, deadzone and smoothing on both networks (different sizes), over a path that
  // crosses the deadzone, against the update written out on plain tables; whole and active
  // leakage. Also checks that the projection prediction includes the smoothing: accepted C_M
  // steps leave Ĉ_M ≽ pd_floor at the input (without the smoothing term in the prediction this
  // fails: measured 0.59998 for pd_floor 0.6; about 1000–1700 of the 3000 steps are rejected).
  for (const bool active_only : {false, true}) {
    ForwardCmacParams p = small_params(1);  // ν = 0.5 everywhere, γ = 0 …
    p.gains.gamma = {30.0, 30.0, 30.0, 10.0, 10.0};  // … plus a learning term, which the deadzone keeps
    p.leakage_active_only = active_only;
    p.pd_floor = 0.6;  // above the least eigenvalue the path reaches: the projection acts often
    p.cmac_m.robust = RobustUpdateParams{1.5, 0.02, 900.0};  // Tc·β·ν_s = 0.45: the smoothing moves Ĉ_M a lot
    p.cmac_f.robust = RobustUpdateParams{0.4, 0.05, 200.0};
    const ReplayResult r = replay(p, 3000, 0.05, 0.05);
    CAPTURE(active_only, r.worst, r.worst_y, r.rejected, r.quiet_m, r.quiet_f, r.min_eig_after);
    CHECK(r.quiet_m > 100);  // both sides of each deadzone were visited
    CHECK(r.quiet_m < 2900);
    CHECK(r.quiet_f > r.quiet_m);
    CHECK(r.quiet_f < 2900);
    CHECK(r.worst_y < 1e-12);
    CHECK(r.worst < 1e-12);
    CHECK(r.min_eig_after >= p.pd_floor - 1e-12);
  }
}

TEST_CASE("robust update: in the deadzone the state-error term and e-modification are off, the learning term and leakage stay", "[robust]") {
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmacParams p = small_params(2);  // γ = 1000 on all five columns, β = 0.05
  p.gains.nu = {0.2, 0.2, 0.2, 0.2, 0.2};
  const ControlInput in = input_at(task, 2.0, Vec2(0.003, -0.002), Vec2(0.001, 0.002));
  const double zn = z_norm(in);
  // One step from fresh networks (Ĉ_M = I, Ĉ_F = 0), once inside and once outside the deadzone.
  ForwardCmacParams inside = p, outside = p;
  for (CmacNetworkParams* n : {&inside.cmac_m, &inside.cmac_f}) n->robust = RobustUpdateParams{5.0, 1.01 * zn, 0.0};
  for (CmacNetworkParams* n : {&outside.cmac_m, &outside.cmac_f}) n->robust = RobustUpdateParams{5.0, 0.99 * zn, 0.0};
  ForwardCmac ci(Arm(kArm), inside), co(Arm(kArm), outside);
  ci.compute(in);
  co.compute(in);
  const auto& ti = ci.last_step();
  const auto& to = co.last_step();
  REQUIRE(ti.in_deadzone[0]);
  REQUIRE(ti.in_deadzone[1]);
  REQUIRE_FALSE(to.in_deadzone[1]);
  CHECK(ti.emod_nu[1] == 0.0);
  CHECK_THAT(to.emod_nu[1], WithinRel(5.0 * zn, 1e-12));
  REQUIRE_FALSE(ti.rejected);
  REQUIRE_FALSE(to.rejected);
  CmacParams fp = p.cmac_f.cmac;
  fp.outputs = 2;
  Cmac af(fp);
  CmacActivation a;
  const double x[2] = {in.q(0), in.q(1)};
  af.activate(x, a);
  const double tcb = p.control_period * p.gains.beta[3];
  double worst_in = 0.0, worst_out = 0.0;
  for (int j = 0; j < 2; ++j) {
    const auto i = static_cast<std::size_t>(3 + j);
    for (int l = 0; l < a.count; ++l) {
      const auto row = a.row[static_cast<std::size_t>(l)];
      const double phi = a.phi[static_cast<std::size_t>(l)];
      // Inside: w = 0·(1 − Tcβν) + φ Tcβ γ (g − 0): no ε, and the leakage of a zero weight is 0.
      worst_in = std::max(worst_in, std::abs(ci.cmac_f().weight(row, j) - phi * tcb * p.gains.gamma[i] * ti.g[i]));
      // Outside: the ε term is back.
      worst_out = std::max(worst_out, std::abs(co.cmac_f().weight(row, j) - phi * tcb * (to.epsilon[i] + p.gains.gamma[i] * to.g[i])));
    }
  }
  CAPTURE(worst_in, worst_out, ti.epsilon[3]);
  CHECK(ti.epsilon[3] != 0.0);  // ε itself is still computed (and non-zero); it is not applied
  CHECK(worst_in < 1e-15);
  CHECK(worst_out < 1e-15);
  // C_M rows the step did not touch: inside the deadzone they decayed by the plain leakage only,
  // outside by the leakage plus the e-modification.
  CmacParams mp = p.cmac_m.cmac;
  mp.outputs = 3;
  Cmac am(mp);
  CmacActivation b;
  am.activate(x, b);
  std::size_t idle = 0;
  while (std::find(b.row.begin(), b.row.begin() + b.count, static_cast<std::uint32_t>(idle)) != b.row.begin() + b.count) ++idle;
  const double tcb_m = p.control_period * p.gains.beta[0];
  CHECK(ci.cmac_m().weight(idle, 0) == 1.0 - tcb_m * 0.2);
  CHECK_THAT(co.cmac_m().weight(idle, 0), WithinRel(1.0 - tcb_m * (0.2 + 5.0 * zn), 1e-14));
  // The lap column counts the step in the deadzone.
  const auto names = test::lap_column_names(ci);
  REQUIRE(names.size() == 10);  // and the two Fig 5.3 means, last
  CHECK(names[4] == "cmac_m_deadzone_steps");
  CHECK(names[5] == "cmac_m_emod_nu_mean");
  CHECK(names[6] == "cmac_f_deadzone_steps");
  std::vector<double> lap = test::take_lap_row(ci).values;
  CHECK(lap[4] == 1.0);
  CHECK(lap[5] == 0.0);
  CHECK(lap[6] == 1.0);
  lap = test::take_lap_row(co).values;
  CHECK(lap[4] == 0.0);
  CHECK_THAT(lap[5], WithinRel(5.0 * zn, 1e-12));
}

TEST_CASE("robust update: smoothing increments by hand for Q = 4, independent of layer order", "[robust]") {
  CmacParams cp;
  cp.inputs = {{0.0, 1.0, 3}};
  cp.layers = 4;
  cp.outputs = 2;
  cp.hashed = false;
  Cmac net(cp);
  CmacActivation a;
  const double x = 0.37;
  net.activate(&x, a);
  REQUIRE(a.count == 4);
  REQUIRE_FALSE(a.shared_rows);
  const double w[4] = {1.0, 2.0, 4.0, 8.0};
  for (int l = 0; l < 4; ++l) {
    net.set_weight(a.row[static_cast<std::size_t>(l)], 1, w[l]);
    net.set_weight(a.row[static_cast<std::size_t>(l)], 0, -w[l]);
  }
  net.decay_column(1, 0.5);  // the lazy scale: targets are of the true (decayed) weights
  double inc[kCmacMaxLayers], dev[kCmacMaxLayers];
  smoothing_increments(net, a, 1, 0.1, inc, dev);
  // True weights 0.5, 1, 2, 4; w̄_l = ½(w_{l−1} + w_{l+1}) cyclic: (4 + 1)/2, (0.5 + 2)/2, (1 + 4)/2, (2 + 0.5)/2.
  const double expected_dev[4] = {0.5 - 2.5, 1.0 - 1.25, 2.0 - 2.5, 4.0 - 1.25};
  for (int l = 0; l < 4; ++l) {
    CHECK(dev[l] == expected_dev[l]);
    CHECK_THAT(inc[l], WithinRel(-0.1 * expected_dev[l], 1e-15));
  }
  // Applied all at once (Jacobi): a layer-by-layer in-place application (either order) would
  // see already-smoothed neighbours and give something else.
  net.add_per_layer(a, 1, inc);
  double after[kCmacMaxLayers];
  net.active_weights(a, 1, after);
  const double jacobi[4] = {0.5 + 0.2, 1.0 + 0.025, 2.0 + 0.05, 4.0 - 0.275};
  for (int l = 0; l < 4; ++l) CHECK_THAT(after[l], WithinAbs(jacobi[l], 1e-15));
  double gs[4] = {0.5, 1.0, 2.0, 4.0};
  for (int l = 0; l < 4; ++l) gs[l] -= 0.1 * (gs[l] - 0.5 * (gs[(l + 3) % 4] + gs[(l + 1) % 4]));
  CHECK(std::abs(gs[1] - jacobi[1]) > 1e-3);
  // Relabelling the layers (rotation, reflection) relabels the increments the same way: the
  // result does not depend on which layer is called 0.
  net.set_weight(a.row[0], 0, 4.0);
  net.set_weight(a.row[1], 0, 2.0);
  net.set_weight(a.row[2], 0, 1.0);
  net.set_weight(a.row[3], 0, 0.5);  // column 0 := column 1 reversed
  double inc_rev[kCmacMaxLayers], dev_rev[kCmacMaxLayers];
  smoothing_increments(net, a, 0, 0.1, inc_rev, dev_rev);
  for (int l = 0; l < 4; ++l) CHECK(inc_rev[l] == inc[3 - l]);
  // Σ_l (ŵ_l − w̄_l) = 0: smoothing moves weight between layers, it does not leak.
  CHECK_THAT(dev[0] + dev[1] + dev[2] + dev[3], WithinAbs(0.0, 1e-15));
}

TEST_CASE("robust update: smoothing with Q = 3 and Q = 1 by hand, and the output change with shared rows", "[robust]") {
  CmacParams cp;
  cp.inputs = {{0.0, 1.0, 2}};
  cp.layers = 3;
  cp.hashed = false;
  Cmac net(cp);
  CmacActivation a;
  const double x = 0.61;
  net.activate(&x, a);
  const double w[3] = {3.0, -1.0, 0.5};
  for (int l = 0; l < 3; ++l) net.set_weight(a.row[static_cast<std::size_t>(l)], 0, w[l]);
  double inc[kCmacMaxLayers], dev[kCmacMaxLayers];
  smoothing_increments(net, a, 0, 0.25, inc, dev);
  // Q = 3: the two neighbours of a layer are the other two layers.
  CHECK(dev[0] == 3.0 - 0.5 * (-1.0 + 0.5));
  CHECK(dev[1] == -1.0 - 0.5 * (3.0 + 0.5));
  CHECK(dev[2] == 0.5 - 0.5 * (3.0 - 1.0));
  CHECK(inc[1] == -0.25 * dev[1]);
  cp.layers = 1;
  Cmac one(cp);
  one.activate(&x, a);
  one.set_weight(a.row[0], 0, 7.0);
  smoothing_increments(one, a, 0, 0.25, inc, dev);
  CHECK(inc[0] == 0.0);  // a single layer is its own neighbour

  // Shared rows: a 2-row hashed table for 4 layers. The output change after add_per_layer must
  // equal per_layer_output_change.
  CmacParams hp;
  hp.inputs = {{0.0, 1.0, 5}};
  hp.layers = 4;
  hp.table_size = 2;
  Cmac hashed(hp);
  CmacActivation h;
  const double xh = 0.43;
  hashed.activate(&xh, h);
  REQUIRE(h.shared_rows);
  hashed.set_weight(0, 0, 0.3);
  hashed.set_weight(1, 0, -0.8);
  const double bump[4] = {0.1, -0.2, 0.4, 0.05};
  double y0 = 0.0, y1 = 0.0;
  hashed.evaluate(h, &y0);
  hashed.add_per_layer(h, 0, bump);
  hashed.evaluate(h, &y1);
  CHECK_THAT(y1 - y0, WithinAbs(per_layer_output_change(h, bump), 1e-15));
}

TEST_CASE("robust update: smoothing alone draws the active weights of adjacent layers together", "[robust]") {
  // Phase 1: state-error learning (method 1, ν = 0, γ = 0) along the path leaves the active
  // weights at a point spread out. Phase 2: at one input with z = 0 (so η = φε = 0), only the
  // smoothing acts: each step equals the hand-computed Jacobi step, the sum over layers is kept,
  // and Σ_l (ŵ_l − ŵ_{l+1})² falls every step.
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmacParams p = small_params(1);
  std::fill(p.gains.nu.begin(), p.gains.nu.end(), 0.0);
  p.cmac_f.robust.smoothing = 30.0;  // Tc·β·ν_s = 0.03
  ForwardCmac c(Arm(kArm), p);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 1500; ++k) c.compute(input_at(task, 0.004 * k, Vec2(u(rng), u(rng)) * 0.2, Vec2(u(rng), u(rng)) * 0.1));
  const ControlInput still = input_at(task, 3.3);
  CmacParams fp = p.cmac_f.cmac;
  fp.outputs = 2;
  Cmac af(fp);
  CmacActivation a;
  const double x[2] = {still.q(0), still.q(1)};
  af.activate(x, a);
  const int Q = a.count;
  auto active = [&](int j) {
    std::vector<double> w;
    for (int l = 0; l < Q; ++l) w.push_back(c.cmac_f().weight(a.row[static_cast<std::size_t>(l)], j));
    return w;
  };
  auto roughness = [&](const std::vector<double>& w) {
    double s = 0.0;
    for (int l = 0; l < Q; ++l) s += std::pow(w[static_cast<std::size_t>(l)] - w[static_cast<std::size_t>((l + 1) % Q)], 2);
    return s;
  };
  const double s = p.control_period * p.gains.beta[3] * 30.0;
  for (int j = 0; j < 2; ++j) {
    std::vector<double> w = active(j);
    const double rough0 = roughness(w);
    REQUIRE(rough0 > 1e-8);
    double sum0 = 0.0;
    for (double v : w) sum0 += v;
    for (int k = 0; k < 50; ++k) {
      c.compute(still);
      REQUIRE(c.last_step().z_norm == 0.0);
      const std::vector<double> next = active(j);
      for (int l = 0; l < Q; ++l) {
        const auto ll = static_cast<std::size_t>(l);
        const double mean = 0.5 * (w[static_cast<std::size_t>((l + Q - 1) % Q)] + w[static_cast<std::size_t>((l + 1) % Q)]);
        // Column j is stepped once per compute; column 1 − j moves too but is checked separately.
        REQUIRE_THAT(next[ll], WithinAbs(w[ll] - s * (w[ll] - mean), 1e-15));
      }
      CHECK(roughness(next) < roughness(w));
      w = next;
    }
    double sum = 0.0;
    for (double v : w) sum += v;
    CHECK_THAT(sum, WithinAbs(sum0, 1e-13));
    CAPTURE(j, rough0, roughness(w));
    CHECK(roughness(w) < 0.5 * rough0);  // 50 steps of s = 0.03: the smoothest mode 1 − s·(1 − cos(2π/Q))
  }
}

TEST_CASE("robust update: all modifications at zero give the thesis update bit for bit", "[robust]") {
  // The thesis step written out with the same Cmac calls in the SPEC §3/§6 order — decay the
  // column, then add φ·Tcβ(ε + γ(g − y)) — next to the controller with RobustUpdateParams{}; and
  // a deadzone below every ‖z‖ of the run, which must change nothing either.
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmacParams p = small_params(3);
  p.gains.nu = {0.1, 0.1, 0.1, 0.01, 0.01};
  ForwardCmacParams tiny = p;
  tiny.cmac_m.robust.deadzone = tiny.cmac_f.robust.deadzone = 1e-300;
  ForwardCmac c(Arm(kArm), p), d(Arm(kArm), tiny);
  CmacParams mp = p.cmac_m.cmac, fp = p.cmac_f.cmac;
  mp.outputs = 3;
  fp.outputs = 2;
  Cmac rm(mp), rf(fp);
  rm.set_constant_output(0, 1.0);
  rm.set_constant_output(1, 0.0);
  rm.set_constant_output(2, 1.0);
  rf.set_constant_output(0, 0.0);
  rf.set_constant_output(1, 0.0);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double tc = p.control_period;
  for (int k = 0; k < 2000; ++k) {
    const ControlInput in = input_at(task, 0.003 * k, Vec2(u(rng), u(rng)) * 0.05, Vec2(u(rng), u(rng)) * 0.05);
    const Vec2 tau = c.compute(in);
    const Vec2 tau_d = d.compute(in);
    REQUIRE(tau == tau_d);
    const auto& t = c.last_step();
    CmacActivation am, af;
    const double x[2] = {in.q(0), in.q(1)};
    rm.activate(x, am);
    rf.activate(x, af);
    double ym[3], yf[2];
    rm.evaluate(am, ym);
    rf.evaluate(af, yf);
    REQUIRE(ym[0] == t.y[0]);
    REQUIRE(yf[1] == t.y[4]);
    double dm[3], df[2];
    for (int i = 0; i < 5; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      const double dv = tc * p.gains.beta[ii] * (t.epsilon[ii] + p.gains.gamma[ii] * (t.g[ii] - t.y[ii]));
      const double cv = tc * p.gains.beta[ii] * p.gains.nu[ii];
      if (i < 3) {
        dm[i] = dv;
        if (!t.rejected && cv != 0.0) rm.decay_column(i, cv);
      } else {
        df[i - 3] = dv;
        if (cv != 0.0) rf.decay_column(i - 3, cv);
      }
    }
    if (!t.rejected) rm.update(am, dm);
    rf.update(af, df);
  }
  CHECK(snapshot(c.cmac_m()) == snapshot(rm));
  CHECK(snapshot(c.cmac_f()) == snapshot(rf));
  CHECK(snapshot(d.cmac_m()) == snapshot(rm));
  CHECK(snapshot(d.cmac_f()) == snapshot(rf));
  CHECK(test::lap_column_names(c).size() == 4 + 2);  // no new iterations.csv columns beside the two Fig 5.3 means
}

TEST_CASE("robust update: an e-modification decay factor <= 0 is a fault and leaves the weights unchanged", "[robust]") {
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmacParams p = small_params(3);
  p.cmac_f.robust.e_modification = 1e3;  // Tc·β·ν_e = 5: fails for ‖z‖ ≥ 0.2
  ForwardCmac c(Arm(kArm), p);
  c.compute(input_at(task, 1.0, Vec2(0.01, 0.0)));  // ‖z‖ = 0.01: factor 1 − 0.05 − Tcβν
  REQUIRE_FALSE(c.fault());
  CHECK_FALSE(c.faulted());
  const std::vector<double> before = snapshot(c.cmac_f());
  c.compute(input_at(task, 1.0, Vec2(0.3, 0.0)));
  REQUIRE(c.fault());
  CHECK(c.faulted());
  CHECK_THAT(*c.fault(), Catch::Matchers::Contains("cmac_f e-modification"));
  CHECK(snapshot(c.cmac_f()) == before);
}

TEST_CASE("robust update: bad parameters are rejected by the controller", "[robust]") {
  ForwardCmacParams p = small_params(3);
  p.cmac_m.robust.deadzone = -1.0;
  CHECK_THROWS_AS(ForwardCmac(Arm(kArm), p), std::invalid_argument);
  p = small_params(3);
  p.cmac_f.robust.smoothing = 101.0;  // Tc·β·ν_s = 0.505 > ½
  CHECK_THROWS_AS(ForwardCmac(Arm(kArm), p), std::invalid_argument);
  p.cmac_f.robust.smoothing = 100.0;
  CHECK_NOTHROW(ForwardCmac(Arm(kArm), p));
}

TEST_CASE("robust update: a short method-3 run with the modifications on records their lap columns", "[robust][sim]") {
  ExperimentConfig cfg;
  cfg.iterations = 2;
  cfg.controller.select("forward_cmac");
  cfg.controller.get<ForwardCmacConfig>().cmac_f.deadzone = 1e-3;
  cfg.controller.get<ForwardCmacConfig>().cmac_f.e_modification = 0.5;
  cfg.controller.get<ForwardCmacConfig>().cmac_m.smoothing = 10.0;
  cfg.output.trace_iterations = {1};
  const ExperimentResult r = run_experiment(cfg);
  REQUIRE_FALSE(r.simulation.status.diverged);
  const Table& it = r.simulation.iterations;
  const std::size_t dz = it.column("cmac_f_deadzone_steps"), em = it.column("cmac_f_emod_nu_mean"),
                    sm = it.column("cmac_m_smoothing_rms_dev_per_kg_m2");
  REQUIRE(dz < it.columns.size());
  REQUIRE(em < it.columns.size());
  REQUIRE(sm < it.columns.size());
  CHECK(it.column("cmac_m_deadzone_steps") >= it.columns.size());  // off for C_M: no column
  for (std::size_t lap = 0; lap < 2; ++lap) {
    CHECK(it.at(lap, dz) >= 0.0);
    CHECK(it.at(lap, dz) <= 12000.0);
    CHECK(it.at(lap, em) > 0.0);
    CHECK(it.at(lap, sm) > 0.0);
  }
}
