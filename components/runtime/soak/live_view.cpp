#include "runtime/soak/live_view.h"

#include <cmath>

#include "runtime/dds/component_app.h"
#include "runtime/dds/device_apps.h"

namespace tether::soak {

struct LiveView::Impl {
  explicit Impl(const runtime::Deployment& d)
      : ctx(dds::profiles_of(d), "tether/soak"),
        health(ctx, d.dds.topic("health"), d.dds.event_profile),
        master(ctx, d.dds.topic("master_state"), d.dds.periodic_profile),
        slave(ctx, d.dds.topic("slave_state"), d.dds.periodic_profile) {}
  dds::DdsContext ctx;
  dds::HealthReader health;
  dds::StateReader master;
  dds::StateReader slave;
  struct Seen {
    std::uint64_t samples = 0;
    std::uint64_t misses = 0;
    double age_ms = 0.0;
    bool safe = false;
  };
  std::map<std::string, Seen> components;
};

LiveView::LiveView(const runtime::Deployment& d) : impl_(std::make_unique<Impl>(d)) {}
LiveView::~LiveView() {
  if (impl_) impl_->ctx.shutdown();
}

LiveFigures LiveView::poll() {
  Impl& m = *impl_;
  m.health.take_each([&m](const tether_msgs::ComponentHealth& h) {
    Impl::Seen& s = m.components[std::string(h.name().c_str())];
    // A restarted component starts counting again: keep the larger of the two.
    s.samples = std::max<std::uint64_t>(s.samples, h.samples_out());
    s.misses = std::max<std::uint64_t>(s.misses, h.deadline_misses());
    s.age_ms = std::max(s.age_ms, h.max_input_age_ms());
    s.safe = h.state() == static_cast<std::uint8_t>(dds::HealthState::kSafe);
  });
  m.master.take();
  m.slave.take();
  LiveFigures f;
  for (const auto& [name, s] : m.components) {
    f.samples += s.samples;
    f.deadline_misses += s.misses;
    f.worst_input_age_ms = std::max(f.worst_input_age_ms, s.age_ms);
    if (s.safe) f.safe += (f.safe.empty() ? "" : ",") + name;
  }
  if (m.master.has_data() && m.slave.has_data()) {
    f.xm_minus_xs_m = std::abs(m.master.latest().x() - m.slave.latest().x());
  }
  return f;
}

}  // namespace tether::soak
