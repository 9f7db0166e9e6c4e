// The seam between the simulator and every control law.
//
// Once per control period the simulator hands a Controller the measured state and the
// reference and holds the torque it returns for the period (zero-order hold, SPEC §3). A
// controller knows nothing of files: it names its own diagnostic signals (trace columns, with
// units in the names) and per-lap columns, and the simulator's recorder writes them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fdcmac/task/square_task.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

struct ControlInput {
  double t = 0.0;  // s since the start of the run
  Vec2 q = Vec2::Zero();
  Vec2 dq = Vec2::Zero();
  JointReference ref;
};

// What a forward-dynamics learning controller currently believes, at the last control step:
// its network outputs and its model estimate g (SPEC §5, §6). The recorder compares them with
// the true plant, which the controller never sees.
struct ForwardModelView {
  Eigen::Vector3d cmac_minv = Eigen::Vector3d::Zero();   // Ĉ_M entries m11, m12, m22
  Vec2 cmac_f = Vec2::Zero();                            // Ĉ_F ≈ −M⁻¹V
  Eigen::Vector3d model_minv = Eigen::Vector3d::Zero();  // g1..3: model estimate of M⁻¹
  Vec2 model_f = Vec2::Zero();                           // g4,5: model estimate of −M⁻¹V
};

class Controller {
 public:
  virtual ~Controller() = default;

  // One control step; may advance internal learning state. Called every Tc.
  virtual Vec2 compute(const ControlInput& in) = 0;

  // Diagnostic signals of the last compute(), written to trace.csv beside the state.
  virtual std::vector<std::string> signal_names() const { return {}; }
  virtual void signals(double* /*out*/) const {}

  // Extra per-lap columns of iterations.csv (e.g. counters); lap_values() is called once at
  // the end of every lap and starts the controller's next lap count.
  virtual std::vector<std::string> lap_column_names() const { return {}; }
  virtual void lap_values(double* /*out*/) {}

  // Non-null for controllers that learn the forward dynamics.
  virtual const ForwardModelView* forward_model() const { return nullptr; }

  // A reason to stop the run (e.g. non-finite weights), checked after every compute().
  virtual std::optional<std::string> fault() const { return std::nullopt; }
};

}  // namespace fdcmac
