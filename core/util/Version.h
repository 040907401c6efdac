#pragma once

namespace hbf {

// The project version (CMake's PROJECT_VERSION), shown by `hbf --version` and written into plan files.
const char* versionString();

}  // namespace hbf
