// Typed ports. A component declares them in its constructor (Setup::input / output) and
// keeps the handles; the host (lockstep or DDS) fills inputs before each step and takes
// outputs after it. What a step reads is explicit, as in OROCOS RTT: no data yet, old data,
// or new data; and every sample that arrived since the last tick, in arrival order, with
// its arrival time (a device applies each command from the moment it arrived).
//
// The host side (deliver, begin_tick, take) is allocation-free: buffers are sized when the
// graph is built.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "framework/sample.h"

namespace tether::fw {

enum class ReadStatus { kNoData, kOldData, kNewData };

// One sample as it reached an input.
template <class T>
struct Arrival {
  T sample{};
  SampleHeader header;
};

// How an input is guarded. Stale: no new sample for longer than max_age_s. The host turns a
// guarded condition into the component's safe mode, counts and logs it, in both hosts alike.
//
// kDeployment resolves to the deployment's dds.max_input_age_s for a direct connection; for
// one through a relay channel, to that plus the spread of the channel's delay over the run
// (its largest minus its smallest value): when the delay rises by D, nothing arrives for D,
// and that is the network the controller is built for, not a dead producer. A dead producer
// is seen on a direct watch (InputPolicy::watch). A watch allows silence up to the link's
// round trip as its consumer knows it (Component::link_round_trip_s), within
// [dds.max_input_age_s, dds.max_input_age_cap_s]: a stall shorter than the round trip is what
// the controller already lives with as delay, and the cap bounds how long a dead peer goes
// unnoticed whatever a command claims.
struct InputPolicy {
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  static constexpr double kDeployment = -1.0;
  double max_age_s = kNever;
  bool safe_when_stale = false;
  // The sample's producer (through relays, the component that wrote it first) is in safe
  // mode: say so at once rather than when its flagged samples have crossed the network.
  bool safe_with_producer = false;
  // Whether the component acts on the value (false: a liveness watch). Descriptive only:
  // `tether components` tells a measurement from a watch by it.
  bool value_used = true;

  // Keep the newest sample, however old: no safety role (a source's law).
  static constexpr InputPolicy hold() { return {}; }
  // The deployment's input age bound; stale or a producer in safe mode means safe mode.
  static constexpr InputPolicy guard() { return {kDeployment, true, true, true}; }
  // Only that the producer is alive (its value unused): stale means safe mode.
  static constexpr InputPolicy watch() { return {kDeployment, true, false, false}; }
  // A measurement a controller acts on: stale means safe mode, the producer's safe mode does
  // not. A producer goes safe when this consumer's commands stop (or are flagged safe), so
  // following its flag would keep both in safe mode for good after any outage.
  static constexpr InputPolicy measurement() { return {kDeployment, true, false, true}; }

  // A liveness watch: stale means safe mode, and nothing else about its producer matters.
  constexpr bool is_watch() const { return safe_when_stale && !safe_with_producer && !value_used; }
};

class InputPort {
 public:
  InputPort(std::string name, const char* type, InputPolicy policy, std::string doc)
      : name_(std::move(name)), type_(type), policy_(policy), doc_(std::move(doc)) {}
  virtual ~InputPort() = default;
  InputPort(const InputPort&) = delete;
  InputPort& operator=(const InputPort&) = delete;

  const std::string& name() const { return name_; }
  const char* type() const { return type_; }
  const InputPolicy& policy() const { return policy_; }
  const std::string& doc() const { return doc_; }
  // An optional input may stay unconnected (a liveness watch); any other must be wired.
  bool is_optional() const { return optional_; }

  bool fresh() const { return fresh_; }  // a newer sample arrived since the last tick
  bool has_data() const { return has_; }
  ReadStatus status() const {
    return fresh_ ? ReadStatus::kNewData : has_ ? ReadStatus::kOldData : ReadStatus::kNoData;
  }
  const SampleHeader& newest_header() const { return newest_header_; }
  // How many samples arrived since the last tick (arrivals() of In<T> holds them).
  std::size_t arrived() const { return n_; }

  // Host side.
  virtual void reserve(std::size_t capacity) = 0;
  // Before the deliveries of the tick at t (the consumer's clock).
  void begin_tick(double t) {
    n_ = 0;
    fresh_ = false;
    now_ = t;
  }
  std::uint64_t older_refused() const { return older_; }
  std::uint64_t overflowed() const { return overflowed_; }
  // A restarted process begins with nothing received.
  void forget() {
    n_ = 0;
    fresh_ = false;
    has_ = false;
    newest_header_ = {};
  }

