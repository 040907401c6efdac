// `hbf plan FILE`: run HBF headless on a problem file and print the outcome (docs/cli.md).
#include "Cli.h"
#include "Commands.h"

#include "ProgressLine.h"

#include "blocksworld/BlocksWorldLoader.h"
#include "manipulation/ManipulationPlanValidator.h"
#include "planio/PlanExport.h"
#include "planio/PlanWriter.h"
#include "planio/ProblemFile.h"
#include "planner/model/PlanValidator.h"
#include "planner/Planner.h"

#include <QCommandLineParser>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hbf::cli {
namespace {

using blocksworld::ProblemFileError;

// The search's counters, then the domain's (planner::Problem::domainStatistics(): for tabletop
// scenes collision_checks, motion_planning_s, ik_calls, motion_queries, rrt_queries).
QJsonObject statsJson(const planner::SearchStatistics& s,
                      const std::vector<std::pair<std::string, double>>& domain) {
    QJsonObject o;
    o[QStringLiteral("expansions")] = static_cast<qint64>(s.expansions);
    o[QStringLiteral("generated")] = static_cast<qint64>(s.statesGenerated);
    o[QStringLiteral("successors")] = static_cast<qint64>(s.successors);
    o[QStringLiteral("dead_ends")] = static_cast<qint64>(s.deadEnds);
    o[QStringLiteral("sampler_calls")] = static_cast<qint64>(s.samplerCalls);
    o[QStringLiteral("samples_tried")] = static_cast<qint64>(s.samplesTried);
    o[QStringLiteral("samples_accepted")] = static_cast<qint64>(s.samplesAccepted);
    o[QStringLiteral("graph_constraints")] = static_cast<qint64>(s.graphConstraints);
    o[QStringLiteral("graph_actions")] = static_cast<qint64>(s.graphActions);
    o[QStringLiteral("graph_edges")] = static_cast<qint64>(s.graphEdges);
    for (const auto& [key, value] : domain) o[QString::fromStdString(key)] = value;
    return o;
}

}  // namespace

