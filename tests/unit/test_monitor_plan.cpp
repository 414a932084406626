// What the dashboard draws of a graph (runtime/monitor/stream_plan.h): the paper through the
// curated streams alone; any other graph through the curated streams it records columns of,
// and a stream of its own for every instance those do not draw.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "framework/registry.h"
#include "runtime/config/deployment_loader.h"
#include "runtime/monitor/monitor_store.h"
#include "runtime/monitor/stream_plan.h"

namespace tether::monitor {
namespace {
namespace fs = std::filesystem;

std::vector<StreamSpec> plan_of(const runtime::Deployment& d) {
  const runtime::Graph g(d);
  return plan_streams(runtime::RecordingLayout(d, g), g);
}

const StreamSpec* find(const std::vector<StreamSpec>& plan, const std::string& name) {
  const auto it = std::find_if(plan.begin(), plan.end(),
                               [&name](const StreamSpec& s) { return s.name == name; });
  return it == plan.end() ? nullptr : &*it;
}

std::vector<std::string> drawn(const StreamSpec& s) {
  std::vector<std::string> out;
  for (const StreamColumn& c : s.columns) {
    if (c.drawn) out.push_back(c.name);
  }
  return out;
}

std::string example_text() {
  std::ifstream in(std::string(TETHER_SOURCE_DIR) + "/examples/pd-baseline.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool has_examples() {
  return fw::Registry::instance().find("controller/pd") != nullptr;
}

TEST(StreamPlan, ThePaperIsDrawnByTheFiveCuratedStreamsWithEveryColumn) {
  const auto plan = plan_of(
      runtime::load_deployment(std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml", {}));
  ASSERT_EQ(plan.size(), kStreams);
  for (std::size_t i = 0; i < kStreams; ++i) {
    EXPECT_TRUE(plan[i].curated);
    EXPECT_EQ(plan[i].name, stream_name(static_cast<Stream>(i)));
    EXPECT_EQ(drawn(plan[i]), stream_columns(static_cast<Stream>(i))) << plan[i].name;
  }
}

TEST(StreamPlan, AGraphOfItsOwnGetsTheCuratedChartsItRecordsAndAStreamPerOtherInstance) {
  if (!has_examples()) GTEST_SKIP() << "built without TETHER_EXAMPLES: no controller/pd";
  const fs::path p =
      fs::path(::testing::TempDir()) / ("plan-" + std::to_string(getpid()) + ".yaml");
  std::ofstream(p) << example_text();
  const auto plan = plan_of(runtime::load_deployment(p.string(), {}));
  // Its recording: section maps x_m, f_h (master), x_s, f_e (slave), f_cs, f_cm (pd).
  ASSERT_NE(find(plan, "master"), nullptr);
  EXPECT_EQ(drawn(*find(plan, "master")), (std::vector<std::string>{"x_m", "f_h"}));
  ASSERT_NE(find(plan, "slave"), nullptr);
  EXPECT_EQ(drawn(*find(plan, "slave")), (std::vector<std::string>{"x_s", "f_e"}));
  for (const char* absent : {"telemetry", "operator", "imposed", "relay", "log", "environment"}) {
    EXPECT_EQ(find(plan, absent), nullptr) << absent << " records nothing here";
  }
  const StreamSpec* pd = find(plan, "pd");
  ASSERT_NE(pd, nullptr);
  EXPECT_FALSE(pd->curated);
  EXPECT_EQ(drawn(*pd), (std::vector<std::string>{"f_cs", "f_cm"}));
  for (const StreamColumn& c : pd->columns) EXPECT_EQ(c.unit, "N") << c.name;
  fs::remove(p);
}

TEST(StreamPlan, WithoutARecordingSectionEveryInstanceWithSignalsIsAStreamOfItsOwn) {
  if (!has_examples()) GTEST_SKIP() << "built without TETHER_EXAMPLES: no controller/pd";
  std::string text = example_text();
  text.resize(text.find("\nrecording:") + 1);  // every signal recorded as instance.signal
  const fs::path p =
      fs::path(::testing::TempDir()) / ("plan-all-" + std::to_string(getpid()) + ".yaml");
  std::ofstream(p) << text;
  const runtime::Deployment d = runtime::load_deployment(p.string(), {});
  const auto plan = plan_of(d);
  for (const StreamSpec& s : plan) EXPECT_FALSE(s.curated) << s.name;
  const StreamSpec* master = find(plan, "master");
  ASSERT_NE(master, nullptr);
  const std::vector<std::string> cols = drawn(*master);
  EXPECT_NE(std::find(cols.begin(), cols.end(), "master.x"), cols.end());
  const runtime::Graph g(d);
  const runtime::RecordingLayout layout(d, g);
  // Every recorded signal is in exactly one stream.
  std::size_t signals = 0, in_streams = 0;
  for (const runtime::Column& c : layout.columns()) {
    signals += c.source == runtime::Column::Source::kSignal;
  }
  for (const StreamSpec& s : plan) in_streams += s.columns.size();
  EXPECT_EQ(in_streams, signals);
  fs::remove(p);
}

TEST(StreamPlan, TheStoreHoldsThePlansStreamsAndTakesNothingForACuratedOneItLeftOut) {
  if (!has_examples()) GTEST_SKIP() << "built without TETHER_EXAMPLES: no controller/pd";
  const fs::path p =
      fs::path(::testing::TempDir()) / ("plan-store-" + std::to_string(getpid()) + ".yaml");
  std::ofstream(p) << example_text();
  RunMeta meta;
  meta.streams = plan_of(runtime::load_deployment(p.string(), {}));
  MonitorStore store(meta, 1.0);
  EXPECT_EQ(store.index_of(Stream::kTelemetry), StreamColumn::kNone);
  const float row[16] = {1.5f, 2.5f, 3.5f};
  store.push(Stream::kTelemetry, 0.001, row);  // left out: taken by nobody
  EXPECT_EQ(store.pushed(Stream::kTelemetry), 0u);
  std::size_t pd = StreamColumn::kNone;
  for (std::size_t i = 0; i < store.plan().size(); ++i) {
    if (store.plan()[i].name == "pd") pd = i;
  }
  ASSERT_NE(pd, StreamColumn::kNone);
  store.push(pd, 0.001, row);
  store.push(Stream::kMaster, 0.001, row);
  EXPECT_EQ(store.pushed(Stream::kMaster), 1u);
  const std::string frame = store.frame_json(0.001, 1, 1);
  EXPECT_NE(frame.find("\"pd\":{\"f_cs\":[1.5,1.5],\"f_cm\":[2.5,2.5]}"), std::string::npos)
      << frame;
  EXPECT_EQ(frame.find("telemetry"), std::string::npos) << frame;
  const std::string m = store.meta_json();
  EXPECT_NE(m.find("{\"name\":\"pd\",\"curated\":false,\"columns\":[{\"name\":\"f_cs\",\"unit\":"
                   "\"N\",\"drawn\":true}"),
            std::string::npos)
      << m;
  fs::remove(p);
}

}  // namespace
}  // namespace tether::monitor
