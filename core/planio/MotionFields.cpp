#include "planio/MotionFields.h"

#include <map>

namespace hbf::planio {

const std::vector<std::string_view>& motionKinds() {
    static const std::vector<std::string_view> kinds = {"move", "move_holding", "pick", "place",
                                                        "push", "stack",        "clean", "cook"};
    return kinds;
}

const std::vector<std::string_view>& motionFields(std::string_view kind) {
    // What manipulation's samplers fill in for each kind (ManipulationSamplers.cpp) and what
    // ManipulationPlanValidator reads.
    static const std::map<std::string_view, std::vector<std::string_view>> fields = {
        {"move", {"path"}},
        {"move_holding", {"object", "held", "path"}},
        {"pick", {"object", "held", "object_before", "path"}},
        {"place", {"object", "held", "object_after", "path"}},
        {"stack", {"object", "base", "held", "object_after", "path"}},
        {"push", {"object", "object_before", "object_after", "path", "object_path"}},
        {"clean", {"object", "region"}},
        {"cook", {"object", "region"}},
    };
    static const std::vector<std::string_view> none;
    const auto it = fields.find(kind);
    return it == fields.end() ? none : it->second;
}

}  // namespace hbf::planio
