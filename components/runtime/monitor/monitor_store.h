// What the monitor knows: the streams it records (each a preallocated ring, long enough for
// the longest window), each component's health, and the run's metadata. Live, DDS listener
// threads push into it; replay fills it once. HTTP threads read it in chunks, so a reader
// never holds the lock long enough to make a 1 kHz listener wait more than a few µs.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "runtime/monitor/stream_plan.h"
#include "runtime/monitor/stream_ring.h"

namespace tether::monitor {

struct ComponentStatus {
  // From the component's own ComponentHealth messages.
  bool health_seen = false;
  std::uint8_t state = 0;  // 0 starting, 1 ready, 2 running, 3 safe, 4 stopped
  std::uint64_t deadline_misses = 0;
  std::uint64_t liveliness_lost = 0;
  std::uint64_t safe_episodes = 0;
  double max_input_age_ms = 0.0;
  double stamp = 0.0;
  // What the monitor sees of the component's periodic topic.
  bool data_seen = false;
  std::int64_t last_heard_ns = 0;  // CLOCK_MONOTONIC
  int alive = -1;                  // writers alive by liveliness; -1: not known yet
  std::uint64_t monitor_liveliness_lost = 0;
  // Replay only: the verdict of summary.json.
  std::string replay_verdict;
};

struct RunMeta {
  std::string mode = "live";  // live | replay
  std::string deployment;     // name
  std::string source;         // the deployment file or the run folder
  double period_s = 1e-3;
  double duration_s = 0.0;
  double end_s = 0.0;  // replay: last recorded time
  std::array<double, 7> theta_min{};
  std::array<double, 7> theta_max{};
  int domain = 0;
  // The instances the health panel lists, in the deployment's order.
  std::vector<std::string> components;
  // The streams the store holds (stream_plan.h); empty: the five curated ones, every column.
  std::vector<StreamSpec> streams;
  // A component heard nothing from for this long while others were heard shows as lost...
  double lost_after_s = 0.3;
  // ...and so does every component when nothing at all was heard for this long.
  double all_silent_s = 3.0;
};

class MonitorStore {
 public:
  // Rings long enough for `history_s` of data at the period.
  MonitorStore(const RunMeta& meta, double history_s);

  // Allocation-free: the 1 kHz path. A curated stream the plan left out takes nothing.
  void push(Stream s, double t, const float* v);
  // By the stream's index in plan(); `v` holds its columns' values.
  void push(std::size_t stream, double t, const float* v);
  void heard(std::size_t component, std::int64_t now_ns);
  void set_alive(std::size_t component, int alive, bool lost_now);
  // Health messages (a few Hz): may allocate.
  void set_health(std::size_t component, const ComponentStatus& from_health);
  void set_replay_verdict(std::size_t component, const ComponentStatus& s);

  const RunMeta& meta() const { return meta_; }
  const std::vector<StreamSpec>& plan() const { return meta_.streams; }
  // Where a curated stream is in plan() (StreamColumn::kNone: left out).
  std::size_t index_of(Stream s) const { return curated_at_[static_cast<std::size_t>(s)]; }
  // The index of an instance in meta().components; its size when there is no such one.
  std::size_t component_index(const std::string& name) const;
  double latest_time() const;
  std::uint64_t pushed(Stream s) const;

  // How far every stream has come: what a live client has been sent up to.
  struct Progress {
    std::vector<std::uint64_t> pushed;  // rows pushed into each stream so far (none: 0)
    double latest = 0.0;                // the newest time over all streams
  };
  // The progress now, in one lock, and in `oldest` the time of the oldest row any stream
  // received after `since` (+inf when none). A stream that stalled and then delivers its
  // backlog has rows older than the newest of the others: a client must send those again.
  Progress progress(const Progress& since, double& oldest) const;

  // The dashboard's JSON: buckets k0 .. k0+n-1 of width b of every stream.
  std::string frame_json(double b, std::int64_t k0, std::size_t n) const;
  std::string health_json(std::int64_t now_ns) const;
  std::string meta_json() const;
  // For tests and the benchmark: a status word per component ("ok", "lost", ...).
  std::string status_of(std::size_t component, std::int64_t now_ns) const;

 private:
  RunMeta meta_;
  mutable std::mutex mu_;
  std::vector<StreamRing> streams_;
  std::array<std::size_t, kStreams> curated_at_{};
  std::vector<ComponentStatus> health_;  // one per meta_.components
};

std::int64_t monotonic_now_ns();
// One JSON number: NaN and infinities as null.
void append_number(std::string& out, double v);

}  // namespace tether::monitor
