#include "raw_side.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <stdexcept>

namespace tether::bench {

bool is_matched(fdds::DataWriter* w) {
  fdds::PublicationMatchedStatus s;
  return w->get_publication_matched_status(s) == ReturnCode_t::RETCODE_OK && s.current_count > 0;
}
bool is_matched(fdds::DataReader* r) {
  fdds::SubscriptionMatchedStatus s;
  return r->get_subscription_matched_status(s) == ReturnCode_t::RETCODE_OK && s.current_count > 0;
}

RawSide::RawSide(const std::string& qos_file, int domain, const std::string& name, const char* out,
                 const char* in, fdds::DataReaderListener* listener,
                 const security::Properties& props) {
  auto* f = fdds::DomainParticipantFactory::get_instance();
  // Loading the same file again (a later phase of this process) is harmless.
  f->load_XML_profiles_file(qos_file);
  fdds::DomainParticipantQos pq;
  if (f->get_participant_qos_from_profile(kParticipantProfile, pq) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(qos_file + ": no participant profile " + kParticipantProfile);
  }
  pq.name(name);
  for (const auto& [k, v] : props) pq.properties().properties().emplace_back(k, v);
  participant_ = f->create_participant(static_cast<fdds::DomainId_t>(domain), pq);
  if (!participant_) throw std::runtime_error("cannot create participant " + name);
  fdds::TypeSupport type(new tether_msgs::CommandPubSubType());
  type.register_type(participant_);
  auto* pub = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  auto* sub = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  auto* to = participant_->create_topic(out, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  auto* ti = participant_->create_topic(in, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!pub || !sub || !to || !ti) throw std::runtime_error("cannot create raw entities");
  writer_ = pub->create_datawriter_with_profile(to, kPeriodicProfile);
  reader_ = sub->create_datareader_with_profile(ti, kPeriodicProfile, listener,
                                                fdds::StatusMask::data_available());
  if (!writer_ || !reader_) throw std::runtime_error("cannot create raw writer/reader");
}

void RawSide::shutdown() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  participant_ = nullptr;
}

}  // namespace tether::bench
