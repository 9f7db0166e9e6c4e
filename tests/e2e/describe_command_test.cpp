// `fdcmac describe` (app/describe_command.hpp): the chain, masses, limits, M and G of a robot
// description, against values computed here by hand, and its refusals (exit 2).
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "robot_files.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

TEST_CASE("describe: the gripper's chain, masses and gravity torques", "[cli][describe]") {
  test::TempDir dir("describe");
  const auto r = test::run_cli("describe \"" + test::robot("three_link_gripper.urdf") + "\" --tip hand", dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("chain: base 'world' -> tip 'hand' (the tool frame), 3 movable joints"));
  CHECK_THAT(r.output, Contains("links not on the chain (ignored, 0.1 kg in all): left_finger (0.05 kg), right_finger (0.05 kg)"));
  // Joint 1's limits as written in the file.
  CHECK_THAT(r.output, Contains("joint1") && Contains("-3") && Contains("60"));
  // 2.0 + 1.5 + 1.0 + 0.4 kg move.
  CHECK_THAT(r.output, Contains("moving mass 4.9 kg"));
  // The arm held horizontal in the world's x–z plane: G_i = g Σ_{k ≥ i} m_k (x_k − x_i), by hand:
  //   G1 = 9.81 (2·0.25 + 1.5·0.7 + 1·1.05 + 0.4·1.22)  = 30.29328
  //   G2 = 9.81 (1.5·0.2 + 1·0.55 + 0.4·0.72)          = 11.16378
  //   G3 = 9.81 (1·0.15 + 0.4·0.32)                    =  2.72718
  CHECK_THAT(r.output, Contains("gravity torques G(q) N m: [30.2933, 11.1638, 2.72718]"));
  CHECK_THAT(r.output, Contains("tool position (base frame) m: [1.2, 0, 0.2]"));
  CHECK_THAT(r.output, Contains("condition number"));
}

TEST_CASE("describe: a published 7-joint arm and the tip candidates of a tree", "[cli][describe]") {
  test::TempDir dir("describe");
  const auto gen3 = test::run_cli("describe \"" + test::robot("kinova_gen3_7dof.urdf") + "\"", dir);
  INFO(gen3.output);
  REQUIRE(gen3.status == 0);
  CHECK_THAT(gen3.output, Contains("chain: base 'base_link' -> tip 'EndEffector_Link' (the tool frame), 7 movable joints"));
  // The masses of the seven moving links as published: 1.3773 + 2·1.1636 + 0.9302 + 2·0.6781 + 0.5006.
  CHECK_THAT(gen3.output, Contains("moving mass 6.4915 kg"));
  // ROS-Industrial's UR5 hangs base_link (4 kg) from world by a fixed joint: it does not move.
  // 3.7 + 8.393 + 2.275 + 2·1.219 + 0.1879 kg do.
  const auto ur5 = test::run_cli("describe \"" + test::robot("ur5_ros_industrial.urdf") + "\"", dir);
  CHECK_THAT(ur5.output, Contains("moving mass 16.9939 kg"));
  const auto panda = test::run_cli("describe \"" + test::robot("franka_panda.urdf") + "\"", dir);
  CHECK(panda.status == 2);
  CHECK_THAT(panda.output, Contains("fdcmac: error: ") && Contains("'panda_link8' (7 of the 7 movable joints)"));
  CHECK_THAT(panda.output, !Contains("chain:"));
}

TEST_CASE("describe: refusals exit 2 and print no report", "[cli][describe][reliability]") {
  test::TempDir dir("describe");
  const std::string bad = dir.file("bad.urdf");
  test::write_text(bad, "<robot name='x'><link name='a'/><link name='b'><inertial><mass value='-2'/>"
                        "<inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>"
                        "<joint name='j' type='continuous'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/></joint></robot>");
  const auto r = test::run_cli("describe \"" + bad + "\"", dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("bad.urdf: link 'b': expected a mass > 0 kg") && Contains("got mass -2 kg"));
  CHECK_THAT(r.output, !Contains("chain:"));
  const auto q = test::run_cli("describe \"" + test::robot("ur5.urdf") + "\" --q 0,1", dir);
  CHECK(q.status == 2);
  CHECK_THAT(q.output, Contains("--q: expected 6 angles (one per movable joint"));
  const auto missing = test::run_cli("describe \"" + dir.file("none.urdf") + "\"", dir);
  CHECK(missing.status == 2);
  CHECK_THAT(missing.output, Contains("none.urdf") && Contains("robot description"));
}

