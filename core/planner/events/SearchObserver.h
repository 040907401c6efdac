#pragma once

#include "planner/events/SearchEvent.h"

namespace hbf::planner {

// Receives the planner's events on the planner's thread. Implementations must be quick (the GUI's
// worker only appends to a batch it flushes every ~50 ms). With no observer attached the planner
// builds no events at all: each emission is behind a null check.
class SearchObserver {
  public:
    virtual ~SearchObserver() = default;
    virtual void onEvent(const SearchEvent& event) = 0;
};

}  // namespace hbf::planner
