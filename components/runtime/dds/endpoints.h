// Typed writers and readers over DdsContext, with the data writer/reader profile named by
// the deployment. A reader returns the newest sample with an explicit NoData / OldData /
// NewData, and counts deadline misses, liveliness changes and matches from its listener.
#pragma once

#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <time.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "runtime/dds/dds_context.h"

namespace tether::dds {

enum class ReadResult { kNoData, kOldData, kNewData };

// Apparent one-way transit of a topic's samples: the reader's reception stamp minus the
// writer's source stamp, both Fast DDS wall-clock stamps of their own hosts. Across hosts it
// includes their clock offset; paired with the reverse hop it estimates that offset.
struct TransitStats {
  double min_s = 1e300;
  double sum_s = 0.0;
  std::uint64_t n = 0;
  void add(const fdds::SampleInfo& info) {
    const double d =
        static_cast<double>(info.reception_timestamp.to_ns() - info.source_timestamp.to_ns()) *
        1e-9;
    if (d < min_s) min_s = d;
    sum_s += d;
    ++n;
  }
};

// A process hosts one component: while muted (a soak's "stops publishing but stays alive"
// fault, sent by the launcher) none of its writers sends anything. CLOCK_MONOTONIC ns.
inline std::atomic<std::int64_t>& mute_until_ns() {
  static std::atomic<std::int64_t> until{0};
  return until;
}
inline bool muted_now() {
  const std::int64_t until = mute_until_ns().load(std::memory_order_relaxed);
  if (until == 0) return false;
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec < until;
}

class WriterStatus : public fdds::DataWriterListener {
 public:
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    matched.store(s.current_count);
  }
  std::atomic<int> matched{0};
};

template <class T, class PubSubType>
class Writer {
 public:
  Writer(DdsContext& ctx, const std::string& topic, const std::string& profile) {
    fdds::Topic* t = ctx.topic(topic, fdds::TypeSupport(new PubSubType()));
    writer_ = ctx.publisher()->create_datawriter_with_profile(
        t, profile, &status_, fdds::StatusMask::publication_matched());
    if (!writer_) throw DdsError("cannot create writer on " + topic + " with profile " + profile);
  }
  bool write(T& sample) {
    if (muted_now()) return false;
    ++written_;
    return writer_->write(&sample);
  }
  int matched() const { return status_.matched.load(); }
  std::uint64_t written() const { return written_; }
  // Reliable writers: waits (bounded) until every matched reader acknowledged what was
  // written, so a last sample written just before leaving is not lost with the participant.
  void wait_acked(double seconds) {
    eprosima::fastrtps::Duration_t d(seconds);
    writer_->wait_for_acknowledgments(d);
  }

 private:
  WriterStatus status_;
  fdds::DataWriter* writer_ = nullptr;
  std::uint64_t written_ = 0;
};

class ReaderStatus : public fdds::DataReaderListener {
 public:
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    matched.store(s.current_count);
  }
  void on_requested_deadline_missed(fdds::DataReader*,
                                    const fdds::RequestedDeadlineMissedStatus&) override {
    ++deadline_misses;
  }
  void on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& s) override {
    alive.store(s.alive_count);
    if (s.not_alive_count_change > 0) ++liveliness_lost;
  }
  std::atomic<int> matched{0};
  std::atomic<int> alive{0};
  std::atomic<std::uint64_t> deadline_misses{0};
  std::atomic<std::uint64_t> liveliness_lost{0};
};

// Every reader of this process with its topic, for the per-topic counts in <name>.json.
inline std::vector<std::pair<std::string, const ReaderStatus*>>& reader_registry() {
  static std::vector<std::pair<std::string, const ReaderStatus*>> readers;
  return readers;
}

template <class T, class PubSubType>
class Reader {
 public:
  ~Reader() {
    auto& r = reader_registry();
    r.erase(
        std::remove_if(r.begin(), r.end(), [this](const auto& e) { return e.second == &status_; }),
        r.end());
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  Reader(DdsContext& ctx, const std::string& topic, const std::string& profile) : topic_(topic) {
    reader_registry().emplace_back(topic, &status_);
    fdds::Topic* t = ctx.topic(topic, fdds::TypeSupport(new PubSubType()));
    fdds::StatusMask mask = fdds::StatusMask::subscription_matched();
    mask << fdds::StatusMask::requested_deadline_missed() << fdds::StatusMask::liveliness_changed();
    reader_ = ctx.subscriber()->create_datareader_with_profile(t, profile, &status_, mask);
    if (!reader_) throw DdsError("cannot create reader on " + topic + " with profile " + profile);
  }

  // Takes everything queued and keeps the newest in `latest()`.
  ReadResult take() {
    bool got = false;
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      transit_.add(info);
      latest_ = scratch_;
      got = true;
      ++received_;
    }
    if (got) {
      has_ = true;
      return ReadResult::kNewData;
    }
    return has_ ? ReadResult::kOldData : ReadResult::kNoData;
  }
  // Takes everything queued and keeps the sample with the greatest key(sample), counting in
  // `older` those not newer than the one held: a sample older than one already seen is never
  // returned. kNewData only when something newer arrived.
  template <class Key>
  ReadResult take_newest(const Key& key, std::uint64_t& older) {
    bool got = false;
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      ++received_;
      transit_.add(info);  // every sample that crossed, older or not
      if (has_ && !(key(scratch_) > key(latest_))) {
        ++older;
        continue;
      }
      latest_ = scratch_;
      has_ = true;
      got = true;
    }
    if (got) return ReadResult::kNewData;
    return has_ ? ReadResult::kOldData : ReadResult::kNoData;
  }
  // Takes every queued sample, calling f on each in arrival order (the relay needs all).
  template <class F>
  std::size_t take_each(F&& f) {
    std::size_t n = 0;
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      transit_.add(info);
      f(scratch_);
      ++n;
      ++received_;
    }
    return n;
  }
  // Takes one queued sample, calling f on it; false when none was queued.
  template <class F>
  bool take_one(F&& f) {
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      transit_.add(info);
      ++received_;
      f(scratch_);
      return true;
    }
    return false;
  }
  const T& latest() const { return latest_; }
  bool has_data() const { return has_; }
  // Blocks until a sample is waiting to be taken, at most `seconds`; false on timeout.
  bool wait_for_data(double seconds) {
    return reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(seconds));
  }
  const ReaderStatus& status() const { return status_; }
  std::uint64_t received() const { return received_; }
  const std::string& topic() const { return topic_; }
  const TransitStats& transit() const { return transit_; }
  fdds::DataReader* raw() const { return reader_; }

 private:
  std::string topic_;
  ReaderStatus status_;
  fdds::DataReader* reader_ = nullptr;
  T scratch_;
  T latest_;
  TransitStats transit_;
  bool has_ = false;
  std::uint64_t received_ = 0;
};

}  // namespace tether::dds
