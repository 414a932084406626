// The relay channel's queue keeps its samples in a ring and releases a due prefix when they
// are in egress order. It must release exactly what the plain form does (partition every
// held sample into due and kept, sort the due ones stably by egress): that form is kept here
// as the reference, and both are fed the same samples through reordering, duplicating and
// spiking faults, with an overflowing capacity and with release times that skip ticks.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "../support/relay_fault.h"
#include "common/samples.h"
#include "framework/channel_queue.h"
#include "framework/faults.h"
#include "model/delay_profile.h"

namespace tether {
namespace {

using fw::FaultKind;
using fw::RelayFault;
using Held = fw::ChannelQueue<CommandSample>::Held;

// The plain form: what the queue did before it kept a ring.
class ReferenceQueue {
 public:
  explicit ReferenceQueue(std::size_t capacity) : capacity_(capacity) {}
  void push(const Held& h) {
    if (held_.size() == capacity_) held_.erase(held_.begin());
    held_.push_back(h);
  }
  std::vector<Held> release(double now) {
    std::vector<Held> due, kept;
    for (const Held& h : held_) (h.egress <= now ? due : kept).push_back(h);
    held_ = kept;
    for (std::size_t k = 1; k < due.size(); ++k) {
      for (std::size_t j = k; j > 0 && due[j].egress < due[j - 1].egress; --j) {
        std::swap(due[j], due[j - 1]);
      }
    }
    return due;
  }

 private:
  std::size_t capacity_;
  std::vector<Held> held_;
};

struct Case {
  std::vector<RelayFault> faults;
  std::size_t capacity;
  std::uint64_t seed;
};

// Feeds one command per tick for 4 s through two channels with the same profile, faults and
// seed: one into the ring, one whose routing fills the reference. Releases at ticks drawn to
// skip up to 40 ms (a consumer that was down), and compares every release.
void expect_same_releases(const Case& c) {
  auto tau = std::make_shared<model::CosineDelay>(0.05, 0.04, 2.0, 0.0);
  fw::FaultInjector ring_faults(c.faults, c.seed, 1);
  fw::FaultInjector ref_faults(c.faults, c.seed, 1);
  fw::DelayChannel ring_channel("ring", tau, 0, &ring_faults);
  fw::DelayChannel ref_channel("ref", tau, 0, &ref_faults);
  fw::ChannelQueue<CommandSample> ring(c.capacity);
  ReferenceQueue ref(c.capacity);
  std::mt19937_64 rng(c.seed);
  std::uniform_int_distribution<int> skip(0, 39);
  long next_release = 0;
  std::size_t releases = 0, released = 0;
  bool out_of_order = false;
  for (long k = 0; k <= 4000; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    if (k == next_release) {
      std::vector<Held> got;
      ring.release(t, [&](const Held& h) { got.push_back(h); });
      const std::vector<Held> want = ref.release(t);
      ASSERT_EQ(got.size(), want.size()) << "release at t = " << t;
      for (std::size_t i = 0; i < got.size(); ++i) {
        ASSERT_EQ(got[i].seq, want[i].seq) << "t = " << t << ", sample " << i;
        ASSERT_EQ(got[i].egress, want[i].egress);
        ASSERT_EQ(got[i].sample.seq, want[i].sample.seq);
        out_of_order = out_of_order || (i > 0 && got[i].seq < got[i - 1].seq);
      }
      ++releases;
      released += got.size();
      next_release = k + 1 + skip(rng);
    }
    CommandSample s;
    s.seq = static_cast<std::uint64_t>(k);
    const fw::SampleHeader h{k, false, t};
    ring.enter(ring_channel, s, h, t);
    Held held{s, h, t, 0.0, ref_channel.next_seq()};
    double copy = 0.0;
    const int copies = ref_channel.route(t, k, held.egress, copy);
    if (copies >= 1) ref.push(held);
    if (copies == 2) {
      held.egress = copy;
      ref.push(held);
    }
  }
  EXPECT_GT(releases, 100u);
  if (c.capacity > 1000) {
    EXPECT_GT(released, 1000u);
  } else {
    EXPECT_GT(released, 10u);
    EXPECT_GT(ring.overflowed(), 1000u);  // the drops compared are many
  }
  // A full queue drops what entered first, which is what the faults held back: only a queue
  // with room lets a reordered sample out behind the ones that overtook it.
  if (!c.faults.empty() && c.capacity > 1000) {
    EXPECT_TRUE(out_of_order) << "the faults never reordered a sample";
  }
}

using test::fault;

RelayFault reorder() {
  RelayFault f = fault(FaultKind::kReorder, 0.5, 1.0);
  f.probability = 0.3;
  f.by_s = 0.015;
  return f;
}

RelayFault duplicate() {
  RelayFault f = fault(FaultKind::kDuplicate, 1.2, 1.5);
  f.probability = 0.4;
  f.after_s = 0.004;
  return f;
}

RelayFault spike() {
  RelayFault f = fault(FaultKind::kSpike, 2.5, 0.3);
  f.factor = 4.0;
  return f;
}

TEST(ChannelQueue, ReleasesWhatThePlainFormReleasesInOrder) {
  expect_same_releases({{}, 4096, 1});
}

TEST(ChannelQueue, ReleasesWhatThePlainFormReleasesThroughFaults) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    expect_same_releases({{reorder(), duplicate(), spike()}, 4096, seed});
  }
}

// 16 samples held at most, against up to ~90 ms of delay at 1 kHz: the queue overflows all
// the time, dropping the sample that entered first.
TEST(ChannelQueue, DropsWhatThePlainFormDropsWhenFull) {
  expect_same_releases({{}, 16, 7});
  expect_same_releases({{reorder(), duplicate(), spike()}, 16, 8});
}

}  // namespace
}  // namespace tether
