// Ports on the wire. A component's typed ports become DDS readers and writers of the IDL
// type their sample type travels as (framework/sample.h names it); this is the one place
// that maps one to the other, by the type's name, so the generic host never lists types.
// A type without a mapping is refused when its port is wired, naming the type.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "framework/channel_queue.h"
#include "framework/port.h"
#include "runtime/dds/dds_context.h"
#include "runtime/dds/endpoints.h"

namespace tether::dds {

// Header flags on the wire.
constexpr std::uint8_t kFlagSafe = 1;
// `run --lockstep`: the producer's last message of its tick (header.tick), and a message that
// only says so (no sample in it). Readers stop at it: what follows belongs to later ticks.
constexpr std::uint8_t kFlagEndOfTick = 2;
constexpr std::uint8_t kFlagNoSample = 4;

// How long a lockstep step waits for a peer's tick before it gives the run up: far longer
// than any tick takes (milliseconds), short enough that a dead peer ends the run soon.
constexpr double kLockstepWait_s = 10.0;
// A lockstep reader's "no tick yet" (before the producer's first end of tick) and lost_after()'s
// "none lost".
constexpr long kNoTickYet = -2;

// One input of the hosted component, fed by a topic.
class WireReader {
 public:
  virtual ~WireReader() = default;
  // Takes every queued sample into the input port (in arrival order); returns how many.
  virtual std::size_t take() = 0;
  virtual const ReaderStatus& status() const = 0;
  virtual const TransitStats& transit() const = 0;
  virtual bool wait_for_data(double seconds) = 0;
  // `run --lockstep`: takes messages up to the producer's end of tick `tick` (the rest stays
  // queued) and delivers their samples: every one in order, or only the newest (a direct
  // connection, as the lockstep simulator delivers it). False after `seconds` without it.
  virtual bool take_through(long tick, bool newest_only, double seconds) = 0;
  // After which tick of the producer a message never came (kNoTickYet: none lost).
  virtual long lost_after() const = 0;
};

// One output of the hosted component, written to its topic.
class WireWriter {
 public:
  virtual ~WireWriter() = default;
  virtual void write(const fw::OutputPort& out, const fw::SampleHeader& h) = 0;
  virtual int matched() const = 0;
  // `run --lockstep`: the sample as the producer's end of its tick, or only that end. False:
  // Fast DDS refused it (a lockstep run cannot go on without it).
  virtual bool write_end_of_tick(const fw::OutputPort& out, const fw::SampleHeader& h) = 0;
  virtual bool write_marker(long tick) = 0;
};

// When a sample entered the network: its producer's tick time plus the producer's phase,
// never after it reached the relay (across hosts a producer's clock may run ahead: clamped,
// and counted).
struct IngressClock {
  double period_s = 1e-3;
  double producer_phase = 0.0;
  double received = 0.0;
  std::uint64_t future = 0;
  double operator()(const fw::SampleHeader& h) {
    const double sent = (static_cast<double>(h.tick) + producer_phase) * period_s;
    if (sent <= received) return sent;
    ++future;
    return received;
  }
};

// A relay channel: the producer's topic in, a delay channel, the consumer's topic out.
class WireChannel {
 public:
  virtual ~WireChannel() = default;
  // Takes every queued sample into the channel's queue; returns how many.
  virtual std::size_t take(IngressClock& clock) = 0;
  // Publishes the newest sample due by `horizon` (older due ones are superseded: the
  // consumer keeps only the newest); false when none was due.
  virtual bool release_newest(double horizon, fw::ChannelStamp& stamp) = 0;
  virtual const ReaderStatus& status() const = 0;
  virtual const TransitStats& transit() const = 0;
  virtual int out_matched() const = 0;
  virtual std::uint64_t overflowed() const = 0;
  virtual std::uint64_t forwarded() const = 0;
  virtual std::uint64_t entered() const = 0;  // samples taken in, before the faults
  virtual std::uint64_t missed() const = 0;   // producer ticks skipped between them
  // `run --lockstep`: takes the producer's messages up to its end of tick `tick` into the
  // queue, each entering at its tick's time (the lockstep simulator's ingress); false after
  // `seconds` without it. Then releases everything due by `t` to the consumer, in egress
  // order, and ends the consumer's tick `tick` (a marker when nothing was due).
  virtual bool enter_through(long tick, double period_s, double seconds) = 0;
  virtual std::size_t release_due(long tick, double t) = 0;
  virtual long lost_after() const = 0;    // as WireReader's
  virtual bool write_failed() const = 0;  // a release_due that Fast DDS refused to send
};

struct WireType {
  std::string name;  // the IDL type
  std::unique_ptr<WireReader> (*reader)(DdsContext&, const std::string& topic,
                                        const std::string& profile, fw::InputPort& in);
  std::unique_ptr<WireWriter> (*writer)(DdsContext&, const std::string& topic,
                                        const std::string& profile);
  std::unique_ptr<WireChannel> (*channel)(DdsContext&, const std::string& in_topic,
                                          const std::string& in_profile,
                                          const std::string& out_topic,
                                          const std::string& out_profile, fw::DelayChannel& ch,
                                          std::size_t capacity);
};

// The mapping for an IDL type name; throws DdsError when there is none.
const WireType& wire_type(const std::string& name);
void register_wire_type(WireType t);

}  // namespace tether::dds
