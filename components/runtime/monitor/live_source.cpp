#include "runtime/monitor/live_source.h"

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <mutex>
#include <utility>
#include <vector>

#include "framework/param_find.h"
#include "model/virtual_tool.h"
#include "runtime/dds/dds_context.h"
#include "runtime/dds/participant_app.h"
#include "runtime/dds/security_access.h"
#include "runtime/graph/graph.h"
#include "runtime/record/layout.h"
#include "tetherPubSubTypes.h"

namespace tether::monitor {
namespace fdds = eprosima::fastdds::dds;
namespace msg = tether_msgs;

namespace {

// A reader whose listener hands every sample to `on_sample` and tells the store that the
// component behind the topic was heard, and whether its writer is alive by liveliness.
class TapBase : public fdds::DataReaderListener {
 public:
  TapBase(MonitorStore& store, std::size_t component, std::atomic<std::uint64_t>& count)
      : store_(store), component_(component), count_(count) {}
  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& s) override {
    store_.set_alive(component_, s.alive_count, s.not_alive_count_change > 0);
  }

 protected:
  MonitorStore& store_;
  std::size_t component_;  // past the store's components: none (the health topic)
  std::atomic<std::uint64_t>& count_;
};

template <class T, class PubSub>
class Tap : public TapBase {
 public:
  Tap(dds::DdsContext& ctx, const std::string& topic, const std::string& profile,
      MonitorStore& store, std::size_t component, std::atomic<std::uint64_t>& count,
      std::function<void(const T&)> on_sample)
      : TapBase(store, component, count), on_sample_(std::move(on_sample)) {
    fdds::Topic* t = ctx.topic(topic, fdds::TypeSupport(new PubSub()));
    fdds::StatusMask mask = fdds::StatusMask::data_available();
    mask << fdds::StatusMask::liveliness_changed();
    reader_ = ctx.subscriber()->create_datareader_with_profile(t, profile, this, mask);
    if (!reader_) {
      throw dds::DdsError("cannot create reader on " + topic + " with profile " + profile);
    }
  }
  void on_data_available(fdds::DataReader* r) override {
    fdds::SampleInfo info;
    bool any = false;
    while (r->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      on_sample_(scratch_);
      any = true;
      count_.fetch_add(1, std::memory_order_relaxed);
    }
    if (any) store_.heard(component_, monotonic_now_ns());
  }

 private:
  std::function<void(const T&)> on_sample_;
  fdds::DataReader* reader_ = nullptr;
  T scratch_;
};

}  // namespace

void set_theta_bounds(const runtime::Deployment& d, RunMeta& m) {
  for (const runtime::InstanceSpec& i : d.components) {
    const auto lo = fw::find_numbers(*i.params, "theta_min");
    const auto hi = fw::find_numbers(*i.params, "theta_max");
    if (!lo || !hi || lo->size() != 7 || hi->size() != 7) continue;
    for (std::size_t k = 0; k < 7; ++k) {
      m.theta_min[k] = (*lo)[k];
      m.theta_max[k] = (*hi)[k];
    }
    return;
  }
}

RunMeta live_meta(const runtime::Deployment& d) {
  RunMeta m;
  m.mode = "live";
  m.deployment = d.name;
  m.source = d.source_path;
  m.period_s = d.period_s;
  m.duration_s = d.duration_s;
  m.domain = d.dds.domain;
  for (const runtime::InstanceSpec& c : d.components) m.components.push_back(c.name);
  set_theta_bounds(d, m);
  const runtime::Graph g(d);
  m.streams = plan_streams(runtime::RecordingLayout(d, g), g);
  return m;
}

namespace {

// Where each stream column comes from: a signal of an instance (through the recording's
// layout, which names it), or what the monitor derives (x_t, the imposed round trip).
struct ColumnSource {
  std::size_t node = runtime::GraphEdge::kNone;
  std::size_t signal = 0;
};

}  // namespace

