#include "models_dir.h"

namespace robodyn::test_support {
const std::string& models_dir() {
  static const std::string path = ROBODYN_MODELS_DIR_PATH;
  return path;
}
}  // namespace robodyn::test_support
