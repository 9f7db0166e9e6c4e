// One activation for both networks (ForwardCmac when C_M and C_F have equal inputs and
// addressing) must be a pure speed-up: torques, network outputs, every weight and every counter
// bit for bit those of two separate activations.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "controller_columns.hpp"

#include "arm_table_4_2.hpp"
#include "forward_cmac_fixture.hpp"

#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/task/square_task.hpp"

using namespace fdcmac;

namespace {

using test::kArm;

// The thesis's ten inputs with SPEC §5 domains, hashed into a small table so that rows collide
// and layers may share rows (the paths where a shared activation could most plausibly differ).
CmacNetworkParams ten_inputs(int layers, std::size_t table_size) {
  CmacNetworkParams net;
  for (const std::string& name : all_joint_signal_names(2)) {
    const CmacSignal s = *parse_joint_signal(name);
    net.inputs.push_back(s);
    const auto d = default_joint_signal_domain(s, 2);
    net.cmac.inputs.push_back({d.first, d.second, 6});
  }
  net.cmac.layers = layers;
  net.cmac.table_size = table_size;
  return net;
}

std::vector<double> weights(const Cmac& net) {
  std::vector<double> w;
  for (std::size_t r = 0; r < net.rows(); ++r)
    for (int j = 0; j < net.outputs(); ++j) w.push_back(net.weight(r, j));
  return w;
}

}  // namespace

TEST_CASE("CMAC same_addressing: equal exactly when every addressing field is", "[cmac][shared_activation]") {
  const CmacParams a = ten_inputs(16, 4096).cmac;
  CmacParams b = a;
  b.outputs = 5;  // outputs do not enter addressing
  CHECK(same_addressing(a, b));
  b = a;
  b.layers = 8;
  CHECK_FALSE(same_addressing(a, b));
  b = a;
  b.table_size = 4095;
  CHECK_FALSE(same_addressing(a, b));
  b = a;
  b.hashed = false;
  CHECK_FALSE(same_addressing(a, b));
  b = a;
  b.inputs[3].cells = 7;
  CHECK_FALSE(same_addressing(a, b));
  b = a;
  b.inputs[9].hi = std::nextafter(a.inputs[9].hi, 2.0);
  CHECK_FALSE(same_addressing(a, b));
  b = a;
  b.inputs.pop_back();
  CHECK_FALSE(same_addressing(a, b));
  // −0 and +0 compare equal but clamp an input of −0 differently: not the same addressing.
  CmacParams z = test::small_network().cmac, zn = z;
  z.inputs[0].lo = 0.0;
  zn.inputs[0].lo = -0.0;
  CHECK_FALSE(same_addressing(z, zn));
  // Dense networks ignore table_size.
  CmacParams d1 = test::small_network().cmac, d2 = d1;
  d2.table_size = 17;
  CHECK(same_addressing(d1, d2));
}

TEST_CASE("forward cmac: sharing is used only when inputs and addressing are equal", "[forward_cmac][shared_activation]") {
  ForwardCmacParams p;
  p.cmac_m = p.cmac_f = ten_inputs(8, 1024);
  CHECK(ForwardCmac(Arm(kArm), p).shares_activation());
  p.share_activation = false;
  CHECK_FALSE(ForwardCmac(Arm(kArm), p).shares_activation());
  p.share_activation = true;
  std::swap(p.cmac_f.inputs[0], p.cmac_f.inputs[4]);  // q1 ↔ q1d: same domains, other signals
  CHECK_FALSE(ForwardCmac(Arm(kArm), p).shares_activation());
  p.cmac_f = p.cmac_m;
  p.cmac_f.cmac.table_size = 2048;
  CHECK_FALSE(ForwardCmac(Arm(kArm), p).shares_activation());
  p.cmac_f = p.cmac_m;
  p.cmac_f.robust.smoothing = 1.0;  // robust modifications are not addressing
  CHECK(ForwardCmac(Arm(kArm), p).shares_activation());
}

