// Reading a whole input file with a size bound. Every file a user names (URDF, MJCF, state
// JSON, QPS, meshes, recordings) goes through here, so `/dev/zero`, a FIFO or a 40 GB file
// gives a one-line error instead of unbounded memory or a hang.
#pragma once

#include <cstddef>
#include <string>

namespace robodyn {

/// Default bound for model and problem files: far above any real URDF/QPS, far below memory.
constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20;

/// The file's bytes. robodyn::Error "PATH: what" when it does not exist, is not a regular
/// file (a device, FIFO or directory), is larger than `max_bytes`, or cannot be read.
/// `what` names the kind of file in the message ("URDF file", "state file").
std::string read_bounded_file(const std::string& path, const char* what,
                              std::size_t max_bytes = kMaxInputFileBytes);

}  // namespace robodyn
