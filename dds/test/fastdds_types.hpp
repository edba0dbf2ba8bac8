#pragma once
/// The test peer's ROS 2 types on eProsima Fast DDS, written by hand from the rosidl definitions
/// (dds/test/rosidl_msg, ros2/mrtt_msgs/msg), not from mrtt's IDL: so the cross-vendor test
/// also checks that IDL's wire layout. Each type's fields are listed once, in .msg order; the
/// CDR encoding (XCDR1, little endian, as ROS 2's RMWs write it) is fastcdr's.

#include <fastcdr/Cdr.h>
#include <fastdds/dds/topic/TopicDataType.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mrtt::fastdds_types {

struct Time { std::int32_t sec = 0; std::uint32_t nanosec = 0; };
struct Header { Time stamp; std::string frame_id; };
struct Vector3 { double x = 0.0, y = 0.0, z = 0.0; };
using Point = Vector3;  // the same fields: x, y, z
struct Quaternion { double x = 0.0, y = 0.0, z = 0.0, w = 1.0; };
struct Pose { Point position; Quaternion orientation; };
struct PoseWithCovariance { Pose pose; std::array<double, 36> covariance{}; };
struct Twist { Vector3 linear, angular; };
struct TwistWithCovariance { Twist twist; std::array<double, 36> covariance{}; };
struct Odometry { Header header; std::string child_frame_id; PoseWithCovariance pose; TwistWithCovariance twist; };
struct Pose2D { double x = 0.0, y = 0.0, theta = 0.0; };
struct Measurement {  // mrtt_msgs/Measurement
  Header header;
  std::string robot;
  std::uint32_t target = 0;
  std::uint8_t kind = 0;
  double range = 0.0, bearing = 0.0;
  Pose2D sensor_pose;
};
struct TargetEstimates { Header header; std::vector<PoseWithCovariance> targets; };  // mrtt_msgs/TargetEstimates
struct PoseArray { Header header; std::vector<Pose> poses; };

template <class A> void fields(A& a, Time& m) { a(m.sec); a(m.nanosec); }
template <class A> void fields(A& a, Header& m) { a(m.stamp); a(m.frame_id); }
template <class A> void fields(A& a, Vector3& m) { a(m.x); a(m.y); a(m.z); }
template <class A> void fields(A& a, Quaternion& m) { a(m.x); a(m.y); a(m.z); a(m.w); }
template <class A> void fields(A& a, Pose& m) { a(m.position); a(m.orientation); }
template <class A> void fields(A& a, PoseWithCovariance& m) { a(m.pose); a(m.covariance); }
template <class A> void fields(A& a, Twist& m) { a(m.linear); a(m.angular); }
template <class A> void fields(A& a, TwistWithCovariance& m) { a(m.twist); a(m.covariance); }
template <class A> void fields(A& a, Odometry& m) { a(m.header); a(m.child_frame_id); a(m.pose); a(m.twist); }
template <class A> void fields(A& a, Pose2D& m) { a(m.x); a(m.y); a(m.theta); }
template <class A> void fields(A& a, Measurement& m) {
  a(m.header); a(m.robot); a(m.target); a(m.kind); a(m.range); a(m.bearing); a(m.sensor_pose);
}
template <class A> void fields(A& a, TargetEstimates& m) { a(m.header); a(m.targets); }
template <class A> void fields(A& a, PoseArray& m) { a(m.header); a(m.poses); }

/// Reads (`in`) or writes a sample field by field: primitives and strings as fastcdr encodes
/// them, fixed arrays element by element, sequences as their length then their elements.
template <bool in>
struct Archive {
  eprosima::fastcdr::Cdr& cdr;
  template <class T>
  void operator()(T& value) {
    if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
      if constexpr (in) cdr >> value; else cdr << value;
    } else if constexpr (requires { value.size(); value[0]; } && !requires { value.resize(0); }) {
      for (auto& element : value) (*this)(element);
    } else if constexpr (requires { value.resize(0); }) {
      std::uint32_t size = static_cast<std::uint32_t>(value.size());
      (*this)(size);
      if constexpr (in) value.resize(size);
      for (auto& element : value) (*this)(element);
    } else {
      fields(*this, value);
    }
  }
};

/// Fast DDS's type support for T under its ROS 2 DDS name, e.g. "nav_msgs::msg::dds_::Odometry_".
template <class T>
class TopicType : public eprosima::fastdds::dds::TopicDataType {
 public:
  explicit TopicType(const char* dds_name) {
    setName(dds_name);
    m_typeSize = 16384;  // the payload pool's buffers; the test's samples are far smaller
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->max_size);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    payload->encapsulation = cdr.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
    try {
      cdr.serialize_encapsulation();
      Archive<false>{cdr}(*static_cast<T*>(data));
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    payload->length = static_cast<std::uint32_t>(cdr.getSerializedDataLength());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(payload->data), payload->length);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    try {
      cdr.read_encapsulation();
      payload->encapsulation = cdr.endianness() == eprosima::fastcdr::Cdr::BIG_ENDIANNESS ? CDR_BE : CDR_LE;
      Archive<true>{cdr}(*static_cast<T*>(data));
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [this, data] {  // serialized once into a scratch buffer: the test's samples are small
      eprosima::fastrtps::rtps::SerializedPayload_t scratch(m_typeSize);
      return serialize(data, &scratch) ? scratch.length : m_typeSize;
    };
  }
  void* createData() override { return new T(); }
  void deleteData(void* data) override { delete static_cast<T*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace mrtt::fastdds_types
