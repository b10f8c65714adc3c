// Change indication: a 60 s run (12 000 ticks) hashed bit for bit. Any change of the model's
// arithmetic changes the hash; update tests/golden/model_60s_*.fnv1a only in a commit that says why.
// The same run is checked on aarch64 and a Cortex-M7 by scripts/cross-check.sh.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

#include "cross/model_golden_run.hpp"
#include "derail/model/parameter_sets.hpp"
#include "derail/model/vehicle.hpp"

using namespace derail::model;

namespace {
// The run itself is shared with the cross-target programs (tests/cross), so the two cannot drift.
std::uint64_t run_hash(CreepLaw law) {
  VehicleParams p = default_high_speed_vehicle();
  p.creep_law = law;
  Vehicle v(p);
  return derail::cross::golden_run_hash(v);
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string golden(const std::string& name) {
  std::ifstream f(std::string(DERAIL_GOLDEN_DIR) + "/" + name);
  std::string line;
  std::getline(f, line);
  return line;
}
}  // namespace

TEST(GoldenHash, SameInputsSameBitsRunAfterRun) {
  EXPECT_EQ(run_hash(CreepLaw::heuristic), run_hash(CreepLaw::heuristic));
}

TEST(GoldenHash, Heuristic60sRunMatchesCommittedHash) {
  EXPECT_EQ(hex(run_hash(CreepLaw::heuristic)), golden("model_60s_heuristic.fnv1a"))
      << "the model's output changed; if intended, update tests/golden/model_60s_heuristic.fnv1a and say why";
}

TEST(GoldenHash, Linear60sRunMatchesCommittedHash) {
  EXPECT_EQ(hex(run_hash(CreepLaw::linear)), golden("model_60s_linear.fnv1a"))
      << "the model's output changed; if intended, update tests/golden/model_60s_linear.fnv1a and say why";
}
