// Tests for the model perturbation of an arm from a robot description (model/arm_perturbation,
// UrdfArm::with_segments): the definition by hand on a made-up body (Σ'_ij = f_m √(f_i f_j) Σ_ij
// of the seed's factors in order), 10 000 draws of the UR5's segments that stay physical
// (positive masses, inertias positive semi-definite with the triangle inequality), perturbed
// models whose M(q) stays symmetric positive definite, the hook's linearity (twice every mass
// and inertia: twice M and G), and the experiment: target model or plant, replicates that draw
// different models.
#include "fdcmac/model/arm_perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "robot_files.hpp"
#include "test_paths.hpp"

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/io/yaml_reader.hpp"
#include "fdcmac/model/gaussian_noise.hpp"
#include "fdcmac/model/urdf_arm.hpp"

using fdcmac::ArmPerturbation;
using fdcmac::UrdfArm;
using fdcmac::VecX;
using fdcmac::test::robot;

namespace {

// Whether an inertia about the COM is a physical body's: symmetric, principal moments ≥ 0 and
// I_a ≤ I_b + I_c, to `tol` of its trace.
bool physical_inertia(const Eigen::Matrix3d& i, double tol) {
  if (!(i - i.transpose()).isZero(0.0)) return false;
  const Eigen::Vector3d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues();
  const double scale = tol * std::max(1e-300, l.sum());
  return l.minCoeff() >= -scale && l(0) <= l(1) + l(2) + scale && l(1) <= l(0) + l(2) + scale && l(2) <= l(0) + l(1) + scale;
}

ArmPerturbation segment_perturbation(double p, std::uint64_t seed, ArmPerturbation::Distribution d) {
  ArmPerturbation a;
  a.fraction = p;
  a.seed = seed;
  a.distribution = d;
  return a;
}

}  // namespace

TEST_CASE("segment perturbation: the definition by hand on a made-up body", "[perturbation][segment_perturbation]") {
  UrdfArm::Segment body;
  body.mass = 2.0;
  body.com = Eigen::Vector3d(0.1, -0.2, 0.3);
  body.inertia << 0.05, 0.004, -0.002, 0.004, 0.04, 0.001, -0.002, 0.001, 0.03;
  const ArmPerturbation p = segment_perturbation(0.4, 77, ArmPerturbation::Distribution::uniform);
  const std::vector<UrdfArm::Segment> out = fdcmac::perturbed(std::vector<UrdfArm::Segment>{body, body}, p);
  REQUIRE(out.size() == 2);
  fdcmac::GaussianNoise draw(77);
  for (const UrdfArm::Segment& seg : out) {
    double f[7];
    for (double& x : f) x = 1.0 + 0.4 * (2.0 * draw.uniform() - 1.0);  // m, cx, cy, cz, axes x, y, z
    CHECK(seg.mass == Approx(2.0 * f[0]).epsilon(1e-15));
    CHECK(seg.com(0) == Approx(0.1 * f[1]).epsilon(1e-15));
    CHECK(seg.com(1) == Approx(-0.2 * f[2]).epsilon(1e-15));
    CHECK(seg.com(2) == Approx(0.3 * f[3]).epsilon(1e-15));
    // Σ = ½ tr(I) 1 − I by hand: tr = 0.12, so Σ = diag(0.01, 0.02, 0.03) minus the products.
    const double s[3][3] = {{0.01, -0.004, 0.002}, {-0.004, 0.02, -0.001}, {0.002, -0.001, 0.03}};
    double sp[3][3];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) sp[i][j] = f[0] * std::sqrt(f[4 + i] * f[4 + j]) * s[i][j];
    }
    CHECK(seg.inertia(0, 0) == Approx(sp[1][1] + sp[2][2]).epsilon(1e-13));
    CHECK(seg.inertia(1, 1) == Approx(sp[0][0] + sp[2][2]).epsilon(1e-13));
    CHECK(seg.inertia(2, 2) == Approx(sp[0][0] + sp[1][1]).epsilon(1e-13));
    CHECK(seg.inertia(0, 1) == Approx(-sp[0][1]).epsilon(1e-13));
    CHECK(seg.inertia(0, 2) == Approx(-sp[0][2]).epsilon(1e-13));
    CHECK(seg.inertia(1, 2) == Approx(-sp[1][2]).epsilon(1e-13));
  }
  // p = 0: exactly the input, no factor drawn.
  const std::vector<UrdfArm::Segment> none = fdcmac::perturbed(std::vector<UrdfArm::Segment>{body}, ArmPerturbation{});
  CHECK(none[0].mass == body.mass);
  CHECK(none[0].inertia == body.inertia);
}

TEST_CASE("segment perturbation: 10 000 draws of the UR5's segments stay physical", "[perturbation][segment_perturbation]") {
  const auto arm = UrdfArm::from_file(robot("ur5.urdf"), Eigen::Vector3d(0.0, 0.0, -9.81));
  const std::vector<UrdfArm::Segment> segments = arm->segments();
  // A slender body at the edge of the triangle inequality (I_x = I_y + I_z: Σ_xx = 0) too.
  UrdfArm::Segment rod;
  rod.mass = 1.0;
  rod.com = Eigen::Vector3d(0.5, 0.0, 0.0);
  rod.inertia = Eigen::Vector3d(0.0, 0.08, 0.08).asDiagonal();
  std::vector<UrdfArm::Segment> bodies = segments;
  bodies.push_back(rod);
  int bad = 0;
  for (std::uint64_t seed = 0; seed < 10000; ++seed) {
    const auto d = seed % 2 == 0 ? ArmPerturbation::Distribution::uniform : ArmPerturbation::Distribution::normal;
    const std::vector<UrdfArm::Segment> out = fdcmac::perturbed(bodies, segment_perturbation(0.9, seed, d));
    for (std::size_t s = 0; s < out.size(); ++s) {
      const bool ok = (bodies[s].mass > 0.0 ? out[s].mass > 0.0 : out[s].mass == 0.0) && physical_inertia(out[s].inertia, 1e-12);
      if (!ok) {
        ++bad;
        CAPTURE(seed, s, out[s].mass, out[s].inertia);
        CHECK(ok);
      }
    }
  }
  CHECK(bad == 0);
}

