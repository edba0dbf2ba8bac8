#pragma once
/// DDS entities on Cyclone DDS's C API, named and configured as ROS 2 names and configures them
/// (the ROS 2 design article "Topic and Service name mapping to DDS"; docs/ros2.md): a ROS topic
/// /a/b is the DDS topic rt/a/b, and the QoS are rclcpp's profiles.

#include <dds/dds.h>

#include <string>
#include <string_view>
#include <utility>

namespace mrtt::dds_io {

/// rclcpp's QoS profiles, as the nodes use them; a topic may set a deeper history.
enum class Qos {
  ros_default,  ///< reliable, volatile, keep last 10 (rclcpp's default)
  sensor_data,  ///< best effort, volatile, keep last 5 (rclcpp::SensorDataQoS)
  latched,      ///< reliable, transient local, keep last 1: a late subscriber gets the last sample
};

/// The DDS topic of ROS topic `name` ("/robot0/odom" or "robot0/odom": "rt/robot0/odom").
std::string dds_topic_name(std::string_view name);

/// The domain ROS 2 would use: $ROS_DOMAIN_ID, or 0. InvalidInput naming ROS_DOMAIN_ID when it is
/// not an integer in [0, 232] (the ids whose ports the DDS specification's mapping can form).
int ros_domain_id();

/// Owns a DDS entity and deletes it (with its children) when it goes.
class Entity {
 public:
  Entity() = default;
  /// IoError naming `what` when `handle` is a DDS error code.
  Entity(dds_entity_t handle, const std::string& what);
  ~Entity();
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;

  dds_entity_t get() const { return handle_; }

 private:
  dds_entity_t handle_ = 0;
};

class Participant {
 public:
  /// IoError when Cyclone DDS cannot create it (its configuration, $CYCLONEDDS_URI, is bad).
  explicit Participant(int domain);
  dds_entity_t get() const { return participant_.get(); }
  int domain() const { return domain_; }

 private:
  int domain_;
  Entity participant_;
};

namespace detail {
dds_entity_t create_writer(const Participant& participant, const dds_topic_descriptor_t& type,
                           const std::string& topic, Qos qos, int depth);
dds_entity_t create_reader(const Participant& participant, const dds_topic_descriptor_t& type,
                           const std::string& topic, Qos qos, int depth);
void write(dds_entity_t writer, const void* sample, const std::string& topic);
bool acknowledged(dds_entity_t writer, double timeout, const std::string& topic);
/// A batch of samples on loan from a reader's cache, returned when it goes.
class Loan {
 public:
  Loan(dds_entity_t reader, const std::string& topic);  ///< takes up to capacity samples; IoError
  ~Loan();
  Loan(const Loan&) = delete;
  Loan& operator=(const Loan&) = delete;
  int size() const { return size_; }
  /// Sample `i`, or null when it only carries a change of the writer's state.
  const void* valid(int i) const { return infos_[i].valid_data ? samples_[i] : nullptr; }

 private:
  static constexpr int capacity = 32;
  dds_entity_t reader_;
  void* samples_[capacity] = {};
  dds_sample_info_t infos_[capacity] = {};
  int size_ = 0;
};
}  // namespace detail

/// One topic's writer of type T, whose descriptor idlc generated.
template <class T>
class Writer {
 public:
  /// `depth`: keep last that many instead of the profile's (0).
  Writer(const Participant& participant, const dds_topic_descriptor_t& type, std::string_view ros_name, Qos qos,
         int depth = 0);
  /// IoError naming the topic when the write fails.
  void write(const T& sample) const;
  /// Whether every matched reliable reader acknowledged what was written, within `timeout` seconds.
  bool acknowledged(double timeout) const { return detail::acknowledged(writer_.get(), timeout, topic_); }
  const std::string& topic() const { return topic_; }

 private:
  std::string topic_;
  Entity writer_;
};

/// One topic's reader of type T.
template <class T>
class Reader {
 public:
  Reader(const Participant& participant, const dds_topic_descriptor_t& type, std::string_view ros_name, Qos qos,
         int depth = 0);
  /// Takes every sample received, calling `handle(sample)` for each valid one, in arrival order.
  template <class Handle>
  void take_each(Handle&& handle) const;
  dds_entity_t get() const { return reader_.get(); }
  const std::string& topic() const { return topic_; }

 private:
  std::string topic_;
  Entity reader_;
};


template <class T>
Writer<T>::Writer(const Participant& participant, const dds_topic_descriptor_t& type, std::string_view ros_name, Qos qos,
                  int depth)
    : topic_(dds_topic_name(ros_name)), writer_(detail::create_writer(participant, type, topic_, qos, depth), topic_) {}

template <class T>
void Writer<T>::write(const T& sample) const {
  detail::write(writer_.get(), &sample, topic_);
}

template <class T>
Reader<T>::Reader(const Participant& participant, const dds_topic_descriptor_t& type, std::string_view ros_name, Qos qos,
                  int depth)
    : topic_(dds_topic_name(ros_name)), reader_(detail::create_reader(participant, type, topic_, qos, depth), topic_) {}

template <class T>
template <class Handle>
void Reader<T>::take_each(Handle&& handle) const {
  for (;;) {
    const detail::Loan loan(reader_.get(), topic_);
    if (loan.size() == 0) return;
    for (int i = 0; i < loan.size(); ++i)
      if (const void* sample = loan.valid(i)) handle(*static_cast<const T*>(sample));
  }
}

}  // namespace mrtt::dds_io