TEST_CASE("run: a reference outside a description's position limits exits 2 and writes nothing", "[cli][reliability]") {
  test::TempDir dir("limits");
  const std::string config = dir.file("panda.yaml");
  test::write_text(config, "name: panda\narm: {description: \"" + test::robot("franka_panda.urdf") +
                               "\", tip: panda_link8}\n"
                               "joint_task: {from: [0, -0.4, 0, -2, 0, 1.6, 0.8], to: [0.6, 0.2, 0.4, -1.5, 0.4, 4.0, 1.2]}\n"
                               "controller: {type: computed_torque}\n");
  const auto r = test::run_cli("run \"" + config + "\" --out \"" + dir.file("out") + "\"", dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("panda.yaml:3:") && Contains("joint_task.to: entry 6 = 4 rad is outside joint 6 ('panda_joint6')'s "
                                                           "position limits [-0.0175, 3.7525]"));
  CHECK_FALSE(std::filesystem::exists(dir.file("out")));
}

namespace {

// One lap of configs/examples/NAME.yaml: its status ok, the one-line result's max pos err (m).
// `set`: more --set options (a shorter lap, another controller).
double example_tool_error(const std::string& name, const test::TempDir& dir, const std::string& set = "") {
  CAPTURE(name, set);
  const auto r = test::run_cli("run \"" + fdcmac::test::source_path() + "/configs/examples/" + name +
                                   ".yaml\" --set iterations=1 " + set + " --out \"" + dir.file("out") + "\"",
                               dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(test::read_text(dir.file("out") + "/" + name + "/summary.json"), Contains("\"status\": \"ok\""));
  const auto at = r.output.find("max pos err ");
  REQUIRE(at != std::string::npos);
  return std::stod(r.output.substr(at + 12));
}

}  // namespace

// Each published arm under computed torque (real model) and method 3 (the model as both
// networks' prior), one lap of the shipped example (12 s, 1 ms): CT tracks to well under a
// millimetre, method 3 stays within centimetres and does not diverge. ~4 s in all.
TEST_CASE("run: computed torque and method 3 on every published arm", "[cli][robots][slow]") {
  test::TempDir dir("robots");
  for (const std::string robot : {"kinova_gen3_7dof", "franka_panda", "kinova_gen3_6dof", "ur5_ros_industrial"}) {
    CHECK(example_tool_error(robot + "_computed_torque", dir) < 2e-4);
    CHECK(example_tool_error(robot + "_forward_cmac", dir) < 0.05);
  }
  // The square in a vertical plane (the base's x–z plane) under gravity on the 6-joint arms:
  // computed torque at gain 200 holds the tool to micrometres (5.5 and 3.0 µm measured).
  for (const std::string robot : {"kinova_gen3_6dof", "ur5_ros_industrial"}) {
    CHECK(example_tool_error(robot + "_vertical_square", dir) < 2e-5);
  }
}

// Issue 28 item 8 on the arms the test above leaves out, each in one short lap: the UR5 from
// UR's DH table (computed torque, method 3, its vertical square), a circle in a vertical plane
// under gravity on the two 7-joint arms by the redundant IK (3 s lap), and the gripper arm's
// vertical square (configs/examples/three_link_gripper_vertical_square.yaml: the chain from the
// turned base frame, gravity given in it, the fingers ignored) under computed torque and method 3
// with the model priors. Measured max |p − pd|: UR5 CT 1.3e-4 m (3 s swing), square 0.4 µm; Panda
// circle 9.1 µm, Gen3 7-joint 14 µm; gripper 0.4 µm (CT) and 3.4 µm (method 3). ~4 CPU s.
TEST_CASE("run: the UR5, a vertical circle on the 7-joint arms and the gripper's vertical square", "[cli][robots]") {
  test::TempDir dir("robots_vertical");
  const std::string swing = "--set task.section_time=0.25 --set joint_task.dwell=0.25";
  CHECK(example_tool_error("ur5_computed_torque", dir, swing) < 2e-3);
  CHECK(example_tool_error("ur5_forward_cmac", dir, swing) < 0.1);
  const std::string square = "--set task.section_time=0.25";
  CHECK(example_tool_error("ur5_vertical_square", dir, square) < 1e-4);
  for (const std::string robot : {"franka_panda", "kinova_gen3_7dof"}) {
    CHECK(example_tool_error(robot + "_vertical_circle", dir, "--set task.period=3") < 1e-4);
  }
  CHECK(example_tool_error("three_link_gripper_vertical_square", dir, square) < 1e-4);
  const std::string method3 = " --set controller.type=forward_cmac --set controller.gain=1 --set controller.cmac_m_prior=model "
                              "--set controller.cmac_f_prior=model";
  CHECK(example_tool_error("three_link_gripper_vertical_square", dir, square + method3) < 1e-3);
}
