// mjcf_mechanism.h without MuJoCo: every loader says what is missing.
#include "robodyn/common/error.h"
#include "robodyn/mjcf/mjcf_mechanism.h"

namespace robodyn {

MjcfModel mjcf_model(const std::string& path, const MjcfOptions&) {
  throw Error(path + ": this robodyn was built without MuJoCo (libmujoco-dev), which reads MJCF");
}

Mechanism mechanism_from_mjcf(const std::string& path, const MjcfOptions& options) {
  return mjcf_model(path, options).mechanism;
}

bool mjcf_available() { return false; }

}  // namespace robodyn
