// `hbf bench FILE...`: repeated trials of `hbf plan`, each in its own child process, J at a time;
// every solved plan re-validated (planio::checkPlanFile, as `hbf validate --plan`); the paper's
// table per problem and heuristic, per-trial rows as CSV / JSON. See docs/cli.md.
#include "Cli.h"
#include "Commands.h"
#include "ProgressLine.h"

#include "blocksworld/BlocksWorldLoader.h"
#include "io/FileIo.h"
#include "planio/PlanCheck.h"
#include "planio/ProblemFile.h"
#include "planner/model/PlannerOptions.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace hbf::cli {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Trial {
    // what to run
    std::size_t file = 0;  // index into the scenes
    std::string problem;   // the file's stem
    std::string heuristic;
    std::string search;
    std::uint64_t seed = 0;
    std::string planPath, outPath, errPath;
    // what happened
    std::string status =
        "pending";        // solved timeout infeasible cancelled invalid crash killed error
    double timeS = kNaN;  // the planner's time (hbf plan --json time_s)
    double wallS = kNaN;  // the child process's wall time
    std::int64_t length = -1, visited = -1, expanded = -1, samples = -1, collisionChecks = -1;
    double motionShare = kNaN;  // motion_planning_s / time_s
    std::string message;        // why it failed, for the report
    bool success() const { return status == "solved"; }
};

struct Running {
    std::size_t trial;
    pid_t pid;
    Clock::time_point start;
    bool killed = false;
};