 protected:
  std::string name_;
  const char* type_;
  InputPolicy policy_;
  std::string doc_;
  SampleHeader newest_header_;
  std::size_t n_ = 0;
  bool fresh_ = false;
  bool has_ = false;
  std::uint64_t older_ = 0;
  std::uint64_t overflowed_ = 0;
  bool optional_ = false;
  double now_ = 0.0;  // the tick being delivered to
};

class Link;
class DelayChannel;

template <class T>
class In final : public InputPort {
 public:
  In(std::string name, InputPolicy policy, std::string doc)
      : InputPort(std::move(name), SampleTraits<T>::name, policy, std::move(doc)) {
    reserve(8);
  }
  In& optional() {
    optional_ = true;
    return *this;
  }
  // A check every sample must pass to reach this input at all (set at configure time): what
  // fails it is dropped and counted, so that it is neither the newest sample nor fresh. A
  // device uses it to drop commands its controller cannot have sent (a forged sequence
  // number would otherwise make every genuine command "older", the input stale, the device
  // safe). A plain function and a context pointer: nothing allocates on delivery.
  // `now`: the time of the tick being delivered to; nothing genuine arrives later than that.
  using Filter = bool (*)(const T& sample, const SampleHeader& header, double now,
                          const void* context);
  In& filter(Filter f, const void* context) {
    filter_ = f;
    filter_context_ = context;
    return *this;
  }
  std::uint64_t filtered() const { return filtered_; }

  // The newest sample by the type's order key; nullptr before the first.
  const T* newest() const { return has_ ? &newest_ : nullptr; }
  // The samples that arrived since the last tick, in arrival order: arrived() of them.
  const Arrival<T>* arrivals() const { return buffer_.data(); }

  void reserve(std::size_t capacity) override { buffer_.resize(capacity); }
  // One sample reaching this input, in arrival order. A full buffer drops the oldest arrival
  // (the first to be late anyway) and counts it.
  void deliver(const T& s, const SampleHeader& h) {
    if (filter_ && !filter_(s, h, now_, filter_context_)) {
      ++filtered_;
      return;
    }
    if (n_ == buffer_.size()) {
      for (std::size_t i = 1; i < n_; ++i) buffer_[i - 1] = buffer_[i];
      --n_;
      ++overflowed_;
    }
    buffer_[n_] = {s, h};
    ++n_;
    if (!has_ || SampleTraits<T>::order(s) > SampleTraits<T>::order(newest_)) {
      newest_ = s;
      newest_header_ = h;
      has_ = true;
      fresh_ = true;
    } else {
      ++older_;
    }
  }

 private:
  std::vector<Arrival<T>> buffer_;
  T newest_{};
  Filter filter_ = nullptr;
  const void* filter_context_ = nullptr;
  std::uint64_t filtered_ = 0;
};

class OutputPort {
 public:
  OutputPort(std::string name, const char* type, std::string doc)
      : name_(std::move(name)), type_(type), doc_(std::move(doc)) {}
  virtual ~OutputPort() = default;
  OutputPort(const OutputPort&) = delete;
  OutputPort& operator=(const OutputPort&) = delete;
  const std::string& name() const { return name_; }
  const char* type() const { return type_; }
  const std::string& doc() const { return doc_; }
  // Host side: whether the component wrote since the host last took it.
  bool written() const { return written_; }
  void taken() { written_ = false; }
  std::uint64_t count() const { return count_; }
  // The lockstep executor's link from this output to `in` (of the same type), direct or
  // through a delay channel holding up to `capacity` samples (framework/link.h).
  virtual std::unique_ptr<Link> link_to(InputPort& in, DelayChannel* channel,
                                        std::size_t capacity) = 0;

 protected:
  std::string name_;
  const char* type_;
  std::string doc_;
  bool written_ = false;
  std::uint64_t count_ = 0;
};

template <class T>
class Out final : public OutputPort {
 public:
  Out(std::string name, std::string doc)
      : OutputPort(std::move(name), SampleTraits<T>::name, std::move(doc)) {}
  void write(const T& s) {
    value_ = s;
    written_ = true;
    ++count_;
  }
  const T& value() const { return value_; }
  std::unique_ptr<Link> link_to(InputPort& in, DelayChannel* channel,
                                std::size_t capacity) override;

 private:
  T value_{};
};

}  // namespace tether::fw

// Out<T>::link_to is defined with the links, which every user of Out<T> needs for its vtable.
#include "framework/link.h"  // IWYU pragma: export
