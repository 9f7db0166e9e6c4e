// The forward-dynamics CMAC controller on an n-joint arm (issue 15 item 5): ForwardCmac
// (forward_cmac.hpp, SPEC §6) with n joints. Two CmacNetworks learn the forward dynamics:
//   C_M: n(n+1)/2 outputs, the upper triangle of the symmetric M⁻¹ row by row
//        ((1,1), (1,2), …, (1,n), (2,2), …, (n,n); for n = 2: m11, m12, m22)
//   C_F: n outputs, −M⁻¹(V + G)
// Each control step, with z = [e1; e2] (2n), P from AᵀP + PA = −Q, A = [[0, I], [−G1, −G2]]:
//   u_w  = −Ĉ_F + q̈d − G1 e1 − G2 e2
//   u_ND = −α ‖u_w‖² BᵀPz
//   τ    = Ĉ_M⁻¹ (u_w + u_ND)                        (LDLᵀ solve; Ĉ_M ≻ 0 by the projection)
//   ε_F  = BᵀPz (n entries; ε4, ε5 for n = 2)
//   ε_M(i, j) = τ_j ε_F,i + τ_i ε_F,j  (i < j),   τ_i ε_F,i  (i = j)
// — the derivative of ε_Fᵀ Ĉ_M τ in the entry (i, j) of the upper triangle, which for n = 2 is
// SPEC §6's ε1 = τ1ε4, ε2 = τ2ε4 + τ1ε5, ε3 = τ2ε5. The weight step of each network (β, ν, γ per
// column, robust options per network) is CmacNetwork's, exactly as in ForwardCmac; g is the
// nominal model's M⁻¹ and −M⁻¹(V + G) at the measured state. Projection [E8]: C_M's step is
// applied only if Ĉ_M at this input after it has λ_min > pd_floor, checked by a Cholesky
// factorisation of Ĉ_M − pd_floor·I (LLᵀ exists iff that matrix is positive definite);
// `invertible`: only if |det Ĉ_M| ≥ pd_floorⁿ (the determinant of pd_floor·I; n = 2: the two-link
// pd_floor²); `none`: every step.
// Beyond the thesis, as on the two-link arm: Ĉ_F = g_F + C_F's output (cmac_f_model_prior) and
// Ĉ_M = M̂⁻¹ + C_M's output (cmac_m_model_prior; C_M then starts at 0, so Ĉ_M starts at M̂⁻¹).
// The update law is unchanged (∂Ĉ/∂ŵ = φ either way); the learning term γ(g − Ĉ) and the
// projection act on the sum.
//
// Against ForwardCmac on the two-link arm (tests/forward_cmac_n_test.cpp): the same torques and
// weights to ~1e-12 relative, not bit for bit — M⁻¹ and τ come from factorisations here, from the
// 2×2 adjugate there.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fdcmac/cmac/cmac.hpp"
#include "fdcmac/cmac/robust_update.hpp"
#include "fdcmac/control/cmac_network.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/control/forward_cmac_columns.hpp"
#include "fdcmac/control/cmac_signal_n.hpp"
#include "fdcmac/control/controller.hpp"
#include "fdcmac/control/trained_cells.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

// The most joints: C_M's n(n+1)/2 outputs within a CMAC's kCmacMaxOutputs.
inline constexpr int kForwardCmacMaxJoints = 7;
static_assert(kForwardCmacMaxJoints * (kForwardCmacMaxJoints + 1) / 2 <= kCmacMaxOutputs, "C_M must fit one CMAC");
constexpr int cmac_m_outputs(int joints) { return joints * (joints + 1) / 2; }
// Column of entry (i, j), 0 ≤ i ≤ j < n, in C_M's row-by-row upper triangle.
constexpr int upper_triangle_index(int i, int j, int joints) { return i * joints - i * (i - 1) / 2 + (j - i); }

// Fixed capacity, dynamic size: the per-step algebra allocates nothing.
using VecJ = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kForwardCmacMaxJoints, 1>;
using MatJ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kForwardCmacMaxJoints, kForwardCmacMaxJoints>;

// β, ν, γ per column: C_M's n(n+1)/2, then C_F's n.
struct ForwardCmacGainsN {
  std::vector<double> beta, nu, gamma;
};
// Table 4.1 method 1, 2 or 3 on n joints: every C_M column takes the preset's C_M value, every
// C_F column its C_F value (the presets are uniform within each network). Throws
// std::invalid_argument for another method or joints outside 1 … kForwardCmacMaxJoints.
ForwardCmacGainsN method_preset_n(int method, int joints);

