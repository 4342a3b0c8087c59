// The link graph of a URDF: joints must connect all links into one tree with a single root.
// Computes the root, a depth-first preorder (parents before children) and each link's parent
// joint; reports unknown links, two parents, cycles and several roots at the offending line.
#include "robodyn/model/urdf_link_tree.h"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "robodyn/model/name_lookup.h"

namespace robodyn::urdf_detail {
namespace {

constexpr std::size_t kNamesListed = 6;  // longer lists of names in messages are cut short

// ", closest: "x", "y"" listing up to three link names nearest to `name` (name_lookup.h), or "".
std::string closest_link_names(const std::string& name, const std::vector<UrdfLink>& links) {
  // Bounds on the work for huge or hostile files: longer names and further links are not compared.
  constexpr std::size_t kMaxComparedLength = 256;
  constexpr std::size_t kMaxComparedLinks = 5000;
  if (name.size() > kMaxComparedLength) return "";
  std::vector<std::string> candidates;
  for (std::size_t i = 0; i < links.size() && i < kMaxComparedLinks; ++i) {
    if (links[i].name.size() <= kMaxComparedLength) candidates.push_back(links[i].name);
  }
  const std::vector<std::string> closest = closest_names(name, candidates, 3);
  if (closest.empty()) return "";
  std::string text = " (closest: ";
  for (std::size_t i = 0; i < closest.size(); ++i) text += (i > 0 ? ", " : "") + quote_text(closest[i]);
  return text + ")";
}

std::string joint_element(const UrdfJoint& joint) { return "<joint name=" + quote_text(joint.name) + ">"; }
std::string link_element(const UrdfLink& link) { return "<link name=" + quote_text(link.name) + ">"; }

// Joins quoted names with `separator`, listing at most kNamesListed of them.
std::string name_list(const std::vector<std::string>& names, std::string_view separator) {
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < kNamesListed; ++i) {
    text += (i > 0 ? std::string(separator) : "") + quote_text(names[i]);
  }
  if (names.size() > kNamesListed) text += " and " + std::to_string(names.size() - kNamesListed) + " more";
  return text;
}

// Follows parent joints from `start` (a link unreachable from every root) until a link repeats;
// reports that cycle at the line of its last-written joint.
[[noreturn]] void fail_with_cycle(const UrdfDocument& document, std::size_t start,
                                  const SourceContext& context) {
  std::vector<std::size_t> seen_at(document.links.size(), SIZE_MAX);
  std::vector<std::size_t> path;
  std::size_t link = start;
  while (seen_at[link] == SIZE_MAX) {
    seen_at[link] = path.size();
    path.push_back(link);
    link = document.joints[*document.parent_joint[link]].parent_link;
  }
  // The cycle is path[seen_at[link]] … path.back(), each the child of the next one's joint.
  std::vector<std::size_t> cycle(path.begin() + static_cast<std::ptrdiff_t>(seen_at[link]), path.end());
  std::reverse(cycle.begin(), cycle.end());  // now parent before child
  std::vector<std::string> link_names;
  std::size_t last_joint = *document.parent_joint[cycle.front()];
  for (std::size_t member : cycle) {
    link_names.push_back(document.links[member].name);
    const std::size_t joint = *document.parent_joint[member];
    if (document.joints[joint].line > document.joints[last_joint].line) last_joint = joint;
  }
  link_names.push_back(document.links[cycle.front()].name);
  const UrdfJoint& closing = document.joints[last_joint];
  context.fail_at_line(closing.line, joint_element(closing) + ": closes a kinematic cycle through links " +
                                         name_list(link_names, " → ") +
                                         "; expected a tree (write loop closures as <loop_joint>)");
}

}  // namespace

void connect_link_tree(UrdfDocument& document, const SourceContext& context) {
  const std::size_t n = document.links.size();
  if (n == 0) context.fail_at_line(0, "<robot name=" + quote_text(document.robot_name) + ">: no <link>; expected at least one link");
  std::unordered_map<std::string_view, std::size_t> index_of;
  for (std::size_t i = 0; i < n; ++i) index_of.emplace(document.links[i].name, i);

  auto lookup = [&](const std::string& name, int line, const std::string& element, const char* role) {
    auto it = index_of.find(name);
    if (it == index_of.end()) {
      context.fail_at_line(line, element + ": unknown " + role + " link " + quote_text(name) +
                                     "; expected the name of a <link>" + closest_link_names(name, document.links));
    }
    return it->second;
  };

  document.parent_joint.assign(n, std::nullopt);
  std::vector<std::vector<std::size_t>> child_joints(n);
  for (std::size_t j = 0; j < document.joints.size(); ++j) {
    UrdfJoint& joint = document.joints[j];
    joint.parent_link = lookup(joint.parent, joint.line, joint_element(joint), "parent");
    joint.child_link = lookup(joint.child, joint.line, joint_element(joint), "child");
    if (joint.parent_link == joint.child_link) {
      context.fail_at_line(joint.line, joint_element(joint) + ": link " + quote_text(joint.child) +
                                           " is both parent and child; expected two different links");
    }
    if (auto& first = document.parent_joint[joint.child_link]) {
      const UrdfJoint& other = document.joints[*first];
      context.fail_at_line(joint.line, joint_element(joint) + ": link " + quote_text(joint.child) +
                                           " already has parent joint " + quote_text(other.name) + " (line " +
                                           std::to_string(other.line) +
                                           "); expected one parent joint per link (write loop closures as <loop_joint>)");
    }
    document.parent_joint[joint.child_link] = j;
    child_joints[joint.parent_link].push_back(j);
  }

  for (UrdfLoopJoint& loop : document.loop_joints) {
    const std::string element = "<loop_joint name=" + quote_text(loop.name) + ">";
    loop.link1_index = lookup(loop.link1, loop.line, element, "link1");
    loop.link2_index = lookup(loop.link2, loop.line, element, "link2");
    if (loop.link1_index == loop.link2_index) {
      context.fail_at_line(loop.line, element + ": link1 and link2 are both " + quote_text(loop.link1) +
                                          "; expected two different links");
    }
  }

  // Depth-first preorder from every root; links left unvisited lie on cycles.
  std::vector<std::size_t> roots;
  for (std::size_t i = 0; i < n; ++i) {
    if (!document.parent_joint[i]) roots.push_back(i);
  }
  std::vector<std::size_t> order;
  order.reserve(n);
  std::vector<bool> visited(n, false);
  std::vector<std::size_t> stack;
  for (std::size_t root : roots) {
    stack.push_back(root);
    while (!stack.empty()) {
      const std::size_t link = stack.back();
      stack.pop_back();
      visited[link] = true;
      order.push_back(link);
      const auto& children = child_joints[link];
      for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(document.joints[*it].child_link);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!visited[i]) fail_with_cycle(document, i, context);
  }
  if (roots.size() > 1) {
    std::vector<std::string> names;
    for (std::size_t root : roots) names.push_back(document.links[root].name);
    const UrdfLink& second = document.links[roots[1]];
    context.fail_at_line(second.line, link_element(second) + ": " + std::to_string(roots.size()) +
                                          " root links (links without a parent joint): " + name_list(names, ", ") +
                                          "; expected exactly one root (connect the others by joints)");
  }
  document.root_link = roots.front();
  document.root_link_name = document.links[roots.front()].name;
  document.topological_order = std::move(order);
}

}  // namespace robodyn::urdf_detail
