// The forward-dynamics CMAC controller: the thesis's contribution (eq. 7.2.0.15 with nonlinear
// damping, weight update eq. 2.5.0.19 / 4.3.1.2; SPEC §6 with §4, §5 and errata E2–E5, E8–E10),
// written once for every arm model type (model/arm_model.hpp): ForwardCmac on the two-link arm,
// ForwardCmacT<ArmDynamics> on a chain of n joints (issue 15 item 5).
//
// Two CMACs learn the forward dynamics online [E4]: C_M (n(n+1)/2 outputs: the upper triangle of
// the symmetric M⁻¹ row by row, (1,1), (1,2), …, (n,n); two joints: m11, m12, m22) and C_F (n
// outputs: −M⁻¹(V + G); −M⁻¹V without gravity). Each control step, with z = [e1; e2]:
//   u_w  = −Ĉ_F + q̈d − G1 e1 − G2 e2                  [E2]
//   u_ND = −α ‖u_w‖² Bᵀ P z                           (nonlinear damping)
//   τ    = Ĉ_M⁻¹ (u_w + u_ND)                         (spd_solve: the 2×2 adjugate, or LDLᵀ)
//   ε_F  = Bᵀ P z (two joints: [ε4 ε5] = zᵀPB)        [E9]
//   ε_M(i, j) = τ_j ε_F,i + τ_i ε_F,j (i < j),  τ_i ε_F,i (i = j)
//        — the derivative of ε_Fᵀ Ĉ_M τ in entry (i, j); two joints: ε1 = τ1 ε4, ε2 = τ2 ε4 + τ1 ε5,
//        ε3 = τ2 ε5 (eq. 7.2.0.21–22) [E5]
//   ŵ̇_i = β_i (φ ε_i − ν_i ŵ_i + γ_i φ (g_i − φᵀ ŵ_i)),  φ = φ_M (C_M's columns), φ_F (C_F's)
// where g is the nominal model's M⁻¹ and −M⁻¹(V + G) at the measured state [E3], and
// P solves AᵀP + PA = −Q with A = [[0, I], [−G1, −G2]] [E1]. The model's arithmetic is its own
// (control/small_linalg.hpp): on the two-link arm the adjugate, the closed-form 2×2 eigenvalue
// and determinant and Arm's sincos memo, so its runs are the thesis's bit for bit; on a chain
// LDLᵀ, LLᵀ and LU. Weights advance by explicit Euler
// once per control period Tc (SPEC §3): ŵ ← (1 − Tc β ν) ŵ + φ · Tc β (ε + γ (g − φᵀŵ)).
// The leakage −ν ŵ acts on the whole column (every row), in O(1) per step through the CMAC's
// lazy column scale; `leakage_active_only` restricts it to the Q active rows. Projection [E8]:
// the C_M step is applied only if the updated Ĉ_M at the current input stays symmetric
// positive definite with λ_min ≥ pd_floor (on a chain: a Cholesky factor of Ĉ_M − pd_floor·I
// exists, λ_min > pd_floor); `invertible`: |det Ĉ_M| ≥ pd_floorⁿ; otherwise C_M is left unchanged this step and the
// rejection is counted. One activation per network per step serves evaluation and update; when
// C_M and C_F have the same signals and addressing (the defaults: all ten signals, same domains,
// cells, layers and table) their activations are identical, so C_M's serves both (weights stay
// two tables; C_F's addressing statistics are taken from C_M's) — the results are bit for bit
// those of two activations.
// Instantiated for Arm (forward_cmac_two_link.cpp, outside the unity batches: the hot path) and
// ArmDynamics (forward_cmac_serial.cpp); the definitions are in forward_cmac_impl.hpp.
// Beyond the thesis, each network can add e-modification, a deadzone and weight smoothing
// (robust_update.hpp, docs/cmac.md §8); all are off by default. Each network — its CMAC,
// activation, weight step, robust modifications and lap statistics — is a CmacNetwork
// (cmac_network.hpp); compute() is the control law (SPEC §6), then the weight step of both
// networks, then the projection of C_M's step.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "fdcmac/cmac/cmac.hpp"
#include "fdcmac/control/cmac_network.hpp"
#include "fdcmac/control/cmac_signal.hpp"
#include "fdcmac/control/controller.hpp"
#include "fdcmac/control/forward_cmac_columns.hpp"
#include "fdcmac/control/forward_model_view.hpp"
#include "fdcmac/control/small_linalg.hpp"
#include "fdcmac/control/trained_cells.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_model.hpp"

