// A device keeps only the newest command: over a real DDS topic (two participants on
// loopback, the deployment's delayed profile), a command older than one already taken is
// refused and counted, never returned, whatever order the network delivers in.
#include <gtest/gtest.h>

#include "runtime/dds/component_app.h"
#include "runtime/dds/device_apps.h"
#include "support/paper.h"
#include "support/process.h"

namespace tether {
namespace {

TEST(NewestOnly, OlderCommandsAreRefusedOverDds) {
  const runtime::Deployment d = test::paper_deployment({"dds.domain=211"});
  dds::DdsContext pub(dds::profiles_of(d), "tether/test-pub");
  dds::DdsContext sub(dds::profiles_of(d), "tether/test-sub");
  dds::CommandWriter w(pub, "tether/test_newest", d.dds.delayed_profile);
  dds::CommandReader r(sub, "tether/test_newest", d.dds.delayed_profile);
  const std::int64_t until = test::monotonic_ns() + 10'000'000'000;
  while ((w.matched() == 0 || r.status().matched == 0) && test::monotonic_ns() < until) {
    usleep(1000);
  }
  ASSERT_GT(w.matched(), 0);
  std::uint64_t older = 0;
  const auto seq = [](const tether_msgs::Command& c) { return c.seq(); };
  // Sends one command and takes until it has arrived (bounded); returns what take_newest said.
  const auto send = [&](std::uint64_t s) {
    tether_msgs::Command c;
    c.seq(s);
    const std::uint64_t before = r.received();
    w.write(c);
    dds::ReadResult res = dds::ReadResult::kNoData;
    const std::int64_t bound = test::monotonic_ns() + 2'000'000'000;
    while (r.received() == before && test::monotonic_ns() < bound) {
      res = r.take_newest(seq, older);
      if (r.received() == before) usleep(200);
    }
    EXPECT_GT(r.received(), before) << "command " << s << " never arrived";
    return res;
  };
  EXPECT_EQ(send(5), dds::ReadResult::kNewData);
  EXPECT_EQ(r.latest().seq(), 5u);
  EXPECT_EQ(send(3), dds::ReadResult::kOldData);  // older: refused
  EXPECT_EQ(r.latest().seq(), 5u);
  EXPECT_EQ(send(5), dds::ReadResult::kOldData);  // a duplicate: refused too
  EXPECT_EQ(send(7), dds::ReadResult::kNewData);
  EXPECT_EQ(send(6), dds::ReadResult::kOldData);
  EXPECT_EQ(r.latest().seq(), 7u);
  EXPECT_EQ(older, 3u);
  pub.shutdown();
  sub.shutdown();
}

}  // namespace
}  // namespace tether
