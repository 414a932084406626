// The QoS file: the profiles the deployment names exist, and the loopback profiles keep UDP
// on 127.0.0.1. Nothing here creates a participant, so nothing touches the network.
#include <gtest/gtest.h>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "runtime/dds/dds_context.h"

namespace tether::dds {
namespace {

DdsProfiles project_profiles(const std::string& participant) {
  DdsProfiles p;
  p.qos_file = std::string(TETHER_SOURCE_DIR) + "/qos/tether.xml";
  p.participant_profile = participant;
  p.periodic_profile = "periodic";
  p.delayed_profile = "delayed";
  p.event_profile = "event";
  return p;
}

std::vector<std::string> udp_whitelist(const fdds::DomainParticipantQos& qos) {
  for (const auto& t : qos.transport().user_transports) {
    if (auto u = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t)) {
      return u->interfaceWhiteList;
    }
  }
  return {};
}

fdds::DomainParticipantQos qos_of(const std::string& name) {
  check_profiles(project_profiles(name));
  fdds::DomainParticipantQos qos;
  EXPECT_EQ(
      fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(name, qos),
      ReturnCode_t::RETCODE_OK);
  return qos;
}

TEST(QosProfiles, EveryProfileADeploymentCanNameExists) {
  for (const char* p : {"loopback", "loopback_udp", "loopback_shm", "lan"}) {
    EXPECT_NO_THROW(check_profiles(project_profiles(p))) << p;
  }
  EXPECT_THROW(check_profiles(project_profiles("nope")), DdsError);
}

TEST(QosProfiles, LoopbackProfilesKeepUdpOnLoopbackWithoutBuiltinTransports) {
  for (const char* p : {"loopback", "loopback_udp"}) {
    const fdds::DomainParticipantQos qos = qos_of(p);
    EXPECT_FALSE(qos.transport().use_builtin_transports) << p;
    EXPECT_EQ(udp_whitelist(qos), std::vector<std::string>{"127.0.0.1"}) << p;
    EXPECT_FALSE(qos.wire_protocol().builtin.metatrafficUnicastLocatorList.empty()) << p;
  }
}

TEST(QosProfiles, LanProfileIsBoundToTheDeploymentsInterfaceAddress) {
  fdds::DomainParticipantQos qos = qos_of("lan");
  EXPECT_TRUE(udp_whitelist(qos).empty());
  bind_udp_to(qos, "192.0.2.7");
  EXPECT_EQ(udp_whitelist(qos), std::vector<std::string>{"192.0.2.7"});
  // The shared descriptor the XML parser holds is untouched.
  EXPECT_TRUE(udp_whitelist(qos_of("lan")).empty());
}

// The health writer's history is bounded by its resource limits, not by KEEP_LAST alone: Fast
// DDS 2.9.1 now and then kept one old health sample for good, and the GAP every heartbeat
// then sent to every reader grew with the run until it stalled the machine's loops (the XML
// says how). A full history evicts its oldest sample, whatever instance it belongs to.
TEST(QosProfiles, TheEventWritersHistoryIsBoundedByItsResourceLimits) {
  check_profiles(project_profiles("loopback_udp"));
  namespace xml = eprosima::fastrtps::xmlparser;
  eprosima::fastrtps::PublisherAttributes attr;
  ASSERT_EQ(xml::XMLProfileManager::fillPublisherAttributes("event", attr, false),
            xml::XMLP_ret::XML_OK);
  EXPECT_EQ(attr.topic.historyQos.kind, eprosima::fastrtps::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(attr.topic.historyQos.depth, 1);
  EXPECT_EQ(attr.qos.m_reliability.kind, eprosima::fastrtps::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(attr.qos.m_durability.kind, eprosima::fastrtps::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(attr.topic.resourceLimitsQos.max_samples_per_instance, 1);
  EXPECT_GE(attr.topic.resourceLimitsQos.max_samples, 1);
  EXPECT_LE(attr.topic.resourceLimitsQos.max_samples, 2);
}

}  // namespace
}  // namespace tether::dds
