#pragma once

#include "planner/model/Ids.h"

#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace hbf::planner {

// The values one variable has taken so far. Discrete values are interned by label; continuous
// values (sampled configurations, poses, grasps) are interned by their exact coordinates, so a
// state is a vector of small integers that hashes and compares exactly. Append-only:
// an id, once handed out, keeps its meaning for the rest of the run.
class ValueTable {
  public:
    // Returns the id of the value with this label, adding it if it is new.
    ValueId addDiscrete(std::string label);
    // Returns the id of the value with exactly these coordinates, adding it if it is new. NaN is
    // rejected (it never compares equal, so it would break interning). `label` is for display only.
    ValueId addSample(std::vector<double> data, std::string label = {});

    ValueId findLabel(std::string_view label) const;  // kNoId when absent
    ValueId findSample(const std::vector<double>& data) const;

    int size() const { return static_cast<int>(labels_.size()); }
    bool contains(ValueId id) const { return id >= 0 && id < size(); }
    const std::string& label(ValueId id) const { return labels_.at(static_cast<size_t>(id)); }
    const std::vector<double>& data(ValueId id) const { return data_.at(static_cast<size_t>(id)); }

  private:
    std::vector<std::string> labels_;
    std::vector<std::vector<double>> data_;
    std::unordered_map<std::string, ValueId> byLabel_;
    std::map<std::vector<double>, ValueId> byData_;
};

}  // namespace hbf::planner
