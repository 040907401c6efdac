// `hbf plan FILE`: run HBF headless on a problem file and print the outcome (docs/cli.md).
#include "Cli.h"
#include "Commands.h"

#include "ProgressLine.h"

#include "blocksworld/BlocksWorldLoader.h"
#include "io/JsonValue.h"
#include "io/JsonWriter.h"
#include "manipulation/ManipulationPlanValidator.h"
#include "planio/ActionWords.h"
#include "planio/ParamCatalogue.h"
#include "planio/PlanExport.h"
#include "planio/PlanWriter.h"
#include "planio/ProblemFile.h"
#include "planner/model/PlanValidator.h"
#include "planner/Planner.h"

#include <QCommandLineParser>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hbf::cli {
namespace {

const QString kCommand = QStringLiteral("plan");

// What the command line asks `hbf plan` to do, every value checked.
struct PlanArguments {
    QString file;
    planner::PlannerOptions options;
    ParamSet params = planio::allParams();  // checks the --set values
    // The explicit parameter settings (--greedy-growth/--full-growth, then each --set), in order;
    // search.* are also in options. They win over the scene's planner block (planio::runParams).
    planio::ParamSettings settings;
    planio::GivenSettings given;  // which of heuristic/search/seed the command line set
    double timeoutS = 60;
    bool timeoutGiven = false;
    std::int64_t maxIterations = -1;  // -1: no budget of expansions
    bool maxIterationsGiven = false;
    bool json = false;
    std::optional<QString> out;  // the plan file to write
    bool printPlan = false;
    bool progress = false;
};

// The options `hbf plan` declares (docs/cli.md lists them).
struct PlanOptions {
    QCommandLineOption heuristic{QStringLiteral("heuristic"),
                                 QStringLiteral("ff, zero, add or max (default: the scene's planner.heuristic, else ff)."),
                                 QStringLiteral("name"), QStringLiteral("ff")};
    QCommandLineOption search{QStringLiteral("search"),
                              QStringLiteral("gbfs (deferred greedy best-first) or hill (default: the scene's, else gbfs)."),
                              QStringLiteral("name"), QStringLiteral("gbfs")};
    QCommandLineOption seed{QStringLiteral("seed"), QStringLiteral("Random seed (default: the scene's planner.seed, else 1)."),
                            QStringLiteral("N"), QStringLiteral("1")};
    QCommandLineOption timeout{QStringLiteral("timeout"),
                               QStringLiteral("Wall-time budget in seconds (default: the scene's planner.timeout_s, else 60)."),
                               QStringLiteral("S"), QStringLiteral("60")};
    QCommandLineOption maxIterations{
        QStringLiteral("max-iterations"),
        QStringLiteral("Budget of forward expansions (default: the scene's planner.max_iterations, else none)."), QStringLiteral("N")};
    QCommandLineOption greedy{QStringLiteral("greedy-growth"),
                              QStringLiteral("Stop growing the backward graph once the goal is "
                                             "reachable (default for tabletop scenes).")};
    QCommandLineOption fullGrowth{
        QStringLiteral("full-growth"),
        QStringLiteral("Grow the backward graph until its queue empties or the budget is used "
                       "(default for blocksworld).")};
    QCommandLineOption json{QStringLiteral("json"),
                            QStringLiteral("Print one JSON object instead of a summary line.")};
    QCommandLineOption out{QStringLiteral("out"),
                           QStringLiteral("Write the plan as JSON to this file."),
                           QStringLiteral("plan.json")};
    QCommandLineOption printPlan{
        QStringLiteral("print-plan"),
        QStringLiteral("After the summary line, print the plan, one action a line.")};
    QCommandLineOption set{QStringLiteral("set"),
                           QStringLiteral("Set a declared parameter (repeatable; see "
                                          "--list-params)."),
                           QStringLiteral("name=value")};
    QCommandLineOption listParams{
        QStringLiteral("list-params"),
        QStringLiteral("List every declared parameter (name, type, unit, range, default, what it "
                       "does) and exit.")};
    QCommandLineOption progress{
        QStringLiteral("progress"),
        QStringLiteral("Draw a live progress line on stderr (visited, samples, best h, elapsed) "
                       "when stderr is a terminal; silent otherwise.")};

