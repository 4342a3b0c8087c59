#include "robodyn/mjcf/model_file.h"

#include <algorithm>
#include <cctype>

#include "robodyn/common/error.h"
#include "robodyn/mjcf/mjcf_mechanism.h"

namespace robodyn {

bool is_mjcf_path(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == "xml" || ext == "mjcf";
}

Mechanism mechanism_from_file(const std::string& path, const UrdfMechanismOptions& urdf_options) {
  if (!is_mjcf_path(path)) return mechanism_from_urdf(path, urdf_options);
  if (urdf_options.floating)
    throw Error(path + ": --floating applies to URDF; an MJCF model declares its free joints (<freejoint/>)");
  return mechanism_from_mjcf(path, {.merge_fixed_joints = urdf_options.merge_fixed_joints});
}

}  // namespace robodyn
