// The random disturbance's shared evaluations (model/disturbance_tape.hpp): a torque that asks
// the recorded times replays them bit for bit, one that asks other times computes exactly what
// a torque of its own would.
#include "fdcmac/model/disturbance_tape.hpp"

#include <vector>

#include <catch2/catch.hpp>

#include "fdcmac/model/disturbance.hpp"

using namespace fdcmac;

TEST_CASE("disturbance tape: a replay is the recording, and leaving it is a torque computed alone, bit for bit", "[plant]") {
  DisturbanceParams p;
  p.type = DisturbanceParams::Type::random;
  p.std_dev = Vec2(0.3, 0.1);
  p.components = 16;
  p.seed = 0x7a9e0001;  // a realisation no other test uses: the first torque of it records
  const double dt = 1e-3;
  // The times of 3 000 plant steps (the recorder's t, RK4's t + dt/2 twice and t + dt), then a
  // jump back and 500 more steps.
  std::vector<double> times;
  for (int k = 0; k < 3000; ++k) {
    for (double ts : {k * dt, k * dt + dt / 2, k * dt + dt / 2, k * dt + dt}) times.push_back(ts);
  }
  std::vector<double> deviating(times.begin(), times.begin() + 4000);
  for (int k = 0; k < 500; ++k) {
    for (double ts : {0.3 + k * dt, 0.3 + k * dt + dt / 2, 0.3 + k * dt + dt}) deviating.push_back(ts);
  }
  std::vector<Vec2> recorded, alone;
  {
    const Disturbance recorder(p);   // the first: records
    const Disturbance computing(p);  // the recording is not published yet: computes by itself
    for (double t : times) recorded.push_back(recorder(t));
    for (double t : deviating) alone.push_back(computing(t));
  }  // published
  const Disturbance replaying(p), leaving(p);
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (!(replaying(times[i]) == recorded[i])) FAIL("replay differs at " << i);
  }
  for (std::size_t i = 0; i < deviating.size(); ++i) {
    if (!(leaving(deviating[i]) == alone[i])) FAIL("the torque leaving the tape differs at " << i);
  }
  // And both agree with the prefix the two shared.
  for (std::size_t i = 0; i < 4000; ++i) CHECK((recorded[i] == alone[i]));
  // Another deviation of the realisation replays the same sums, scaled.
  p.std_dev = Vec2(0.6, 0.2);
  const Disturbance doubled(p);
  for (std::size_t i = 0; i < 400; ++i) CHECK((doubled(times[i]) == Vec2(2.0 * recorded[i](0), 2.0 * recorded[i](1))));
}
