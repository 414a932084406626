// tether-security-peer: one DDS participant for the security tests, in its own process, on a
// loopback profile of qos/tether.xml. It publishes and/or subscribes tether_msgs::Command on
// one topic, with DDS Security from a keystore (--keystore, --name) or without, and counts
// what it saw:
//   writer    writes Commands at 1 kHz (f_cs = --value) until stdin closes or --seconds
//   reader    takes Commands until --until samples arrived, stdin closes or --seconds
//   intruder  both, on the same topic (its writer's samples carry --value)
// It prints READY once its endpoints exist, FIRST_SAMPLE when a sample from another
// participant arrived, and last, "RESULT key=value ...", the counters the tests assert on:
//   participant  1 if the participant was created (0: Fast DDS refused it)
//   writer, reader  1 if created (0: refused, e.g. by access control)
//   participants  remote participants discovered;  endpoints  remote writers and readers
//   (an intruder's own writer and reader match each other: only other participants count)
//   matched_w, matched_r  most remote readers/writers matched at once
//   received  samples taken from other participants;  foreign  of which f_cs != --expect;
//   written  samples written
#include <fastdds/rtps/common/InstanceHandle.h>
#include <poll.h>
#include <unistd.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

#include "runtime/security/keystore.h"
#include "tetherPubSubTypes.h"

namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GUID_t;
using eprosima::fastrtps::rtps::GuidPrefix_t;
using eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
using eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
using eprosima::fastrtps::rtps::WriterDiscoveryInfo;

struct Options {
  std::string role;
  std::string qos_file;
  std::string profile = "loopback_udp";
  std::string data_profile = "periodic";
  int domain = 0;
  std::string keystore;
  std::string name;
  std::string topic = "tether/command";
  double value = 0.0;
  double expect = 0.0;
  double seconds = 20.0;
  long until = 0;
  unsigned long long seq_start = 0;  // the first sequence number written (a forger's: 2^40)
};

// This participant's GUID prefix: the intruder's own writer and reader find each other, and
// only what comes from other participants counts. Set before any endpoint exists.
GuidPrefix_t& own_prefix() {
  static GuidPrefix_t prefix;
  return prefix;
}
bool remote(const GUID_t& g) {
  return g.guidPrefix != own_prefix();
}
bool remote(const fdds::InstanceHandle_t& h) {
  return remote(eprosima::fastrtps::rtps::iHandle2GUID(h));
}

// Discovery counts. The listener is given at creation with StatusMask::none(): discovery
// callbacks still come, and no data callback is taken from the readers.
class Discovery : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*,
                                ParticipantDiscoveryInfo&& info) override {
    if (info.status == ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) ++participants;
  }
  void on_subscriber_discovery(fdds::DomainParticipant*, ReaderDiscoveryInfo&& info) override {
    if (info.status == ReaderDiscoveryInfo::DISCOVERED_READER && remote(info.info.guid())) {
      ++endpoints;
    }
  }
  void on_publisher_discovery(fdds::DomainParticipant*, WriterDiscoveryInfo&& info) override {
    if (info.status == WriterDiscoveryInfo::DISCOVERED_WRITER && remote(info.info.guid())) {
      ++endpoints;
    }
  }
  std::atomic<int> participants{0};
  std::atomic<int> endpoints{0};
};

// Matches with other participants' endpoints: now and the most at once.
struct RemoteMatches {
  void change(const fdds::InstanceHandle_t& peer, int delta) {
    if (!remote(peer)) return;
    const int n = now.fetch_add(delta) + delta;
    int m = most.load();
    while (n > m && !most.compare_exchange_weak(m, n)) {
    }
  }
  std::atomic<int> now{0};
  std::atomic<int> most{0};
};
class WriterMatches : public fdds::DataWriterListener {
 public:
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    m.change(s.last_subscription_handle, s.current_count_change);
  }
  RemoteMatches m;
};
class ReaderMatches : public fdds::DataReaderListener {
 public:
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& s) override {
    m.change(s.last_publication_handle, s.current_count_change);
  }
  RemoteMatches m;
};

struct Counts {
  int participant = 0, writer = 0, reader = 0, matched_w = 0, matched_r = 0;
  long received = 0, foreign = 0, written = 0;
};

void print(const Counts& c, const Discovery& d) {
  std::printf(
      "RESULT participant=%d writer=%d reader=%d participants=%d endpoints=%d matched_w=%d "
      "matched_r=%d received=%ld foreign=%ld written=%ld\n",
      c.participant, c.writer, c.reader, d.participants.load(), d.endpoints.load(), c.matched_w,
      c.matched_r, c.received, c.foreign, c.written);
  std::fflush(stdout);
}

