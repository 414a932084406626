#include "runtime/monitor/stream_plan.h"

#include <algorithm>
#include <stdexcept>

#include "framework/signal.h"
#include "model/device_dynamics.h"

namespace tether::monitor {

const std::vector<std::string>& stream_columns(Stream s) {
  static const std::vector<std::string> cols[kStreams] = {
      {"d", "m", "q", "dq_dt", "dd_dt", "delay_margin", "delay_model_error", "theta1", "theta2",
       "theta3", "theta4", "theta5", "theta6", "theta7", "mode"},
      {"x_m", "f_h"},
      {"x_s", "f_e", "x_t"},
      {"fh_star"},
      {"d_imposed", "tau1", "tau2"},
  };
  return cols[static_cast<std::size_t>(s)];
}

const char* stream_name(Stream s) {
  static const char* names[kStreams] = {"telemetry", "master", "slave", "operator", "imposed"};
  return names[static_cast<std::size_t>(s)];
}

std::vector<StreamSpec> curated_streams() {
  std::vector<StreamSpec> out;
  for (std::size_t i = 0; i < kStreams; ++i) {
    StreamSpec s;
    s.name = stream_name(static_cast<Stream>(i));
    s.curated = true;
    s.curated_index = i;
    for (const std::string& c : stream_columns(static_cast<Stream>(i))) {
      s.columns.push_back({c, "", StreamColumn::kNone, true});
    }
    out.push_back(std::move(s));
  }
  return out;
}

namespace {

using runtime::Column;
using runtime::RecordingLayout;

StreamColumn recorded(const RecordingLayout& layout, const std::string& name, std::size_t at) {
  return {name, layout.columns()[at].unit, at, true};
}

// The columns of the curated column `name`: the recording's `name`; else, on more axes than
// one, its `name.0`, `name.1`, ... (model::kMaxAxes at most); else one column the graph does
// not record (drawn when the monitor derives it).
void add_columns(const RecordingLayout& layout, const std::string& name, StreamSpec& s) {
  const std::size_t at = layout.index(name);
  if (at != RecordingLayout::kNone) {
    s.columns.push_back(recorded(layout, name, at));
    return;
  }
  const std::size_t before = s.columns.size();
  for (std::size_t i = 0; i < model::kMaxAxes; ++i) {
    const std::string axis = fw::axis_name(name, i, model::kMaxAxes);  // name.i
    const std::size_t a = layout.index(axis);
    if (a == RecordingLayout::kNone) break;
    s.columns.push_back(recorded(layout, axis, a));
  }
  if (s.columns.size() == before) s.columns.push_back({name, "", RecordingLayout::kNone, false});
}

// A curated stream's columns, sourced from the layout by name. What the monitor derives is
// drawn when what it derives it from is recorded.
StreamSpec curated(const RecordingLayout& layout, Stream which) {
  StreamSpec s;
  s.name = stream_name(which);
  s.curated = true;
  s.curated_index = static_cast<std::size_t>(which);
  for (const std::string& c : stream_columns(which)) add_columns(layout, c, s);
  if (s.columns.size() > kMaxCuratedColumns) {  // a new curated column without a larger bound
    throw std::logic_error(std::string("monitor: stream ") + s.name + " has " +
                           std::to_string(s.columns.size()) + " columns, more than " +
                           std::to_string(kMaxCuratedColumns));
  }
  if (which == Stream::kTelemetry) {
    s.columns.back().drawn = layout.index("active") != RecordingLayout::kNone;  // mode
  }
  if (which == Stream::kImposed) {
    s.columns.front().unit = "s";
    s.columns.front().drawn = layout.index("tau1") != RecordingLayout::kNone &&
                              layout.index("tau2") != RecordingLayout::kNone;
  }
  return s;
}

bool any_drawn(const StreamSpec& s) {
  return std::any_of(s.columns.begin(), s.columns.end(),
                     [](const StreamColumn& c) { return c.drawn; });
}

}  // namespace

std::vector<StreamSpec> plan_streams(const RecordingLayout& layout, const runtime::Graph& g) {
  std::vector<StreamSpec> out;
  std::vector<bool> covered(g.nodes().size(), false);
  for (std::size_t i = 0; i < kStreams; ++i) {
    StreamSpec s = curated(layout, static_cast<Stream>(i));
    if (!any_drawn(s)) continue;
    for (const StreamColumn& c : s.columns) {
      if (c.layout == RecordingLayout::kNone) continue;
      const Column& lc = layout.columns()[c.layout];
      if (lc.source == Column::Source::kSignal) covered[lc.node] = true;
    }
    out.push_back(std::move(s));
  }
  // Every other instance that records a signal: a stream of its own, its recorded columns.
  for (std::size_t n = 0; n < g.nodes().size(); ++n) {
    if (covered[n]) continue;
    StreamSpec s;
    s.name = g.nodes()[n].name();
    s.node = n;
    for (std::size_t c = 0; c < layout.size(); ++c) {
      const Column& lc = layout.columns()[c];
      if (lc.source == Column::Source::kSignal && lc.node == n) {
        s.columns.push_back({lc.name, lc.unit, c, true});
      }
    }
    if (s.columns.empty()) continue;
    // An instance may be named like a curated stream that another instance fills.
    while (std::any_of(out.begin(), out.end(),
                       [&s](const StreamSpec& o) { return o.name == s.name; })) {
      s.name += "'";
    }
    out.push_back(std::move(s));
  }
  return out;
}

std::size_t column_index(const StreamSpec& s, const std::string& name) {
  for (std::size_t c = 0; c < s.columns.size(); ++c) {
    if (s.columns[c].name == name) return c;
  }
  return StreamColumn::kNone;
}

}  // namespace tether::monitor