    void addTo(QCommandLineParser& parser) const {
        parser.addOptions({heuristic, search, seed, timeout, maxIterations, greedy, fullGrowth,
                           json, out, printPlan, progress, set, listParams});
    }
};

// The search settings of the command line, or nullopt after printing the first bad one.
std::optional<planner::PlannerOptions> readPlannerOptions(const QCommandLineParser& parser,
                                                          const PlanOptions& o,
                                                          PlanArguments& a) {
    planner::PlannerOptions options;
    a.given.heuristic = parser.isSet(o.heuristic);
    a.given.search = parser.isSet(o.search);
    a.given.seed = parser.isSet(o.seed);
    const auto h = planner::parseHeuristic(parser.value(o.heuristic).toStdString());
    if (!h) {
        printError(kCommand,
                   QStringLiteral("--heuristic: unknown heuristic '%1' (ff, zero, add, max)")
                       .arg(parser.value(o.heuristic)));
        return std::nullopt;
    }
    options.heuristic = *h;
    const auto s = planner::parseSearch(parser.value(o.search).toStdString());
    if (!s) {
        printError(kCommand, QStringLiteral("--search: unknown search '%1' (gbfs, hill)")
                                 .arg(parser.value(o.search)));
        return std::nullopt;
    }
    options.search = *s;
    const auto seed = numberOption<std::uint64_t>(parser, o.seed, kCommand,
                                                  QStringLiteral("a non-negative integer"));
    if (!seed) return std::nullopt;
    options.seed = *seed;
    // Unset: the scene's planner.params, else the domain's preset decides (planio::runParams).
    for (const auto& [flag, value] : {std::pair{&o.greedy, 1.0}, std::pair{&o.fullGrowth, 0.0}}) {
        if (!parser.isSet(*flag)) continue;
        (void)options.set("search.greedy_growth", value);
        a.settings.emplace_back("search.greedy_growth", value);
    }
    return options;
}

// Applies each --set name=value to the declared parameters (search.* also to the planner's
// options); false after printing the first bad one.
bool applySettings(const QStringList& settings, PlanArguments& a) {
    if (!assignSettings(kCommand, settings, a.params)) return false;
    for (const QString& setting : settings) {
        const std::string text = setting.toStdString();
        const std::string name = text.substr(0, text.find('='));
        a.settings.emplace_back(name, a.params.value(name));
        if (name.rfind("search.", 0) == 0) (void)a.options.set(name, a.params.value(name));
    }
    return true;
}

// Parses and checks the command line into `a`: nullopt, or the exit code to return now (--help,
// or a bad value, printed).
std::optional<int> parsePlanArguments(const QStringList& args, PlanArguments& a) {
    QCommandLineParser parser;
    describeCommand(parser, QStringLiteral("Plan with HBF on a problem file (headless)."),
                    QStringLiteral("FILE"),
                    QStringLiteral("Problem file (kind: blocksworld or tabletop)."));
    const PlanOptions o;
    o.addTo(parser);
    if (const auto done = parseArguments(parser, args, kCommand)) return *done;
    if (parser.isSet(o.listParams)) {
        printOut(QString::fromStdString(listParams(a.params)));
        return kExitOk;
    }
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) {
        printError(
            kCommand,
            QStringLiteral("expected one FILE, got %1 (see hbf plan --help)").arg(files.size()));
        return kExitBadInput;
    }
    a.file = files.front();
    const auto options = readPlannerOptions(parser, o, a);
    if (!options) return kExitBadInput;
    a.options = *options;
    if (!applySettings(parser.values(o.set), a)) return kExitBadInput;
    const auto seconds = numberOption<double>(parser, o.timeout, kCommand,
                                              QStringLiteral("a positive number of seconds"),
                                              [](double s) { return s > 0; });
    if (!seconds) return kExitBadInput;
    a.timeoutS = *seconds;
    a.timeoutGiven = parser.isSet(o.timeout);
    a.maxIterationsGiven = parser.isSet(o.maxIterations);
    if (parser.isSet(o.maxIterations)) {
        const auto n = numberOption<std::int64_t>(parser, o.maxIterations, kCommand,
                                                  QStringLiteral("a non-negative integer"),
                                                  [](std::int64_t v) { return v >= 0; });
        if (!n) return kExitBadInput;
        a.maxIterations = *n;
    }
    a.json = parser.isSet(o.json);
    if (parser.isSet(o.out)) a.out = parser.value(o.out);
    a.printPlan = parser.isSet(o.printPlan);
    a.progress = parser.isSet(o.progress);
    return std::nullopt;
}

