#pragma once

#include "io/LocatedError.h"

namespace hbf::planio {

// Why a plan file was refused. what() is "file:line:column: field.path: message", as for scene
// files (line and column left out when the error is about the file as a whole).
class PlanFileError : public io::LocatedError {
  public:
    using io::LocatedError::LocatedError;
};

}  // namespace hbf::planio
