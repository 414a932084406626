#include "runtime/monitor/live_source.h"

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <atomic>
#include <cmath>
#include <functional>
#include <mutex>
#include <vector>

#include "model/virtual_tool.h"
#include "runtime/dds/component_app.h"
#include "runtime/dds/dds_context.h"
#include "tetherPubSubTypes.h"

namespace tether::monitor {
namespace fdds = eprosima::fastdds::dds;
namespace msg = tether_msgs;

namespace {

constexpr std::size_t kOperator = 0, kMaster = 1, kSlave = 2, kEnvironment = 3, kController = 4,
                      kRelay = 5;

// A reader whose listener hands every sample to `on_sample` and tells the store that the
// component behind the topic was heard, and whether its writer is alive by liveliness.
class TapBase : public fdds::DataReaderListener {
 public:
  TapBase(MonitorStore& store, std::size_t component, std::atomic<std::uint64_t>& count)
      : store_(store), component_(component), count_(count) {}
  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& s) override {
    if (component_ < kComponents.size()) {
      store_.set_alive(component_, s.alive_count, s.not_alive_count_change > 0);
    }
  }

 protected:
  MonitorStore& store_;
  std::size_t component_;  // kComponents.size(): none (the health topic)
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
    if (any && component_ < kComponents.size()) store_.heard(component_, monotonic_now_ns());
  }

 private:
  std::function<void(const T&)> on_sample_;
  fdds::DataReader* reader_ = nullptr;
  T scratch_;
};

}  // namespace

RunMeta live_meta(const runtime::Deployment& d) {
  RunMeta m;
  m.mode = "live";
  m.deployment = d.name;
  m.source = d.source_path;
  m.period_s = d.period_s;
  m.duration_s = d.duration_s;
  m.domain = d.dds.domain;
  for (int i = 0; i < 7; ++i) {
    m.theta_min[static_cast<std::size_t>(i)] = d.controller.gains.theta_min(i);
    m.theta_max[static_cast<std::size_t>(i)] = d.controller.gains.theta_max(i);
  }
  return m;
}

struct LiveSource::Impl {
  Impl(const runtime::Deployment& d, MonitorStore& s)
      : store(s),
        period(d.period_s),
        tool(d.controller.known.tool, d.controller.known.alpha_f, d.period_s),
        ctx(dds::profiles_of(d), "tether/monitor") {
    cmd_egress.resize(kCommandRing);
    cmd_imposed.resize(kCommandRing);
    const auto& p = d.dds.monitor_profile;
    auto add = [&](auto tap) { taps.emplace_back(std::move(tap)); };
    using TelTap = Tap<msg::ControllerTelemetry, msg::ControllerTelemetryPubSubType>;
    using StateTap = Tap<msg::DeviceState, msg::DeviceStatePubSubType>;
    add(std::make_unique<TelTap>(ctx, d.dds.topic("telemetry"), p, store, kController, count,
                                 [this](const msg::ControllerTelemetry& m) { on_telemetry(m); }));
    add(std::make_unique<StateTap>(ctx, d.dds.topic("master_state"), p, store, kMaster, count,
                                   [this](const msg::DeviceState& m) { on_master(m); }));
    add(std::make_unique<StateTap>(ctx, d.dds.topic("slave_state"), p, store, kSlave, count,
                                   [this](const msg::DeviceState& m) { on_slave(m); }));
    add(std::make_unique<Tap<msg::OperatorForce, msg::OperatorForcePubSubType>>(
        ctx, d.dds.topic("operator_force"), p, store, kOperator, count,
        [this](const msg::OperatorForce& m) {
          const float v[1] = {static_cast<float>(m.fh_star())};
          store.push(Stream::kOperator, m.stamp(), v);
        }));
    add(std::make_unique<Tap<msg::EnvironmentForce, msg::EnvironmentForcePubSubType>>(
        ctx, d.dds.topic("environment_force"), p, store, kEnvironment, count,
        [](const msg::EnvironmentForce&) {}));
    add(std::make_unique<Tap<msg::RelayStamp, msg::RelayStampPubSubType>>(
        ctx, d.dds.topic("relay_stamps"), p, store, kRelay, count,
        [this](const msg::RelayStamp& m) { on_stamp(m); }));
    add(std::make_unique<Tap<msg::ComponentHealth, msg::ComponentHealthPubSubType>>(
        ctx, d.dds.topic("health"), d.dds.event_profile, store, kComponents.size(), count,
        [this](const msg::ComponentHealth& m) { on_health(m); }));
  }
  ~Impl() { ctx.shutdown(); }  // before the taps the readers point to go away

  void on_telemetry(const msg::ControllerTelemetry& m) {
    float v[15] = {static_cast<float>(m.d()),
                   static_cast<float>(m.m()),
                   static_cast<float>(m.q()),
                   static_cast<float>(m.qdot()),
                   static_cast<float>(m.dd_dt()),
                   static_cast<float>(m.margin()),
                   static_cast<float>(m.model_error()),
                   0,
                   0,
                   0,
                   0,
                   0,
                   0,
                   0,
                   static_cast<float>(m.mode())};
    for (std::size_t i = 0; i < 7; ++i) v[7 + i] = static_cast<float>(m.theta()[i]);
    store.push(Stream::kTelemetry, m.stamp(), v);
  }
  void on_master(const msg::DeviceState& m) {
    {
      std::lock_guard<std::mutex> lock(mu);
      master_x = m.x();
      master_v = m.v();
      master_f = m.force();
      has_master = true;
    }
    const float v[2] = {static_cast<float>(m.x()), static_cast<float>(m.force())};
    store.push(Stream::kMaster, m.stamp(), v);
  }
  // The delay-free virtual tool driven by the true forces, as the recording's x_t: stepped
  // once per control period up to the slave sample's tick, with the newest master force.
  void on_slave(const msg::DeviceState& m) {
    float xt = std::nanf("");
    {
      std::lock_guard<std::mutex> lock(mu);
      const long k = std::lround(m.stamp() / period);
      if (has_master && tool_k < 0) {
        tool.reset(master_x, master_v, master_f, m.force());
        tool_k = k;
      } else if (tool_k >= 0) {
        // A restarted run, or a gap longer than a second: restart the tool where it is.
        if (k < tool_k || k - tool_k > 1000) {
          tool.reset(master_x, master_v, master_f, m.force());
          tool_k = k;
        }
        for (; tool_k < k; ++tool_k) tool.step(master_f, m.force());
      }
      if (tool_k >= 0) xt = static_cast<float>(tool.x());
    }
    const float v[3] = {static_cast<float>(m.x()), static_cast<float>(m.force()), xt};
    store.push(Stream::kSlave, m.stamp(), v);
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
    for (std::size_t c = 0; c < kComponents.size(); ++c) {
      if (m.name() != kComponents[c]) continue;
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
  std::mutex mu;  // the derived state below: listeners of different readers run concurrently
  model::VirtualTool tool;
  long tool_k = -1;
  bool has_master = false;
  double master_x = 0, master_v = 0, master_f = 0;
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
