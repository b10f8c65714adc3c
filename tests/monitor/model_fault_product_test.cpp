// The product's tick has no test hook: linked against derail_monitor_core alone (as every image
// is), a forced-reset request is never read and the model does not reset.
#include <gtest/gtest.h>

#include "monitor_support.hpp"
#include "monitor_test_access.hpp"

using namespace derail;
using namespace derail::monitor;

TEST(ModelFaultProduct, TheProductTickIgnoresTheTestHook) {
  CanMonitor m(test::default_settings(), nullptr);
  test::InputFeeder in;
  TickFrames out;
  for (long k = 0; k < 400; ++k) {
    if (k == 100) MonitorTestAccess::force_model_reset(m);
    in.feed(m, k, test::tick_ns(k));
    const TickReport& r = m.tick(test::tick_ns(k), out);
    if (k > 20) ASSERT_EQ(r.alert.level, AlertLevel::normal) << k;
  }
  EXPECT_TRUE(MonitorTestAccess::request_pending(m));
  EXPECT_EQ(m.counters().model_resets, 0u);
}
