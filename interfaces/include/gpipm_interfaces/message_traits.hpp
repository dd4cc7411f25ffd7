#ifndef GPIPM_INTERFACES__MESSAGE_TRAITS_HPP_
#define GPIPM_INTERFACES__MESSAGE_TRAITS_HPP_

// Ties a C++ message type to its wire form. Specialised for every message by the generated header
// <pkg>/msg/detail/<snake_case>__type_support.hpp; undefined for anything else. Nothing here needs DDS.
// A specialisation provides:
//   static constexpr const char* type_name;      // DDS type name, "sensor_msgs::msg::dds_::PointCloud2_"
//   static constexpr const char* ros_type_name;  // rosbag2 / ROS 2 name, "sensor_msgs/msg/PointCloud2"
//   static void cdr_size(const T& msg, gpipm_interfaces::CdrSizer& out);   // measures the CDR body
//   static void to_cdr(const T& msg, gpipm_interfaces::CdrWriter& out);    // writes it
//   static void from_cdr(gpipm_interfaces::CdrReader& in, T& out);         // reads it back (one copy)

#include <type_traits>

namespace gpipm_interfaces {
class CdrReader;
class CdrSizer;
class CdrWriter;
}  // namespace gpipm_interfaces

namespace gpipm {

template <class T>
struct MessageTraits;

// Specialised for every service by the generated <pkg>/srv/<snake_case>.hpp: `ros_type_name`, "pkg/srv/Name".
// The service type itself has `Request` and `Response`, both messages.
template <class S>
struct ServiceTraits;

namespace detail {
template <class T, class = void>
struct IsMessage : std::false_type {};
template <class T>
struct IsMessage<T, std::void_t<decltype(MessageTraits<T>::ros_type_name)>> : std::true_type {};
}  // namespace detail

// True for message types, i.e. when MessageTraits<T> is specialised (include the message's header first).
template <class T>
inline constexpr bool is_message_v = detail::IsMessage<T>::value;

}  // namespace gpipm

#endif  // GPIPM_INTERFACES__MESSAGE_TRAITS_HPP_
