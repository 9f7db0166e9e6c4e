// UrdfArm::Impl: the KDL chain of a UrdfArm, its solvers and workspaces. Private to the model
// folder's KDL code (model/urdf_arm*.cpp); nothing outside lib/fdcmac/model includes it, so KDL
// stays out of every other translation unit.
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "fdcmac/model/rigid_body_chain.hpp"
#include "fdcmac/model/urdf_arm.hpp"

namespace fdcmac {

// How a KDL segment places its tip frame in the previous segment's tip frame (or the base):
//   x_prev = R0 Rot(axis, q) x + p0 (revolute),  R0 x + p0 + R0 axis q (prismatic),  R0 x + p0 (fixed),
// with the unit axis in the tip frame. Throws std::logic_error for a joint that does not move
// its segment about the tip frame's origin (never the case for the chains UrdfArm builds).
struct SegmentMotion {
  Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  bool movable = false;
  bool prismatic = false;
};
SegmentMotion segment_motion(const KDL::Segment& segment, const std::string& source);

// The chain's bodies for RigidBodyChain (model/urdf_arm_chain.cpp). Throws std::logic_error for a
// joint that does not move its segment about the segment's tip frame origin (never the case for
// the chains UrdfArm builds from URDF).
RigidBodyChain rigid_body_chain_from_kdl(const KDL::Chain& chain, const Eigen::Vector3d& gravity, const std::string& source);

struct UrdfArm::Impl {
  Impl(KDL::Chain c, std::vector<std::string> names, std::string src, const Eigen::Vector3d& g, double kg)
      : chain(std::move(c)),
        joint_names(std::move(names)),
        source(std::move(src)),
        gravity(g),
        payload(kg),
        dynamics(chain, KDL::Vector(g(0), g(1), g(2))),
        rne(chain, KDL::Vector(g(0), g(1), g(2))),
        fk(chain),
        jac(chain),
        jac_dot(chain),
        q(chain.getNrOfJoints()),
        dq(chain.getNrOfJoints()),
        out(chain.getNrOfJoints()),
        zero(chain.getNrOfJoints()),
        no_wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()),
        m(chain.getNrOfJoints()),
        j(chain.getNrOfJoints()),
        fast(rigid_body_chain_from_kdl(chain, g, source)) {
    zero.data.setZero();
  }

  // The KDL solvers keep a reference to `chain`: Impl lives behind a pointer and never moves.
  KDL::Chain chain;
  // What the description says beyond the chain's dynamics (copied by with_payload).
  struct Info {
    std::vector<UrdfArm::JointLimit> limits;
    std::string base, tip;
    std::vector<std::pair<std::string, double>> ignored;
  } info;
  std::vector<std::string> joint_names;
  std::string source;
  Eigen::Vector3d gravity;
  double payload;
  KDL::ChainDynParam dynamics;
  KDL::ChainIdSolver_RNE rne;  // V + G in one pass: the inverse dynamics at q̈ = 0
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac;
  KDL::ChainJntToJacDotSolver jac_dot;
  // Workspaces.
  KDL::JntArray q, dq, out, zero;
  KDL::Wrenches no_wrenches;
  KDL::JntSpaceInertiaMatrix m;
  KDL::Jacobian j;
  // M, V + G, q̈ and the tool position without KDL's per-call overhead (the hot path of the
  // n-joint plant and controllers; checked against the KDL solvers above in the tests).
  RigidBodyChain fast;

  int n() const { return static_cast<int>(chain.getNrOfJoints()); }

  void load(const VecX& v, KDL::JntArray& into, const char* what) const {
    check_sizes({{v.size(), what}});
    into.data = v;
  }

  // Each (size, what) of an argument must be the joint count.
  void check_sizes(std::initializer_list<std::pair<Eigen::Index, const char*>> sizes) const {
    for (const auto& [size, what] : sizes) {
      if (size != n()) {
        throw std::invalid_argument(fmt::format("UrdfArm ({}): {} has {} entries, the arm has {} joints", source, what, size, n()));
      }
    }
  }

  void check(int status, const char* solver) const {
    if (status < 0) throw std::runtime_error(fmt::format("UrdfArm ({}): KDL {} failed with status {}", source, solver, status));
  }
};

}  // namespace fdcmac