namespace fdcmac {

// The most joints: C_M's n(n+1)/2 outputs within a CMAC's kCmacMaxOutputs.
inline constexpr int kForwardCmacMaxJoints = kSmallMaxJoints;
static_assert(upper_triangle_size(kForwardCmacMaxJoints) <= kCmacMaxOutputs, "C_M must fit one CMAC");
constexpr int cmac_m_outputs(int joints) { return upper_triangle_size(joints); }

// Weight-update coefficients per column: C_M's n(n+1)/2, then C_F's n (Table 4.1's five columns
// on two joints).
struct ForwardCmacGains {
  std::vector<double> beta, nu, gamma;
};
// Table 4.1 presets: method 1 (state error only), 2 (model estimate for both), 3 (proposed:
// model estimate for C_M, state error for C_F), on `joints` joints: every C_M column takes the
// preset's C_M value, every C_F column its C_F value (the presets are uniform within each
// network). Throws std::invalid_argument for another method or joints outside
// 1 … kForwardCmacMaxJoints.
ForwardCmacGains method_preset(int method, int joints = 2);

// Which C_M steps the projection admits (ch. 4.1, [E8]): the step is applied only if the
// updated Ĉ_M at this input is positive definite with λ_min ≥ pd_floor (this project's
// strengthening), or only invertible with |det Ĉ_M| ≥ pd_floorⁿ (ch. 4.1 as printed: "only
// updated if the result is not a singular matrix"), or always.
enum class CmacMProjection { positive_definite, invertible, none };
// The learning term of C_F [E3]: `corrected` +γφ(g − φᵀŵ) with g = −M̂⁻¹V, the uniform form of
// every column; `printed_sign` −γφ(g − φᵀŵ), the sign of eq. 5.2.0.4–5 as printed with the same
// g (φᵀŵ runs away from g); `printed_target` +γφ(g′ − φᵀŵ) with the printed g′ = +M̂⁻¹V (C_F
// learns the wrong sign, so −Ĉ_F doubles V instead of cancelling it).
enum class CmacFSupervision { corrected, printed_sign, printed_target };

// The per-step algebra's types on each model: the two-link arm's fixed sizes (today's Eigen
// kernels, so the thesis's bits), a chain's fixed capacity (no allocation per step).
template <class Model>
struct ForwardCmacTypes;
template <>
struct ForwardCmacTypes<Arm> {
  using Vec = Vec2;
  using ParamMat = Mat2;                         // G1, G2 as given
  using Mat = Mat2;                              // G1, G2 in the step
  using StateMat = Mat4;                         // Q, P
  using ErrorVec = Vec4;                         // z
  using PBt = Eigen::Matrix<double, 2, 4>;       // (PB)ᵀ
  using Columns = std::array<double, 5>;         // per column: C_M's 3, C_F's 2
  using CmColumns = std::array<double, 3>;       // C_M's
  using ModelHandle = Arm;                       // the nominal model, held by value
};
template <>
struct ForwardCmacTypes<ArmDynamics> {
  using Vec = VecJ;
  using ParamMat = MatX;
  using Mat = MatJ;
  using StateMat = MatX;
  using ErrorVec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 2 * kSmallMaxJoints, 1>;
  using PBt = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kSmallMaxJoints, 2 * kSmallMaxJoints>;
  using Columns = std::vector<double>;
  using CmColumns = std::vector<double>;
  using ModelHandle = std::shared_ptr<const ArmDynamics>;  // shared: it must outlive the controller
};

template <class Model>
struct ForwardCmacParamsT {
  using Mat = typename ForwardCmacTypes<Model>::ParamMat;
  using StateMat = typename ForwardCmacTypes<Model>::StateMat;
  int joints = 2;                     // the model's joint count (checked against it)
  // Two joints: 0.5·I and I; on a chain an empty matrix means 0.5·I (n×n) and I (2n×2n).
  Mat G1 = default_gain();
  Mat G2 = default_gain();
  double alpha = 0.01;
  StateMat lyapunov_q = default_q();
  ForwardCmacGains gains = default_gains();  // a chain's empty: method_preset(3, joints)
  double pd_floor = 1e-2;             // 1/(kg·m²): least eigenvalue Ĉ_M may take
  CmacMProjection projection = CmacMProjection::positive_definite;
  CmacFSupervision cmac_f_supervision = CmacFSupervision::corrected;
  bool leakage_active_only = false;   // false: leakage on the whole table (SPEC §6)
  bool feedforward = true;            // include q̈d in u_w (SPEC §7)
  // Beyond the thesis: Ĉ_F = g_F (the model estimate of −M⁻¹(V + G)) + C_F's output, so C_F
  // starts from the model and learns its residual; the thesis's Ĉ_F = C_F's output when false.
  bool cmac_f_model_prior = false;
  // Beyond the thesis: Ĉ_M = g_M (the model estimate M̂⁻¹) + C_M's output, C_M starting at 0.
  bool cmac_m_model_prior = false;
  double control_period = 1e-3;       // s: Tc, the Euler step of the weights
  // Beyond the thesis: learn in laps 1 … learning_until only, then freeze both networks (no
  // weight step, no leakage, no projection); 0 learns throughout.
  long long learning_until = 0;
  // Beyond the thesis: report per lap the fraction of C_M's active rows trained in an earlier
  // lap (TrainedCells, column cmac_m_trained_fraction).
  bool trained_fraction = false;
  CmacNetworkParams cmac_m;           // n(n+1)/2 outputs
  CmacNetworkParams cmac_f;           // n outputs
  // Performance only, not a config key: compute one activation for both networks when their
  // inputs and addressing are equal (shares_activation()). Tests switch it off to compare.
  bool share_activation = true;

