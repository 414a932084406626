// What the dashboard draws of a deployment, derived from its recording's layout: the paper's
// curated streams (the controller's telemetry, master, slave, operator, the imposed round
// trip), each with only the columns this graph records, and one stream of its own for every
// instance none of whose recorded signals a curated stream draws (a controller, a device or
// a logger of a user's graph). Live and replay fill the same plan, so a run looks the same in
// both. A quantity recorded with a value per axis (x_m.0, x_m.1, ... on more axes than one)
// keeps a column per axis in its curated stream, so every axis is drawn.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "runtime/graph/graph.h"
#include "runtime/record/layout.h"

namespace tether::monitor {

// The curated streams, in this order (their index in a plan that holds all five).
enum class Stream : std::size_t { kTelemetry, kMaster, kSlave, kOperator, kImposed };
constexpr std::size_t kStreams = 5;

// The curated streams' columns, as the dashboard names them, and their names.
const std::vector<std::string>& stream_columns(Stream s);
const char* stream_name(Stream s);

// The most columns a curated stream of a plan has: each of its columns on the most axes. The
// hosts fill a row of a curated stream on the stack, in the 1 kHz listeners.
constexpr std::size_t kMaxCuratedColumns = 96;

struct StreamColumn {
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::string name;
  std::string unit;
  // The recording column it shows: kNone for what the monitor derives (the imposed round
  // trip from the relay's stamps, the controller's mode) and for a column this graph lacks.
  std::size_t layout = kNone;
  bool drawn = true;  // false: this graph has nothing for it (its values stay NaN)
};

struct StreamSpec {
  std::string name;
  bool curated = false;
  std::size_t curated_index = 0;           // curated: its Stream
  std::size_t node = StreamColumn::kNone;  // an instance's own stream: the instance
  std::vector<StreamColumn> columns;
};

// The five curated streams with all their columns and no sources: what the store holds when
// it is given no plan (tests, the synthetic feed).
std::vector<StreamSpec> curated_streams();

// The plan of a deployment. A curated stream keeps all its columns (the hosts fill them by
// position) and is left out when this graph records none of them. A column the recording has
// only per axis (`x_m.0`, `x_m.1`, ... and no `x_m`) becomes those columns, in axis order.
std::vector<StreamSpec> plan_streams(const runtime::RecordingLayout& layout,
                                     const runtime::Graph& g);

// The position of the column `name` in a stream; StreamColumn::kNone when it has none.
std::size_t column_index(const StreamSpec& s, const std::string& name);

}  // namespace tether::monitor
