#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hbf {

// The kind of value a declared parameter takes. Integers and reals are both stored as double
// (integers are exact up to 2^53, far beyond any budget here); a boolean is 0 or 1.
enum class ParamType { Integer, Real, Boolean };

const char* toString(ParamType type);

// One tuning number, declared once: what a user sees in `hbf plan --list-params`, in the GUI's
// planner panel, and what `--set name=value` and a scene's `planner.params` are checked against
// (as OMPL's declareParam does for its planners).
struct ParamSpec {
    std::string name;  // dotted lower_snake, prefixed by its owner: "search.regen_penalty"
    ParamType type = ParamType::Real;
    std::string unit;  // "m", "rad", "s", "calls", "restarts", ... ("" for a pure number)
    double min = 0.0;  // inclusive range
    double max = 0.0;
    double defaultValue = 0.0;
    std::string description;  // one line: what it does
};

// A set of declared parameters with their current values. Declaration order is kept (listings
// group a component's parameters together). Lookups by name are for set-up time: a component
// reads its values once into a plain struct, never in an inner loop.
class ParamSet {
public:
    // Declares a parameter at its default. Throws std::logic_error on a duplicate name, an empty
    // name, a range with min > max, a default outside the range, or a non-integral integer bound.
    void declare(ParamSpec spec);

    const std::vector<ParamSpec>& specs() const { return specs_; }
    const ParamSpec* find(std::string_view name) const;
    bool empty() const { return specs_.empty(); }

    // Current values; std::out_of_range for an undeclared name, std::logic_error when the type
    // asked for is not the declared one (a programming error, not a user's).
    double real(std::string_view name) const;
    std::int64_t integer(std::string_view name) const;
    bool flag(std::string_view name) const;
    double value(std::string_view name) const;

    // Sets a value from text ("8", "0.05", "true"/"false"/"1"/"0"). Returns nothing on success,
    // or a one-line message (no trailing newline; the caller adds where it was) such as
    // "unknown parameter 'ik.restart' (did you mean 'ik.restarts'?)" or
    // "parameter 'ik.restarts' must be an integer in [1, 100] (restarts), got '0.5'".
    std::optional<std::string> set(std::string_view name, std::string_view text);
    std::optional<std::string> set(std::string_view name, double value);

    // Parses "name=value" (the command line's --set) and sets it.
    std::optional<std::string> assign(std::string_view nameEqualsValue);

    // Every declared parameter back to its default.
    void reset();

    // The parameters whose value differs from their default, in declaration order, as
    // (name, value) pairs: what a plan file or a benchmark row records to be reproduced.
    std::vector<std::pair<std::string, double>> changed() const;

    // A value formatted the way its type reads ("12", "0.05", "true").
    std::string format(std::string_view name) const;
    static std::string format(const ParamSpec& spec, double value);

    // The range as text: "[1, 100]" or "true|false".
    static std::string rangeText(const ParamSpec& spec);

private:
    std::size_t indexOf(std::string_view name) const;  // specs_.size() when absent
    std::optional<std::string> setShown(std::string_view name, double v, const std::string& shown);
    std::vector<ParamSpec> specs_;
    std::vector<double> values_;
};

// Prints the listing `--list-params` shows: one line a parameter, name, type, unit, range,
// default (and the current value where any differs), description, in columns.
std::string listParams(const ParamSet& params);

}  // namespace hbf