 private:
  static constexpr bool kFixed = ArmTraits<Model>::kJoints != Eigen::Dynamic;
  static Mat default_gain() {
    if constexpr (kFixed) return 0.5 * Mat::Identity();
    else return Mat();
  }
  static StateMat default_q() {
    if constexpr (kFixed) return StateMat::Identity();
    else return StateMat();
  }
  static ForwardCmacGains default_gains() {
    if constexpr (kFixed) return method_preset(3, ArmTraits<Model>::kJoints);
    else return ForwardCmacGains{};
  }
};

template <class Model>
class ForwardCmacT final : public ControllerT<Model>, public ForwardModelSourceT<Model> {
 public:
  using Types = ForwardCmacTypes<Model>;
  using Vec = typename Types::Vec;
  using Params = ForwardCmacParamsT<Model>;
  using Columns = typename Types::Columns;
  using ModelHandle = typename Types::ModelHandle;

  // `model` is the nominal model that gives the estimate g. Throws std::invalid_argument for
  // bad parameters — naming the first input whose joint is beyond the arm's, or a size that is
  // not the joint count's — and std::domain_error when A is not Hurwitz (from the Lyapunov
  // solver).
  ForwardCmacT(ModelHandle model, const Params& params);
  ForwardCmacT(const ForwardCmacT&) = delete;  // C_F may use C_M's activation by reference
  ForwardCmacT& operator=(const ForwardCmacT&) = delete;

  ArmVec<Model> compute(const ControlInputT<Model>& in) override;

