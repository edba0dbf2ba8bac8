#pragma once
/// The test's ROS 2 peer on eProsima Fast DDS: a participant with writers and readers of ROS 2
/// topics (rt/<name>), the QoS of rclcpp's profiles.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <map>
#include <optional>
#include <string>

#include "fastdds_types.hpp"

namespace mrtt::fastdds_types {

class Peer {
 public:
  /// On domain $ROS_DOMAIN_ID (0 when unset), as the nodes.
  Peer();
  ~Peer();
  Peer(const Peer&) = delete;
  Peer& operator=(const Peer&) = delete;

  /// The type support of T under its ROS 2 DDS name, registered once.
  template <class T>
  void register_type(const char* dds_name) {
    eprosima::fastdds::dds::TypeSupport type(new TopicType<T>(dds_name));
    type.register_type(participant_);
  }
  /// A writer or reader of ROS topic `ros_name` ("/robot0/odom": DDS topic rt/robot0/odom) of the
  /// registered type `dds_name`; latched: transient local, keep last 1, else keep last 10; always reliable.
  eprosima::fastdds::dds::DataWriter* writer(const std::string& ros_name, const char* dds_name, bool latched = false);
  eprosima::fastdds::dds::DataReader* reader(const std::string& ros_name, const char* dds_name, bool latched = false);

 private:
  eprosima::fastdds::dds::Topic* topic(const std::string& ros_name, const char* dds_name);
  eprosima::fastdds::dds::DomainParticipant* participant_;
  eprosima::fastdds::dds::Publisher* publisher_;
  eprosima::fastdds::dds::Subscriber* subscriber_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

/// The number of remote endpoints matched with a writer or reader right now.
int matched(eprosima::fastdds::dds::DataWriter* writer);
int matched(eprosima::fastdds::dds::DataReader* reader);

/// The next valid sample of `reader` within `timeout_seconds`, none by then.
template <class T>
std::optional<T> take(eprosima::fastdds::dds::DataReader* reader, double timeout_seconds);

}  // namespace mrtt::fastdds_types
