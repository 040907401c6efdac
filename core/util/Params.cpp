#include "util/Params.h"

#include "util/Suggest.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

namespace hbf {

namespace {

std::string shortest(double x) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

bool isIntegral(double x) { return std::isfinite(x) && std::floor(x) == x; }

std::optional<double> parseNumber(std::string_view text) {
    if (text.empty()) return std::nullopt;
    double v = 0.0;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    if (*first == '+') ++first;
    const auto r = std::from_chars(first, last, v);
    if (r.ec != std::errc() || r.ptr != last || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<double> parseBoolean(std::string_view text) {
    if (text == "true" || text == "1" || text == "on" || text == "yes") return 1.0;
    if (text == "false" || text == "0" || text == "off" || text == "no") return 0.0;
    return std::nullopt;
}

std::string expectation(const ParamSpec& s) {
    std::string what = s.type == ParamType::Boolean   ? "true or false"
                       : s.type == ParamType::Integer ? "an integer in " + ParamSet::rangeText(s)
                                                      : "a number in " + ParamSet::rangeText(s);
    if (!s.unit.empty() && s.type != ParamType::Boolean) what += " (" + s.unit + ")";
    return what;
}

}  // namespace

const char* toString(ParamType type) {
    switch (type) {
        case ParamType::Integer: return "int";
        case ParamType::Real: return "real";
        case ParamType::Boolean: return "bool";
    }
    return "?";
}

void ParamSet::declare(ParamSpec spec) {
    if (spec.name.empty()) throw std::logic_error("ParamSet::declare: empty parameter name");
    if (indexOf(spec.name) != specs_.size())
        throw std::logic_error("ParamSet::declare: parameter '" + spec.name + "' declared twice");
    if (spec.type == ParamType::Boolean) {
        spec.min = 0.0;
        spec.max = 1.0;
        spec.defaultValue = spec.defaultValue != 0.0 ? 1.0 : 0.0;
    }
    if (!(spec.min <= spec.max) || !(spec.defaultValue >= spec.min) ||
        !(spec.defaultValue <= spec.max))
        throw std::logic_error("ParamSet::declare: parameter '" + spec.name +
                               "' has its default outside its range");
    if (spec.type == ParamType::Integer &&
        !(isIntegral(spec.min) && isIntegral(spec.max) && isIntegral(spec.defaultValue)))
        throw std::logic_error("ParamSet::declare: integer parameter '" + spec.name +
                               "' has a non-integral bound or default");
    values_.push_back(spec.defaultValue);
    specs_.push_back(std::move(spec));
}

std::size_t ParamSet::indexOf(std::string_view name) const {
    for (std::size_t i = 0; i < specs_.size(); ++i)
        if (specs_[i].name == name) return i;
    return specs_.size();
}

const ParamSpec* ParamSet::find(std::string_view name) const {
    const std::size_t i = indexOf(name);
    return i == specs_.size() ? nullptr : &specs_[i];
}

double ParamSet::value(std::string_view name) const {
    const std::size_t i = indexOf(name);
    if (i == specs_.size())
        throw std::out_of_range("ParamSet: no parameter '" + std::string(name) + "' is declared");
    return values_[i];
}

double ParamSet::real(std::string_view name) const {
    const ParamSpec* s = find(name);
    if (s && s->type != ParamType::Real)
        throw std::logic_error("ParamSet: parameter '" + s->name + "' is not a real");
    return value(name);
}

std::int64_t ParamSet::integer(std::string_view name) const {
    const ParamSpec* s = find(name);
    if (s && s->type != ParamType::Integer)
        throw std::logic_error("ParamSet: parameter '" + s->name + "' is not an integer");
    return static_cast<std::int64_t>(value(name));
}

bool ParamSet::flag(std::string_view name) const {
    const ParamSpec* s = find(name);
    if (s && s->type != ParamType::Boolean)
        throw std::logic_error("ParamSet: parameter '" + s->name + "' is not a boolean");
    return value(name) != 0.0;
}

std::optional<std::string> ParamSet::set(std::string_view name, double v) {
    return setShown(name, v, shortest(v));
}

std::optional<std::string> ParamSet::setShown(std::string_view name, double v,
                                              const std::string& shown) {
    const std::size_t i = indexOf(name);
    if (i == specs_.size()) {
        std::vector<std::string> names;
        names.reserve(specs_.size());
        for (const ParamSpec& s : specs_) names.push_back(s.name);
        const std::string guess = closestName(std::string(name), names);
        std::string msg = "unknown parameter '" + std::string(name) + "'";
        if (!guess.empty()) msg += " (did you mean '" + guess + "'?)";
        return msg;
    }
    const ParamSpec& s = specs_[i];
    const bool typeOk = s.type == ParamType::Real || isIntegral(v);
    if (!std::isfinite(v) || !typeOk || v < s.min || v > s.max)
        return "parameter '" + s.name + "' must be " + expectation(s) + ", got " + shown;
    values_[i] = v;
    return std::nullopt;
}

std::optional<std::string> ParamSet::set(std::string_view name, std::string_view text) {
    const ParamSpec* s = find(name);
    const std::string shown = "'" + std::string(text) + "'";
    if (!s) return setShown(name, 0.0, shown);  // the unknown-name message
    const std::optional<double> v =
        s->type == ParamType::Boolean ? parseBoolean(text) : parseNumber(text);
    if (!v) return "parameter '" + s->name + "' must be " + expectation(*s) + ", got " + shown;
    return setShown(name, *v, shown);
}

std::optional<std::string> ParamSet::assign(std::string_view nameEqualsValue) {
    const std::size_t eq = nameEqualsValue.find('=');
    if (eq == std::string_view::npos || eq == 0)
        return "expected name=value, got '" + std::string(nameEqualsValue) + "'";
    return set(nameEqualsValue.substr(0, eq), nameEqualsValue.substr(eq + 1));
}

void ParamSet::reset() {
    for (std::size_t i = 0; i < specs_.size(); ++i) values_[i] = specs_[i].defaultValue;
}

std::vector<std::pair<std::string, double>> ParamSet::changed() const {
    std::vector<std::pair<std::string, double>> out;
    for (std::size_t i = 0; i < specs_.size(); ++i)
        if (values_[i] != specs_[i].defaultValue) out.emplace_back(specs_[i].name, values_[i]);
    return out;
}

std::string ParamSet::format(const ParamSpec& spec, double v) {
    if (spec.type == ParamType::Boolean) return v != 0.0 ? "true" : "false";
    return shortest(v);
}

std::string ParamSet::format(std::string_view name) const {
    const std::size_t i = indexOf(name);
    if (i == specs_.size())
        throw std::out_of_range("ParamSet: no parameter '" + std::string(name) + "' is declared");
    return format(specs_[i], values_[i]);
}

std::string ParamSet::rangeText(const ParamSpec& spec) {
    if (spec.type == ParamType::Boolean) return "true|false";
    return "[" + shortest(spec.min) + ", " + shortest(spec.max) + "]";
}

std::string listParams(const ParamSet& params) {
    // The "value" column appears only when some value differs from its default.
    const bool showValue = !params.changed().empty();
    std::vector<std::vector<std::string>> rows;
    rows.push_back({"name", "type", "unit", "range", "default"});
    if (showValue) rows.back().push_back("value");
    rows.back().push_back("description");
    for (const ParamSpec& s : params.specs()) {
        rows.push_back({s.name, toString(s.type), s.unit.empty() ? "-" : s.unit,
                        ParamSet::rangeText(s), ParamSet::format(s, s.defaultValue)});
        if (showValue) rows.back().push_back(params.format(s.name));
        rows.back().push_back(s.description);
    }
    std::vector<std::size_t> width(rows.front().size() - 1, 0);
    for (const auto& r : rows)
        for (std::size_t c = 0; c < width.size(); ++c) width[c] = std::max(width[c], r[c].size());
    std::string out;
    for (const auto& r : rows) {
        for (std::size_t c = 0; c < width.size(); ++c)
            out += r[c] + std::string(width[c] - r[c].size() + 2, ' ');
        out += r.back() + "\n";
    }
    return out;
}

}  // namespace hbf