TEST_CASE("segment perturbation: the perturbed UR5's M(q) stays symmetric positive definite", "[perturbation][segment_perturbation]") {
  const auto arm = UrdfArm::from_file(robot("ur5.urdf"), Eigen::Vector3d(0.0, 0.0, -9.81));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const auto model = fdcmac::perturbed(arm->with_segments(arm->segments()), segment_perturbation(0.9, seed, ArmPerturbation::Distribution::uniform));
    for (int k = 0; k < 10; ++k) {
      VecX q(6);
      for (int j = 0; j < 6; ++j) q(j) = angle(rng);
      const fdcmac::MatX m = model->mass_matrix(q);
      CAPTURE(seed, k);
      CHECK((m - m.transpose()).cwiseAbs().maxCoeff() < 1e-12 * m.cwiseAbs().maxCoeff());
      CHECK(Eigen::SelfAdjointEigenSolver<fdcmac::MatX>(m).eigenvalues().minCoeff() > 0.0);
    }
  }
}

TEST_CASE("UrdfArm::with_segments: twice every mass and inertia gives twice M and G", "[perturbation][segment_perturbation]") {
  // The dynamics are linear in the inertial parameters; the centre of mass is kept.
  const auto arm = UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d(0.0, -9.81, 0.0));
  std::vector<UrdfArm::Segment> twice = arm->segments();
  for (UrdfArm::Segment& s : twice) {
    s.mass *= 2.0;
    s.inertia *= 2.0;
  }
  const auto heavy = arm->with_segments(twice);
  const VecX q = Eigen::Vector3d(0.4, -1.1, 0.7), dq = Eigen::Vector3d(0.3, -0.2, 0.5);
  CHECK((heavy->mass_matrix(q) - 2.0 * arm->mass_matrix(q)).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((heavy->bias(q, dq) - 2.0 * arm->bias(q, dq)).cwiseAbs().maxCoeff() < 1e-11);
  CHECK(heavy->joint_names() == arm->joint_names());
  CHECK_THROWS_AS(arm->with_segments({}), std::invalid_argument);
  twice[0].mass = -1.0;
  CHECK_THROWS_AS(arm->with_segments(twice), std::invalid_argument);
}

namespace {

fdcmac::ExperimentConfig perturbed_run_config(const std::string& text) {
  return fdcmac::parse_experiment(
      fdcmac::YamlDocument::from_string(text, fdcmac::test::source_path() + "/configs/examples/segment_perturbation.yaml"), "x");
}

}  // namespace

TEST_CASE("perturbation on an arm from a description: model or plant, and replicates draw different models",
          "[perturbation][segment_perturbation][description_config]") {
  const std::string base =
      "arm: {description: ../robots/three_link_planar.urdf}\n"
      "joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1], dwell: 0.1}\n"
      "task: {section_time: 0.5}\niterations: 1\nsim: {dt: 0.001}\n"
      "output: {trace_iterations: [1], trace_stride: 1000}\n";
  const auto rms = [](const fdcmac::ExperimentConfig& c) {
    const fdcmac::ExperimentResult r = fdcmac::run_experiment(c);
    REQUIRE_FALSE(r.simulation.status.diverged);
    const auto& cols = r.simulation.iterations.columns;
    const auto it = std::find(cols.begin(), cols.end(), "rms_q_err_2_rad");
    REQUIRE(it != cols.end());
    return r.simulation.iterations.at(0, static_cast<std::size_t>(it - cols.begin()));
  };
  // The exact model's computed torque tracks to its zero-order hold's error; a perturbed model,
  // of either target, by far less well.
  const double exact = rms(perturbed_run_config(base + "controller: {type: computed_torque, gain: 5}\n"));
  const fdcmac::ExperimentConfig model_cfg =
      perturbed_run_config(base + "controller: {type: computed_torque, gain: 5, model: nominal}\nperturbation: {fraction: 0.3}\n");
  CHECK(fdcmac::to_yaml(model_cfg).find("perturbation:\n  fraction: 0.3\n") != std::string::npos);
  const double model_err = rms(model_cfg);
  const double plant_err = rms(perturbed_run_config(
      base + "controller: {type: computed_torque, gain: 5, model: nominal}\nperturbation: {fraction: 0.3, target: plant}\n"));
  // `model: real` is the plant, which `target: model` leaves alone: exact again, to the bit.
  const double real_err = rms(perturbed_run_config(
      base + "controller: {type: computed_torque, gain: 5, model: real}\nperturbation: {fraction: 0.3}\n"));
  const double other_replicate = rms(perturbed_run_config(
      base + "replicate: 1\ncontroller: {type: computed_torque, gain: 5, model: nominal}\nperturbation: {fraction: 0.3}\n"));
  CAPTURE(exact, model_err, plant_err, real_err, other_replicate);
  CHECK(model_err > 10.0 * exact);
  CHECK(plant_err > 10.0 * exact);
  CHECK(real_err == exact);
  CHECK(other_replicate != model_err);
}