struct LiveSource::Impl {
  Impl(const runtime::Deployment& d, MonitorStore& s)
      : store(s),
        period(d.period_s),
        graph(d),
        layout(d, graph),
        tool(d.recording.tool, d.recording.alpha_f, d.period_s),
        ctx(dds::profiles_of(d, dds::kMonitorParticipant), "tether/monitor") {
    cmd_egress.resize(kCommandRing);
    cmd_imposed.resize(kCommandRing);
    const auto& p = d.dds.monitor_profile;
    for (std::size_t i = 0; i < store.plan().size(); ++i) plan_sources(store.plan()[i], i);
    const std::size_t a = layout.index("active");
    if (a != runtime::RecordingLayout::kNone) active_signal = layout.columns()[a].signal;
    const auto& names = graph.nodes();
    for (std::size_t n = 0; n < names.size(); ++n) {
      const std::size_t comp = store.component_index(names[n].name());
      using FrameTap = Tap<msg::SignalFrame, msg::SignalFramePubSubType>;
      taps.emplace_back(
          std::make_unique<FrameTap>(ctx, dds::signals_topic(*names[n].spec), p, store, comp, count,
                                     [this, n](const msg::SignalFrame& m) { on_frame(n, m); }));
      if (names[n].channels) {
        taps.emplace_back(std::make_unique<Tap<msg::RelayStamp, msg::RelayStampPubSubType>>(
            ctx, dds::stamps_topic(*names[n].spec), p, store, comp, count,
            [this](const msg::RelayStamp& m) { on_stamp(m); }));
      }
    }
    taps.emplace_back(std::make_unique<Tap<msg::ComponentHealth, msg::ComponentHealthPubSubType>>(
        ctx, d.dds.topic("health"), d.dds.event_profile, store, store.meta().components.size(),
        count, [this](const msg::ComponentHealth& m) { on_health(m); }));
  }
  ~Impl() { ctx.shutdown(); }  // before the taps the readers point to go away

  // Where each of a stream's columns comes from: a signal of an instance, through the
  // recording's layout, which names it.
  void plan_sources(const StreamSpec& spec, std::size_t index) {
    std::vector<ColumnSource> src;
    for (const StreamColumn& c : spec.columns) {
      ColumnSource cs;
      if (c.layout != runtime::RecordingLayout::kNone &&
          layout.columns()[c.layout].source == runtime::Column::Source::kSignal) {
        cs = {layout.columns()[c.layout].node, layout.columns()[c.layout].signal};
      }
      src.push_back(cs);
    }
    if (spec.curated) {
      sources[spec.curated_index] = std::move(src);
      // The virtual tool is one axis': where the recording has x_m, f_h, f_e and x_t, not
      // a column per axis, the monitor steps it.
      if (spec.curated_index == static_cast<std::size_t>(Stream::kMaster)) {
        master_cols = {column_index(spec, "x_m"), column_index(spec, "f_h")};
      }
      if (spec.curated_index == static_cast<std::size_t>(Stream::kSlave)) {
        slave_cols = {column_index(spec, "f_e"), column_index(spec, "x_t")};
      }
      return;
    }
    OwnStream own;
    own.index = index;
    for (const ColumnSource& cs : src) own.signals.push_back(cs.signal);
    own.values.resize(src.size());
    own_streams[spec.node].push_back(std::move(own));
  }

