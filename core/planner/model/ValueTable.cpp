#include "planner/model/ValueTable.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hbf::planner {

ValueId ValueTable::addDiscrete(std::string label) {
    if (auto it = byLabel_.find(label); it != byLabel_.end()) return it->second;
    const auto id = static_cast<ValueId>(labels_.size());
    byLabel_.emplace(label, id);
    labels_.push_back(std::move(label));
    data_.emplace_back();
    return id;
}

ValueId ValueTable::addSample(std::vector<double> data, std::string label) {
    for (double x : data) {
        if (std::isnan(x)) throw std::invalid_argument("ValueTable::addSample: NaN coordinate");
    }
    if (auto it = byData_.find(data); it != byData_.end()) return it->second;
    const auto id = static_cast<ValueId>(labels_.size());
    if (label.empty()) {
        std::ostringstream out;
        out << "#" << id;
        label = out.str();
    }
    byData_.emplace(data, id);
    labels_.push_back(std::move(label));
    data_.push_back(std::move(data));
    return id;
}

ValueId ValueTable::findLabel(std::string_view label) const {
    auto it = byLabel_.find(std::string(label));
    return it == byLabel_.end() ? kNoId : it->second;
}

ValueId ValueTable::findSample(const std::vector<double>& data) const {
    auto it = byData_.find(data);
    return it == byData_.end() ? kNoId : it->second;
}

}  // namespace hbf::planner
