// The digest of a tick's consumed inputs (InputDigest): every part of a preview sample counts,
// and a refused frame counts as an input of its own, folded unlike any sample.
#include <gtest/gtest.h>

#include <cstdint>
#include <set>

#include "derail/monitor/channel_check.hpp"

namespace derail::monitor {
namespace {

std::uint32_t digest_of(const InputSample& s) {
  InputDigest d;
  d.add(s);
  return d.value();
}

TEST(InputDigest, EachPartOfAPreviewChangesTheDigest) {
  InputSample s;
  s.preview = PreviewInputSample{500.0, 1.0 / 2000.0, 0.1};
  std::set<std::uint32_t> seen{digest_of(InputSample{}), digest_of(s)};
  InputSample t = s;
  t.preview->distance_m = 501.0;
  seen.insert(digest_of(t));
  t = s;
  t.preview->curvature_per_m = 1.0 / 2001.0;
  seen.insert(digest_of(t));
  t = s;
  t.preview->cant_m = 0.11;
  seen.insert(digest_of(t));
  EXPECT_EQ(seen.size(), 5u);
}

TEST(InputDigest, ARefusedFrameCountsAndFoldsUnlikeAnEmptySample) {
  InputDigest refused, empty;
  refused.add_refused();
  empty.add(InputSample{});
  EXPECT_EQ(refused.count(), 1u);
  EXPECT_EQ(empty.count(), 1u);
  EXPECT_NE(refused.value(), empty.value());
  EXPECT_NE(refused.value(), InputDigest{}.value());
  // The count starts again each tick; the digest runs on.
  const std::uint32_t before = refused.value();
  refused.begin_tick();
  EXPECT_EQ(refused.count(), 0u);
  EXPECT_EQ(refused.previous_count(), 1u);
  EXPECT_EQ(refused.value(), before);
}

}  // namespace
}  // namespace derail::monitor
