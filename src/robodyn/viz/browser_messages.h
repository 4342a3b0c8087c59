// Frames that browsers send to the server: the capture_image reply (a JSON text frame
// {"type":"img","data":"data:image/png;base64,..."} from MeshCat's page, or the same map in
// msgpack), robodyn's echo reply {type:"robodyn_echo", id}, and control events
// {type:"slider", name, value} and {type:"button", name} (Drake's names).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "robodyn/viz/value.h"

namespace robodyn::viz {

/// Parses one browser frame. Text frames must be a flat JSON object (string, number, bool
/// or null values); binary frames one msgpack map. Throws robodyn::Error for garbage, for
/// frames over `max_bytes`, and for unknown or malformed commands.
Value parse_browser_message(bool text, std::string_view payload, std::size_t max_bytes = 64u << 20);

/// The bytes of a "data:image/png;base64,..." URI; throws robodyn::Error otherwise.
std::vector<std::uint8_t> decode_png_data_uri(std::string_view uri);

}  // namespace robodyn::viz
