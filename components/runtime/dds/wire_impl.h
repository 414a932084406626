// The typed implementation of a wire mapping: TETHER_WIRE_TYPE(SAMPLE, IDL, PUBSUB) in one
// source file, with two functions beside it:
//   void to_wire(const SAMPLE&, IDL&);     void from_wire(const IDL&, SAMPLE&);
// (the header is handled here). Registered before main(), like component kinds.
#pragma once

#include "runtime/dds/periodic_loop.h"
#include "runtime/dds/wire.h"

namespace tether::dds {

template <class Idl>
void put_header(const fw::SampleHeader& h, std::uint8_t extra, Idl& m) {
  m.header().tick(h.tick);
  m.header().flags(static_cast<std::uint8_t>((h.safe ? kFlagSafe : 0) | extra));
  m.header().delivered_at(h.arrival);
}

template <class Idl>
fw::SampleHeader get_header(const Idl& m) {
  fw::SampleHeader h;
  h.tick = static_cast<long>(m.header().tick());
  h.safe = (m.header().flags() & kFlagSafe) != 0;
  h.arrival = m.header().delivered_at();
  return h;
}

// Takes one queued message of a lockstep stream and hands it to `on_sample` unless it is a
// marker; returns false when none was queued. `through` becomes its tick at its end of tick.
// Every producer ends every tick, so ends come one tick apart: one that skips a tick means a
// message was lost, and `lost` says after which tick (a lockstep run then cannot go on).
template <class Idl, class PubSub, class F>
bool take_lockstep_one(Reader<Idl, PubSub>& r, long& through, long& lost, F&& on_sample) {
  return r.take_one([&](const Idl& m) {
    const std::uint8_t flags = m.header().flags();
    if ((flags & kFlagNoSample) == 0) on_sample(m);
    if ((flags & kFlagEndOfTick) == 0) return;
    const long tick = static_cast<long>(m.header().tick());
    if (through != kNoTickYet && tick != through + 1 && lost == kNoTickYet) lost = through;
    through = tick;
  });
}

// Until `through` reaches `tick`: takes (take() returns false when nothing was queued) and
// waits for more, at most `seconds` in all.
template <class Take, class Wait>
bool lockstep_until(const long& through, const long& lost, long tick, double seconds, Take&& take,
                    Wait&& wait) {
  const std::int64_t give_up = monotonic_ns() + static_cast<std::int64_t>(seconds * 1e9);
  while (through < tick) {
    if (take()) {
      if (lost != kNoTickYet) return false;
      continue;
    }
    const double left = static_cast<double>(give_up - monotonic_ns()) * 1e-9;
    if (left <= 0 || !wait(left)) return false;
  }
  return true;
}

template <class T, class Idl, class PubSub>
class TypedReader final : public WireReader {
 public:
  TypedReader(DdsContext& ctx, const std::string& topic, const std::string& profile,
              fw::InputPort& in)
      : reader_(ctx, topic, profile), in_(static_cast<fw::In<T>&>(in)) {}
  std::size_t take() override {
    return reader_.take_each([this](const Idl& m) {
      from_wire(m, scratch_);
      in_.deliver(scratch_, get_header(m));
    });
  }
  const ReaderStatus& status() const override { return reader_.status(); }
  const TransitStats& transit() const override { return reader_.transit(); }
  bool wait_for_data(double s) override { return reader_.wait_for_data(s); }
  long lost_after() const override { return lost_; }
  bool take_through(long tick, bool newest_only, double seconds) override {
    bool held = false;
    const bool ok = lockstep_until(
        through_, lost_, tick, seconds,
        [&] {
          return take_lockstep_one(reader_, through_, lost_, [&](const Idl& m) {
            from_wire(m, scratch_);
            held_header_ = get_header(m);
            held = true;
            if (!newest_only) in_.deliver(scratch_, held_header_);
          });
        },
        [&](double left) { return reader_.wait_for_data(left); });
    if (ok && newest_only && held) in_.deliver(scratch_, held_header_);
    return ok;
  }

 private:
  Reader<Idl, PubSub> reader_;
  fw::In<T>& in_;
  T scratch_{};
  fw::SampleHeader held_header_;
  long through_ = kNoTickYet;  // the producer's initial outputs are its tick -1
  long lost_ = kNoTickYet;
};

template <class T, class Idl, class PubSub>
class TypedWriter final : public WireWriter {
 public:
  TypedWriter(DdsContext& ctx, const std::string& topic, const std::string& profile)
      : writer_(ctx, topic, profile) {}
  void write(const fw::OutputPort& out, const fw::SampleHeader& h) override {
    to_wire(static_cast<const fw::Out<T>&>(out).value(), msg_);
    put_header(h, 0, msg_);
    writer_.write(msg_);
  }
  int matched() const override { return writer_.matched(); }
  bool write_end_of_tick(const fw::OutputPort& out, const fw::SampleHeader& h) override {
    to_wire(static_cast<const fw::Out<T>&>(out).value(), msg_);
    put_header(h, kFlagEndOfTick, msg_);
    return writer_.write(msg_);
  }
  bool write_marker(long tick) override {
    fw::SampleHeader h;
    h.tick = tick;
    put_header(h, kFlagEndOfTick | kFlagNoSample, msg_);
    return writer_.write(msg_);
  }

