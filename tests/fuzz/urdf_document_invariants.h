// What every UrdfDocument returned by the parser guarantees, checked by the fuzzer
// (urdf_fuzzer.cc) and by the corpus replay test (tests/model/urdf_fuzz_corpus_test.cc).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "robodyn/model/urdf_document.h"

namespace robodyn {

/// The first broken invariant of `document`, or an empty string if all hold.
inline std::string broken_urdf_invariant(const UrdfDocument& document) {
  const std::size_t n = document.links.size();
  if (n == 0) return "a document has links";
  if (document.topological_order.size() != n) return "topological_order lists every link";
  if (document.parent_joint.size() != n) return "parent_joint has one entry per link";
  if (document.root_link >= n || document.links[document.root_link].name != document.root_link_name) {
    return "root_link names the root";
  }
  std::vector<int> position(n, -1);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t link = document.topological_order[k];
    if (link >= n || position[link] >= 0) return "topological_order is a permutation";
    position[link] = static_cast<int>(k);
  }
  for (std::size_t link = 0; link < n; ++link) {
    const auto& parent_joint = document.parent_joint[link];
    if (parent_joint.has_value() == (link == document.root_link)) return "only the root has no parent joint";
    if (!parent_joint) continue;
    if (*parent_joint >= document.joints.size()) return "parent_joint indexes a joint";
    const UrdfJoint& joint = document.joints[*parent_joint];
    if (joint.child_link != link || joint.parent_link >= n) return "joint link indices agree";
    if (position[joint.parent_link] >= position[link]) return "parents come before children";
  }
  if (document.joints.size() != n - 1) return "a tree of n links has n - 1 joints";
  // Unit axes: normalization leaves an error of a few ulps; 1e-12 is far above that.
  for (const UrdfJoint& joint : document.joints) {
    if (!(std::abs(joint.axis.norm() - 1.0) < 1e-12)) return "joint axes are unit vectors";
  }
  for (const UrdfLoopJoint& loop : document.loop_joints) {
    if (loop.link1_index >= n || loop.link2_index >= n || loop.link1_index == loop.link2_index) {
      return "loop joints name two different links";
    }
    if (!(std::abs(loop.axis.norm() - 1.0) < 1e-12)) return "loop joint axes are unit vectors";
  }
  for (const std::string& warning : document.warnings) {
    if (warning.find('\n') != std::string::npos) return "warnings are one line";
  }
  return "";
}

}  // namespace robodyn
