#include "fastdds_peer.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <chrono>
#include <cstdlib>
#include <stdexcept>

namespace mrtt::fastdds_types {

using namespace eprosima::fastdds::dds;

Peer::Peer() {
  const char* text = std::getenv("ROS_DOMAIN_ID");
  const int domain = text ? std::atoi(text) : 0;
  DomainParticipantQos qos = PARTICIPANT_QOS_DEFAULT;
  qos.name("mrtt_dds_test_peer");
  participant_ = DomainParticipantFactory::get_instance()->create_participant(static_cast<DomainId_t>(domain), qos);
  if (participant_ == nullptr) throw std::runtime_error("Fast DDS: no participant on domain " + std::to_string(domain));
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
}

Peer::~Peer() {
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Topic* Peer::topic(const std::string& ros_name, const char* dds_name) {
  const std::string name = "rt" + ros_name;
  auto [found, added] = topics_.emplace(name, nullptr);
  if (added) found->second = participant_->create_topic(name, dds_name, TOPIC_QOS_DEFAULT);
  if (found->second == nullptr) throw std::runtime_error("Fast DDS: no topic " + name + " of type " + dds_name);
  return found->second;
}

namespace {

template <class Qos>
Qos ros_qos(Qos qos, bool latched) {
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = latched ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = latched ? 1 : 10;
  return qos;
}

}  // namespace

DataWriter* Peer::writer(const std::string& ros_name, const char* dds_name, bool latched) {
  DataWriterQos qos = ros_qos(DATAWRITER_QOS_DEFAULT, latched);
  // Fast DDS asks for acknowledgements every 3 s by default; the test waits for them every step.
  qos.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 10'000'000);
  DataWriter* writer = publisher_->create_datawriter(topic(ros_name, dds_name), qos);
  if (writer == nullptr) throw std::runtime_error("Fast DDS: no writer of rt" + ros_name);
  return writer;
}

DataReader* Peer::reader(const std::string& ros_name, const char* dds_name, bool latched) {
  DataReader* reader = subscriber_->create_datareader(topic(ros_name, dds_name), ros_qos(DATAREADER_QOS_DEFAULT, latched));
  if (reader == nullptr) throw std::runtime_error("Fast DDS: no reader of rt" + ros_name);
  return reader;
}

int matched(DataWriter* writer) {
  PublicationMatchedStatus status;
  writer->get_publication_matched_status(status);
  return status.current_count;
}

int matched(DataReader* reader) {
  SubscriptionMatchedStatus status;
  reader->get_subscription_matched_status(status);
  return status.current_count;
}

template <class T>
std::optional<T> take(DataReader* reader, double timeout_seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_seconds);
  for (;;) {
    T sample{};
    SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      if (info.valid_data) return sample;
    const double left = std::chrono::duration<double>(until - std::chrono::steady_clock::now()).count();
    if (left <= 0.0) return std::nullopt;
    reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(std::min(left, 0.5)));
  }
}

template std::optional<Twist> take<Twist>(DataReader*, double);
template std::optional<TargetEstimates> take<TargetEstimates>(DataReader*, double);
template std::optional<Odometry> take<Odometry>(DataReader*, double);
template std::optional<Measurement> take<Measurement>(DataReader*, double);
template std::optional<PoseArray> take<PoseArray>(DataReader*, double);

}  // namespace mrtt::fastdds_types
