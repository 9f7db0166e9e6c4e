// docs/outputs.md's column tables are generated from the column declarations (ColumnSink::put in
// the recorder, the forward-model score, the plant options and each controller), on both arm
// kinds (the two-link closed form and an arm from a robot description, whose tables differ: z_m,
// s_k_rad_s, a column per joint past 2, the velocity-limit columns): this test builds a recorder
// for each case, renders the columns that case adds, and checks the blocks
// between `<!-- columns: NAME -->` and `<!-- end columns -->` in the file. FDCMAC_WRITE_DOCS=1
// rewrites the blocks instead (the prose around them is kept).
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>

#include <catch2/catch.hpp>

#include "fdcmac/control/adaptive_computed_torque.hpp"
#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/control/slotine_li.hpp"
#include "fdcmac/control/ilc.hpp"
#include "fdcmac/model/arm_regressor_chain.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/sim/recorder.hpp"
#include "forward_cmac_fixture.hpp"
#include "robot_files.hpp"
#include "test_paths.hpp"

using namespace fdcmac;

namespace {

struct Schemas {
  std::vector<ColumnDecl> iterations, trace;
};

Schemas schemas_of(const PlantOptions& options, std::unique_ptr<Controller> controller) {
  const Plant plant(ArmParams{}, options);
  Recorder recorder(plant, *controller, RecorderOptions{});
  return {recorder.iteration_columns(), recorder.trace_columns()};
}

// The same on an arm from a robot description (the file at `path`) in a vertical plane.
std::unique_ptr<UrdfArm> chain_arm(const std::string& path) {
  return UrdfArm::from_file(path, Eigen::Vector3d(0.0, -9.81, 0.0));
}

Schemas chain_schemas_of(const std::string& path, const PlantOptionsT<VecX>& options, std::unique_ptr<ControllerT<ArmDynamics>> controller) {
  const PlantT<ArmDynamics> plant(chain_arm(path), options);
  RecorderT<ArmDynamics> recorder(plant, *controller, RecorderOptions{});
  return {recorder.iteration_columns(), recorder.trace_columns()};
}

// The chain's controllers on the arm at `path` (n joints), with fixed gains (the columns do not depend on them).
std::unique_ptr<ControllerT<ArmDynamics>> chain_computed_torque(const std::string& path, int n) {
  return std::make_unique<ComputedTorqueT<ArmDynamics>>(chain_arm(path), ComputedTorqueParamsT<ArmDynamics>{VecX::Constant(n, 400.0), VecX::Constant(n, 40.0), true});
}
std::unique_ptr<ControllerT<ArmDynamics>> chain_forward_cmac(const std::string& path, int n) {
  ForwardCmacParamsT<ArmDynamics> p;
  p.joints = n;
  p.gains = method_preset(3, n);
  p.cmac_m = p.cmac_f = default_network_params(n);
  return std::make_unique<ForwardCmacT<ArmDynamics>>(chain_arm(path), p);
}
std::unique_ptr<ControllerT<ArmDynamics>> chain_slotine_li(const std::string& path, int n) {
  ChainRegressor y = chain_arm(path)->regressor();
  VecX theta0 = y.parameters_of_arm();
  SlotineLiParamsT<ArmDynamics> params;  // λ = 5, Tc = 1 ms
  params.adaptation = VecX::Constant(y.parameters(), 1.0);
  params.kd = VecX::Constant(n, 20.0);
  return std::make_unique<SlotineLiT<ArmDynamics>>(std::move(y), std::move(theta0), params);
}

std::unique_ptr<Controller> computed_torque() { return std::make_unique<ComputedTorque>(Arm(ArmParams{}), ComputedTorqueParams{}); }

std::unique_ptr<Controller> forward_cmac(bool robust) {
  ForwardCmacParams p = test::small_params(3);
  if (robust) {
    for (CmacNetworkParams* n : {&p.cmac_m, &p.cmac_f}) n->robust = RobustUpdateParams{0.1, 0.01, 1.0};
    p.trained_fraction = true;  // the other beyond-the-thesis column of forward_cmac
  }
  return std::make_unique<ForwardCmac>(Arm(ArmParams{}), p);
}

// One markdown table of the columns in `cols` that are not in `base`; neighbours with the same
// unit and doc line share a row.
std::string render(const std::vector<ColumnDecl>& cols, const std::vector<ColumnDecl>& base, bool header = true) {
  auto in_base = [&base](const ColumnDecl& c) {
    for (const ColumnDecl& b : base) {
      if (b.name == c.name) return true;
    }
    return false;
  };
  std::ostringstream out;
  if (header) out << "| column | meaning | unit |\n|---|---|---|\n";
  const ColumnDecl* open = nullptr;
  std::string names;
  auto cell = [](const std::string& text) {  // a '|' in a cell must be escaped in markdown
    std::string escaped;
    for (char c : text) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
    return escaped;
  };
  auto flush = [&] {
    if (open != nullptr) out << "| " << names << " | " << cell(open->doc) << " | " << cell(open->unit) << " |\n";
  };
  for (const ColumnDecl& c : cols) {
    if (in_base(c)) continue;
    if (open != nullptr && open->doc == c.doc && open->unit == c.unit) {
      names += ", `" + c.name + "`";
      continue;
    }
    flush();
    open = &c;
    names = "`" + c.name + "`";
  }
  flush();
  return out.str();
}

std::map<std::string, std::string> generated_blocks() {
  PlantOptions none;
  PlantOptions limited;
  limited.torque_limit = Vec2(5.0, 5.0);
  PlantOptions disturbed;
  disturbed.disturbance.type = DisturbanceParams::Type::constant;
  PlantOptions scheduled;
  scheduled.payload_schedule.mass = 0.5;
  const Schemas base = schemas_of(none, computed_torque());
  const Schemas fc = schemas_of(none, forward_cmac(false));
  const Schemas robust = schemas_of(none, forward_cmac(true));
  const Schemas sat = schemas_of(limited, computed_torque());
  const Schemas dist = schemas_of(disturbed, computed_torque());
  const Schemas pay = schemas_of(scheduled, computed_torque());
  const Schemas sl = schemas_of(none, std::make_unique<SlotineLi>(Arm(ArmParams{}), SlotineLiParams{}));
  const Schemas act = schemas_of(none, std::make_unique<AdaptiveComputedTorque>(Arm(ArmParams{}), AdaptiveComputedTorqueParams{}));
  IlcParams ilc_params;
  ilc_params.learning_p = ilc_params.learning_d = VecX::Zero(2);
  const Schemas ilc = schemas_of(none, std::make_unique<IlcController>(std::make_unique<const Arm>(ArmParams{}), ilc_params));
  // An arm from a description: the three-link planar arm (a joint past 2, no velocity limits),
  // and the three-link arm of the shipped gripper without its fingers (tests/data), whose
  // description limits each joint's velocity.
  const std::string planar = test::robot("three_link_planar.urdf");
  const std::string limited_arm = test::data_path("three_link_gripper_pruned.urdf");
  const int n = 3;
  PlantOptionsT<VecX> chain_limited = PlantOptionsT<VecX>().resized_to(n);
  chain_limited.torque_limit = VecX::Constant(n, 5.0);
  PlantOptionsT<VecX> chain_disturbed = PlantOptionsT<VecX>().resized_to(n);
  chain_disturbed.disturbance.type = DisturbanceType::constant;
  PlantOptionsT<VecX> chain_scheduled = PlantOptionsT<VecX>().resized_to(n);
  chain_scheduled.payload_schedule.mass = 0.5;
  const PlantOptionsT<VecX> chain_none = PlantOptionsT<VecX>().resized_to(n);
  const Schemas chain = chain_schemas_of(planar, chain_none, chain_computed_torque(planar, n));
  const Schemas chain_vel = chain_schemas_of(limited_arm, chain_none, chain_computed_torque(limited_arm, n));
  const Schemas chain_fc = chain_schemas_of(planar, chain_none, chain_forward_cmac(planar, n));
  const Schemas chain_sl = chain_schemas_of(planar, chain_none, chain_slotine_li(planar, n));
  const Schemas chain_sat = chain_schemas_of(planar, chain_limited, chain_computed_torque(planar, n));
  const Schemas chain_dist = chain_schemas_of(planar, chain_disturbed, chain_computed_torque(planar, n));
  const Schemas chain_pay = chain_schemas_of(planar, chain_scheduled, chain_computed_torque(planar, n));
  return {
      {"chain iterations", render(chain.iterations, {})},
      {"chain iterations velocity_limit", render(chain_vel.iterations, chain.iterations)},
      {"chain iterations forward_cmac", render(chain_fc.iterations, chain.iterations)},
      {"chain iterations slotine_li", render(chain_sl.iterations, chain.iterations)},
      {"chain iterations torque_limit", render(chain_sat.iterations, chain.iterations)},
      {"chain trace", render(chain.trace, {})},
      {"chain trace forward_cmac", render(chain_fc.trace, chain.trace)},
      {"chain trace slotine_li", render(chain_sl.trace, chain.trace)},
      {"chain trace plant options", render(chain_sat.trace, chain.trace) + render(chain_dist.trace, chain.trace, false) +
                                        render(chain_pay.trace, chain.trace, false)},
      {"iterations", render(base.iterations, {})},
      {"iterations ilc", render(ilc.iterations, base.iterations)},
      {"trace ilc", render(ilc.trace, base.trace)},
      {"iterations forward_cmac", render(fc.iterations, base.iterations)},
      {"iterations robust", render(robust.iterations, fc.iterations)},
      {"iterations torque_limit", render(sat.iterations, base.iterations)},
      {"iterations slotine_li", render(sl.iterations, base.iterations)},
      {"iterations adaptive_ct", render(act.iterations, base.iterations)},
      {"trace", render(base.trace, {})},
      {"trace forward_cmac", render(fc.trace, base.trace)},
      {"trace plant options", render(sat.trace, base.trace) + render(dist.trace, base.trace, false) +
                                  render(pay.trace, base.trace, false)},
      {"trace slotine_li", render(sl.trace, base.trace)},
      {"trace adaptive_ct", render(act.trace, base.trace)},
  };
}

// `doc` with every block replaced by its generated text; the names of blocks it lacks in `missing`.
std::string with_blocks(const std::string& doc, const std::map<std::string, std::string>& blocks, std::vector<std::string>& missing) {
  std::string out = doc;
  for (const auto& [name, text] : blocks) {
    const std::string begin = "<!-- columns: " + name + " -->\n", end = "<!-- end columns -->";
    const std::size_t b = out.find(begin);
    const std::size_t e = b == std::string::npos ? b : out.find(end, b);
    if (e == std::string::npos) {
      missing.push_back(name);
      continue;
    }
    out.replace(b + begin.size(), e - b - begin.size(), text);
  }
  return out;
}

}  // namespace

TEST_CASE("docs/outputs.md lists every declared column with its unit and meaning", "[docs][columns]") {
  const std::string path = fdcmac::test::source_path() + "/docs/outputs.md";
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string doc = text.str();
  std::vector<std::string> missing;
  const std::string want = with_blocks(doc, generated_blocks(), missing);
  CHECK(missing.empty());
  const char* write = std::getenv("FDCMAC_WRITE_DOCS");
  if (write != nullptr && std::string(write) == "1") {
    std::ofstream(path, std::ios::binary) << want;
    WARN("rewrote " << path);
    return;
  }
  CHECK(doc == want);  // run with FDCMAC_WRITE_DOCS=1 to regenerate the tables
}

TEST_CASE("every declared column has a unit and a doc line", "[docs][columns]") {
  const auto blocks = generated_blocks();
  for (const auto& [name, table] : blocks) {
    CAPTURE(name);
    CHECK(table.find("|  |") == std::string::npos);  // an empty unit or doc cell
    CHECK(table.find("| column | meaning | unit |\n|---|---|---|\n|") == 0);  // at least one column
  }
}
