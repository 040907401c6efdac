#include "manipulation/ManipulationPayload.h"

namespace hbf::manipulation {

const char* toString(ManipulationActionKind kind) {
    switch (kind) {
        case ManipulationActionKind::Move:
            return "move";
        case ManipulationActionKind::MoveHolding:
            return "move_holding";
        case ManipulationActionKind::Pick:
            return "pick";
        case ManipulationActionKind::Place:
            return "place";
        case ManipulationActionKind::Push:
            return "push";
        case ManipulationActionKind::Stack:
            return "stack";
        case ManipulationActionKind::Clean:
            return "clean";
        case ManipulationActionKind::Cook:
            return "cook";
    }
    return "?";
}

std::string ManipulationPayload::describe() const {
    std::string out = toString(kind);
    out.append(": ").append(std::to_string(path.size())).append(" waypoints");
    if (object >= 0) out.append(", object ").append(std::to_string(object));
    return out;
}

}  // namespace hbf::manipulation
