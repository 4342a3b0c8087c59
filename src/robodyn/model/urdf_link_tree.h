// Internal to the URDF parser: checking that the joints of a document connect its links into
// one tree, and computing the root, a topological order and each link's parent joint.
#pragma once

#include "robodyn/model/urdf_document.h"
#include "robodyn/model/urdf_xml_reader.h"

namespace robodyn::urdf_detail {

/// Resolves joint and loop-joint link names to indices and fills document.root_link,
/// root_link_name, topological_order and parent_joint. Throws UrdfError, located at the
/// offending joint or link, for: an unknown parent/child/loop link, a joint whose parent is
/// its child, a link with two parent joints, a cycle, more than one root, no links at all.
/// Link names must already be unique.
void connect_link_tree(UrdfDocument& document, const SourceContext& context);

}  // namespace robodyn::urdf_detail
