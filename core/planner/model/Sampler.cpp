#include "planner/model/Sampler.h"

namespace hbf::planner {

const char* toString(SampleStatus status) {
    switch (status) {
        case SampleStatus::Produced:
            return "produced";
        case SampleStatus::Idle:
            return "idle";
        case SampleStatus::Exhausted:
            return "exhausted";
    }
    return "produced";
}

}  // namespace hbf::planner
