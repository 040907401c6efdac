// `hbf plan FILE`: run HBF headless on a problem file and print the outcome (docs/cli.md).
#include "Cli.h"
#include "Commands.h"

#include "blocksworld/BlocksWorldDomain.h"
#include "blocksworld/BlocksWorldLoader.h"
#include "manipulation/TabletopProblem.h"
#include "planner/PlanValidator.h"
#include "planner/Planner.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneError.h"
#include "scene/SceneLimits.h"
#include "scene/SceneLoader.h"

#include <QCommandLineParser>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include "io/FileIo.h"

#include <filesystem>
#include <memory>
#include <string_view>
#include <stdexcept>

namespace hbf::cli {
namespace {

using blocksworld::ProblemFileError;

// The problem-kind dispatch: one entry per kind of problem file (blocksworld, tabletop).
std::unique_ptr<planner::Problem> loadProblemFile(const std::string& path, std::string& kind) {
    // Refuse a file too large to be a problem before reading a byte, as `hbf validate` does (a
    // 100 MB file was read whole first; docs/reliability.md).
    std::error_code sizeError;
    const std::uintmax_t size = std::filesystem::file_size(path, sizeError);
    if (!sizeError && size > scene::SceneLimits::kMaxFileBytes) {
        throw ProblemFileError(path + ": file too large (" + std::to_string(size) +
                                   " bytes; the limit is " +
                                   std::to_string(scene::SceneLimits::kMaxFileBytes) + ")",
                               path);
    }
    const std::string text = blocksworld::BlocksWorldLoader::readFile(path);
    try {
        kind = blocksworld::BlocksWorldLoader::peekKind(text, path);
    } catch (const ProblemFileError&) {
        // Not valid JSON: report it as `hbf validate` and the window do (core's reader: line,
        // column and field, e.g. "objects[1].pose.xyz[0]: 'NaN' is not a JSON number").
        try {
            (void)scene::detectSceneKind(path);
        } catch (const scene::SceneError& e) {
            throw ProblemFileError(e.what(), path, static_cast<int>(e.line()),
                                   static_cast<int>(e.column()));
        }
        throw;
    }
    // docs/scene-format.md: a file without "kind" is a tabletop scene (the scene loader agrees).
    if (kind.empty()) kind = "tabletop";
    if (kind == "blocksworld") {
        try {
            return blocksworld::BlocksWorldDomain(blocksworld::BlocksWorldLoader::parse(text, path))
                .makeProblem();
        } catch (const std::invalid_argument& e) {
            throw ProblemFileError(path + ": " + e.what(), path);
        }
    }
    if (kind == "tabletop") {
        try {
            return manipulation::buildProblem(scene::loadScene(path, scene::fullLoadOptions()));
        } catch (const scene::SceneError& e) {
            throw ProblemFileError(e.what(), path, static_cast<int>(e.line()),
                                   static_cast<int>(e.column()));
        } catch (const std::invalid_argument& e) {
            throw ProblemFileError(path + ": " + e.what(), path);
        }
    }
    throw ProblemFileError(path + ": field 'kind': unknown problem kind '" + kind +
                               "' (supported: blocksworld, tabletop)",
                           path);
}

QJsonObject statsJson(const planner::SearchStatistics& s) {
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
    const QCommandLineOption printPlan(QStringLiteral("print-plan"),
                                       QStringLiteral("After the summary line, print the plan, one action a line."));
    parser.addOptions({heuristic, search, seed, timeout, maxIterations, greedy, fullGrowth, json, out, printPlan});
    if (!parser.parse(args)) {
        printError(cmd, parser.errorText());
        return kExitBadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        printOut(commandHelp(parser, QStringLiteral("plan")));
        return kExitOk;
    }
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
    bool ok = false;
    options.seed = parser.value(seed).toULongLong(&ok);
    if (!ok) {
        printError(
            cmd,
            QStringLiteral("--seed: '%1' is not a non-negative integer").arg(parser.value(seed)));
        return kExitBadInput;
    }
    const double seconds = parser.value(timeout).toDouble(&ok);
    if (!ok || !(seconds > 0)) {
        printError(cmd, QStringLiteral("--timeout: '%1' is not a positive number of seconds")
                            .arg(parser.value(timeout)));
        return kExitBadInput;
    }
    qint64 iterations = -1;
    if (parser.isSet(maxIterations)) {
        iterations = parser.value(maxIterations).toLongLong(&ok);
        if (!ok || iterations < 0) {
            printError(cmd, QStringLiteral("--max-iterations: '%1' is not a non-negative integer")
                                .arg(parser.value(maxIterations)));
            return kExitBadInput;
        }
    }
    if (parser.isSet(greedy)) options.greedyGrowth = true;  // unset: the problem's preference
    if (parser.isSet(fullGrowth)) options.greedyGrowth = false;

    const std::string path = files.front().toStdString();
    std::unique_ptr<planner::Problem> problem;
    std::string kind;
    try {
        problem = loadProblemFile(path, kind);
    } catch (const ProblemFileError& e) {
        printError(cmd, QString::fromStdString(e.what()));
        return kExitBadInput;
    }

    planner::Control control;
    control.setTimeLimit(seconds);
    control.setIterationLimit(iterations);
    const planner::Result result = planner::Planner(options).solve(*problem, control);
    if (result.status == planner::PlanStatus::Error) {
        printError(
            cmd, QStringLiteral("internal error: %1").arg(QString::fromStdString(result.message)));
        return kExitInternalError;
    }
    planner::ValidationReport validation;
    if (result.solved()) validation = planner::PlanValidator(*problem).validate(result.plan);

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
    o[QStringLiteral("statistics")] = statsJson(result.stats);
    if (result.solved()) {
        o[QStringLiteral("valid")] = validation.valid;
        o[QStringLiteral("plan")] = planJson;
    } else {
        o[QStringLiteral("why")] = QString::fromStdString(result.diagnosis.summary);
    }

    if (parser.isSet(out)) {
        // The file also gets each action's template and arguments, for playback and other tools.
        QJsonArray actions;
        for (const planner::Action& a : result.plan) {
            QJsonObject ja;
            ja[QStringLiteral("name")] = QString::fromStdString(a.name);
            ja[QStringLiteral("template")] =
                a.actionTemplate >= 0 && a.actionTemplate < problem->numTemplates()
                    ? QString::fromStdString(problem->actionTemplate(a.actionTemplate).name)
                    : QString();
            QJsonArray jargs;
            for (std::int64_t x : a.args) jargs.append(static_cast<qint64>(x));
            ja[QStringLiteral("args")] = jargs;
            ja[QStringLiteral("cost")] = a.cost;
            actions.append(ja);
        }
        QJsonObject fileJson = o;
        // The file is a function of the problem, the options and the seed only (same seed, same
        // bytes: docs/reliability.md); the run's wall-clock time goes to stdout, not into it.
        fileJson.remove(QStringLiteral("time_s"));
        fileJson[QStringLiteral("actions")] = actions;
        // Atomic (temporary file, fsync, rename): an interrupted run never leaves half a plan.
        const QByteArray bytes = QJsonDocument(fileJson).toJson(QJsonDocument::Indented);
        try {
            io::writeFileAtomically(parser.value(out).toStdString(),
                                    std::string_view(bytes.constData(), static_cast<size_t>(bytes.size())));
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
                printOut(QStringLiteral("%1. %2\n").arg(++step, 3).arg(QString::fromStdString(a.name)));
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
