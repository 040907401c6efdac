#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <typeinfo>

namespace hbf::planner {

// Data a domain keeps about one forward state (e.g. which motions an object has been asked to
// keep clear of in that state's growths). The planner owns one slot per state for the whole run
// and hands it to every sampler call through SamplerContext, so a domain keeps no table keyed by
// state ids. A slot holds one value, of the one type the domain asks for (created on first use).
class StateSlot {
  public:
    template <class T>
    T& get() {
        if (!data_) {
            data_ = std::make_shared<T>();
            type_ = &typeid(T);
        } else if (*type_ != typeid(T)) {
            throw std::logic_error(std::string("StateSlot: holds a ") + type_->name() +
                                   ", asked for a " + typeid(T).name());
        }
        return *static_cast<T*>(data_.get());
    }
    bool empty() const { return !data_; }

  private:
    std::shared_ptr<void> data_;
    const std::type_info* type_ = nullptr;
};

}  // namespace hbf::planner
