// The names of a channel pair's disagreements: each enumerator's own identifier, distinct, and a
// value outside the enumeration named "unknown" (never a null pointer).
#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <string_view>
#include <utility>

#include "derail/monitor/cross_check.hpp"

namespace derail::monitor {
namespace {

TEST(DisagreementNames, EachEnumeratorIsNamedByItsIdentifier) {
  const std::pair<Disagreement, std::string_view> names[] = {
      {Disagreement::none, "none"},
      {Disagreement::inputs, "inputs"},
      {Disagreement::decision, "decision"},
      {Disagreement::model_state, "model_state"},
      {Disagreement::check_missing, "check_missing"},
      {Disagreement::out_of_step, "out_of_step"},
  };
  std::set<std::string_view> seen;
  for (const auto& [d, name] : names) {
    EXPECT_EQ(std::string_view(to_string(d)), name);
    seen.insert(to_string(d));
  }
  EXPECT_EQ(seen.size(), std::size(names));
  // The enumerators are 0..5 in order: the table above holds them all.
  EXPECT_EQ(static_cast<std::uint8_t>(Disagreement::out_of_step), std::size(names) - 1);
}

TEST(DisagreementNames, AValueOutsideTheEnumerationIsUnknown) {
  for (unsigned v : {6u, 7u, 255u}) EXPECT_STREQ(to_string(static_cast<Disagreement>(v)), "unknown") << v;
}

}  // namespace
}  // namespace derail::monitor