 private:
  Writer<Idl, PubSub> writer_;
  Idl msg_;
};

template <class T, class Idl, class PubSub>
class TypedChannel final : public WireChannel {
 public:
  TypedChannel(DdsContext& ctx, const std::string& in_topic, const std::string& in_profile,
               const std::string& out_topic, const std::string& out_profile, fw::DelayChannel& ch,
               std::size_t capacity)
      : reader_(ctx, in_topic, in_profile),
        writer_(ctx, out_topic, out_profile),
        channel_(ch),
        queue_(capacity) {}
  std::size_t take(IngressClock& clock) override {
    return reader_.take_each([&](const Idl& m) {
      from_wire(m, scratch_);
      const fw::SampleHeader h = get_header(m);
      queue_.enter(channel_, scratch_, h, clock(h));
    });
  }
  bool release_newest(double horizon, fw::ChannelStamp& stamp) override {
    const typename fw::ChannelQueue<T>::Held* newest = nullptr;
    due_ = {};
    const std::size_t n = queue_.release(horizon, [this](const auto& held) { due_ = held; });
    if (n == 0) return false;
    newest = &due_;
    to_wire(newest->sample, msg_);
    fw::SampleHeader h = newest->header;
    h.arrival = newest->egress;
    put_header(h, 0, msg_);
    writer_.write(msg_);
    stamp = queue_.last();
    return true;
  }
  const ReaderStatus& status() const override { return reader_.status(); }
  const TransitStats& transit() const override { return reader_.transit(); }
  int out_matched() const override { return writer_.matched(); }
  std::uint64_t overflowed() const override { return queue_.overflowed(); }
  std::uint64_t forwarded() const override { return queue_.forwarded(); }
  std::uint64_t entered() const override { return queue_.entered(); }
  std::uint64_t missed() const override { return queue_.missed(); }
  bool enter_through(long tick, double period_s, double seconds) override {
    return lockstep_until(
        through_, lost_, tick, seconds,
        [&] {
          return take_lockstep_one(reader_, through_, lost_, [&](const Idl& m) {
            from_wire(m, scratch_);
            const fw::SampleHeader h = get_header(m);
            // As the simulator's link takes it: at the producer's tick time (its initial
            // outputs at 0).
            const double t = h.tick < 0 ? 0.0 : static_cast<double>(h.tick) * period_s;
            queue_.enter(channel_, scratch_, h, t);
          });
        },
        [&](double left) { return reader_.wait_for_data(left); });
  }
  long lost_after() const override { return lost_; }
  std::size_t release_due(long tick, double t) override {
    const std::size_t n = queue_.release(t, [this](const auto& held) {
      to_wire(held.sample, msg_);
      fw::SampleHeader h = held.header;
      h.arrival = held.egress;
      put_header(h, 0, msg_);
      failed_ = !writer_.write(msg_) || failed_;
    });
    fw::SampleHeader end;
    end.tick = tick;
    put_header(end, kFlagEndOfTick | kFlagNoSample, msg_);
    failed_ = !writer_.write(msg_) || failed_;
    return n;
  }
  bool write_failed() const override { return failed_; }

 private:
  long through_ = kNoTickYet;
  long lost_ = kNoTickYet;
  bool failed_ = false;
  Reader<Idl, PubSub> reader_;
  Writer<Idl, PubSub> writer_;
  fw::DelayChannel& channel_;
  fw::ChannelQueue<T> queue_;
  typename fw::ChannelQueue<T>::Held due_;
  T scratch_{};
  Idl msg_;
};

template <class T, class Idl, class PubSub>
bool register_typed_wire() {
  WireType w;
  w.name = fw::SampleTraits<T>::name;
  w.reader = [](DdsContext& c, const std::string& t, const std::string& p,
                fw::InputPort& in) -> std::unique_ptr<WireReader> {
    return std::make_unique<TypedReader<T, Idl, PubSub>>(c, t, p, in);
  };
  w.writer = [](DdsContext& c, const std::string& t,
                const std::string& p) -> std::unique_ptr<WireWriter> {
    return std::make_unique<TypedWriter<T, Idl, PubSub>>(c, t, p);
  };
  w.channel = [](DdsContext& c, const std::string& it, const std::string& ip, const std::string& ot,
                 const std::string& op, fw::DelayChannel& ch,
                 std::size_t cap) -> std::unique_ptr<WireChannel> {
    return std::make_unique<TypedChannel<T, Idl, PubSub>>(c, it, ip, ot, op, ch, cap);
  };
  register_wire_type(std::move(w));
  return true;
}

}  // namespace tether::dds

#define TETHER_WIRE_TYPE(SAMPLE, IDL, PUBSUB, TAG)                  \
  [[maybe_unused]] static const bool tether_wire_registered_##TAG = \
      ::tether::dds::register_typed_wire<SAMPLE, IDL, PUBSUB>()
