// One DDS participant with its publisher and subscriber, created from named XML profiles.
// QoS comes only from the profile file the deployment names: nothing here sets a QoS value.
// Every returned pointer is checked; failure throws with the profile or topic named.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tether::dds {

namespace fdds = eprosima::fastdds::dds;

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DdsProfiles {
  std::string qos_file;             // Fast DDS XML profiles
  std::string participant_profile;  // e.g. loopback
  std::string periodic_profile;     // data writer/reader profile of the 1 kHz topics
  std::string delayed_profile;      // data writer/reader profile of the relay's delayed copies
  std::string event_profile;        // data writer/reader profile of events and health
  std::string lockstep_profile;     // `run --lockstep`: of every port's topic (empty: not one)
  int domain = 0;
  std::string interface_address;  // bind UDP to this interface (empty: as the profile says)
  // Across hosts (a deployment with hosts:); on one machine the profile decides alone.
  enum class Discovery { kProfile, kMulticast, kPeers, kClient } discovery = Discovery::kProfile;
  std::vector<std::string> peers;  // kPeers: every host's address
  std::string server_address;      // kClient: the discovery server
  int server_port = 0;
  // Extra participant properties, name -> value (DDS Security's, from the keystore).
  std::vector<std::pair<std::string, std::string>> properties;
};

// Applies the deployment's discovery mode and interface to a participant QoS read from the
// profile: the addresses are the deployment's, which a shared XML file cannot know.
void apply_network(fdds::DomainParticipantQos& qos, const DdsProfiles& p);

// Restricts every UDPv4 transport of the participant QoS to `address`. The descriptors are
// copied first: the XML parser shares them between participants.
void bind_udp_to(fdds::DomainParticipantQos& qos, const std::string& address);

// Loads the XML file and checks that every named profile exists in it, without creating
// anything. Throws DdsError naming the file and the missing profile.
void check_profiles(const DdsProfiles& p);
// The same for one data reader profile (the monitor's).
void check_reader_profile(const std::string& qos_file, const std::string& name);

class DdsContext {
 public:
  explicit DdsContext(const DdsProfiles& profiles, const std::string& participant_name);
  ~DdsContext();  // deletes every entity and the participant: peers see us leave at once
  // The same, now: call it while the listeners the entities point to are still alive.
  void shutdown();
  DdsContext(const DdsContext&) = delete;
  DdsContext& operator=(const DdsContext&) = delete;

  // The topic of that name and type, created once per participant.
  fdds::Topic* topic(const std::string& name, const fdds::TypeSupport& type);

  fdds::DomainParticipant* participant() const { return participant_; }
  fdds::Publisher* publisher() const { return publisher_; }
  fdds::Subscriber* subscriber() const { return subscriber_; }
  const DdsProfiles& profiles() const { return profiles_; }

 private:
  DdsProfiles profiles_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
};

}  // namespace tether::dds