  // A frame of one instance's signals: every stream whose columns it holds gets a row.
  void on_frame(std::size_t node, const msg::SignalFrame& m) {
    const double t = m.t();
    for (std::size_t st = 0; st < kStreams; ++st) {
      const auto& src = sources[st];
      bool mine = false;
      // Only the stream's columns are read (StreamRing::push): zeroing all kMaxCuratedColumns
      // for every stream of every frame would be wasted on the listener's 1 kHz path.
      float v[kMaxCuratedColumns];
      std::fill_n(v, src.size(), 0.0f);
      for (std::size_t c = 0; c < src.size(); ++c) {
        if (src[c].node != node) continue;
        mine = true;
        v[c] = src[c].signal < m.values().size() ? static_cast<float>(m.values()[src[c].signal])
                                                 : std::nanf("");
      }
      if (!mine) continue;
      const auto s = static_cast<Stream>(st);
      if (s == Stream::kTelemetry) {
        const bool active = active_signal < m.values().size() && m.values()[active_signal] > 0.5;
        v[src.size() - 1] = m.mode() ? 2.0f : active ? 1.0f : 0.0f;  // 0 waiting, 1 active, 2 safe
      }
      if (s == Stream::kMaster && master_cols.first != StreamColumn::kNone &&
          master_cols.second != StreamColumn::kNone) {
        remember_master(v[master_cols.first], v[master_cols.second]);
      }
      if (s == Stream::kSlave && slave_cols.second != StreamColumn::kNone) {
        // Without its one-axis input, a gap, as replay has it.
        v[slave_cols.second] = slave_cols.first != StreamColumn::kNone
                                   ? tool_x(t, v[slave_cols.first])
                                   : std::nanf("");
      }
      store.push(s, t, v);
    }
    // Its own stream, if the curated ones do not draw it: only this listener writes it.
    for (OwnStream& own : own_streams[node]) {
      for (std::size_t c = 0; c < own.signals.size(); ++c) {
        own.values[c] = own.signals[c] < m.values().size()
                            ? static_cast<float>(m.values()[own.signals[c]])
                            : std::nanf("");
      }
      store.push(own.index, t, own.values.data());
    }
  }
  void remember_master(float x, float f) {
    std::lock_guard<std::mutex> lock(mu);
    master_x = x;
    master_f = f;
    has_master = true;
  }
  // The delay-free virtual tool driven by the true forces, as the recording's x_t: stepped
  // once per control period up to the slave sample's tick, with the newest master force.
  float tool_x(double t, float fe) {
    std::lock_guard<std::mutex> lock(mu);
    const long k = std::lround(t / period);
    if (has_master && tool_k < 0) {
      tool.reset(master_x, 0.0, master_f, fe);
      tool_k = k;
    } else if (tool_k >= 0) {
      // A restarted run, or a gap longer than a second: restart the tool where it is.
      if (k < tool_k || k - tool_k > 1000) {
        tool.reset(master_x, 0.0, master_f, fe);
        tool_k = k;
      }
      for (; tool_k < k; ++tool_k) tool.step(master_f, fe);
    }
    return tool_k >= 0 ? static_cast<float>(tool.x()) : std::nanf("");
  }
  // The round trip the relay imposed on each measurement it forwards to the controller:
  // its own tau2 plus the tau1 of the command that was acting when the sample was taken
  // (the newest command delivered to the slave at or before the sample's stamp).
  void on_stamp(const msg::RelayStamp& m) {
    float v[3];
    {
      std::lock_guard<std::mutex> lock(mu);
      if (m.channel() == 0) {
        const std::size_t slot = cmd_n % kCommandRing;
        cmd_egress[slot] = m.egress();
        cmd_imposed[slot] = m.imposed();
        ++cmd_n;
        last_tau1 = m.profile();
        return;
      }
      if (m.channel() != 2) return;
      // Binary search over the held commands (egress non-decreasing).
      std::uint64_t lo = cmd_n > kCommandRing ? cmd_n - kCommandRing : 0, hi = cmd_n;
      if (lo == hi) return;
      while (lo < hi) {
        const std::uint64_t mid = lo + (hi - lo) / 2;
        if (cmd_egress[mid % kCommandRing] <= m.ingress()) {
          lo = mid + 1;
        } else {
          hi = mid;
        }
      }
      if (lo == (cmd_n > kCommandRing ? cmd_n - kCommandRing : 0)) return;  // before any command
      v[0] = static_cast<float>(m.imposed() + cmd_imposed[(lo - 1) % kCommandRing]);
      v[1] = static_cast<float>(last_tau1);
      v[2] = static_cast<float>(m.profile());
    }
    store.push(Stream::kImposed, m.egress(), v);
  }
  void on_health(const msg::ComponentHealth& m) {
    const std::size_t c = store.component_index(std::string(m.name().c_str()));
    {
      ComponentStatus s;
      s.state = m.state();
      s.deadline_misses = m.deadline_misses();
      s.liveliness_lost = m.liveliness_lost();
      s.safe_episodes = m.safe_episodes();
      s.max_input_age_ms = m.max_input_age_ms();
      s.stamp = m.stamp();
      store.set_health(c, s);
    }
  }

  static constexpr std::size_t kCommandRing = 16384;  // > the longest round trip at 1 kHz
  MonitorStore& store;
  double period;
  runtime::Graph graph;
  runtime::RecordingLayout layout;
  std::vector<ColumnSource> sources[kStreams];
  // The tool's inputs and output in the master's and the slave's rows: (x_m, f_h), (f_e, x_t).
  std::pair<std::size_t, std::size_t> master_cols{StreamColumn::kNone, StreamColumn::kNone};
  std::pair<std::size_t, std::size_t> slave_cols{StreamColumn::kNone, StreamColumn::kNone};
  // An instance's own stream: its index in the plan, the signals of its columns, a buffer.
  struct OwnStream {
    std::size_t index = 0;
    std::vector<std::size_t> signals;
    std::vector<float> values;
  };
  std::vector<std::vector<OwnStream>> own_streams =
      std::vector<std::vector<OwnStream>>(graph.nodes().size());
  std::size_t active_signal = static_cast<std::size_t>(-1);
  std::mutex mu;  // the derived state below: listeners of different readers run concurrently
  model::VirtualTool tool;
  long tool_k = -1;
  bool has_master = false;
  double master_x = 0, master_f = 0;
  std::vector<double> cmd_egress, cmd_imposed;
  std::uint64_t cmd_n = 0;
  double last_tau1 = 0.0;
  std::atomic<std::uint64_t> count{0};
  dds::DdsContext ctx;
  std::vector<std::unique_ptr<TapBase>> taps;
};

LiveSource::LiveSource(const runtime::Deployment& d, MonitorStore& store)
    : impl_(std::make_unique<Impl>(d, store)) {}

LiveSource::~LiveSource() = default;

std::uint64_t LiveSource::samples() const {
  return impl_->count.load();
}

}  // namespace tether::monitor
