#include "participant.hpp"

#include <charconv>
#include <cstdlib>
#include <cstring>

#include "mrtt/error.hpp"

namespace mrtt::dds_io {

std::string dds_topic_name(std::string_view name) {
  std::string topic = "rt";
  if (!name.starts_with('/')) topic += '/';
  return topic.append(name);
}

int ros_domain_id() {
  const char* text = std::getenv("ROS_DOMAIN_ID");
  if (text == nullptr || *text == '\0') return 0;
  int domain = -1;
  const char* end = text + std::strlen(text);
  const auto [stop, error] = std::from_chars(text, end, domain);
  if (error != std::errc{} || stop != end || domain < 0 || domain > 232)
    throw InvalidInput("ROS_DOMAIN_ID", std::string("not a domain id in [0, 232]: \"") + text + "\"");
  return domain;
}

Entity::Entity(dds_entity_t handle, const std::string& what) : handle_(handle) {
  if (handle_ < 0) throw IoError(what, std::string("DDS: ") + dds_strretcode(handle_));
}

Entity::~Entity() {
  if (handle_ > 0) dds_delete(handle_);
}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

Participant::Participant(int domain)
    : domain_(domain),
      participant_(dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr),
                   "DDS domain " + std::to_string(domain)) {}

namespace detail {
namespace {

struct QosHandle {
  QosHandle(Qos qos, int depth) : qos(dds_create_qos()) {
    switch (qos) {
      case Qos::ros_default:
        dds_qset_reliability(this->qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
        dds_qset_durability(this->qos, DDS_DURABILITY_VOLATILE);
        dds_qset_history(this->qos, DDS_HISTORY_KEEP_LAST, 10);
        break;
      case Qos::sensor_data:
        dds_qset_reliability(this->qos, DDS_RELIABILITY_BEST_EFFORT, 0);
        dds_qset_durability(this->qos, DDS_DURABILITY_VOLATILE);
        dds_qset_history(this->qos, DDS_HISTORY_KEEP_LAST, 5);
        break;
      case Qos::latched:
        dds_qset_reliability(this->qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
        dds_qset_durability(this->qos, DDS_DURABILITY_TRANSIENT_LOCAL);
        dds_qset_history(this->qos, DDS_HISTORY_KEEP_LAST, 1);
        break;
    }
    if (depth > 0) dds_qset_history(this->qos, DDS_HISTORY_KEEP_LAST, depth);
  }
  ~QosHandle() { dds_delete_qos(qos); }
  QosHandle(const QosHandle&) = delete;
  QosHandle& operator=(const QosHandle&) = delete;
  dds_qos_t* qos;
};

dds_entity_t topic(const Participant& participant, const dds_topic_descriptor_t& type, const std::string& name) {
  const dds_entity_t handle = dds_create_topic(participant.get(), &type, name.c_str(), nullptr, nullptr);
  if (handle < 0) throw IoError(name, std::string("DDS topic of type ") + type.m_typename + ": " + dds_strretcode(handle));
  return handle;  // the participant's: deleted with it
}

}  // namespace

dds_entity_t create_writer(const Participant& participant, const dds_topic_descriptor_t& type, const std::string& name,
                           Qos qos, int depth) {
  const QosHandle settings(qos, depth);
  return dds_create_writer(participant.get(), topic(participant, type, name), settings.qos, nullptr);
}

dds_entity_t create_reader(const Participant& participant, const dds_topic_descriptor_t& type, const std::string& name,
                           Qos qos, int depth) {
  const QosHandle settings(qos, depth);
  return dds_create_reader(participant.get(), topic(participant, type, name), settings.qos, nullptr);
}

void write(dds_entity_t writer, const void* sample, const std::string& topic) {
  const dds_return_t result = dds_write(writer, sample);
  if (result < 0) throw IoError(topic, std::string("DDS write: ") + dds_strretcode(result));
}

bool acknowledged(dds_entity_t writer, double timeout, const std::string& topic) {
  const dds_return_t result = dds_wait_for_acks(writer, static_cast<dds_duration_t>(timeout * 1e9));
  if (result == DDS_RETCODE_TIMEOUT) return false;
  if (result < 0) throw IoError(topic, std::string("DDS wait for acknowledgements: ") + dds_strretcode(result));
  return true;
}

Loan::Loan(dds_entity_t reader, const std::string& topic) : reader_(reader) {
  const dds_return_t taken = dds_take(reader, samples_, infos_, capacity, capacity);
  if (taken < 0) throw IoError(topic, std::string("DDS take: ") + dds_strretcode(taken));
  size_ = taken;
}

Loan::~Loan() {
  if (size_ > 0) dds_return_loan(reader_, samples_, size_);
}

}  // namespace detail
}  // namespace mrtt::dds_io
