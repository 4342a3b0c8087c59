// Map of the viz module (include this one header to use it).
//
// Server
//   Visualizer                 scene server: set_object / set_transform / remove /
//                              set_property / set_animation / camera / capture_image /
//                              flush / sync / static_html                  (visualizer.h)
//   VisualizerOptions          host (127.0.0.1), port (7000+ / 0 / fixed), files_root,
//                              frame and queue limits, log callback        (visualizer.h)
// Scene objects (three.js JSON)
//   Box, Sphere, Cylinder, MeshFile (obj/stl/dae), TriangleMesh, Material, Rgba
//   mesh_object, points_object, line_object, mesh_file_object             (geometry.h)
// Animation
//   Animation, AnimationOptions, LoopMode                                  (animation.h)
// Controls in the page's panel
//   Visualizer::add_slider / slider_value / add_button / button_clicks,
//   VisualizerOptions::on_control                                          (visualizer.h)
// Robots (needs model + dynamics; include it yourself)
//   MechanismVisualizer: URDF visuals, set_configuration, animation
//                                                       (mechanism_visualizer.h)
// Protocol (for programs that build commands themselves, and tests)
//   Value, TypedArray, encode, decode                                      (value.h)
//   set_object_command, set_transform_command, delete_command,
//   set_property_command, set_target_command, capture_image_command,
//   validate_command, normalize_path                                       (commands.h)
//   SceneTree (replay order), static_html                   (scene_tree.h, static_html.h)
#pragma once

#include "robodyn/viz/animation.h"
#include "robodyn/viz/commands.h"
#include "robodyn/viz/geometry.h"
#include "robodyn/viz/scene_tree.h"
#include "robodyn/viz/static_html.h"
#include "robodyn/viz/value.h"
#include "robodyn/viz/visualizer.h"
