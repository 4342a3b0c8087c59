// The MeshCat commands (server → browser), each one msgpack map (protocol notes §4).
//
// Paths are '/'-separated; empty pieces are ignored, so "/a//b/" is "/a/b".
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "robodyn/viz/value.h"

namespace robodyn::viz {

/// "/a/b" from any spelling ("a/b", "/a//b/"); "/" for the root.
std::string normalize_path(std::string_view path);
/// The pieces of a path ("/a/b" → {"a", "b"}).
std::vector<std::string> split_path(std::string_view path);

/// {type: set_object, path, object}: `object` is three.js JSON (see geometry.h).
Value set_object_command(std::string_view path, Value object);
/// {type: set_transform, path, matrix: 16 float64, column-major}: X_PN, the node's pose in
/// its parent node (z-up, metres).
Value set_transform_command(std::string_view path, const Eigen::Matrix4d& X_PN);
/// {type: delete, path}: the node and its subtree.
Value delete_command(std::string_view path);
/// {type: set_property, path, property, value}; property may be a dotted chain
/// ("material.opacity").
Value set_property_command(std::string_view path, std::string_view property, Value value);
/// {type: set_target, value}: orbit target p_WT (z-up world; sent as three's y-up x, z, -y).
Value set_target_command(const Eigen::Vector3d& p_WT);
/// {type: capture_image, xres, yres}: the browser answers with a PNG.
Value capture_image_command(int xres, int yres);
/// {type: robodyn_echo, id}: robodyn's client answers {type: robodyn_echo, id} once it has
/// handled every earlier command (a protocol extension; MeshCat's page ignores it).
Value echo_command(std::uint64_t id);

/// {type: set_control, name, callback: "", value, min, max, step}: a slider in the page's
/// panel. robodyn's client never evaluates `callback`; it reports changes itself as
/// {type: slider, name, value}.
Value set_slider_command(std::string_view name, double min, double max, double step, double value);
/// {type: set_control, name, callback: ""}: a button; clicks come back as {type: button, name}.
Value set_button_command(std::string_view name);
/// {type: set_control_value, name, value, invoke_callback: false}.
Value set_control_value_command(std::string_view name, double value);
/// {type: delete_control, name}.
Value delete_control_command(std::string_view name);

/// z-up world → three.js y-up: (x, y, z) ↦ (x, z, −y).
Eigen::Vector3d to_y_up(const Eigen::Vector3d& p_W);

/// Appends the msgpack bytes of set_transform_command(path, X) without building a Value
/// (the hot path when streaming poses).
void encode_set_transform(std::string_view path, const Eigen::Matrix4d& X_PN,
                          std::vector<std::uint8_t>& out);

/// Checks that a decoded message is a well-formed command of a known type (all the above,
/// plus set_animation and the browser's replies): throws robodyn::Error saying what is wrong.
void validate_command(const Value& command);

}  // namespace robodyn::viz
