#include "planner/events/SearchEvent.h"
#include "planner/events/EventLog.h"

#include <sstream>

namespace hbf::planner {
namespace {

template <typename T>
void list(std::ostringstream& out, const std::vector<T>& v) {
    out << "[";
    for (size_t i = 0; i < v.size(); ++i) out << (i ? "," : "") << v[i];
    out << "]";
}

struct Formatter {
    std::ostringstream& out;
    void operator()(const ConstraintNodeAdded& e) {
        out << "constraint " << e.id << " '" << e.text << "'" << (e.goal ? " goal" : "")
            << (e.test ? " test" : "");
    }
    void operator()(const ActionNodeAdded& e) {
        out << "action " << e.id << " " << e.name << " pre=";
        list(out, e.preconditions);
        out << " eff=";
        list(out, e.effects);
    }
    void operator()(const AchieverEdgeAdded& e) {
        out << "achieves " << e.action << " -> " << e.constraint;
    }
    void operator()(const SamplerCalled& e) {
        out << "sampler " << e.sampler << " " << e.samplerName << " for " << e.constraint
            << " at state " << e.state << " tried=" << e.stats.tried
            << " accepted=" << e.stats.accepted;
        for (const auto& [r, n] : e.stats.rejected) out << " rejected[" << r << "]=" << n;
        out << " yielded=" << e.actionsYielded << " new=" << e.newActions
            << (e.exhausted ? " exhausted" : "");
    }
    void operator()(const StateGenerated& e) {
        out << "generated " << e.id << " parent=" << e.parent << " g=" << e.g << " via=";
        list(out, e.actions);
    }
    void operator()(const StateExpanded& e) {
        out << "expanded " << e.id << " parent=" << e.parent << " g=" << e.g << " h=" << e.h
            << " generation=" << e.generation << " reachable=" << e.goalReachable
            << " exhausted=" << e.exhausted << " successors=" << e.successors << " via=";
        list(out, e.creatingActions);
    }
    void operator()(const ApproximatePlan& e) {
        out << "approximate-plan state=" << e.state << " h=" << e.h << " ";
        list(out, e.actions);
    }
    void operator()(const SolutionFound& e) {
        out << "solution state=" << e.state << " cost=" << e.cost << " ";
        list(out, e.plan);
    }
    void operator()(const GraphReachability& e) {
        out << "reachability state=" << e.state << " satisfied=" << e.satisfied.size()
            << " reached=" << e.reached.size() << " actions=" << e.reachedActions.size();
    }
    void operator()(const StatisticsUpdate& e) {
        const auto& s = e.stats;
        out << "stats expansions=" << s.expansions << " visited=" << s.statesVisited
            << " expanded=" << s.statesExpanded << " generated=" << s.statesGenerated
            << " sampler-calls=" << s.samplerCalls << " graph=" << s.graphConstraints << "/"
            << s.graphActions << "/" << s.graphEdges;
    }
};

}  // namespace

std::string formatEvent(const SearchEvent& event) {
    std::ostringstream out;
    std::visit(Formatter{out}, event);
    return out.str();
}

std::vector<std::string> EventLog::lines() const {
    std::vector<std::string> out;
    out.reserve(events_.size());
    for (const auto& e : events_) out.push_back(formatEvent(e));
    return out;
}

}  // namespace hbf::planner
