// The monitor's decimation and storage: min/max per bucket, in time order, over every
// sample; a spike of one sample survives any window; the rings wrap and search correctly.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "runtime/monitor/decimator.h"
#include "runtime/monitor/monitor_store.h"
#include "runtime/monitor/stream_ring.h"

namespace tether::monitor {
namespace {

TEST(Decimator, AOneSampleSpikeSurvivesInItsBucket) {
  // 10 s at 1 kHz into 100 buckets of 100 ms: one sample of 5 among zeros.
  Decimator dec(0.1, 0, 100, 1);
  for (int i = 0; i < 10000; ++i) {
    const float v = i == 4321 ? 5.0f : 0.0f;
    dec.add(i * 1e-3, &v);
  }
  EXPECT_EQ(dec.samples(), 10000u);
  for (std::size_t k = 0; k < 100; ++k) {
    const float hi = std::max(dec.first(k, 0), dec.second(k, 0));
    EXPECT_EQ(hi, k == 43 ? 5.0f : 0.0f) << "bucket " << k;
  }
  // A negative spike too, in the other column order.
  Decimator neg(0.1, 0, 100, 1);
  for (int i = 0; i < 10000; ++i) {
    const float v = i == 777 ? -3.0f : 1.0f;
    neg.add(i * 1e-3, &v);
  }
  EXPECT_EQ(std::min(neg.first(7, 0), neg.second(7, 0)), -3.0f);
}

TEST(Decimator, KeepsMinAndMaxInTheOrderTheyOccurred) {
  Decimator dec(1.0, 0, 2, 1);
  const float rising[] = {1, 2, 3, 4};
  const float falling[] = {4, 3, 2, 1};
  for (int i = 0; i < 4; ++i) dec.add(0.1 * i, &rising[i]);
  for (int i = 0; i < 4; ++i) dec.add(1.0 + 0.1 * i, &falling[i]);
  EXPECT_EQ(dec.first(0, 0), 1.0f);
  EXPECT_EQ(dec.second(0, 0), 4.0f);
  EXPECT_EQ(dec.first(1, 0), 4.0f);
  EXPECT_EQ(dec.second(1, 0), 1.0f);
}

TEST(Decimator, EmptyBucketsAndNaNsStayEmptyAndOutsideSamplesAreIgnored) {
  Decimator dec(0.01, 100, 3, 2);  // buckets [1.00, 1.03)
  const float a[] = {std::nanf(""), 2.0f};
  dec.add(1.005, a);
  dec.add(0.5, a);    // before
  dec.add(1.031, a);  // after
  EXPECT_EQ(dec.samples(), 1u);
  EXPECT_FALSE(dec.has(0, 0));
  EXPECT_TRUE(std::isnan(dec.first(0, 0)));
  EXPECT_EQ(dec.first(0, 1), 2.0f);
  EXPECT_FALSE(dec.has(1, 1));
  EXPECT_TRUE(std::isnan(dec.second(2, 1)));
}

TEST(Decimator, BucketsAlignOnWholeMultiplesOfTheWidth) {
  // Tick stamps k * 1 ms land in bucket k even where k * 0.001 / 0.001 rounds below k.
  for (int k = 0; k < 100000; ++k) {
    ASSERT_EQ(Decimator::bucket_of(k * 1e-3, 1e-3), k) << k;
  }
}

TEST(StreamRing, WrapsKeepingTheNewestAndSearchesByTime) {
  StreamRing r("s", {"a"}, 100);
  for (int i = 0; i < 250; ++i) {
    const float v = static_cast<float>(i);
    r.push(i * 0.5, &v);
  }
  EXPECT_EQ(r.size(), 100u);
  EXPECT_EQ(r.first(), 150u);
  EXPECT_EQ(r.value(r.first(), 0), 150.0f);
  EXPECT_EQ(r.lower_bound(100.0), 200u);  // t = 100 is row 200
  EXPECT_EQ(r.lower_bound(100.1), 201u);
  EXPECT_EQ(r.lower_bound(0.0), 150u);  // older than held: the first held
  EXPECT_EQ(r.lower_bound(1e9), 250u);
  // A repeated or older stamp (a restarted producer) is clamped, never breaks the order.
  const float v = -1;
  r.push(3.0, &v);
  EXPECT_EQ(r.time(r.pushed() - 1), 124.5);
}

TEST(MonitorStore, TenMinutesAt1kHzIntoAPixelWideFrameKeepsTheSpike) {
  RunMeta meta;
  MonitorStore store(meta, 600.0);
  float row[15] = {};
  for (long k = 0; k < 600000; ++k) {
    row[0] = k == 345678 ? 0.75f : 0.1f;  // d: one late sample in ten minutes
    store.push(Stream::kTelemetry, static_cast<double>(k) * 1e-3, row);
  }
  EXPECT_DOUBLE_EQ(store.latest_time(), 599.999);
  // 10 min over 1000 px: buckets of 0.6 s, 1000 samples each.
  const std::string js = store.frame_json(0.6, 0, 1000);
  EXPECT_NE(js.find("0.75"), std::string::npos);
  // Bucket 576 (345.6 s .. 346.2 s) holds it: the 1153rd value pair of "d".
  const auto d = js.find("\"d\":[");
  ASSERT_NE(d, std::string::npos);
  std::size_t at = d + 5;
  for (int i = 0; i < 2 * 576; ++i) at = js.find(',', at) + 1;
  const std::string pair = js.substr(at, js.find(',', js.find(',', at) + 1) - at);
  EXPECT_NE(pair.find("0.75"), std::string::npos) << pair;
}

// What a live client must send again: the oldest row any stream received since its last
// frame, however far behind the newest of the other streams (a stalled producer's backlog).
TEST(MonitorStore, ProgressNamesTheOldestRowNotYetSentInAnyStream) {
  RunMeta meta;
  MonitorStore store(meta, 10.0);
  const float row[15] = {};
  double oldest = 0.0;
  const MonitorStore::Progress none = store.progress({}, oldest);
  EXPECT_TRUE(std::isinf(oldest));  // nothing pushed yet
  for (long k = 0; k <= 2000; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    store.push(Stream::kMaster, t, row);
    if (k <= 1500) store.push(Stream::kSlave, t, row);  // the slave stalls at 1.5 s
  }
  const MonitorStore::Progress first = store.progress(none, oldest);
  EXPECT_DOUBLE_EQ(oldest, 0.0);
  EXPECT_DOUBLE_EQ(first.latest, 2.0);
  store.progress(first, oldest);
  EXPECT_TRUE(std::isinf(oldest));  // all sent
  // The slave's backlog arrives 0.5 s late, with the master's next row.
  for (long k = 1501; k <= 2000; ++k)
    store.push(Stream::kSlave, static_cast<double>(k) * 1e-3, row);
  store.push(Stream::kMaster, 2.001, row);
  const MonitorStore::Progress second = store.progress(first, oldest);
  EXPECT_DOUBLE_EQ(oldest, 1.501);
  EXPECT_EQ(second.pushed[static_cast<std::size_t>(Stream::kSlave)], 2001u);
  EXPECT_DOUBLE_EQ(second.latest, 2.001);
}

TEST(MonitorStore, ComponentSilentWhileOthersSpeakIsLost) {
  RunMeta meta;
  meta.components = {"operator", "master", "slave"};
  meta.lost_after_s = 0.3;
  meta.all_silent_s = 3.0;
  MonitorStore store(meta, 1.0);
  EXPECT_EQ(store.status_of(2, 0), "waiting");
  const std::int64_t s = 1'000'000'000;
  ComponentStatus h;
  h.state = 2;
  for (std::size_t c : {1u, 2u}) {
    store.heard(c, s);
    store.set_alive(c, 1, false);
    store.set_health(c, h);
  }
  EXPECT_EQ(store.status_of(2, s + s / 10), "ok");
  // The master speaks on, the slave has been silent for 400 ms: lost.
  store.heard(1, s + 4 * s / 10);
  EXPECT_EQ(store.status_of(2, s + 4 * s / 10), "lost");
  EXPECT_EQ(store.status_of(1, s + 4 * s / 10), "ok");
  // Both silent for 2 s (the monitor was descheduled): neither is lost...
  store.heard(2, s + 4 * s / 10);
  EXPECT_EQ(store.status_of(2, s + 24 * s / 10), "ok");
  // ...until nothing was heard for 3 s.
  EXPECT_EQ(store.status_of(2, s + 35 * s / 10), "lost");
  // The writer's liveliness lease ran out: lost at once.
  store.heard(2, s + 35 * s / 10);
  store.heard(1, s + 35 * s / 10);
  store.set_alive(2, 0, true);
  EXPECT_EQ(store.status_of(2, s + 35 * s / 10), "lost");
  h.state = 4;
  store.set_health(2, h);
  EXPECT_EQ(store.status_of(2, s + 35 * s / 10), "stopped");
}

TEST(MonitorStore, TheHealthPanelListsTheDeploymentsInstancesByName) {
  RunMeta meta;
  meta.components = {"pd", "log \"1\""};
  MonitorStore store(meta, 1.0);
  EXPECT_EQ(store.component_index("pd"), 0u);
  EXPECT_EQ(store.component_index("nobody"), 2u);
  store.heard(7, 0);  // an index past the list is ignored, not a crash
  const std::string h = store.health_json(0);
  EXPECT_NE(h.find("{\"name\":\"pd\",\"status\":\"waiting\""), std::string::npos) << h;
  EXPECT_NE(h.find("\"name\":\"log \\\"1\\\"\""), std::string::npos) << h;
  EXPECT_NE(store.meta_json().find("\"components\":[\"pd\",\"log \\\"1\\\"\"]"), std::string::npos)
      << store.meta_json();
}

}  // namespace
}  // namespace tether::monitor