// One run of the planner and what is read from the problem right after it.
struct PlanRun {
    planner::Result result;
    // Read before validation, which queries the same collision world.
    std::vector<std::pair<std::string, double>> domainStatistics;
};

PlanRun solve(planner::Problem& problem, const PlanArguments& a) {
    planner::Control control;
    control.setTimeLimit(a.timeoutS);
    control.setIterationLimit(a.maxIterations);
    planner::Planner planner(a.options);
    // The observer costs event construction: attached only when a line is drawn.
    std::unique_ptr<PlanProgress> progressData;
    std::unique_ptr<LiveLine> progressLine;
    if (a.progress && stderrIsTerminal()) {
        progressData = std::make_unique<PlanProgress>();
        planner.setObserver(progressData.get());
        progressLine = std::make_unique<LiveLine>([p = progressData.get()] { return p->line(); },
                                                  std::chrono::milliseconds(100));
    }
    PlanRun run;
    run.result = planner.solve(problem, control);
    if (progressLine) progressLine->stop();
    run.domainStatistics = problem.domainStatistics();
    return run;
}

// Two checks of a solved plan: against the planner's model (every precondition through the
// constraints' own holds()), and for tabletop scenes the independent geometric re-simulation
// (ManipulationPlanValidator: trajectories against every object, grasps, placements, pushes).
planner::ValidationReport validate(const planio::LoadedProblem& loaded,
                                   const planner::Result& result) {
    planner::ValidationReport validation =
        planner::PlanValidator(*loaded.problem).validate(result.plan);
    if (validation.valid && loaded.world())
        validation = manipulation::ManipulationPlanValidator(*loaded.world()).validate(result.plan);
    return validation;
}

// Plan format v1 (docs/plan-format.md), written atomically: an interrupted run never leaves half
// a plan. Returns the exit code of a failure, or nullopt.
std::optional<int> writePlanFile(const planio::LoadedProblem& loaded, const PlanArguments& a,
                                 const PlanRun& run) {
    planio::PlanOrigin origin;
    origin.scenePath = a.file.toStdString();
    origin.sceneKind = loaded.kind;
    origin.sceneHash = loaded.hash;
    origin.timeoutS = a.timeoutS;
    if (a.maxIterations >= 0) origin.maxIterations = a.maxIterations;
    origin.extraStatistics = run.domainStatistics;
    origin.params = loaded.params.changed();
    planio::PlanFile file;
    try {
        file = planio::exportPlan(*loaded.problem, run.result, a.options, origin, loaded.world());
    } catch (const std::invalid_argument& e) {
        printError(kCommand, QStringLiteral("internal error: cannot export the plan: %1")
                                 .arg(QString::fromUtf8(e.what())));
        return kExitInternalError;
    }
    try {
        planio::savePlan(a.out->toStdString(), file);
    } catch (const std::exception& e) {
        printError(kCommand, QString::fromUtf8(e.what()));  // names the file and what failed
        return kExitBadInput;
    }
    return std::nullopt;
}

// The members of a --json object, kept in key order: the order the output has always had.
using JsonMembers = std::map<std::string, io::JsonValue>;

io::JsonValue jsonObject(JsonMembers members) {
    io::JsonValue o = io::JsonValue::object();
    for (auto& [key, value] : members) o.set(key, std::move(value));
    return o;
}

