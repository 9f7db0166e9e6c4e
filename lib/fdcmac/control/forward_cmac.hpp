// The forward-dynamics CMAC controller: the thesis's contribution (eq. 7.2.0.15 with nonlinear
// damping, weight update eq. 2.5.0.19 / 4.3.1.2; SPEC §6 with §4, §5 and errata E2–E5, E8–E10).
//
// Two CMACs learn the forward dynamics online: C_M (3 outputs: m11, m12, m22 of the symmetric
// M⁻¹) and C_F (2 outputs: −M⁻¹V) [E4]. Each control step, with z = [e1; e2]:
//   u_w  = −Ĉ_F + q̈d − G1 e1 − G2 e2                  [E2]
//   u_ND = −α ‖u_w‖² Bᵀ P z                           (nonlinear damping)
//   τ    = Ĉ_M⁻¹ (u_w + u_ND)
//   [ε4 ε5] = zᵀ P B,  ε1 = τ1 ε4,  ε2 = τ2 ε4 + τ1 ε5,  ε3 = τ2 ε5      (eq. 7.2.0.21–22) [E5][E9]
//   ŵ̇_i = β_i (φ ε_i − ν_i ŵ_i + γ_i φ (g_i − φᵀ ŵ_i)),  φ = φ_M (i ≤ 3), φ_F (i = 4, 5)
// where g_1..3 is the nominal model's M⁻¹ and g_4,5 its −M⁻¹V at the measured state [E3], and
// P solves AᵀP + PA = −Q with A = [[0, I], [−G1, −G2]] [E1]. Weights advance by explicit Euler
// once per control period Tc (SPEC §3): ŵ ← (1 − Tc β ν) ŵ + φ · Tc β (ε + γ (g − φᵀŵ)).
// The leakage −ν ŵ acts on the whole column (every row), in O(1) per step through the CMAC's
// lazy column scale; `leakage_active_only` restricts it to the Q active rows. Projection [E8]:
// the C_M step is applied only if the updated Ĉ_M at the current input stays symmetric
// positive definite with λ_min ≥ pd_floor; otherwise C_M is left unchanged this step and the
// rejection is counted. One activation per network per step serves evaluation and update; when
// C_M and C_F have the same signals and addressing (the defaults: all ten signals, same domains,
// cells, layers and table) their activations are identical, so C_M's serves both (weights stay
// two tables; C_F's addressing statistics are taken from C_M's) — the results are bit for bit
// those of two activations.
// Beyond the thesis, each network can add e-modification, a deadzone and weight smoothing
// (robust_update.hpp, docs/cmac.md §8); all are off by default. Each network — its CMAC,
// activation, weight step, robust modifications and lap statistics — is a CmacNetwork
// (cmac_network.hpp); compute() is the control law (SPEC §6), then the weight step of both
// networks, then the projection of C_M's step.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fdcmac/cmac/cmac.hpp"
#include "fdcmac/control/cmac_network.hpp"
#include "fdcmac/control/forward_cmac_columns.hpp"
#include "fdcmac/control/trained_cells.hpp"
#include "fdcmac/control/controller.hpp"
#include "fdcmac/control/forward_model_view.hpp"
#include "fdcmac/model/arm.hpp"

namespace fdcmac {

// Weight-update coefficients of the five columns (Table 4.1).
struct ForwardCmacGains {
  std::array<double, 5> beta{};
  std::array<double, 5> nu{};
  std::array<double, 5> gamma{};
};
// Table 4.1 presets: method 1 (state error only), 2 (model estimate for both), 3 (proposed:
// model estimate for C_M, state error for C_F). Throws std::invalid_argument for other values.
ForwardCmacGains method_preset(int method);

// Which C_M steps the projection admits (ch. 4.1, [E8]): the step is applied only if the
// updated Ĉ_M at this input is positive definite with λ_min ≥ pd_floor (this project's
// strengthening), or only invertible with |det Ĉ_M| ≥ pd_floor² (ch. 4.1 as printed: "only
// updated if the result is not a singular matrix"), or always.
enum class CmacMProjection { positive_definite, invertible, none };
// The learning term of C_F (columns 4, 5) [E3]: `corrected` +γφ(g − φᵀŵ) with g = −M̂⁻¹V, the
// uniform form of every column; `printed_sign` −γφ(g − φᵀŵ), the sign of eq. 5.2.0.4–5 as
// printed with the same g (φᵀŵ runs away from g); `printed_target` +γφ(g′ − φᵀŵ) with the
// printed g′ = +M̂⁻¹V (C_F learns the wrong sign, so −Ĉ_F doubles V instead of cancelling it).
enum class CmacFSupervision { corrected, printed_sign, printed_target };

struct ForwardCmacParams {
  Mat2 G1 = 0.5 * Mat2::Identity();
  Mat2 G2 = 0.5 * Mat2::Identity();
  double alpha = 0.01;
  Mat4 lyapunov_q = Mat4::Identity();
  ForwardCmacGains gains = method_preset(3);
  double pd_floor = 1e-2;             // 1/(kg·m²): least eigenvalue Ĉ_M may take
  CmacMProjection projection = CmacMProjection::positive_definite;
  CmacFSupervision cmac_f_supervision = CmacFSupervision::corrected;
  bool leakage_active_only = false;   // false: leakage on the whole table (SPEC §6)
  bool feedforward = true;            // include q̈d in u_w (SPEC §7)
  // Beyond the thesis: Ĉ_F = g4,5 (the model estimate of −M⁻¹(V + G)) + C_F's output, so C_F
  // starts from the model and learns its residual; the thesis's Ĉ_F = C_F's output when false.
  bool cmac_f_model_prior = false;
  // Beyond the thesis: Ĉ_M = g1–3 (the model estimate M̂⁻¹) + C_M's output, C_M starting at 0.
  bool cmac_m_model_prior = false;
  double control_period = 1e-3;       // s: Tc, the Euler step of the weights
  // Beyond the thesis: learn in laps 1 … learning_until only, then freeze both networks (no
  // weight step, no leakage, no projection); 0 learns throughout.
  long long learning_until = 0;
  // Beyond the thesis: report per lap the fraction of C_M's active rows trained in an earlier
  // lap (TrainedCells, column cmac_m_trained_fraction).
  bool trained_fraction = false;
  CmacNetworkParams cmac_m;           // 3 outputs
  CmacNetworkParams cmac_f;           // 2 outputs
  // Performance only, not a config key: compute one activation for both networks when their
  // inputs and addressing are equal (shares_activation()). Tests switch it off to compare.
  bool share_activation = true;
};

class ForwardCmac final : public Controller, public ForwardModelSource {
 public:
  // `model` is the nominal model that gives the estimate g. Throws std::invalid_argument for
  // bad parameters and std::domain_error when A is not Hurwitz (from the Lyapunov solver).
  ForwardCmac(const Arm& model, const ForwardCmacParams& params);
  ForwardCmac(const ForwardCmac&) = delete;  // C_F may use C_M's activation by reference
  ForwardCmac& operator=(const ForwardCmac&) = delete;

