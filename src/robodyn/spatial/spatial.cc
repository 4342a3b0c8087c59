// The spatial module is header-only templates; this unit checks the headers compile alone
// and instantiates the common types for double and Dual once.
#include "robodyn/spatial/spatial.h"

namespace robodyn {
template struct Transform<double>;
template struct Transform<Dual>;
template struct Motion<double>;
template struct Motion<Dual>;
template struct Force<double>;
template struct Force<Dual>;
template struct SpatialInertia<double>;
template struct SpatialInertia<Dual>;
}  // namespace robodyn
