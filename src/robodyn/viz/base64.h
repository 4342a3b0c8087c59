// Base64 (RFC 4648, standard alphabet with padding) for data URIs and static export.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace robodyn::viz {

std::string base64_encode(std::span<const std::uint8_t> bytes);
/// Throws robodyn::Error on characters outside the alphabet or a bad length.
std::vector<std::uint8_t> base64_decode(std::string_view text);

}  // namespace robodyn::viz
