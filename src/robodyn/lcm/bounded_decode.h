// Decoding received bytes without trusting them. The decoders lcm-gen generates size every
// array from the message's own length field before reading it, so one 24-byte datagram
// claiming 10⁸ joints makes them allocate gigabytes. Here the length fields are read from
// their fixed offsets first and must equal what this side expects (the joint count of the
// model both sides share); only then does the generated decoder run, and it must consume
// exactly the bytes received. Any failure is a robodyn::Error naming the message and field.
#pragma once

#include <bot_core/atlas_command_t.hpp>
#include <bot_core/robot_state_t.hpp>
#include <bot_core/utime_t.hpp>

namespace robodyn::lcm {

/// Largest datagram either side accepts [bytes] (a 30-joint state is ~1 kB, a command ~3 kB).
inline constexpr int kMaxMessageBytes = 1 << 16;

void decode_bounded(const void* data, int size, int expected_joints, bot_core::robot_state_t& msg);
void decode_bounded(const void* data, int size, int expected_joints,
                    bot_core::atlas_command_t& msg);
/// Exactly one utime_t (16 bytes).
void decode_bounded(const void* data, int size, bot_core::utime_t& msg);

}  // namespace robodyn::lcm