struct CmacNetworkParamsN {
  std::vector<CmacSignalN> inputs;  // one per CMAC input dimension, in order
  CmacParams cmac;                  // domains and cells per input; outputs set by the controller
  RobustUpdateParams robust;        // off
};

struct ForwardCmacNParams {
  int joints = 2;
  MatX G1, G2;              // n×n; empty: 0.5·I
  double alpha = 0.01;
  MatX lyapunov_q;          // 2n×2n; empty: I
  ForwardCmacGainsN gains;  // empty: method_preset_n(3, joints)
  double pd_floor = 1e-2;   // 1/(kg·m²)
  bool leakage_active_only = false;
  bool feedforward = true;
  bool cmac_f_model_prior = false;
  bool cmac_m_model_prior = false;  // Ĉ_M = M̂⁻¹ + C_M's output (beyond the thesis)
  CmacMProjection projection = CmacMProjection::positive_definite;    // [E8]
  CmacFSupervision cmac_f_supervision = CmacFSupervision::corrected;  // [E3]
  long long learning_until = 0;   // learn in laps 1 … learning_until only; 0 throughout
  bool trained_fraction = false;  // the lap column cmac_m_trained_fraction (TrainedCells)
  double control_period = 1e-3;  // s
  CmacNetworkParamsN cmac_m, cmac_f;
  bool share_activation = true;  // performance only (as ForwardCmacParams::share_activation)
};

// A network of default inputs (default_joint_signal_names), domains and sizes on n joints.
CmacNetworkParamsN default_cmac_network_n(int joints);

class ForwardCmacN final : public ControllerN {
 public:
  // `model`: the nominal model of the estimate g (kept by reference: it must outlive this).
  // Throws std::invalid_argument for bad parameters — naming the first input whose joint is
  // beyond the arm's, or a size that is not the joint count's — and std::domain_error when A is
  // not Hurwitz.
  ForwardCmacN(std::shared_ptr<const ArmDynamics> model, const ForwardCmacNParams& params);
  ForwardCmacN(const ForwardCmacN&) = delete;
  ForwardCmacN& operator=(const ForwardCmacN&) = delete;

  VecX compute(const ControlInputN& in) override;

  void trace_columns(ColumnSink& out) const override;
  void lap_columns(ColumnSink& out) const override;
  void start_lap() override;
  std::optional<std::string> fault() const override;

  int joints() const { return n_; }
  const MatX& lyapunov_p() const { return P_; }
  const Cmac& cmac_m() const { return cm_->cmac(); }
  const Cmac& cmac_f() const { return cf_->cmac(); }
  std::uint64_t projection_rejections() const { return counts_.rejections_total; }
  bool shares_activation() const { return share_; }

  // The quantities of the last compute(): for tests and diagnostics.
  struct StepTerms {
    VecJ e1, e2, u_w, u_nd, tau, zPB;  // zPB = BᵀPz = ε_F
    std::vector<double> epsilon, g, y;  // per column: C_M's, then C_F's
    std::vector<double> target;         // the learning term's g: g, with C_F's supervision target [E3]
    std::vector<double> cm_network;     // C_M's own output (without the model prior)
    double phi_m_sq = 0.0, phi_f_sq = 0.0;
    bool rejected = false;
    double z_norm = 0.0;
  };
  const StepTerms& last_step() const { return terms_; }

 private:
  VecJ control_law(const ControlInputN& in, const double* ym, const double* yf);
  bool projection_rejects() const;
  ForwardCmacTraceTerms trace_terms() const;

  std::shared_ptr<const ArmDynamics> model_;
  ForwardCmacNParams params_;
  int n_, nm_;  // joints, C_M outputs
  MatJ G1_, G2_;
  MatX P_;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kForwardCmacMaxJoints, 2 * kForwardCmacMaxJoints> PBt_;
  std::unique_ptr<CmacNetwork> cm_, cf_;  // stable addresses: C_F may read C_M's activation
  bool share_ = false;
  StepTerms terms_;
  ForwardCmacCounts counts_;
  bool non_finite_ = false;
  long long lap_ = 0;
  double eta_norm_cm_sum_lap_ = 0.0, learning_norm_cm_sum_lap_ = 0.0;  // Fig 5.3 norms over the lap
  std::optional<TrainedCells> trained_m_;                             // with params.trained_fraction
};

}  // namespace fdcmac
