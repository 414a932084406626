// The samples of one relay channel, waiting for their egress time. Preallocated at build
// time; push and release never allocate. Due samples leave in egress order (a profile with
// tau' >= 1, or a fault, can make a later sample due first), stably: samples due at the same
// time keep their order of entry.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "framework/delay_channel.h"
#include "framework/sample.h"

namespace tether::fw {

template <class T>
class ChannelQueue {
 public:
  struct Held {
    T sample{};
    SampleHeader header;
    double ingress = 0.0;
    double egress = 0.0;
    std::uint64_t seq = 0;
  };

  explicit ChannelQueue(std::size_t capacity) : ring_(capacity), due_(capacity) {}

  // Routes a sample through the channel's delay and faults, holding 0, 1 or 2 copies.
  void enter(DelayChannel& ch, const T& s, const SampleHeader& h, double ingress) {
    Held held{s, h, ingress, 0.0, ch.next_seq()};
    double copy_egress = 0.0;
    ++entered_;
    // Producer ticks skipped since the last sample taken in: what never reached the relay.
    if (h.tick > last_tick_ + 1 && entered_ > 1)
      missed_ += static_cast<std::uint64_t>(h.tick - last_tick_ - 1);
    if (h.tick > last_tick_) last_tick_ = h.tick;
    const int copies = ch.route(ingress, h.tick, held.egress, copy_egress);
    if (copies >= 1) push(held);
    if (copies == 2) {
      held.egress = copy_egress;
      push(held);
    }
  }

  // Hands every sample due by `now` to deliver(const Held&), in egress order; returns how
  // many. The queue keeps the rest.
  template <class F>
  std::size_t release(double now, F&& deliver) {
    if (in_order_) return release_front(now, deliver);
    return release_any(now, deliver);
  }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return ring_.size(); }
  const ChannelStamp& last() const { return last_; }
  std::uint64_t forwarded() const { return forwarded_; }
  std::uint64_t entered() const { return entered_; }  // samples routed in, before faults
  // Producer ticks between the first and the newest sample taken in that never came.
  std::uint64_t missed() const { return missed_; }
  std::uint64_t overflowed() const { return overflowed_; }

 private:
  Held& at(std::size_t k) { return ring_[(head_ + k) % ring_.size()]; }

  void push(const Held& h) {
    if (size_ == ring_.size()) {
      // Full: drop the oldest, which is the first to be late anyway.
      pop_front();
      ++overflowed_;
    }
    // Held in egress order (what a causal profile without faults gives): the due samples are
    // then a prefix, released from the front without touching the rest.
    // A NaN egress counts as out of order: it is never due, and must not block the front.
    if (size_ > 0 && !(h.egress >= at(size_ - 1).egress)) in_order_ = false;
    at(size_++) = h;
  }
  void pop_front() {
    head_ = (head_ + 1) % ring_.size();
    --size_;
  }

  template <class F>
  std::size_t release_front(double now, F& deliver) {
    std::size_t n_due = 0;
    while (size_ > 0 && at(0).egress <= now) {
      const Held& h = at(0);
      last_ = {h.seq, h.ingress, h.egress};
      deliver(h);
      pop_front();
      ++n_due;
    }
    forwarded_ += n_due;
    return n_due;
  }

  // Out of egress order: the due samples leave sorted by egress, stably, and the kept ones
  // stay in their order of entry.
  template <class F>
  std::size_t release_any(double now, F& deliver) {
    std::size_t n_due = 0;
    std::size_t kept = 0;
    for (std::size_t k = 0; k < size_; ++k) {
      if (at(k).egress <= now) {
        due_[n_due++] = at(k);
      } else {
        at(kept++) = at(k);
      }
    }
    size_ = kept;
    in_order_ = true;
    for (std::size_t k = 1; k < size_ && in_order_; ++k) {
      in_order_ = at(k).egress >= at(k - 1).egress;
    }
    // Insertion sort: stable, allocation-free (std::stable_sort takes a heap buffer), and
    // linear on the nearly ordered input a fault leaves.
    for (std::size_t k = 1; k < n_due; ++k) {
      for (std::size_t j = k; j > 0 && due_[j].egress < due_[j - 1].egress; --j) {
        std::swap(due_[j], due_[j - 1]);
      }
    }
    for (std::size_t k = 0; k < n_due; ++k) {
      last_ = {due_[k].seq, due_[k].ingress, due_[k].egress};
      deliver(due_[k]);
    }
    forwarded_ += n_due;
    return n_due;
  }

  std::vector<Held> ring_;  // size_ samples from head_, wrapping
  std::vector<Held> due_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  bool in_order_ = true;
  ChannelStamp last_;
  std::uint64_t forwarded_ = 0;
  std::uint64_t entered_ = 0;
  std::uint64_t missed_ = 0;
  long last_tick_ = -1;
  std::uint64_t overflowed_ = 0;
};

}  // namespace tether::fw
