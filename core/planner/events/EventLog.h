#pragma once

#include "planner/events/SearchObserver.h"

#include <string>
#include <vector>

namespace hbf::planner {

// An observer that keeps every event (tests, `hbf plan --events`, offline inspection).
class EventLog : public SearchObserver {
  public:
    void onEvent(const SearchEvent& event) override { events_.push_back(event); }
    const std::vector<SearchEvent>& events() const { return events_; }
    std::vector<std::string> lines() const;
    void clear() { events_.clear(); }

  private:
    std::vector<SearchEvent> events_;
};

}  // namespace hbf::planner