int runPlan(int& /*argc*/, char** /*argv*/, const QStringList& args) {
    const QString cmd = QStringLiteral("plan");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Plan with HBF on a problem file (headless)."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("Problem file (kind: blocksworld or tabletop)."));
    const QCommandLineOption heuristic(QStringLiteral("heuristic"),
                                       QStringLiteral("ff (default), zero, add or max."),
                                       QStringLiteral("name"), QStringLiteral("ff"));
    const QCommandLineOption search(
        QStringLiteral("search"),
        QStringLiteral("gbfs (deferred greedy best-first, default) or hill."),
        QStringLiteral("name"), QStringLiteral("gbfs"));
    const QCommandLineOption seed(QStringLiteral("seed"),
                                  QStringLiteral("Random seed (default 1)."), QStringLiteral("N"),
                                  QStringLiteral("1"));
    const QCommandLineOption timeout(QStringLiteral("timeout"),
                                     QStringLiteral("Wall-time budget in seconds (default 60)."),
                                     QStringLiteral("S"), QStringLiteral("60"));
    const QCommandLineOption maxIterations(
        QStringLiteral("max-iterations"),
        QStringLiteral("Budget of forward expansions (default: none)."), QStringLiteral("N"));
    const QCommandLineOption greedy(
        QStringLiteral("greedy-growth"),
        QStringLiteral("Stop growing the backward graph once the goal is reachable "
                       "(default for tabletop scenes)."));
    const QCommandLineOption fullGrowth(
        QStringLiteral("full-growth"),
        QStringLiteral("Grow the backward graph until its queue empties or the budget is used "
                       "(default for blocksworld)."));
    const QCommandLineOption json(
        QStringLiteral("json"), QStringLiteral("Print one JSON object instead of a summary line."));
    const QCommandLineOption out(QStringLiteral("out"),
                                 QStringLiteral("Write the plan as JSON to this file."),
                                 QStringLiteral("plan.json"));
    const QCommandLineOption printPlan(
        QStringLiteral("print-plan"),
        QStringLiteral("After the summary line, print the plan, one action a line."));
    const QCommandLineOption progress(
        QStringLiteral("progress"),
        QStringLiteral("Draw a live progress line on stderr (visited, samples, best h, elapsed) "
                       "when stderr is a terminal; silent otherwise."));
    parser.addOptions({heuristic, search, seed, timeout, maxIterations, greedy, fullGrowth, json,
                       out, printPlan, progress});
    if (const auto done = parseArguments(parser, args, cmd)) return *done;
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) {
        printError(
            cmd,
            QStringLiteral("expected one FILE, got %1 (see hbf plan --help)").arg(files.size()));
        return kExitBadInput;
    }

    planner::PlannerOptions options;
    const auto h = planner::parseHeuristic(parser.value(heuristic).toStdString());
    if (!h) {
        printError(cmd, QStringLiteral("--heuristic: unknown heuristic '%1' (ff, zero, add, max)")
                            .arg(parser.value(heuristic)));
        return kExitBadInput;
    }
    options.heuristic = *h;
    const auto s = planner::parseSearch(parser.value(search).toStdString());
    if (!s) {
        printError(
            cmd,
            QStringLiteral("--search: unknown search '%1' (gbfs, hill)").arg(parser.value(search)));
        return kExitBadInput;
    }
    options.search = *s;
    const auto seedArg =
        numberOption<std::uint64_t>(parser, seed, cmd, QStringLiteral("a non-negative integer"));
    if (!seedArg) return kExitBadInput;
    options.seed = *seedArg;
    const auto secondsArg =
        numberOption<double>(parser, timeout, cmd, QStringLiteral("a positive number of seconds"),
                             [](double s) { return s > 0; });
    if (!secondsArg) return kExitBadInput;
    const double seconds = *secondsArg;
    qint64 iterations = -1;
    if (parser.isSet(maxIterations)) {
        const auto n = numberOption<std::int64_t>(parser, maxIterations, cmd,
                                                  QStringLiteral("a non-negative integer"),
                                                  [](std::int64_t v) { return v >= 0; });
        if (!n) return kExitBadInput;
        iterations = *n;
    }
    // Unset: the domain's preset decides (planner::Problem::preset).
    if (parser.isSet(greedy)) options.set("search.greedy_growth", 1.0);
    if (parser.isSet(fullGrowth)) options.set("search.greedy_growth", 0.0);

    const std::string path = files.front().toStdString();
    planio::LoadedProblem loaded;
    try {
        loaded = planio::loadProblemFile(path);
    } catch (const ProblemFileError& e) {
        printError(cmd, QString::fromStdString(e.what()));
        return kExitBadInput;
    }
    planner::Problem* problem = loaded.problem.get();
    const std::string& kind = loaded.kind;

    planner::Control control;
    control.setTimeLimit(seconds);
    control.setIterationLimit(iterations);
    planner::Planner planner(options);
    // The observer costs event construction: attached only when a line is drawn.
    std::unique_ptr<PlanProgress> progressData;
    std::unique_ptr<LiveLine> progressLine;
    if (parser.isSet(progress) && stderrIsTerminal()) {
        progressData = std::make_unique<PlanProgress>();
        planner.setObserver(progressData.get());
        progressLine = std::make_unique<LiveLine>([p = progressData.get()] { return p->line(); },
                                                  std::chrono::milliseconds(100));
    }
    const planner::Result result = planner.solve(*problem, control);
    if (progressLine) progressLine->stop();
    // Read before validation, which queries the same collision world.
    const std::vector<std::pair<std::string, double>> domainStats = problem->domainStatistics();
    if (result.status == planner::PlanStatus::Error) {
        printError(
            cmd, QStringLiteral("internal error: %1").arg(QString::fromStdString(result.message)));
        return kExitInternalError;
    }
    // Two checks of a solved plan: against the planner's model (every precondition through the
    // constraints' own holds()), and for tabletop scenes the independent geometric re-simulation
    // (ManipulationPlanValidator: trajectories against every object, grasps, placements, pushes).
    planner::ValidationReport validation;
    if (result.solved()) {
        validation = planner::PlanValidator(*problem).validate(result.plan);
        if (validation.valid && loaded.world())
            validation =
                manipulation::ManipulationPlanValidator(*loaded.world()).validate(result.plan);
    }

    QJsonArray planJson;
    for (const planner::Action& a : result.plan) planJson.append(QString::fromStdString(a.name));
    QJsonObject o;
    o[QStringLiteral("file")] = files.front();
    o[QStringLiteral("kind")] = QString::fromStdString(kind);
    o[QStringLiteral("problem")] = QString::fromStdString(problem->name);
    o[QStringLiteral("status")] = QString::fromLatin1(planner::toString(result.status));
    o[QStringLiteral("message")] = QString::fromStdString(result.message);
    o[QStringLiteral("length")] = static_cast<qint64>(result.plan.size());
    o[QStringLiteral("cost")] = result.cost;
    o[QStringLiteral("visited")] = static_cast<qint64>(result.stats.statesVisited);
    o[QStringLiteral("expanded")] = static_cast<qint64>(result.stats.statesExpanded);
    o[QStringLiteral("time_s")] = result.stats.timeSeconds;
    o[QStringLiteral("seed")] = static_cast<qint64>(options.seed);
    o[QStringLiteral("heuristic")] = QString::fromLatin1(planner::toString(options.heuristic));
    o[QStringLiteral("search")] = QString::fromLatin1(planner::toString(options.search));
    o[QStringLiteral("statistics")] = statsJson(result.stats, domainStats);
    if (result.solved()) {
        o[QStringLiteral("valid")] = validation.valid;
        o[QStringLiteral("validation")] = QString::fromStdString(validation.message);
        o[QStringLiteral("plan")] = planJson;
    } else {
        o[QStringLiteral("why")] = QString::fromStdString(result.diagnosis.summary);
    }

    if (parser.isSet(out)) {
        // Plan format v1 (docs/plan-format.md), written atomically: an interrupted run never
        // leaves half a plan.
        planio::PlanOrigin origin;
        origin.scenePath = path;
        origin.sceneKind = kind;
        origin.sceneHash = loaded.hash;
        origin.timeoutS = seconds;
        if (iterations >= 0) origin.maxIterations = iterations;
        origin.extraStatistics = domainStats;
        planio::PlanFile file;
        try {
            file = planio::exportPlan(*problem, result, options, origin, loaded.world());
        } catch (const std::invalid_argument& e) {
            printError(cmd, QStringLiteral("internal error: cannot export the plan: %1")
                                .arg(QString::fromUtf8(e.what())));
            return kExitInternalError;
        }
        try {
            planio::savePlan(parser.value(out).toStdString(), file);
        } catch (const std::exception& e) {
            printError(cmd, QString::fromUtf8(e.what()));  // names the file and what failed
            return kExitBadInput;
        }
    }
    if (parser.isSet(json)) {
        printOut(QString::fromUtf8(QJsonDocument(o).toJson(QJsonDocument::Compact)) +
                 QLatin1Char('\n'));
    } else {
        QString line =
            QStringLiteral("%1: %2 actions, %3 visited, %4 expanded, %5 s (%6/%7, seed %8)")
                .arg(QString::fromLatin1(planner::toString(result.status)))
                .arg(result.plan.size())
                .arg(result.stats.statesVisited)
                .arg(result.stats.statesExpanded)
                .arg(result.stats.timeSeconds, 0, 'f', 3)
                .arg(QString::fromLatin1(planner::toString(options.search)),
                     QString::fromLatin1(planner::toString(options.heuristic)))
                .arg(options.seed);
        printOut(line + QLatin1Char('\n'));
        if (parser.isSet(printPlan)) {
            int step = 0;
            for (const planner::Action& a : result.plan) {
                printOut(
                    QStringLiteral("%1. %2\n").arg(++step, 3).arg(QString::fromStdString(a.name)));
            }
        }
        if (!result.solved() && !result.diagnosis.summary.empty()) {
            printOut(QString::fromStdString(result.diagnosis.summary));
        }
    }
    if (result.solved() && !validation.valid) {
        printError(cmd, QStringLiteral("plan failed validation: %1")
                            .arg(QString::fromStdString(validation.message)));
        return kExitNotSolved;
    }
    return result.solved() ? kExitOk : kExitNotSolved;
}

}  // namespace hbf::cli
