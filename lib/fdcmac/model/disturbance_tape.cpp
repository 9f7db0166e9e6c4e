#include "fdcmac/model/disturbance_tape.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <mutex>
#include <utility>

#include <fmt/format.h>

namespace fdcmac {
namespace {

struct Tapes {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<const RandomTape>> kept;
  std::deque<std::string> published;  // the kept keys, oldest first
  std::map<std::string, bool> recording;
};

Tapes& tapes() {
  static Tapes t;
  return t;
}

}  // namespace

std::string disturbance_tape_key(std::uint64_t seed, double bandwidth, int components, int joints) {
  return fmt::format("{}/{:a}/{}/{}", seed, bandwidth, components, joints);
}

std::string normals_tape_key(std::uint64_t seed) { return fmt::format("normals/{}", seed); }

RandomTapeUse use_random_tape(const std::string& key) {
  Tapes& all = tapes();
  std::lock_guard<std::mutex> lock(all.mutex);
  RandomTapeUse use;
  if (const auto it = all.kept.find(key); it != all.kept.end()) {
    use.replay = it->second;
  } else if (!all.recording[key]) {
    all.recording[key] = true;
    use.record = std::make_shared<RandomTape>();
  }
  return use;
}

void publish_random_tape(const std::string& key, std::shared_ptr<RandomTape> tape) {
  Tapes& all = tapes();
  std::lock_guard<std::mutex> lock(all.mutex);
  all.recording.erase(key);
  if (!tape || tape->values.empty()) return;
  const auto it = all.kept.find(key);
  if (it != all.kept.end()) {
    if (it->second->values.size() >= tape->values.size()) return;
    it->second = std::move(tape);
    return;
  }
  all.kept.emplace(key, std::move(tape));
  all.published.push_back(key);
  while (all.published.size() > static_cast<std::size_t>(kKeptTapes)) {
    all.kept.erase(all.published.front());
    all.published.pop_front();
  }
}

}  // namespace fdcmac
