// What the dashboard is given of a run of several axes (deployment/three-axis-box.yaml): each
// curated stream holds a column per axis of every quantity recorded per axis, live and in
// replay, and the frames the server sends carry each axis' own values.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "runtime/config/deployment_loader.h"
#include "runtime/monitor/live_source.h"
#include "runtime/monitor/monitor_store.h"
#include "runtime/monitor/replay_loader.h"
#include "runtime/monitor/stream_plan.h"

namespace tether::monitor {
namespace {
namespace fs = std::filesystem;

const std::string kBox = std::string(TETHER_SOURCE_DIR) + "/deployment/three-axis-box.yaml";

std::vector<StreamSpec> plan_of(const runtime::Deployment& d) {
  const runtime::Graph g(d);
  return plan_streams(runtime::RecordingLayout(d, g), g);
}

std::vector<std::string> names(const StreamSpec& s, bool drawn_only) {
  std::vector<std::string> out;
  for (const StreamColumn& c : s.columns) {
    if (c.drawn || !drawn_only) out.push_back(c.name);
  }
  return out;
}

std::vector<std::string> per_axis(const std::vector<std::string>& quantities) {
  std::vector<std::string> out;
  for (const std::string& q : quantities) {
    for (int i = 0; i < 3; ++i) out.push_back(q + "." + std::to_string(i));
  }
  return out;
}

TEST(StreamPlanAxes, EachCuratedStreamHasAColumnPerAxisOfWhatIsRecordedPerAxis) {
  const auto plan = plan_of(runtime::load_deployment(kBox, {}));
  ASSERT_EQ(plan.size(), kStreams) << "every instance's signals are in a curated stream";
  const StreamSpec& master = plan[static_cast<std::size_t>(Stream::kMaster)];
  EXPECT_EQ(names(master, false), per_axis({"x_m", "f_h"}));
  EXPECT_EQ(master.columns[2].unit, "m");
  EXPECT_EQ(master.columns[3].unit, "N");
  // No delay-free tool on several axes: its column stays, never drawn.
  const StreamSpec& slave = plan[static_cast<std::size_t>(Stream::kSlave)];
  std::vector<std::string> slave_all = per_axis({"x_s", "f_e"});
  slave_all.push_back("x_t");
  EXPECT_EQ(names(slave, false), slave_all);
  EXPECT_EQ(names(slave, true), per_axis({"x_s", "f_e"}));
  EXPECT_EQ(names(plan[static_cast<std::size_t>(Stream::kOperator)], true), per_axis({"fh_star"}));
  // The delay model is the link's, once; the estimates are per axis; the mode is last.
  std::vector<std::string> telemetry = {
      "d", "m", "q", "dq_dt", "dd_dt", "delay_margin", "delay_model_error"};
  for (const std::string& c :
       per_axis({"theta1", "theta2", "theta3", "theta4", "theta5", "theta6", "theta7"})) {
    telemetry.push_back(c);
  }
  telemetry.push_back("mode");
  EXPECT_EQ(names(plan[static_cast<std::size_t>(Stream::kTelemetry)], true), telemetry);
  EXPECT_EQ(names(plan[static_cast<std::size_t>(Stream::kImposed)], true),
            (std::vector<std::string>{"d_imposed", "tau1", "tau2"}));
  // The live source steps the virtual tool only where it finds its one-axis inputs.
  EXPECT_EQ(column_index(master, "x_m"), StreamColumn::kNone);
  EXPECT_EQ(column_index(slave, "f_e"), StreamColumn::kNone);
  EXPECT_EQ(column_index(slave, "x_t"), 6u);
}

TEST(StreamPlanAxes, OneAxisKeepsThePapersColumnsWhereTheLiveSourceFillsThem) {
  const auto plan = plan_of(
      runtime::load_deployment(std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml", {}));
  const StreamSpec& master = plan[static_cast<std::size_t>(Stream::kMaster)];
  const StreamSpec& slave = plan[static_cast<std::size_t>(Stream::kSlave)];
  EXPECT_EQ(column_index(master, "x_m"), 0u);
  EXPECT_EQ(column_index(master, "f_h"), 1u);
  EXPECT_EQ(column_index(slave, "f_e"), 1u);
  EXPECT_EQ(column_index(slave, "x_t"), 2u);
  EXPECT_EQ(plan[static_cast<std::size_t>(Stream::kTelemetry)].columns.size(), 15u);
}

TEST(StreamPlanAxes, TheLivePlanIsTheReplaysAndItsMetaNamesEveryAxis) {
  const runtime::Deployment d = runtime::load_deployment(kBox, {});
  RunMeta meta = live_meta(d);
  const auto plan = plan_of(d);
  ASSERT_EQ(meta.streams.size(), plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(names(meta.streams[i], true), names(plan[i], true)) << plan[i].name;
  }
  const MonitorStore store(meta, 1.0);
  const nlohmann::json m = nlohmann::json::parse(store.meta_json());
  std::vector<std::string> drawn;
  for (const auto& s : m["streams"]) {
    for (const auto& c : s["columns"]) {
      if (c["drawn"].get<bool>()) {
        drawn.push_back(s["name"].get<std::string>() + "." + c["name"].get<std::string>());
      }
    }
  }
  for (const char* c : {"master.x_m.0", "master.x_m.2", "slave.x_s.1", "slave.f_e.2",
                        "operator.fh_star.2", "telemetry.theta7.2"}) {
    EXPECT_NE(std::find(drawn.begin(), drawn.end(), c), drawn.end()) << c;
  }
  for (const char* c : {"master.x_m", "slave.x_t", "telemetry.theta1"}) {
    EXPECT_EQ(std::find(drawn.begin(), drawn.end(), c), drawn.end()) << c;
  }
}

// A run folder of the three-axis deployment whose recording has three rows, at t = 1.5, 2.5
// and 3.5 s, each column's value telling the column and the row apart.
class ReplayAxes : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("tether-axes-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(kBox, dir_ / "deployment.resolved.yaml");
    std::ofstream(dir_ / "summary.json") << "{\n  \"mode\": \"sim\"\n}\n";
    const runtime::Deployment d = runtime::load_deployment(kBox, {});
    const runtime::Graph g(d);
    layout_ = std::make_unique<runtime::RecordingLayout>(d, g);
    std::ofstream rec(dir_ / "recording.csv");
    rec << layout_->header() << "\n";
    for (int row = 0; row < 3; ++row) {
      for (std::size_t c = 0; c < layout_->size(); ++c) {
        rec << (c ? "," : "") << value(c, row);
      }
      rec << "\n";
    }
  }
  void TearDown() override { fs::remove_all(dir_); }
  double value(std::size_t column, int row) const {
    const std::string& name = layout_->columns()[column].name;
    if (name == "t") return 1.5 + row;
    if (name == "active") return 1.0;
    if (name == "tau1" || name == "tau2") return 0.05;
    return static_cast<double>(column) + 0.25 * row;
  }
  double value(const std::string& name, int row) const { return value(layout_->index(name), row); }
  fs::path dir_;
  std::unique_ptr<runtime::RecordingLayout> layout_;
};

TEST_F(ReplayAxes, TheFramesCarryEachAxisOwnValues) {
  const std::unique_ptr<MonitorStore> store = load_replay(dir_.string());
  const nlohmann::json f = nlohmann::json::parse(store->frame_json(1.0, 1, 3));
  // Bucket k holds the row at k + 0.5 s alone: its min and max are that row's value.
  const auto expect_column = [&](const std::string& stream, const std::string& column,
                                 const std::string& recorded) {
    ASSERT_TRUE(f["streams"][stream].contains(column)) << stream << "." << column;
    const auto& v = f["streams"][stream][column];
    ASSERT_EQ(v.size(), 6u) << column;
    for (std::size_t row = 0; row < 3; ++row) {
      EXPECT_FLOAT_EQ(v[2 * row].get<float>(),
                      static_cast<float>(value(recorded, static_cast<int>(row))))
          << stream << "." << column << " row " << row;
      EXPECT_FLOAT_EQ(v[2 * row + 1].get<float>(),
                      static_cast<float>(value(recorded, static_cast<int>(row))));
    }
  };
  for (const char* axis : {".0", ".1", ".2"}) {
    const std::string a = axis;
    expect_column("master", "x_m" + a, "x_m" + a);
    expect_column("master", "f_h" + a, "f_h" + a);
    expect_column("slave", "x_s" + a, "x_s" + a);
    expect_column("slave", "f_e" + a, "f_e" + a);
    expect_column("operator", "fh_star" + a, "fh_star" + a);
    expect_column("telemetry", "theta1" + a, "theta1" + a);
    expect_column("telemetry", "theta7" + a, "theta7" + a);
  }
  expect_column("telemetry", "d", "d");
  expect_column("telemetry", "mode", "active");
  // Nothing recorded for the one-axis tool: a gap, not another column's values.
  for (const auto& v : f["streams"]["slave"]["x_t"]) EXPECT_TRUE(v.is_null());
}

}  // namespace
}  // namespace tether::monitor
