#include "robodyn/lcm/bounded_decode.h"

#include <cstdint>
#include <stdexcept>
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

template <typename Message>
void decode_all(const char* type, const void* data, int size, Message& msg) {
  int used = -1;
  try {
    used = msg.decode(data, 0, size);
  } catch (const std::length_error&) {  // lcm-gen passes a string length ≤ 0 on to assign()
    throw Error(std::string(type) + ": a string's length field is zero or negative");
  }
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
  decode_all("robot_state_t", data, size, msg);
}

// atlas_command_t: fingerprint 8, utime 8, then int32 num_joints.
void decode_bounded(const void* data, int size, int expected_joints,
                    bot_core::atlas_command_t& msg) {
  constexpr int kJointsAt = 8 + 8;
  check_size("atlas_command_t", size, kJointsAt + 4);
  check_joints("atlas_command_t", read_big_endian(data, kJointsAt, 4), expected_joints);
  decode_all("atlas_command_t", data, size, msg);
}

void decode_bounded(const void* data, int size, bot_core::utime_t& msg) {
  if (size != 16) throw Error("utime_t: " + std::to_string(size) + " bytes; expected exactly 16");
  decode_all("utime_t", data, size, msg);
}

}  // namespace robodyn::lcm