  void trace_columns(ColumnSink& out) const override;
  void lap_columns(ColumnSink& out) const override;
  void start_lap() override;
  const ForwardModelViewT<Model>& forward_model() const override { return view_; }

  int joints() const { return n_; }
  const typename Types::StateMat& lyapunov_p() const { return P_; }
  const Cmac& cmac_m() const { return cm_.cmac(); }
  const Cmac& cmac_f() const { return cf_.cmac(); }
  std::uint64_t projection_rejections() const { return counts_.rejections_total; }
  // C_M's activation also serves C_F (share_activation and equal inputs and addressing).
  bool shares_activation() const { return share_; }

  // The quantities of the last compute(), for tests and diagnostics. Per column: C_M's
  // n(n+1)/2, then C_F's n.
  struct StepTerms {
    Vec e1, e2, u_w, u_nd, tau;
    Vec zPB;                         // ε_F = BᵀPz (two joints: [ε4 ε5])
    Columns epsilon{};               // ε
    Columns g{};                     // model estimate
    Columns target{};                // the learning term's g: g, with C_F's supervision target [E3]
    Columns y{};                     // network outputs before the update (Ĉ_M, Ĉ_F: with a prior, the sum)
    typename Types::CmColumns cm_network{};  // C_M's own output (without cmac_m_model_prior's M̂⁻¹)
    double phi_m_sq = 0.0, phi_f_sq = 0.0;   // Σφ² of each network
    bool rejected = false;
    // Robust modifications, per network [C_M, C_F]:
    double z_norm = 0.0;                   // ‖z‖
    std::array<bool, 2> in_deadzone{};     // ‖z‖ < d0: φε and the e-modification were off
    std::array<double, 2> emod_nu{};       // ν_e‖z‖ applied (0 when off or in the deadzone)
  };
  const StepTerms& last_step() const { return terms_; }

 private:
  static constexpr int kJoints = ArmTraits<Model>::kJoints;
  // The joint count, a constant on the two-link arm (so its loops unroll).
  int n() const { return kJoints == Eigen::Dynamic ? n_ : kJoints; }
  int nm() const { return kJoints == Eigen::Dynamic ? nm_ : upper_triangle_size(kJoints); }
  const Model& model() const;
  // SPEC §6 with [E2], [E3], [E5], [E9]: fills terms_ (all but the weight step's) and view_ from
  // the network outputs ym (C_M) and yf (C_F); returns τ.
  Vec control_law(const ControlInputT<Model>& in, const double* ym, const double* yf);
  // Projection [E8]: whether C_M's prepared step leaves Ĉ_M at this input outside what
  // params_.projection admits (λ_min ≥ pd_floor, or |det| ≥ pd_floorⁿ).
  bool projection_rejects() const;
  ForwardCmacTraceTerms trace_terms() const;

  ModelHandle model_;
  Params params_;
  int n_, nm_;  // joints, C_M's outputs
  typename Types::Mat G1_, G2_;
  typename Types::StateMat P_;
  typename Types::PBt PBt_;  // (P B)ᵀ: zᵀPB = (PBt_ z)ᵀ
  CmacNetwork cm_, cf_;  // not copied or moved: C_F may read C_M's activation by reference
  bool share_ = false;
  StepTerms terms_;
  ForwardModelViewT<Model> view_;
  ForwardCmacCounts counts_;
  double eta_norm_cm_sum_lap_ = 0.0, learning_norm_cm_sum_lap_ = 0.0;  // Fig 5.3's terms, summed over the lap
  std::optional<TrainedCells> trained_m_;  // with params.trained_fraction
  long long lap_ = 0;  // the current lap: start_lap() is called before lap 1 and after every lap
};

using ForwardCmacParams = ForwardCmacParamsT<Arm>;
using ForwardCmac = ForwardCmacT<Arm>;

extern template class ForwardCmacT<Arm>;
extern template class ForwardCmacT<ArmDynamics>;

}  // namespace fdcmac