// A domain statistic is a double, but most are counts: a whole number is written as an integer
// ("643831", not "6.43831e+05"); JSON has no NaN or infinity, so those are null.
io::JsonValue jsonNumber(double v) {
    if (!std::isfinite(v)) return io::JsonValue::null();
    constexpr double kExactIntegers = 9007199254740992.0;  // 2^53: every integer below is a double
    if (v == std::floor(v) && std::fabs(v) < kExactIntegers)
        return io::JsonValue::integer(static_cast<std::int64_t>(v));
    return io::JsonValue::number(v);
}

io::JsonValue jsonString(const std::string& text) {
    return io::JsonValue::string(text);
}

// The search's counters, then the domain's (planner::Problem::domainStatistics(): for tabletop
// scenes collision_checks, motion_planning_s, ik_calls, motion_queries, rrt_queries).
io::JsonValue statisticsJson(const planner::SearchStatistics& s,
                             const std::vector<std::pair<std::string, double>>& domain) {
    JsonMembers m;
    m["expansions"] = io::JsonValue::integer(s.expansions);
    m["generated"] = io::JsonValue::integer(s.statesGenerated);
    m["successors"] = io::JsonValue::integer(s.successors);
    m["dead_ends"] = io::JsonValue::integer(s.deadEnds);
    m["sampler_calls"] = io::JsonValue::integer(s.samplerCalls);
    m["samples_tried"] = io::JsonValue::integer(s.samplesTried);
    m["samples_accepted"] = io::JsonValue::integer(s.samplesAccepted);
    m["graph_constraints"] = io::JsonValue::integer(s.graphConstraints);
    m["graph_actions"] = io::JsonValue::integer(s.graphActions);
    m["graph_edges"] = io::JsonValue::integer(s.graphEdges);
    for (const auto& [key, value] : domain) m[key] = jsonNumber(value);
    return jsonObject(std::move(m));
}

// The --json object (docs/cli.md).
io::JsonValue summaryJson(const planio::LoadedProblem& loaded, const PlanArguments& a,
                          const PlanRun& run, const planner::ValidationReport& validation) {
    const planner::Result& r = run.result;
    JsonMembers m;
    m["file"] = jsonString(a.file.toStdString());
    m["kind"] = jsonString(loaded.kind);
    m["problem"] = jsonString(loaded.problem->name);
    m["status"] = jsonString(planner::toString(r.status));
    m["message"] = jsonString(r.message);
    m["length"] = io::JsonValue::integer(static_cast<std::int64_t>(r.plan.size()));
    m["cost"] = jsonNumber(r.cost);
    m["visited"] = io::JsonValue::integer(r.stats.statesVisited);
    m["expanded"] = io::JsonValue::integer(r.stats.statesExpanded);
    m["time_s"] = jsonNumber(r.stats.timeSeconds);
    m["seed"] = io::JsonValue::unsignedInteger(a.options.seed);
    m["heuristic"] = jsonString(planner::toString(a.options.heuristic));
    m["search"] = jsonString(planner::toString(a.options.search));
    m["statistics"] = statisticsJson(r.stats, run.domainStatistics);
    // The non-default declared parameters of the run (defaults, preset, scene, --set).
    io::JsonValue params = io::JsonValue::object();
    for (const auto& [name, value] : loaded.params.changed())
        params.set(name, io::JsonValue::string(loaded.params.format(name)));
    m["params"] = std::move(params);
    if (r.solved()) {
        m["valid"] = io::JsonValue::boolean(validation.valid);
        m["validation"] = jsonString(validation.message);
        io::JsonValue plan = io::JsonValue::array();
        for (const planner::Action& action : r.plan) plan.push(jsonString(action.name));
        m["plan"] = std::move(plan);
    } else {
        m["why"] = jsonString(r.diagnosis.summary);
    }
    return jsonObject(std::move(m));
}

