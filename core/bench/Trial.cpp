#include "bench/Trial.h"

#include <array>
#include <utility>

namespace hbf::bench {
namespace {

constexpr std::array<std::pair<TrialStatus, const char*>, 9> kNames = {{
    {TrialStatus::Pending, "pending"},
    {TrialStatus::Solved, "solved"},
    {TrialStatus::Timeout, "timeout"},
    {TrialStatus::Infeasible, "infeasible"},
    {TrialStatus::Cancelled, "cancelled"},
    {TrialStatus::Invalid, "invalid"},
    {TrialStatus::Crash, "crash"},
    {TrialStatus::Killed, "killed"},
    {TrialStatus::Error, "error"},
}};

}  // namespace

const char* toString(TrialStatus status) {
    for (const auto& [s, name] : kNames)
        if (s == status) return name;
    return "error";
}

std::optional<TrialStatus> parseTrialStatus(std::string_view text) {
    for (const auto& [s, name] : kNames)
        if (text == name) return s;
    return std::nullopt;
}

Trial Trial::planned(std::size_t file, std::string problem, std::string heuristic,
                     std::string search, std::uint64_t seed) {
    Trial t;
    t.file = file;
    t.problem = std::move(problem);
    t.heuristic = std::move(heuristic);
    t.search = std::move(search);
    t.seed = seed;
    return t;
}

bool Trial::failedLoudly() const {
    return status == TrialStatus::Invalid || childFailed();
}

bool Trial::childFailed() const {
    return status == TrialStatus::Crash || status == TrialStatus::Killed ||
           status == TrialStatus::Error;
}

}  // namespace hbf::bench