  Vec2 compute(const ControlInput& in) override;

  void trace_columns(ColumnSink& out) const override;
  void lap_columns(ColumnSink& out) const override;
  void start_lap() override;
  const ForwardModelView& forward_model() const override { return view_; }
  std::optional<std::string> fault() const override;

  const Mat4& lyapunov_p() const { return P_; }
  const Cmac& cmac_m() const { return cm_.cmac(); }
  const Cmac& cmac_f() const { return cf_.cmac(); }
  std::uint64_t projection_rejections() const { return counts_.rejections_total; }
  // C_M's activation also serves C_F (share_activation and equal inputs and addressing).
  bool shares_activation() const { return share_; }

  // The quantities of the last compute(), for tests and diagnostics.
  struct StepTerms {
    Vec2 e1, e2, u_w, u_nd, tau;
    Vec2 zPB;                        // [ε4 ε5]
    std::array<double, 5> epsilon{}; // ε1..ε5
    std::array<double, 5> g{};       // model estimate
    std::array<double, 2> target{};  // C_F's supervision target: g4,5 (or +M̂⁻¹V, printed_target)
    std::array<double, 5> y{};       // network outputs before the update (Ĉ_M, Ĉ_F: with a prior, the sum)
    std::array<double, 3> cm_network{};  // C_M's own output (y1–3 without cmac_m_model_prior's M̂⁻¹)
    double phi_m_sq = 0.0, phi_f_sq = 0.0;  // Σφ² of each network
    bool rejected = false;
    // Robust modifications, per network [C_M, C_F]:
    double z_norm = 0.0;                   // ‖z‖
    std::array<bool, 2> in_deadzone{};     // ‖z‖ < d0: φε and the e-modification were off
    std::array<double, 2> emod_nu{};       // ν_e‖z‖ applied (0 when off or in the deadzone)
  };
  const StepTerms& last_step() const { return terms_; }

 private:
  // SPEC §6 with [E2], [E3], [E5], [E9]: fills terms_ (all but the weight step's) and view_ from
  // the network outputs ym (C_M) and yf (C_F); returns τ.
  Vec2 control_law(const ControlInput& in, const double* ym, const double* yf);
  // Projection [E8]: whether C_M's prepared step leaves Ĉ_M at this input outside what
  // params_.projection admits (≻ pd_floor·I, or |det| ≥ pd_floor²).
  bool projection_rejects() const;
  // This step's terms for the Fig 5.3 norms (`target` holds each column's learning target).
  ForwardCmacTraceTerms trace_terms(std::array<double, 5>& target) const;

  Arm model_;
  ForwardCmacParams params_;
  Mat4 P_;
  Eigen::Matrix<double, 2, 4> PBt_;  // (P B)ᵀ: zᵀPB = (PBt_ z)ᵀ
  CmacNetwork cm_, cf_;
  bool share_ = false;
  StepTerms terms_;
  ForwardModelView view_;
  ForwardCmacCounts counts_;
  double eta_norm_cm_sum_lap_ = 0.0, learning_norm_cm_sum_lap_ = 0.0;  // Fig 5.3's terms, summed over the lap
  std::optional<TrainedCells> trained_m_;  // with params.trained_fraction
  long long lap_ = 0;  // the current lap: start_lap() is called before lap 1 and after every lap
  bool non_finite_ = false;
};

}  // namespace fdcmac
