#ifndef GPIPM_INTERFACES__MESSAGE_TRAITS_HPP_
#define GPIPM_INTERFACES__MESSAGE_TRAITS_HPP_

#include <type_traits>

#include "dds/ddsc/dds_public_impl.h"
#include "gpipm_interfaces/c_arena.hpp"

namespace gpipm {

// Ties a C++ message type to its idlc-generated C type. Specialised for every message by the
// generated header <gpipm_interfaces/msg/<snake_case>.hpp>; undefined for anything else.
// A specialisation provides:
//   using CType = <idlc C struct>;
//   static constexpr const char* type_name;   // DDS type name, "gpipm_interfaces::msg::X"
//   static constexpr const char* idl_path;    // "gpipm_interfaces/msg/X.idl" under share/.../idl
//   static const dds_topic_descriptor_t* descriptor();
//   static void to_c(const T& msg, CType& out, CArena& arena);   // borrows, valid while msg and arena live
//   static void from_c(const CType& in, T& out);                 // deep copy
template <class T>
struct MessageTraits;

namespace detail {
template <class T, class = void>
struct IsMessage : std::false_type {};
template <class T>
struct IsMessage<T, std::void_t<typename MessageTraits<T>::CType>> : std::true_type {};
}  // namespace detail

// True for message types, i.e. when MessageTraits<T> is specialised (include the message's
// header before asking).
template <class T>
inline constexpr bool is_message_v = detail::IsMessage<T>::value;

}  // namespace gpipm

#endif  // GPIPM_INTERFACES__MESSAGE_TRAITS_HPP_
