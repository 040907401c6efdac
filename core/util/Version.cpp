#include "util/Version.h"

namespace hbf {

const char* versionString() { return HBF_VERSION; }

}  // namespace hbf
