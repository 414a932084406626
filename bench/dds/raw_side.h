// The pingpong bench's raw path: one participant, writer and reader straight on the Fast DDS
// API (no Tether class between), with QoS from the bench's XML profiles. What the `raw` echo
// and its parent use, and the yardstick the Tether classes are measured against.
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <functional>
#include <string>
#include <utility>

#include "runtime/security/keystore.h"
#include "tetherPubSubTypes.h"

namespace tether::bench {

// The profiles of the QoS file every bench participant uses: loopback only.
constexpr const char* kParticipantProfile = "loopback";
constexpr const char* kPeriodicProfile = "periodic";

namespace fdds = eprosima::fastdds::dds;

bool is_matched(fdds::DataWriter* w);
bool is_matched(fdds::DataReader* r);

// One participant with a writer on `out` and a reader on `in` (with `listener` for
// on_data_available), straight on the Fast DDS API, QoS from the named XML profiles.
class RawSide {
 public:
  RawSide(const std::string& qos_file, int domain, const std::string& name, const char* out,
          const char* in, fdds::DataReaderListener* listener, const security::Properties& props);
  ~RawSide() { shutdown(); }
  RawSide(const RawSide&) = delete;
  RawSide& operator=(const RawSide&) = delete;
  void shutdown();
  bool matched() const { return is_matched(writer_) && is_matched(reader_); }
  fdds::DataWriter* writer() const { return writer_; }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
};

// Calls f on on_data_available (the raw echo, and the listener swapped onto Reader::raw()).
class OnData : public fdds::DataReaderListener {
 public:
  explicit OnData(std::function<void(fdds::DataReader*)> f) : f_(std::move(f)) {}
  void on_data_available(fdds::DataReader* r) override { f_(r); }

 private:
  std::function<void(fdds::DataReader*)> f_;
};

// Takes every sample queued on a raw reader.
template <class F>
void take_all(fdds::DataReader* r, F&& f) {
  tether_msgs::Command c;
  fdds::SampleInfo info;
  while (r->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) f(c);
  }
}

}  // namespace tether::bench
