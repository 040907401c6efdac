#include "planner/Planner.h"

#include "planner/forward/ForwardSearch.h"
#include "planner/forward/SearchCore.h"

#include <algorithm>
#include <deque>
#include <exception>
#include <sstream>

namespace hbf::planner {

const char* toString(PlanStatus status) {
    switch (status) {
        case PlanStatus::Solved:
            return "solved";
        case PlanStatus::Timeout:
            return "timeout";
        case PlanStatus::Cancelled:
            return "cancelled";
        case PlanStatus::Infeasible:
            return "infeasible";
        case PlanStatus::Error:
            return "error";
    }
    return "error";
}

const char* toString(HeuristicKind kind) {
    switch (kind) {
        case HeuristicKind::Zero:
            return "zero";
        case HeuristicKind::Ff:
            return "ff";
        case HeuristicKind::Add:
            return "add";
        case HeuristicKind::Max:
            return "max";
    }
    return "ff";
}

const char* toString(SearchKind kind) {
    return kind == SearchKind::HillClimbing ? "hill" : "gbfs";
}

std::optional<HeuristicKind> parseHeuristic(std::string_view name) {
    if (name == "zero" || name == "h0") return HeuristicKind::Zero;
    if (name == "ff") return HeuristicKind::Ff;
    if (name == "add") return HeuristicKind::Add;
    if (name == "max") return HeuristicKind::Max;
    return std::nullopt;
}

std::optional<SearchKind> parseSearch(std::string_view name) {
    if (name == "hill") return SearchKind::HillClimbing;
    if (name == "gbfs") return SearchKind::GreedyBestFirst;
    return std::nullopt;
}

namespace {

SamplerReport reportOf(const SamplerRecord& rec) {
    return SamplerReport{rec.name, rec.calls, rec.exhausted, rec.total};
}

// "Why did it fail?" (the issue): for each goal constraint never reachable from any expanded state,
// the unreachable constraints at the end of its backward cone (from the initial state) and what
// their samplers did.
FailureDiagnosis diagnose(SearchCore& core) {
    const auto maxFrontier = static_cast<size_t>(core.params().diagnosisFrontier);
    const auto maxCone = static_cast<size_t>(core.params().diagnosisCone);
    FailureDiagnosis d;
    Problem& problem = core.problem();
    BackwardSearch& bw = core.backward();
    RelaxedConnectivityGraph& graph = bw.graph();
    graph.setState(problem.initialState());
    std::ostringstream text;
    const auto& goal = problem.goal();
    for (size_t i = 0; i < goal.size(); ++i) {
        if (core.goalEverReached()[i]) continue;
        const ConstraintId g = goal[i];
        UnreachedGoal u{g, problem.describe(g), {}};
        // Breadth-first over the unreachable part of the goal's backward cone.
        std::vector<ConstraintId> cone;
        std::vector<std::uint8_t> seenC(static_cast<size_t>(problem.constraints().size()), 0);
        std::vector<std::uint8_t> seenA(static_cast<size_t>(problem.actions().size()), 0);
        std::deque<ConstraintId> work{g};
        seenC[static_cast<size_t>(g)] = 1;
        while (!work.empty() && cone.size() < maxCone) {
            const ConstraintId c = work.front();
            work.pop_front();
            if (!graph.hasConstraint(c) || graph.reached(c)) continue;
            cone.push_back(c);
            for (ActionId a : graph.achievers(c)) {
                if (seenA[static_cast<size_t>(a)]) continue;
                seenA[static_cast<size_t>(a)] = 1;
                for (ConstraintId p : graph.preconditions(a)) {
                    if (!seenC[static_cast<size_t>(p)]) {
                        seenC[static_cast<size_t>(p)] = 1;
                        work.push_back(p);
                    }
                }
            }
        }
        std::vector<ConstraintId> frontier;
        for (ConstraintId c : cone) {
            if (graph.achievers(c).empty()) frontier.push_back(c);
        }
        if (frontier.empty())
            frontier = cone;  // every candidate achiever waits on another: a cycle
        if (frontier.size() > maxFrontier) frontier.resize(maxFrontier);
        text << "goal '" << u.text << "' never became reachable";
        for (ConstraintId c : frontier) {
            FrontierConstraint f{
                c, problem.describe(c), static_cast<int>(graph.achievers(c).size()), {}};
            for (int s : bw.samplersOf(c))
                f.samplers.push_back(reportOf(bw.samplers()[static_cast<size_t>(s)]));
            text << "\n  frontier '" << f.text << "': " << f.achievers << " achiever(s)";
            if (f.samplers.empty()) text << ", no sampler for it";
            for (const SamplerReport& r : f.samplers) {
                text << "\n    sampler " << r.sampler << ": " << r.calls << " call(s), "
                     << r.stats.tried << " tried, " << r.stats.accepted << " accepted"
                     << (r.exhausted ? ", exhausted" : "");
                for (const auto& [reason, n] : r.stats.rejected)
                    text << "; " << n << " rejected: " << reason;
            }
            u.frontier.push_back(std::move(f));
        }
        text << "\n";
        d.unreachedGoals.push_back(std::move(u));
    }
    if (d.unreachedGoals.empty() && !goal.empty()) {
        text << "every goal constraint was reachable in the relaxation; the forward search did not "
                "find a plan "
                "combining them";
    }
    d.summary = text.str();
    return d;
}

}  // namespace

Result Planner::solve(Problem& problem, Control& control) {
    Result result;
    result.seed = options_.seed;
    control.start();
    try {
        problem.check();
        SearchCore core(problem, options_, control, observer_);
        const SearchRun run = ForwardSearch::create(options_.search)->run(core);
        switch (run.outcome) {
            case SearchOutcome::Solved:
                result.status = PlanStatus::Solved;
                break;
            case SearchOutcome::Exhausted:
                result.status = PlanStatus::Infeasible;
                break;
            case SearchOutcome::Cancelled:
                result.status = PlanStatus::Cancelled;
                break;
            case SearchOutcome::TimeLimit:
            case SearchOutcome::IterationLimit:
                result.status = PlanStatus::Timeout;
                break;
        }
        if (run.outcome == SearchOutcome::Solved) {
            const std::vector<ActionId> ids = core.space().path(run.goal);
            for (ActionId a : ids) {
                result.plan.push_back(problem.actions().get(a));
                result.cost += problem.actions().get(a).cost;
            }
            result.message = "solved: " + std::to_string(ids.size()) + " actions";
            result.stats = core.statistics();
            if (observer_) {
                observer_->onEvent(SolutionFound{run.goal, ids, result.cost});
                observer_->onEvent(StatisticsUpdate{result.stats});
            }
        } else {
            result.stats = core.statistics();
            switch (run.outcome) {
                case SearchOutcome::Exhausted:
                    result.message =
                        "infeasible: every sampler is exhausted and no state is left to expand";
                    break;
                case SearchOutcome::Cancelled:
                    result.message = "cancelled";
                    break;
                case SearchOutcome::TimeLimit:
                    result.message = "time budget used up";
                    break;
                case SearchOutcome::IterationLimit:
                    result.message = "iteration budget used up (" +
                                     std::to_string(control.iterationLimit()) + " expansions)";
                    break;
                default:
                    break;
            }
            if (run.outcome != SearchOutcome::Cancelled) result.diagnosis = diagnose(core);
            if (observer_) observer_->onEvent(StatisticsUpdate{result.stats});
        }
        result.stats.timeSeconds = control.elapsedSeconds();
    } catch (const std::exception& e) {
        result.status = PlanStatus::Error;
        result.message = e.what();
        result.plan.clear();
        result.stats.timeSeconds = control.elapsedSeconds();
    }
    return result;
}

}  // namespace hbf::planner
