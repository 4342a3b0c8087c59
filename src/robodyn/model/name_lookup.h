// Name look-ups that fail helpfully: the error lists the closest known names.
#pragma once

#include <string>
#include <vector>

namespace robodyn {

/// Up to `count` of `candidates` closest to `name` by edit distance, closest first.
std::vector<std::string> closest_names(const std::string& name,
                                       const std::vector<std::string>& candidates, int count = 3);

/// Index of `name` in `names`, or throws robodyn::Error "unknown <what> 'name'; closest: …".
int find_name_or_throw(const std::string& name, const std::vector<std::string>& names,
                       const char* what);

}  // namespace robodyn
