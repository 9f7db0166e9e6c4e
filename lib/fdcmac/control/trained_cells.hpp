// TrainedCells: how much of what a CMAC addresses in this lap it had already learned. Per table
// row a state — never updated, updated in an earlier lap, first updated in this lap — and per
// lap the fraction, over control steps and active layers, of active rows updated in an earlier
// lap. On a path the network has never run, it says how much of the new path's cells the old
// path trained (the generalization study, issue 13). O(Q) per step; O(rows) per lap.
#pragma once

#include <cstdint>
#include <vector>

#include "fdcmac/cmac/cmac.hpp"

namespace fdcmac {

class TrainedCells {
 public:
  explicit TrainedCells(std::size_t rows) : state_(rows, kNever) {}

  // One control step's activation; `learned`: its rows were updated in this step.
  void visit(const CmacActivation& a, bool learned) {
    for (int l = 0; l < a.count; ++l) {
      std::uint8_t& s = state_[a.row[static_cast<std::size_t>(l)]];
      if (s == kEarlier) ++hits_;
      if (learned && s == kNever) s = kThisLap;
      ++visits_;
    }
  }
  void start_lap();
  // Fraction of this lap's active rows updated in an earlier lap (0 when no step yet).
  double fraction() const { return visits_ > 0 ? static_cast<double>(hits_) / static_cast<double>(visits_) : 0.0; }

 private:
  static constexpr std::uint8_t kNever = 0, kEarlier = 1, kThisLap = 2;
  std::vector<std::uint8_t> state_;
  std::uint64_t hits_ = 0, visits_ = 0;
};

}  // namespace fdcmac
