// `hbf bench FILE...`: the command-line front end of bench::BenchmarkRunner (core/bench), which
// runs every trial as a child `hbf plan`, re-validates every solved plan and makes the table.
// This file reads the options, draws the progress line and writes the table, CSV and JSON.
// See docs/cli.md.
#include "Cli.h"
#include "Commands.h"
#include "ProgressLine.h"

#include "bench/BenchmarkReport.h"
#include "bench/BenchmarkRunner.h"
#include "blocksworld/BlocksWorldLoader.h"
#include "io/FileIo.h"
#include "planio/ParamCatalogue.h"
#include "planner/model/PlannerOptions.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QProcess>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace hbf::cli {
namespace {

const QString kCommand = QStringLiteral("bench");

struct BenchOptions {
    QCommandLineOption trials{QStringLiteral("trials"),
                              QStringLiteral("Trials per problem and heuristic (default 10)."),
                              QStringLiteral("N"), QStringLiteral("10")};
    QCommandLineOption timeout{QStringLiteral("timeout"),
                               QStringLiteral("Budget of one trial in seconds (default 60)."),
                               QStringLiteral("S"), QStringLiteral("60")};
    QCommandLineOption heuristics{QStringLiteral("heuristics"),
                                  QStringLiteral("Comma-separated heuristics (default ff,zero)."),
                                  QStringLiteral("list"), QStringLiteral("ff,zero")};
    QCommandLineOption search{QStringLiteral("search"), QStringLiteral("gbfs (default) or hill."),
                              QStringLiteral("name"), QStringLiteral("gbfs")};
    QCommandLineOption jobs{QStringLiteral("jobs"),
                            QStringLiteral("Trials run at a time (default 1)."),
                            QStringLiteral("J"), QStringLiteral("1")};
    QCommandLineOption seedBase{
        QStringLiteral("seed-base"),
        QStringLiteral("Trial i (0-based) uses seed B + i (default B = 1)."), QStringLiteral("B"),
        QStringLiteral("1")};
    QCommandLineOption csv{QStringLiteral("csv"),
                           QStringLiteral("Write one row per trial to this CSV file."),
                           QStringLiteral("out.csv")};
    QCommandLineOption json{QStringLiteral("json"),
                            QStringLiteral("Write the trials and the table to this JSON file."),
                            QStringLiteral("out.json")};
    QCommandLineOption grace{QStringLiteral("grace"),
                             QStringLiteral("Seconds a trial may run past --timeout before it is "
                                            "killed as hung (default 10 + timeout/4)."),
                             QStringLiteral("S")};
    QCommandLineOption set{QStringLiteral("set"),
                           QStringLiteral("Run every trial with this declared parameter (repeatable; "
                                          "hbf plan --set)."),
                           QStringLiteral("name=value")};
    QCommandLineOption listParams{
        QStringLiteral("list-params"),
        QStringLiteral("List every declared parameter (as hbf plan --list-params) and exit.")};
    QCommandLineOption plot{
        QStringLiteral("plot"),
        QStringLiteral("Write the rows to DIR/bench.csv and chart them as PNG in DIR/<problem>/ "
                       "(success rate, runtime histogram, states visited; hbf plot)."),
        QStringLiteral("DIR")};
};

// What the command line asks for: the runner's config and where to write the results.
struct BenchRequest {
    bench::BenchmarkConfig config;
    QString csv, json, plot;
};

void describe(QCommandLineParser& parser, const BenchOptions& o) {
    parser.setApplicationDescription(QStringLiteral(
        "Benchmark HBF: run `hbf plan` repeatedly on problem files, each trial in its own child "
        "process (a crash or a runaway trial fails that trial only), re-validate every solved plan "
        "independently, and print the paper's table per problem and heuristic: success %, median "
        "runtime (MAD), median length (MAD), median visited (MAD).\n"
        "Exit code 0 when every trial ran cleanly (solved or out of budget), 1 when a plan was "
        "invalid or a trial crashed, hung or failed, 2 on bad input."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Problem file(s)."),
                                 QStringLiteral("FILE..."));
    parser.addOptions({o.trials, o.timeout, o.heuristics, o.search, o.jobs, o.seedBase, o.csv,
                       o.json, o.grace, o.plot, o.set, o.listParams});
}

// The numeric options; false (the error printed) when one is out of range.
bool readNumbers(const QCommandLineParser& parser, const BenchOptions& o,
                 bench::BenchmarkConfig& c) {
    const auto trials =
        numberOption<int>(parser, o.trials, kCommand, QStringLiteral("a positive integer"),
                          [](int n) { return n >= 1; });
    if (!trials) return false;
    const auto timeout = numberOption<double>(parser, o.timeout, kCommand,
                                              QStringLiteral("a positive number of seconds"),
                                              [](double s) { return s > 0 && s <= 1e6; });
    if (!timeout) return false;
    const auto jobs =
        numberOption<int>(parser, o.jobs, kCommand, QStringLiteral("an integer from 1 to 256"),
                          [](int n) { return n >= 1 && n <= bench::BenchmarkConfig::kMaxJobs; });
    if (!jobs) return false;
    std::optional<double> grace = -1.0;  // the runner's default
    if (parser.isSet(o.grace))
        grace = numberOption<double>(parser, o.grace, kCommand,
                                     QStringLiteral("a non-negative number of seconds"),
                                     [](double s) { return s >= 0 && s <= 1e6; });
    if (!grace) return false;
    const auto base = numberOption<std::uint64_t>(parser, o.seedBase, kCommand,
                                                  QStringLiteral("a non-negative integer"));
    if (!base) return false;
    c.trialsPerCell = *trials;
    c.timeoutS = *timeout;
    c.jobs = *jobs;
    c.graceS = *grace;
    c.seedBase = *base;
    return true;
}

// The search and the heuristics (each once, in the order given); false when one is unknown.
bool readNames(const QCommandLineParser& parser, const BenchOptions& o, bench::BenchmarkConfig& c) {
    const QString search = parser.value(o.search);
    if (!planner::parseSearch(search.toStdString())) {
        printError(kCommand,
                   QStringLiteral("--search: unknown search '%1' (gbfs, hill)").arg(search));
        return false;
    }
    c.searches = {search.toStdString()};
    for (const QString& h : parser.value(o.heuristics).split(QLatin1Char(','))) {
        const std::string name = h.trimmed().toStdString();
        if (!planner::parseHeuristic(name)) {
            printError(kCommand,
                       QStringLiteral("--heuristics: unknown heuristic '%1' (ff, zero, add, max)")
                           .arg(h.trimmed()));
            return false;
        }
        if (std::find(c.heuristics.begin(), c.heuristics.end(), name) == c.heuristics.end())
            c.heuristics.push_back(name);
    }
    return true;
}

// The --set values, each checked against the declared parameters; false after printing the first
// bad one. The trials get them as they are.
bool readSettings(const QCommandLineParser& parser, const BenchOptions& o,
                  bench::BenchmarkConfig& c) {
    ParamSet params = planio::allParams();
    if (!assignSettings(kCommand, parser.values(o.set), params)) return false;
    for (const QString& setting : parser.values(o.set)) c.settings.push_back(setting.toStdString());
    return true;
}

// Parses the command line into `request`; a value when the command is done (help, bad input).
std::optional<int> parseRequest(const QStringList& args, BenchRequest& request) {
    QCommandLineParser parser;
    const BenchOptions o;
    describe(parser, o);
    if (const auto done = parseArguments(parser, args, kCommand)) return *done;
    if (parser.isSet(o.listParams)) {
        printOut(QString::fromStdString(listParams(planio::allParams())));
        return kExitOk;
    }
#ifndef HBF_WITH_GUI
    if (parser.isSet(o.plot)) {
        printError(kCommand, QStringLiteral("--plot: this hbf was built without the GUI "
                                            "(HBF_BUILD_GUI=OFF), which draws the charts"));
        return kExitBadInput;
    }
#endif
    if (parser.positionalArguments().isEmpty()) {
        printError(kCommand, QStringLiteral("expected a FILE (see hbf bench --help)"));
        return kExitBadInput;
    }
    if (!readNumbers(parser, o, request.config) || !readNames(parser, o, request.config) ||
        !readSettings(parser, o, request.config))
        return kExitBadInput;
    for (const QString& f : parser.positionalArguments())
        request.config.files.push_back(f.toStdString());
    request.csv = parser.value(o.csv);
    request.json = parser.value(o.json);
    request.plot = parser.value(o.plot);
    // The trials run this very executable. HBF_BENCH_CHILD replaces it (the CLI tests use it to
    // stand in a child that crashes, hangs or writes an invalid plan).
    request.config.executable = QCoreApplication::applicationFilePath().toStdString();
    if (const char* child = std::getenv("HBF_BENCH_CHILD"); child && *child)
        request.config.executable = child;
    return std::nullopt;
}

// The counters the progress line shows, updated from the runner's callbacks.
struct Progress {
    std::atomic<int> done{0}, running{0}, notSolved{0};
    int total = 0;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

    std::string line() const {
        constexpr int kWidth = 30;
        const int d = done.load();
        const int filled = total ? d * kWidth / total : kWidth;
        std::string bar = "[";
        bar.append(std::size_t(filled), '#');
        bar.append(std::size_t(kWidth - filled), '.');
        bar += "] ";
        char text[128];
        std::snprintf(
            text, sizeof text, "%d/%d trials, %d running, %d not solved, %.0f s", d, total,
            running.load(), notSolved.load(),
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        return bar + text;
    }
};

// A trial that failed loudly, on stderr as it happens.
void reportFailure(const bench::Trial& t, bool progressShown) {
    if (progressShown) std::fprintf(stderr, "\r\033[K");
    const QString what = t.status == bench::TrialStatus::Invalid
                             ? QStringLiteral("INVALID PLAN")
                             : QString::fromLatin1(bench::toString(t.status));
    printError(kCommand,
               QStringLiteral("%1 %2 seed %3: %4: %5")
                   .arg(QString::fromStdString(t.problem), QString::fromStdString(t.heuristic))
                   .arg(t.seed)
                   .arg(what, QString::fromStdString(t.message)));
}

bench::BenchmarkResult runTrials(bench::BenchmarkRunner& runner) {
    Progress progress;
    progress.total = static_cast<int>(runner.plannedTrials().size());
    std::unique_ptr<LiveLine> bar;
    if (stderrIsTerminal())
        bar = std::make_unique<LiveLine>([&progress] { return progress.line(); },
                                         std::chrono::milliseconds(100));
    bench::BenchmarkObserver observer;
    observer.trialStarted = [&](const bench::Trial&, std::size_t) { ++progress.running; };
    observer.trialFinished = [&](const bench::Trial& t, std::size_t) {
        --progress.running;
        ++progress.done;
        if (!t.success()) ++progress.notSolved;
        if (t.failedLoudly()) reportFailure(t, bar != nullptr);
    };
    bench::BenchmarkResult result = runner.run(observer);
    if (bar) bar->stop();
    return result;
}

bool writeText(const QString& path, const std::string& text) {
    try {
        io::writeFileAtomically(path.toStdString(), text);
        return true;
    } catch (const std::exception& e) {
        printError(kCommand, QString::fromUtf8(e.what()));
        return false;
    }
}

// --plot: the charts need a QApplication, this command has a QCoreApplication: `hbf plot` draws
// them in a child process (offscreen when there is no display).
int writePlots(const QString& dir, const bench::BenchmarkResult& result) {
    std::error_code ec;
    std::filesystem::create_directories(dir.toStdString(), ec);
    if (ec) {
        printError(kCommand, QStringLiteral("--plot: cannot create '%1': %2")
                                 .arg(dir, QString::fromStdString(ec.message())));
        return kExitBadInput;
    }
    const QString rowsFile = QDir(dir).filePath(QStringLiteral("bench.csv"));
    if (!writeText(rowsFile, bench::trialsCsv(result.trials))) return kExitBadInput;
    QProcess plotter;
    plotter.setProcessChannelMode(QProcess::ForwardedChannels);
    plotter.start(QCoreApplication::applicationFilePath(),
                  {QStringLiteral("plot"), rowsFile, QStringLiteral("--out"), dir});
    if (!plotter.waitForFinished(120000) || plotter.exitStatus() != QProcess::NormalExit ||
        plotter.exitCode() != 0) {
        printError(kCommand,
                   QStringLiteral("--plot: hbf plot failed (exit %1)").arg(plotter.exitCode()));
        return kExitInternalError;
    }
    return kExitOk;
}

// The table on stdout, then the files asked for; the exit code.
int report(const BenchRequest& request, const bench::BenchmarkResult& result) {
    if (!result.keptFolder.empty())
        printError(kCommand,
                   QStringLiteral("INVALID PLANS: the trials' plans and output are kept in %1")
                       .arg(QString::fromStdString(result.keptFolder)));
    printOut(QString::fromStdString(bench::formatTable(request.config, result)));
    if (!request.csv.isEmpty() && !writeText(request.csv, bench::trialsCsv(result.trials)))
        return kExitBadInput;
    if (!request.plot.isEmpty())
        if (const int code = writePlots(request.plot, result); code != kExitOk) return code;
    if (!request.json.isEmpty() &&
        !writeText(request.json, bench::benchmarkJson(request.config, result)))
        return kExitBadInput;
    return result.anyLoudFailure() ? kExitNotSolved : kExitOk;
}

}  // namespace

int runBench(int& /*argc*/, char** /*argv*/, const QStringList& args) {
    BenchRequest request;
    if (const auto done = parseRequest(args, request)) return *done;
    try {
        bench::BenchmarkRunner runner(request.config);
        // Every file is loaded first: a bad file stops the batch before it starts (exit 2).
        try {
            runner.loadProblems();
        } catch (const blocksworld::ProblemFileError& e) {
            printError(kCommand, QString::fromStdString(e.what()));
            return kExitBadInput;
        }
        return report(request, runTrials(runner));
    } catch (const std::exception& e) {  // no pipe, no temporary folder: the machine's fault
        printError(kCommand, QString::fromUtf8(e.what()));
        return kExitInternalError;
    }
}

}  // namespace hbf::cli