TEST_CASE("forward cmac: a shared activation gives bit-identical torques, weights and counters", "[forward_cmac][shared_activation]") {
  struct Case {
    const char* what;
    int method;
    bool leakage_active_only;
    double smoothing;
  };
  const Case c = GENERATE(Case{"method 3, whole-table leakage", 3, false, 0.0},
                          Case{"method 1, active-row leakage", 1, true, 0.0},
                          Case{"method 2, smoothing on both networks", 2, false, 2.0});
  CAPTURE(c.what);
  ForwardCmacParams p;
  p.gains = method_preset(c.method);
  p.leakage_active_only = c.leakage_active_only;
  p.cmac_m = p.cmac_f = ten_inputs(8, 512);  // Q = 8 in 512 rows: collisions and shared rows
  p.cmac_m.robust.smoothing = p.cmac_f.robust.smoothing = c.smoothing;
  ForwardCmac shared(Arm(kArm), p);
  p.share_activation = false;
  ForwardCmac separate(Arm(kArm), p);
  REQUIRE(shared.shares_activation());
  REQUIRE_FALSE(separate.shares_activation());

  const SquareTask task(SquareTaskParams{}, kArm);
  test::ColumnRow lap_s, lap_p;
  int tau_mismatches = 0, y_mismatches = 0, lap_mismatches = 0;
  bool rejection_differs = false;
  for (int k = 0; k < 3000; ++k) {
    // A wandering tracking error; every 50th step a rate far outside [−1, 1] (clamped).
    const double t = 1e-3 * k;
    const Vec2 q_off(0.05 * std::sin(7.0 * t), -0.04 * std::cos(5.0 * t));
    const Vec2 dq_off = k % 50 == 0 ? Vec2(3.0, -2.5) : Vec2(0.3 * std::cos(3.0 * t), 0.2 * std::sin(4.0 * t));
    const ControlInput in = test::input_at(task, t, dq_off, q_off);
    const Vec2 a = shared.compute(in), b = separate.compute(in);
    tau_mismatches += (a(0) == b(0) && a(1) == b(1)) ? 0 : 1;
    y_mismatches += shared.last_step().y == separate.last_step().y ? 0 : 1;
    rejection_differs = rejection_differs || shared.last_step().rejected != separate.last_step().rejected;
    if (k % 1000 == 999) {
      lap_s = test::take_lap_row(shared);
      lap_p = test::take_lap_row(separate);
      lap_mismatches += lap_s.values == lap_p.values && lap_s.names == lap_p.names ? 0 : 1;
    }
  }
  CHECK(tau_mismatches == 0);
  CHECK(y_mismatches == 0);
  CHECK(lap_mismatches == 0);
  CHECK_FALSE(rejection_differs);  // the projection decided alike on every step
  CHECK(weights(shared.cmac_m()) == weights(separate.cmac_m()));
  CHECK(weights(shared.cmac_f()) == weights(separate.cmac_f()));
  CHECK(shared.projection_rejections() == separate.projection_rejections());
  const CmacStatistics fs = shared.cmac_f().statistics(), fp = separate.cmac_f().statistics();
  CHECK(fs.clamped_inputs == fp.clamped_inputs);
  CHECK(fs.touched_rows == fp.touched_rows);
  CHECK(fs.collisions == fp.collisions);
  CHECK(fs.collisions_saturated == fp.collisions_saturated);
  // The run exercised what it is meant to: clamping and hash collisions.
  CHECK(fp.clamped_inputs > 0);
  CHECK(fp.collisions > 0);
  REQUIRE(lap_p.names.size() > 1);
  CHECK(lap_p.names[1] == "clamped_inputs");
  CHECK(lap_p.values[1] > 0.0);  // clamped_inputs column of the last "lap"
}

TEST_CASE("CMAC network: its inputs are the chosen signals, read in place or gathered", "[cmac][shared_activation]") {
  // The ten signals in index order (read in place) and a reordered subset (gathered by index):
  // each network's activation must be its CMAC's activation at exactly those values.
  const ControlInput in{0.3, Vec2(1.1, -1.9), Vec2(0.2, -0.4), JointReference{Vec2(1.0, -2.0), Vec2(0.25, -0.35), Vec2(0.6, -0.7)}};
  const double all[10] = {1.1, -1.9, 0.2, -0.4, 1.0, -2.0, 0.25, -0.35, 0.6, -0.7};
  double signals[10];
  joint_signal_values(in, signals);
  for (int s = 0; s < 10; ++s) CHECK(signals[s] == all[s]);

  const CmacNetworkParams every = ten_inputs(16, 1u << 12);
  CmacNetworkParams subset;
  subset.inputs = {{CmacSignalKind::dq, 2}, {CmacSignalKind::q, 1}, {CmacSignalKind::ddqd, 1}};
  for (const CmacSignal& s : subset.inputs) {
    const auto d = default_joint_signal_domain(s, 2);
    subset.cmac.inputs.push_back({d.first, d.second, 6});
  }
  subset.cmac.layers = 8;
  const NetworkGains gains{};
  const CmacNetworkParams* const networks[] = {&every, &subset};
  for (const CmacNetworkParams* p : networks) {
    CmacNetwork net(*p, 2, 2, "cmac_f", 3, gains, 1e-3, false);
    net.activate_signals(signals);
    std::vector<double> x;
    for (const CmacSignal& s : p->inputs) x.push_back(all[joint_signal_index(s, 2)]);
    CmacParams cp = p->cmac;
    cp.outputs = 2;
    Cmac direct(cp);
    CmacActivation a;
    direct.activate(x.data(), a);
    CHECK(net.activation().count == a.count);
    CHECK(net.activation().row == a.row);
    CHECK(net.activation().phi == a.phi);
  }
}
