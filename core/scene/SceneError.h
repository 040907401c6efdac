#pragma once

#include "io/LocatedError.h"

namespace hbf::scene {

// Why a scene file was refused. what() is "file:line:column: field.path: message" (line and
// column left out when the error is about the file as a whole, e.g. it is too large).
class SceneError : public io::LocatedError {
  public:
    using io::LocatedError::LocatedError;
};

}  // namespace hbf::scene
