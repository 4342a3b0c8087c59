#include "robodyn/lcm/bounded_decode.h"

#include <cstdint>
#include <string>

#include "robodyn/common/error.h"

namespace robodyn::lcm {

namespace {

// LCM encodes integers big-endian; a message starts with its 8-byte type fingerprint.
int64_t read_big_endian(const void* data, int offset, int bytes) {
  const auto* p = static_cast<const uint8_t*>(data) + offset;
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  if (bytes < 8 && ((v >> (8 * bytes - 1)) & 1)) v |= ~uint64_t{0} << (8 * bytes);  // sign-extend
  return static_cast<int64_t>(v);
}

void check_size(const char* type, int size, int minimum) {
  if (size < minimum)
    throw Error(std::string(type) + ": " + std::to_string(size) +
                " bytes, fewer than its fixed part (" + std::to_string(minimum) + ")");
  if (size > kMaxMessageBytes)
    throw Error(std::string(type) + ": " + std::to_string(size) + " bytes, more than the " +
                std::to_string(kMaxMessageBytes) + " accepted");
}

void check_joints(const char* type, int64_t got, int expected) {
  if (got != expected)
    throw Error(std::string(type) + ": num_joints is " + std::to_string(got) + "; expected " +
                std::to_string(expected) + " (checked before decoding)");
}

// lcm-gen's string decoder computes length − 1 (signed overflow for INT32_MIN) and passes it to
// assign() (std::length_error for 0), so the joint names' length fields are checked first:
// each at least 1 (the terminating NUL) and within the datagram.
void check_strings(const char* type, const void* data, int size, int at, int count) {
  for (int i = 0; i < count; ++i) {
    if (size - at < 4) return;  // truncated: the generated decoder reports it
    const int64_t length = read_big_endian(data, at, 4);
    if (length < 1 || length > size - at - 4)
      throw Error(std::string(type) + ": joint name " + std::to_string(i) + " has length field " +
                  std::to_string(length) + "; a string's length field must be 1.." +
                  std::to_string(size - at - 4));
    at += 4 + static_cast<int>(length);
  }
}

template <typename Message>
void decode_all(const char* type, const void* data, int size, Message& msg) {
  const int used = msg.decode(data, 0, size);
  if (used < 0)
    throw Error(std::string(type) + ": cannot decode the message (wrong type or truncated)");
  if (used != size)
    throw Error(std::string(type) + ": " + std::to_string(size - used) +
                " bytes after the end of the message");
}

}  // namespace

// robot_state_t: fingerprint 8, utime 8, pose 7 doubles, twist 6 doubles, then int16 num_joints.
void decode_bounded(const void* data, int size, int expected_joints, bot_core::robot_state_t& msg) {
  constexpr int kJointsAt = 8 + 8 + 7 * 8 + 6 * 8;
  check_size("robot_state_t", size, kJointsAt + 2);
  check_joints("robot_state_t", read_big_endian(data, kJointsAt, 2), expected_joints);
  check_strings("robot_state_t", data, size, kJointsAt + 2, expected_joints);
  decode_all("robot_state_t", data, size, msg);
}

// atlas_command_t: fingerprint 8, utime 8, then int32 num_joints.
void decode_bounded(const void* data, int size, int expected_joints,
                    bot_core::atlas_command_t& msg) {
  constexpr int kJointsAt = 8 + 8;
  check_size("atlas_command_t", size, kJointsAt + 4);
  check_joints("atlas_command_t", read_big_endian(data, kJointsAt, 4), expected_joints);
  check_strings("atlas_command_t", data, size, kJointsAt + 4, expected_joints);
  decode_all("atlas_command_t", data, size, msg);
}

void decode_bounded(const void* data, int size, bot_core::utime_t& msg) {
  if (size != 16) throw Error("utime_t: " + std::to_string(size) + " bytes; expected exactly 16");
  decode_all("utime_t", data, size, msg);
}

}  // namespace robodyn::lcm