// With --print-plan, one line an action: its words (planio::describePlan), then its planner name
// in brackets; `file` is the run's plan as exportPlan makes it.
void printPlanWords(const planio::PlanFile& file, const planio::LoadedProblem& loaded) {
    const std::vector<planio::ActionWords> words = planio::describePlan(file, loaded.world());
    for (std::size_t i = 0; i < words.size(); ++i)
        printOut(QStringLiteral("%1. %2  [%3]\n")
                     .arg(i + 1, 3)
                     .arg(QString::fromStdString(words[i].text),
                          QString::fromStdString(file.actions[i].name)));
}

// The summary line, then with --print-plan the plan, or why there is none.
void printSummary(const PlanArguments& a, const planio::LoadedProblem& loaded,
                  const planner::Result& r) {
    const QString line =
        QStringLiteral("%1: %2 actions, %3 visited, %4 expanded, %5 s (%6/%7, seed %8)")
            .arg(QString::fromLatin1(planner::toString(r.status)))
            .arg(r.plan.size())
            .arg(r.stats.statesVisited)
            .arg(r.stats.statesExpanded)
            .arg(r.stats.timeSeconds, 0, 'f', 3)
            .arg(QString::fromLatin1(planner::toString(a.options.search)),
                 QString::fromLatin1(planner::toString(a.options.heuristic)))
            .arg(a.options.seed);
    printOut(line + QLatin1Char('\n'));
    if (a.printPlan && r.solved()) {
        try {
            printPlanWords(planio::exportPlan(*loaded.problem, r, a.options, {}, loaded.world()),
                           loaded);
        } catch (const std::invalid_argument& e) {  // an action without its motion: names only
            printError(kCommand, QStringLiteral("internal error: cannot describe the plan: %1")
                                     .arg(QString::fromUtf8(e.what())));
            for (std::size_t i = 0; i < r.plan.size(); ++i)
                printOut(QStringLiteral("%1. %2\n")
                             .arg(i + 1, 3)
                             .arg(QString::fromStdString(r.plan[i].name)));
        }
    }
    if (!r.solved() && !r.diagnosis.summary.empty())
        printOut(QString::fromStdString(r.diagnosis.summary));
}

}  // namespace

int runPlan(int& /*argc*/, char** /*argv*/, const QStringList& args) {
    PlanArguments a;
    if (const auto done = parsePlanArguments(args, a)) return *done;

    planio::LoadedProblem loaded;
    try {
        loaded = planio::loadProblemFile(a.file.toStdString(), a.settings);
        a.options = planio::layeredOptions(loaded.planner, a.options, a.given);
    } catch (const blocksworld::ProblemFileError& e) {
        printError(kCommand, QString::fromStdString(e.what()));
        return kExitBadInput;
    } catch (const std::invalid_argument& e) {
        printError(kCommand, QString::fromStdString(a.file.toStdString() + ": " + e.what()));
        return kExitBadInput;
    }
    if (!a.timeoutGiven && loaded.planner.timeoutS) a.timeoutS = *loaded.planner.timeoutS;
    if (!a.maxIterationsGiven && loaded.planner.maxIterations)
        a.maxIterations = static_cast<std::int64_t>(*loaded.planner.maxIterations);
    const PlanRun run = solve(*loaded.problem, a);
    const planner::Result& result = run.result;
    if (result.status == planner::PlanStatus::Error) {
        printError(
            kCommand,
            QStringLiteral("internal error: %1").arg(QString::fromStdString(result.message)));
        return kExitInternalError;
    }
    planner::ValidationReport validation;
    if (result.solved()) validation = validate(loaded, result);
    if (a.out) {
        if (const auto failed = writePlanFile(loaded, a, run)) return *failed;
    }
    if (a.json)
        printOut(
            QString::fromStdString(io::writeJsonLine(summaryJson(loaded, a, run, validation))));
    else
        printSummary(a, loaded, result);
    if (result.solved() && !validation.valid) {
        printError(kCommand, QStringLiteral("plan failed validation: %1")
                                 .arg(QString::fromStdString(validation.message)));
        return kExitNotSolved;
    }
    return result.solved() ? kExitOk : kExitNotSolved;
}

}  // namespace hbf::cli
