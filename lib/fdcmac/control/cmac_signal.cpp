#include "fdcmac/control/cmac_signal.hpp"

#include <cctype>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/cmac/cmac.hpp"

namespace fdcmac {
namespace {

// Name = prefix + joint number + suffix, per kind.
struct KindSpelling {
  CmacSignalKind kind;
  const char* prefix;
  const char* suffix;
};
// Longest prefix first, so "ddq3d" is not read as "dq…".
constexpr KindSpelling kSpellings[kCmacSignalKinds] = {
    {CmacSignalKind::ddqd, "ddq", "d"}, {CmacSignalKind::dqd, "dq", "d"}, {CmacSignalKind::dq, "dq", ""},
    {CmacSignalKind::qd, "q", "d"},     {CmacSignalKind::q, "q", ""}};

const KindSpelling& spelling(CmacSignalKind kind) {
  for (const auto& s : kSpellings) {
    if (s.kind == kind) return s;
  }
  return kSpellings[4];
}

}  // namespace

std::string joint_signal_name(const CmacSignal& s) {
  const KindSpelling& sp = spelling(s.kind);
  return std::string(sp.prefix) + std::to_string(s.joint) + sp.suffix;
}

std::optional<CmacSignal> parse_joint_signal(const std::string& name) {
  for (const auto& sp : kSpellings) {
    const std::string prefix = sp.prefix, suffix = sp.suffix;
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
    if (name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (digits.size() > 4 || digits[0] == '0') continue;  // no leading zeros: one name per signal
    bool all_digits = true;
    for (char c : digits) all_digits = all_digits && std::isdigit(static_cast<unsigned char>(c)) != 0;
    if (!all_digits) continue;
    return CmacSignal{sp.kind, std::stoi(digits)};
  }
  return std::nullopt;
}

std::vector<std::string> all_joint_signal_names(int joints) {
  std::vector<std::string> names;
  for (int kind = 0; kind < kCmacSignalKinds; ++kind) {
    for (int k = 1; k <= joints; ++k) names.push_back(joint_signal_name({static_cast<CmacSignalKind>(kind), k}));
  }
  return names;
}

std::vector<std::string> default_joint_signal_names(int joints) {
  std::vector<std::string> names = all_joint_signal_names(joints);
  if (kCmacSignalKinds * joints > kCmacMaxInputs) names.resize(static_cast<std::size_t>(2 * joints));  // q, dq
  return names;
}

std::pair<double, double> default_joint_signal_domain(const CmacSignal& s, int joints) {
  if (s.kind != CmacSignalKind::q && s.kind != CmacSignalKind::qd) return {-1.0, 1.0};
  if (joints == 2) return s.joint == 1 ? std::pair<double, double>{0.0, M_PI} : std::pair<double, double>{-M_PI, 0.0};
  return {-M_PI, M_PI};
}

void joint_signal_values(const ControlInputT<ArmDynamics>& in, double* out) {
  const auto n = in.q.size();
  const VecX* kinds[kCmacSignalKinds] = {&in.q, &in.dq, &in.ref.q, &in.ref.dq, &in.ref.ddq};
  for (int kind = 0; kind < kCmacSignalKinds; ++kind) {
    const VecX& v = *kinds[kind];
    for (Eigen::Index k = 0; k < n; ++k) out[kind * n + k] = v(k);
  }
}

std::vector<int> joint_signal_indices(const std::vector<CmacSignal>& signals, int joints, const char* which) {
  std::vector<int> index;
  for (const CmacSignal& s : signals) {
    if (s.joint < 1 || s.joint > joints) {
      throw std::invalid_argument(fmt::format("ForwardCmac: {} input '{}' names joint {}, but the arm has {} joints (1 … {})",
                                              which, joint_signal_name(s), s.joint, joints, joints));
    }
    index.push_back(joint_signal_index(s, joints));
  }
  return index;
}

}  // namespace fdcmac