bool stdin_closed() {
  pollfd p{0, POLLIN, 0};
  if (poll(&p, 1, 0) <= 0) return false;
  char buf[64];
  return read(0, buf, sizeof buf) <= 0;
}

int run(const Options& o) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(o.qos_file) != ReturnCode_t::RETCODE_OK) {
    std::fprintf(stderr, "%s: cannot load\n", o.qos_file.c_str());
    return 2;
  }
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(o.profile, qos) != ReturnCode_t::RETCODE_OK) {
    std::fprintf(stderr, "no participant profile %s\n", o.profile.c_str());
    return 2;
  }
  qos.name("security-peer/" + o.role);
  if (!o.keystore.empty()) {
    for (const auto& [k, v] : tether::security::participant_properties(o.keystore, o.name)) {
      qos.properties().properties().emplace_back(k, v);
    }
  }
  Discovery discovery;
  Counts c;
  fdds::DomainParticipant* p = factory->create_participant(
      static_cast<fdds::DomainId_t>(o.domain), qos, &discovery, fdds::StatusMask::none());
  if (!p) {
    print(c, discovery);
    return 3;
  }
  c.participant = 1;
  own_prefix() = p->guid().guidPrefix;
  fdds::TypeSupport type(new tether_msgs::CommandPubSubType());
  type.register_type(p);
  fdds::Topic* topic = p->create_topic(o.topic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
  WriterMatches writer_matches;
  ReaderMatches reader_matches;
  if (topic && (o.role == "writer" || o.role == "intruder")) {
    fdds::Publisher* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    writer = pub ? pub->create_datawriter_with_profile(topic, o.data_profile, &writer_matches,
                                                       fdds::StatusMask::publication_matched())
                 : nullptr;
    c.writer = writer ? 1 : 0;
  }
  if (topic && (o.role == "reader" || o.role == "intruder")) {
    fdds::Subscriber* sub = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    reader = sub ? sub->create_datareader_with_profile(topic, o.data_profile, &reader_matches,
                                                       fdds::StatusMask::subscription_matched())
                 : nullptr;
    c.reader = reader ? 1 : 0;
  }
  std::printf("READY\n");
  std::fflush(stdout);

  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.seconds);
  auto next = std::chrono::steady_clock::now();
  tether_msgs::Command msg;
  fdds::SampleInfo info;
  for (long k = 0; std::chrono::steady_clock::now() < end && !stdin_closed(); ++k) {
    if (writer) {
      msg.seq(o.seq_start + static_cast<unsigned long long>(k));
      msg.f_cs()[0] = o.value;
      if (writer->write(&msg)) ++c.written;
    }
    if (reader) {
      while (reader->take_next_sample(&msg, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || !remote(info.sample_identity.writer_guid())) continue;
        if (++c.received == 1) {
          std::printf("FIRST_SAMPLE\n");
          std::fflush(stdout);
        }
        if (msg.f_cs()[0] != o.expect) ++c.foreign;
      }
      if (o.until > 0 && c.received >= o.until) break;
    }
    next += std::chrono::milliseconds(1);
    std::this_thread::sleep_until(next);
  }
  p->delete_contained_entities();
  factory->delete_participant(p);
  c.matched_w = writer_matches.m.most.load();
  c.matched_r = reader_matches.m.most.load();
  print(c, discovery);
  return 0;
}

int parse_and_run(int argc, char** argv) {
  Options o;
  CLI::App app{"One DDS participant for the security tests (loopback only)"};
  app.add_option("--role", o.role)
      ->required()
      ->check(CLI::IsMember({"writer", "reader", "intruder"}));
  app.add_option("--qos", o.qos_file)->required();
  app.add_option("--profile", o.profile);
  app.add_option("--data-profile", o.data_profile);
  app.add_option("--domain", o.domain)->required()->check(CLI::Range(150, 169));
  app.add_option("--keystore", o.keystore);
  app.add_option("--name", o.name);
  app.add_option("--topic", o.topic);
  app.add_option("--value", o.value);
  app.add_option("--expect", o.expect);
  app.add_option("--seconds", o.seconds);
  app.add_option("--until", o.until);
  app.add_option("--seq-start", o.seq_start, "the first sequence number written");
  CLI11_PARSE(app, argc, argv);
  return run(o);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return parse_and_run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "security-peer: %s\n", e.what());
    return 2;
  }
}
