#include "runtime/soak/live_view.h"

#include <cmath>
#include <vector>

#include "framework/signal.h"
#include "runtime/dds/participant_app.h"
#include "runtime/dds/security_access.h"
#include "runtime/graph/graph.h"
#include "runtime/record/layout.h"
#include "runtime/soak/tracking_norm.h"

namespace tether::soak {
namespace {

using SignalReader = dds::Reader<tether_msgs::SignalFrame, tether_msgs::SignalFramePubSubType>;

// Where a recording column's signals are published: its instance's signal topic, and the
// index of each axis' value in the frame (one column per axis, x_m.0 ..., with more than one).
struct SignalTap {
  std::unique_ptr<SignalReader> reader;
  std::vector<std::size_t> index;
  bool has() const {
    return reader && reader->has_data() && !index.empty() &&
           reader->latest().values().size() > index.back();
  }
  double value(std::size_t axis) const { return reader->latest().values()[index[axis]]; }
};

SignalTap tap(dds::DdsContext& ctx, const runtime::Deployment& d, const runtime::Graph& g,
              const runtime::RecordingLayout& layout, const std::string& column) {
  SignalTap t;
  const runtime::Column* first = nullptr;
  for (std::size_t i = 0; i < d.axes; ++i) {
    const std::size_t c = layout.index(fw::axis_name(column, i, d.axes));
    if (c == runtime::RecordingLayout::kNone) return t;
    const runtime::Column& col = layout.columns()[c];
    if (col.source != runtime::Column::Source::kSignal) return t;
    if (first && col.node != first->node) return t;
    if (!first) first = &col;
    t.index.push_back(col.signal);
  }
  t.reader = std::make_unique<SignalReader>(ctx, dds::signals_topic(*g.nodes()[first->node].spec),
                                            d.dds.periodic_profile);
  return t;
}

}  // namespace

struct LiveView::Impl {
  explicit Impl(const runtime::Deployment& d)
      : ctx(dds::profiles_of(d, dds::kSoakParticipant), "tether/soak"),
        health(ctx, d.dds.topic("health"), d.dds.event_profile),
        graph(d),
        layout(d, graph),
        master(tap(ctx, d, graph, layout, "x_m")),
        slave(tap(ctx, d, graph, layout, "x_s")) {}
  dds::DdsContext ctx;
  dds::HealthReader health;
  runtime::Graph graph;
  runtime::RecordingLayout layout;
  SignalTap master;
  SignalTap slave;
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
  if (m.master.reader) m.master.reader->take();
  if (m.slave.reader) m.slave.reader->take();
  LiveFigures f;
  for (const auto& [name, s] : m.components) {
    f.samples += s.samples;
    f.deadline_misses += s.misses;
    f.worst_input_age_ms = std::max(f.worst_input_age_ms, s.age_ms);
    if (s.safe) f.safe += (f.safe.empty() ? "" : ",") + name;
  }
  if (m.master.has() && m.slave.has()) {
    f.xm_minus_xs_m = tracking_norm(m.master.index.size(), [&m](std::size_t i) {
      return m.master.value(i) - m.slave.value(i);
    });
  }
  return f;
}

}  // namespace tether::soak