std::string tail(const std::string& path, std::size_t max = 400) {
    std::string text;
    try {
        text = io::readFileLimited(path, 16u << 20);
    } catch (const std::exception&) {
        return {};
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    if (text.size() > max) text = "..." + text.substr(text.size() - max);
    return text;
}

pid_t spawnTrial(const std::string& self, const Trial& t, const std::string& scenePath,
                 double timeout) {
    const std::string seed = std::to_string(t.seed);
    char timeoutText[32];
    std::snprintf(timeoutText, sizeof timeoutText, "%g", timeout);
    std::vector<std::string> args = {self,       "plan",        scenePath,   "--json",   "--out",
                                     t.planPath, "--heuristic", t.heuristic, "--search", t.search,
                                     "--seed",   seed,          "--timeout", timeoutText};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, t.outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, t.errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    return rc == 0 ? pid : -1;
}

std::int64_t intOf(const QJsonObject& o, const char* key) {
    const QJsonValue v = o.value(QLatin1String(key));
    return v.isDouble() ? static_cast<std::int64_t>(v.toDouble()) : -1;
}

// A finished child: its exit, its JSON line, and for a solved plan the independent check.
void finishTrial(Trial& t, int waitStatus, bool killed, double wall, planio::LoadedProblem& scene,
                 double timeout) {
    t.wallS = wall;
    if (killed) {
        t.status = "killed";
        t.timeS = wall;
        t.message = "no answer " + std::to_string(static_cast<int>(std::lround(wall))) +
                    " s after a " + std::to_string(timeout) + " s budget: killed";
        return;
    }
    if (WIFSIGNALED(waitStatus)) {
        t.status = "crash";
        t.timeS = wall;
        t.message = std::string("killed by signal ") + std::to_string(WTERMSIG(waitStatus)) + " (" +
                    strsignal(WTERMSIG(waitStatus)) + ")";
        const std::string err = tail(t.errPath);
        if (!err.empty()) t.message += ": " + err;
        return;
    }
    const int code = WIFEXITED(waitStatus) ? WEXITSTATUS(waitStatus) : -1;
    if (code != kExitOk && code != kExitNotSolved) {
        t.status = code == kExitInternalError || code == kExitBadInput ? "error" : "crash";
        t.timeS = wall;
        t.message = "hbf plan exited with code " + std::to_string(code);
        const std::string err = tail(t.errPath);
        if (!err.empty()) t.message += ": " + err;
        return;
    }
    QFile out(QString::fromStdString(t.outPath));
    QJsonObject o;
    if (out.open(QIODevice::ReadOnly)) {
        QJsonParseError error{};
        const QJsonDocument doc = QJsonDocument::fromJson(out.readAll(), &error);
        if (error.error == QJsonParseError::NoError && doc.isObject()) o = doc.object();
    }
    if (o.isEmpty() || !o.value(QLatin1String("status")).isString()) {
        t.status = "error";
        t.timeS = wall;
        t.message =
            "hbf plan exited with code " + std::to_string(code) + " but printed no JSON summary";
        return;
    }
    t.status = o.value(QLatin1String("status")).toString().toStdString();
    t.timeS = o.value(QLatin1String("time_s")).toDouble(kNaN);
    t.length = intOf(o, "length");
    t.visited = intOf(o, "visited");
    t.expanded = intOf(o, "expanded");
    const QJsonObject stats = o.value(QLatin1String("statistics")).toObject();
    t.samples = intOf(stats, "samples_tried");
    t.collisionChecks = intOf(stats, "collision_checks");
    const QJsonValue motion = stats.value(QLatin1String("motion_planning_s"));
    if (motion.isDouble() && t.timeS > 0) t.motionShare = motion.toDouble() / t.timeS;
    if (t.status == "solved" && code != kExitOk) {
        // hbf plan's own model check failed: keep it loud.
        t.status = "invalid";
        t.message = "hbf plan reported its plan invalid: " + tail(t.errPath);
        return;
    }
    if (t.status != "solved") {
        t.message = o.value(QLatin1String("why")).toString().toStdString();
        return;
    }
    const planio::PlanCheckResult check = planio::checkPlanFile(scene, t.planPath);
    if (check.status != planio::PlanCheckStatus::Valid) {
        t.status = "invalid";
        t.message = std::string(planio::toString(check.status)) + ": " + check.message;
    }
}

double median(std::vector<double> v) {
    if (v.empty()) return kNaN;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median absolute deviation (unscaled).
double mad(const std::vector<double>& v) {
    const double m = median(v);
    std::vector<double> d;
    for (double x : v) d.push_back(std::abs(x - m));
    return median(d);
}

struct Summary {
    std::string problem, heuristic, search;
    int trials = 0, successes = 0, invalid = 0, failed = 0;  // failed: crash, killed, error
    double timeMedian = kNaN, timeMad = kNaN, lengthMedian = kNaN, lengthMad = kNaN,
           visitedMedian = kNaN, visitedMad = kNaN;
};

QString num(double x, int precision) {
    return std::isnan(x) ? QStringLiteral("-") : QString::number(x, 'f', precision);
}

QJsonValue jnum(double x) {
    return std::isnan(x) ? QJsonValue() : QJsonValue(x);
}
QJsonValue jint(std::int64_t x) {
    return x < 0 ? QJsonValue() : QJsonValue(static_cast<qint64>(x));
}

QString csvNumber(double x) {
    return std::isnan(x) ? QString() : QString::number(x, 'g', 10);
}
QString csvInt(std::int64_t x) {
    return x < 0 ? QString() : QString::number(x);
}

}  // namespace

int runBench(int& /*argc*/, char** /*argv*/, const QStringList& args) {
    const QString cmd = QStringLiteral("bench");
    QCommandLineParser parser;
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
    const QCommandLineOption trials(
        QStringLiteral("trials"), QStringLiteral("Trials per problem and heuristic (default 10)."),
        QStringLiteral("N"), QStringLiteral("10"));
    const QCommandLineOption timeout(QStringLiteral("timeout"),
                                     QStringLiteral("Budget of one trial in seconds (default 60)."),
                                     QStringLiteral("S"), QStringLiteral("60"));
    const QCommandLineOption heuristics(
        QStringLiteral("heuristics"),
        QStringLiteral("Comma-separated heuristics (default ff,zero)."), QStringLiteral("list"),
        QStringLiteral("ff,zero"));
    const QCommandLineOption search(QStringLiteral("search"),
                                    QStringLiteral("gbfs (default) or hill."),
                                    QStringLiteral("name"), QStringLiteral("gbfs"));
    const QCommandLineOption jobs(QStringLiteral("jobs"),
                                  QStringLiteral("Trials run at a time (default 1)."),
                                  QStringLiteral("J"), QStringLiteral("1"));
    const QCommandLineOption seedBase(
        QStringLiteral("seed-base"),
        QStringLiteral("Trial i (0-based) uses seed B + i (default B = 1)."), QStringLiteral("B"),
        QStringLiteral("1"));
    const QCommandLineOption csv(QStringLiteral("csv"),
                                 QStringLiteral("Write one row per trial to this CSV file."),
                                 QStringLiteral("out.csv"));
    const QCommandLineOption json(
        QStringLiteral("json"), QStringLiteral("Write the trials and the table to this JSON file."),
        QStringLiteral("out.json"));
    const QCommandLineOption graceOption(
        QStringLiteral("grace"),
        QStringLiteral("Seconds a trial may run past --timeout before it is killed as hung "
                       "(default 10 + timeout/4)."),
        QStringLiteral("S"));
    const QCommandLineOption plot(
        QStringLiteral("plot"),
        QStringLiteral("Write the rows to DIR/bench.csv and chart them as PNG in DIR/<problem>/ "
                       "(success rate, runtime histogram, states visited; hbf plot)."),
        QStringLiteral("DIR"));
    parser.addOptions(
        {trials, timeout, heuristics, search, jobs, seedBase, csv, json, graceOption, plot});
    if (const auto done = parseArguments(parser, args, cmd)) return *done;
#ifndef HBF_WITH_GUI
    if (parser.isSet(plot)) {
        printError(cmd, QStringLiteral("--plot: this hbf was built without the GUI "
                                       "(HBF_BUILD_GUI=OFF), which draws the charts"));
        return kExitBadInput;
    }
#endif
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty()) {
        printError(cmd, QStringLiteral("expected a FILE (see hbf bench --help)"));
        return kExitBadInput;
    }
    const auto nTrialsArg = numberOption<int>(
        parser, trials, cmd, QStringLiteral("a positive integer"), [](int n) { return n >= 1; });
    if (!nTrialsArg) return kExitBadInput;
    const int nTrials = *nTrialsArg;
    const auto secondsArg =
        numberOption<double>(parser, timeout, cmd, QStringLiteral("a positive number of seconds"),
                             [](double s) { return s > 0 && s <= 1e6; });
    if (!secondsArg) return kExitBadInput;
    const double seconds = *secondsArg;
    const auto nJobsArg =
        numberOption<int>(parser, jobs, cmd, QStringLiteral("an integer from 1 to 256"),
                          [](int n) { return n >= 1 && n <= 256; });
    if (!nJobsArg) return kExitBadInput;
    const int nJobs = *nJobsArg;
    double grace = 10.0 + 0.25 * seconds;  // loading, writing the plan, a slow machine
    if (parser.isSet(graceOption)) {
        const auto g = numberOption<double>(parser, graceOption, cmd,
                                            QStringLiteral("a non-negative number of seconds"),
                                            [](double s) { return s >= 0 && s <= 1e6; });
        if (!g) return kExitBadInput;
        grace = *g;
    }
    const auto baseArg = numberOption<std::uint64_t>(parser, seedBase, cmd,
                                                     QStringLiteral("a non-negative integer"));
    if (!baseArg) return kExitBadInput;
    const std::uint64_t base = *baseArg;
    if (!planner::parseSearch(parser.value(search).toStdString())) {
        printError(
            cmd,
            QStringLiteral("--search: unknown search '%1' (gbfs, hill)").arg(parser.value(search)));
        return kExitBadInput;
    }
    const std::string searchName = parser.value(search).toStdString();
    std::vector<std::string> heuristicNames;
    for (const QString& h : parser.value(heuristics).split(QLatin1Char(','))) {
        const QString name = h.trimmed();
        if (!planner::parseHeuristic(name.toStdString())) {
            printError(cmd,
                       QStringLiteral("--heuristics: unknown heuristic '%1' (ff, zero, add, max)")
                           .arg(name));
            return kExitBadInput;
        }
        if (std::find(heuristicNames.begin(), heuristicNames.end(), name.toStdString()) ==
            heuristicNames.end())
            heuristicNames.push_back(name.toStdString());
    }

    // Every file is loaded here first: a bad file stops the batch before it starts (exit 2), and
    // the loaded scenes are what the solved plans are checked against.
    std::vector<planio::LoadedProblem> scenes;
    for (const QString& f : files) {
        try {
            scenes.push_back(planio::loadProblemFile(f.toStdString()));
        } catch (const blocksworld::ProblemFileError& e) {
            printError(cmd, QString::fromStdString(e.what()));
            return kExitBadInput;
        }
    }

    QTemporaryDir tmp;
    if (!tmp.isValid()) {
        printError(cmd,
                   QStringLiteral("cannot create a temporary folder: %1").arg(tmp.errorString()));
        return kExitInternalError;
    }
    std::vector<Trial> all;
    for (std::size_t f = 0; f < scenes.size(); ++f) {
        for (const std::string& h : heuristicNames) {
            for (int i = 0; i < nTrials; ++i) {
                Trial t;
                t.file = f;
                t.problem = std::filesystem::path(scenes[f].path).stem().string();
                t.heuristic = h;
                t.search = searchName;
                t.seed = base + static_cast<std::uint64_t>(i);
                const std::string stem =
                    tmp.path().toStdString() + "/trial" + std::to_string(all.size());
                t.planPath = stem + "-plan.json";
                t.outPath = stem + ".out";
                t.errPath = stem + ".err";
                all.push_back(std::move(t));
            }
        }
    }

    // The trials run this very executable. HBF_BENCH_CHILD replaces it (the CLI tests use it to
    // stand in a child that crashes, hangs or writes an invalid plan).
    std::string self = QCoreApplication::applicationFilePath().toStdString();
    if (const char* child = std::getenv("HBF_BENCH_CHILD"); child && *child) self = child;
    std::atomic<int> done{0}, failed{0};
    std::atomic<int> runningCount{0};
    const auto batchStart = Clock::now();
    std::unique_ptr<LiveLine> bar;
    if (stderrIsTerminal()) {
        const int total = static_cast<int>(all.size());
        bar = std::make_unique<LiveLine>(
            [&, total] {
                const int d = done.load();
                const int width = 30;
                const int filled = total ? d * width / total : width;
                std::string s(static_cast<std::size_t>(width + 3), '.');
                s.front() = '[';
                for (int i = 0; i < filled; ++i) s[static_cast<std::size_t>(i + 1)] = '#';
                s[static_cast<std::size_t>(width + 1)] = ']';
                s.back() = ' ';
                char buf[128];
                std::snprintf(buf, sizeof buf, "%d/%d trials, %d running, %d not solved, %.0f s", d,
                              total, runningCount.load(), failed.load(),
                              std::chrono::duration<double>(Clock::now() - batchStart).count());
                return s + buf;
            },
            std::chrono::milliseconds(100));
    }

    std::vector<Running> running;
    std::size_t next = 0;
    bool loudFailure = false;
    while (next < all.size() || !running.empty()) {
        while (static_cast<int>(running.size()) < nJobs && next < all.size()) {
            Trial& t = all[next];
            const pid_t pid = spawnTrial(self, t, scenes[t.file].path, seconds);
            if (pid < 0) {
                t.status = "error";
                t.message = "cannot start a child process";
                ++done;
                ++failed;
            } else {
                running.push_back({next, pid, Clock::now()});
            }
            ++next;
        }
        runningCount = static_cast<int>(running.size());
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        for (std::size_t k = 0; k < running.size();) {
            Running& r = running[k];
            const double wall = std::chrono::duration<double>(Clock::now() - r.start).count();
            int status = 0;
            pid_t got = ::waitpid(r.pid, &status, WNOHANG);
            if (got == 0 && wall > seconds + grace) {
                ::kill(r.pid, SIGKILL);
                r.killed = true;
                got = ::waitpid(r.pid, &status, 0);
            }
            if (got == 0) {
                ++k;
                continue;
            }
            Trial& t = all[r.trial];
            finishTrial(t, status, r.killed, wall, scenes[t.file], seconds);
            ++done;
            if (!t.success()) ++failed;
            if (t.status == "invalid" || t.status == "crash" || t.status == "killed" ||
                t.status == "error") {
                loudFailure = true;
                if (bar) std::fprintf(stderr, "\r\033[K");
                printError(cmd, QStringLiteral("%1 %2 seed %3: %4: %5")
                                    .arg(QString::fromStdString(t.problem),
                                         QString::fromStdString(t.heuristic))
                                    .arg(t.seed)
                                    .arg(t.status == "invalid" ? QStringLiteral("INVALID PLAN")
                                                               : QString::fromStdString(t.status))
                                    .arg(QString::fromStdString(t.message)));
            }
            running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
        }
    }
    runningCount = 0;
    if (bar) bar->stop();
    bool anyInvalid = false;
    for (const Trial& t : all) anyInvalid = anyInvalid || t.status == "invalid";
    if (anyInvalid) {
        // Keep the evidence: the invalid plans (and every trial's output) stay on disk.
        tmp.setAutoRemove(false);
        printError(cmd, QStringLiteral("INVALID PLANS: the trials' plans and output are kept in %1")
                            .arg(tmp.path()));
    }

    // The table, per problem and heuristic, in the order given.
    std::vector<Summary> table;
    for (std::size_t f = 0; f < scenes.size(); ++f) {
        for (const std::string& h : heuristicNames) {
            Summary s;
            s.heuristic = h;
            s.search = searchName;
            std::vector<double> times, lengths, visited;
            for (const Trial& t : all) {
                if (t.file != f || t.heuristic != h) continue;
                s.problem = t.problem;
                ++s.trials;
                if (t.status == "invalid") ++s.invalid;
                if (t.status == "crash" || t.status == "killed" || t.status == "error") ++s.failed;
                if (!t.success()) continue;
                ++s.successes;
                times.push_back(t.timeS);
                lengths.push_back(static_cast<double>(t.length));
                visited.push_back(static_cast<double>(t.visited));
            }
            s.timeMedian = median(times);
            s.timeMad = mad(times);
            s.lengthMedian = median(lengths);
            s.lengthMad = mad(lengths);
            s.visitedMedian = median(visited);
            s.visitedMad = mad(visited);
            table.push_back(s);
        }
    }

    QString text = QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                       .arg(QStringLiteral("problem"), -22)
                       .arg(QStringLiteral("heur"), -5)
                       .arg(QStringLiteral("success"), 8)
                       .arg(QStringLiteral("runtime s (MAD)"), 18)
                       .arg(QStringLiteral("length (MAD)"), 14)
                       .arg(QStringLiteral("visited (MAD)"), 15)
                       .arg(QStringLiteral("notes"));
    for (const Summary& s : table) {
        QString notes;
        if (s.invalid) notes += QStringLiteral("%1 INVALID ").arg(s.invalid);
        if (s.failed) notes += QStringLiteral("%1 crashed/hung/error").arg(s.failed);
        text +=
            QStringLiteral("%1 %2 %3 %4 %5 %6 %7\n")
                .arg(QString::fromStdString(s.problem), -22)
                .arg(QString::fromStdString(s.heuristic), -5)
                .arg(QStringLiteral("%1 %").arg(100.0 * s.successes / s.trials, 0, 'f', 0), 8)
                .arg(QStringLiteral("%1 (%2)").arg(num(s.timeMedian, 3), num(s.timeMad, 3)), 18)
                .arg(QStringLiteral("%1 (%2)").arg(num(s.lengthMedian, 1), num(s.lengthMad, 1)), 14)
                .arg(QStringLiteral("%1 (%2)").arg(num(s.visitedMedian, 1), num(s.visitedMad, 1)),
                     15)
                .arg(notes.trimmed());
    }
    text += QStringLiteral(
                "%1 trials of %2 s budget (search %3, seeds %4..%5, %6 at a time), %7 s in all\n")
                .arg(all.size())
                .arg(seconds)
                .arg(QString::fromStdString(searchName))
                .arg(base)
                .arg(base + static_cast<std::uint64_t>(nTrials) - 1)
                .arg(nJobs)
                .arg(std::chrono::duration<double>(Clock::now() - batchStart).count(), 0, 'f', 1);
    printOut(text);

    auto writeCsv = [&](const std::string& target) -> bool {
        QString rows = QStringLiteral(
            "problem,heuristic,search,seed,status,time_s,length,visited,expanded,samples,"
            "collision_checks,motion_share,wall_s\n");
        for (const Trial& t : all) {
            rows += QStringList{QString::fromStdString(t.problem),
                                QString::fromStdString(t.heuristic),
                                QString::fromStdString(t.search),
                                QString::number(t.seed),
                                QString::fromStdString(t.status),
                                csvNumber(t.timeS),
                                csvInt(t.length),
                                csvInt(t.visited),
                                csvInt(t.expanded),
                                csvInt(t.samples),
                                csvInt(t.collisionChecks),
                                csvNumber(t.motionShare),
                                csvNumber(t.wallS)}
                        .join(QLatin1Char(',')) +
                    QLatin1Char('\n');
        }
        const QByteArray bytes = rows.toUtf8();
        try {
            io::writeFileAtomically(
                target,
                std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
        } catch (const std::exception& e) {
            printError(cmd, QString::fromUtf8(e.what()));
            return false;
        }
        return true;
    };
    if (parser.isSet(csv) && !writeCsv(parser.value(csv).toStdString())) return kExitBadInput;
    if (parser.isSet(plot)) {
        // The charts need a QApplication, this command has a QCoreApplication: `hbf plot` draws
        // them in a child process (offscreen when there is no display).
        const QString dir = parser.value(plot);
        std::error_code ec;
        std::filesystem::create_directories(dir.toStdString(), ec);
        const QString rowsFile = QDir(dir).filePath(QStringLiteral("bench.csv"));
        if (ec) {
            printError(cmd, QStringLiteral("--plot: cannot create '%1': %2")
                                .arg(dir, QString::fromStdString(ec.message())));
            return kExitBadInput;
        }
        if (!writeCsv(rowsFile.toStdString())) return kExitBadInput;
        QProcess plotter;
        plotter.setProcessChannelMode(QProcess::ForwardedChannels);
        plotter.start(QCoreApplication::applicationFilePath(),
                      {QStringLiteral("plot"), rowsFile, QStringLiteral("--out"), dir});
        if (!plotter.waitForFinished(120000) || plotter.exitStatus() != QProcess::NormalExit ||
            plotter.exitCode() != 0) {
            printError(cmd,
                       QStringLiteral("--plot: hbf plot failed (exit %1)").arg(plotter.exitCode()));
            return kExitInternalError;
        }
    }
    if (parser.isSet(json)) {
        QJsonArray jt;
        for (const Trial& t : all) {
            QJsonObject o;
            o[QStringLiteral("problem")] = QString::fromStdString(t.problem);
            o[QStringLiteral("file")] = QString::fromStdString(scenes[t.file].path);
            o[QStringLiteral("heuristic")] = QString::fromStdString(t.heuristic);
            o[QStringLiteral("search")] = QString::fromStdString(t.search);
            o[QStringLiteral("seed")] = static_cast<qint64>(t.seed);
            o[QStringLiteral("status")] = QString::fromStdString(t.status);
            o[QStringLiteral("time_s")] = jnum(t.timeS);
            o[QStringLiteral("length")] = jint(t.length);
            o[QStringLiteral("visited")] = jint(t.visited);
            o[QStringLiteral("expanded")] = jint(t.expanded);
            o[QStringLiteral("samples")] = jint(t.samples);
            o[QStringLiteral("collision_checks")] = jint(t.collisionChecks);
            o[QStringLiteral("motion_share")] = jnum(t.motionShare);
            o[QStringLiteral("wall_s")] = jnum(t.wallS);
            if (!t.message.empty())
                o[QStringLiteral("message")] = QString::fromStdString(t.message);
            jt.append(o);
        }
        QJsonArray js;
        for (const Summary& s : table) {
            QJsonObject o;
            o[QStringLiteral("problem")] = QString::fromStdString(s.problem);
            o[QStringLiteral("heuristic")] = QString::fromStdString(s.heuristic);
            o[QStringLiteral("search")] = QString::fromStdString(s.search);
            o[QStringLiteral("trials")] = s.trials;
            o[QStringLiteral("successes")] = s.successes;
            o[QStringLiteral("success_rate")] = static_cast<double>(s.successes) / s.trials;
            o[QStringLiteral("invalid")] = s.invalid;
            o[QStringLiteral("failed")] = s.failed;
            o[QStringLiteral("time_s_median")] = jnum(s.timeMedian);
            o[QStringLiteral("time_s_mad")] = jnum(s.timeMad);
            o[QStringLiteral("length_median")] = jnum(s.lengthMedian);
            o[QStringLiteral("length_mad")] = jnum(s.lengthMad);
            o[QStringLiteral("visited_median")] = jnum(s.visitedMedian);
            o[QStringLiteral("visited_mad")] = jnum(s.visitedMad);
            js.append(o);
        }
        QJsonObject root;
        root[QStringLiteral("trials_per_cell")] = nTrials;
        root[QStringLiteral("timeout_s")] = seconds;
        root[QStringLiteral("jobs")] = nJobs;
        root[QStringLiteral("seed_base")] = static_cast<qint64>(base);
        root[QStringLiteral("trials")] = jt;
        root[QStringLiteral("summary")] = js;
        const QByteArray bytes = QJsonDocument(root).toJson(QJsonDocument::Indented);
        try {
            io::writeFileAtomically(
                parser.value(json).toStdString(),
                std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
        } catch (const std::exception& e) {
            printError(cmd, QString::fromUtf8(e.what()));
            return kExitBadInput;
        }
    }
    return loudFailure ? kExitNotSolved : kExitOk;
}

}  // namespace hbf::cli
