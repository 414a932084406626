#include "runtime/dds/dds_context.h"

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/attributes/ParticipantAttributes.h>
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <filesystem>
#include <mutex>

namespace tether::dds {
namespace xml = eprosima::fastrtps::xmlparser;

namespace {

// The factory keeps loaded profiles process-wide; load each file once.
void load_once(const std::string& file) {
  static std::mutex mu;
  static std::string loaded;
  std::lock_guard<std::mutex> lock(mu);
  if (loaded == file) return;
  if (!std::filesystem::exists(file)) throw DdsError(file + ": QoS profile file not found");
  if (xml::XMLProfileManager::loadXMLFile(file) != xml::XMLP_ret::XML_OK) {
    throw DdsError(file + ": not a valid Fast DDS XML profile file");
  }
  if (fdds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError(file + ": Fast DDS could not load it");
  }
  loaded = file;
}

}  // namespace

void check_profiles(const DdsProfiles& p) {
  load_once(p.qos_file);
  eprosima::fastrtps::ParticipantAttributes pa;
  if (xml::XMLProfileManager::fillParticipantAttributes(p.participant_profile, pa, false) !=
      xml::XMLP_ret::XML_OK) {
    throw DdsError(p.qos_file + ": no such participant profile '" + p.participant_profile + "'");
  }
  for (const std::string& name :
       {p.periodic_profile, p.delayed_profile, p.event_profile, p.lockstep_profile}) {
    if (name.empty()) continue;
    eprosima::fastrtps::PublisherAttributes w;
    eprosima::fastrtps::SubscriberAttributes r;
    if (xml::XMLProfileManager::fillPublisherAttributes(name, w, false) != xml::XMLP_ret::XML_OK) {
      throw DdsError(p.qos_file + ": no data_writer profile '" + name + "'");
    }
    if (xml::XMLProfileManager::fillSubscriberAttributes(name, r, false) != xml::XMLP_ret::XML_OK) {
      throw DdsError(p.qos_file + ": no data_reader profile '" + name + "'");
    }
  }
}

void check_reader_profile(const std::string& qos_file, const std::string& name) {
  load_once(qos_file);
  eprosima::fastrtps::SubscriberAttributes r;
  if (xml::XMLProfileManager::fillSubscriberAttributes(name, r, false) != xml::XMLP_ret::XML_OK) {
    throw DdsError(qos_file + ": no data_reader profile '" + name + "'");
  }
}

void bind_udp_to(fdds::DomainParticipantQos& qos, const std::string& address) {
  for (auto& t : qos.transport().user_transports) {
    auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(t);
    if (!udp) continue;
    auto copy = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(*udp);
    copy->interfaceWhiteList = {address};
    t = copy;
  }
}

namespace {

eprosima::fastrtps::rtps::Locator_t udp_locator(const std::string& address, int port) {
  eprosima::fastrtps::rtps::Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(l, address);
  l.port = static_cast<std::uint32_t>(port);  // 0: Fast DDS fills in the domain's ports
  return l;
}

}  // namespace

void apply_network(fdds::DomainParticipantQos& qos, const DdsProfiles& p) {
  if (!p.interface_address.empty()) bind_udp_to(qos, p.interface_address);
  using D = DdsProfiles::Discovery;
  if (p.discovery == D::kProfile || p.discovery == D::kMulticast) return;
  auto& b = qos.wire_protocol().builtin;
  // An explicit metatraffic unicast locator turns multicast discovery off.
  b.metatrafficUnicastLocatorList.clear();
  b.metatrafficUnicastLocatorList.push_back(udp_locator(p.interface_address, 0));
  b.metatrafficMulticastLocatorList.clear();
  if (p.discovery == D::kPeers) {
    b.initialPeersList.clear();
    for (const auto& a : p.peers) b.initialPeersList.push_back(udp_locator(a, 0));
    return;
  }
  // A client of the discovery server `fastdds discovery -i 0` starts: its GUID prefix is the
  // default one of server id 0.
  eprosima::fastrtps::rtps::RemoteServerAttributes server;
  eprosima::fastrtps::rtps::get_server_client_default_guidPrefix(0, server.guidPrefix);
  server.metatrafficUnicastLocatorList.push_back(udp_locator(p.server_address, p.server_port));
  b.discovery_config.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
  b.discovery_config.m_DiscoveryServers.clear();
  b.discovery_config.m_DiscoveryServers.push_back(server);
  b.initialPeersList.clear();
}

DdsContext::DdsContext(const DdsProfiles& profiles, const std::string& participant_name)
    : profiles_(profiles) {
  check_profiles(profiles_);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(profiles_.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    throw DdsError("participant profile '" + profiles_.participant_profile + "' unreadable");
  }
  qos.name(participant_name);
  apply_network(qos, profiles_);
  for (const auto& [name, value] : profiles_.properties) {
    qos.properties().properties().emplace_back(name, value);
  }
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(profiles_.domain), qos);
  if (!participant_) throw DdsError("cannot create participant " + participant_name);
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw DdsError("cannot create publisher/subscriber");
}

DdsContext::~DdsContext() {
  shutdown();
}

void DdsContext::shutdown() {
  if (participant_) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    participant_ = nullptr;
  }
}

fdds::Topic* DdsContext::topic(const std::string& name, const fdds::TypeSupport& type) {
  // Creating the same topic twice in one participant returns nullptr: look it up first.
  if (auto* d = participant_->lookup_topicdescription(name)) return static_cast<fdds::Topic*>(d);
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
    // Already registered by an earlier topic of the same type: fine.
  }
  fdds::Topic* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("cannot create topic " + name + " of type " + type.get_type_name());
  return t;
}

}  // namespace tether::dds
