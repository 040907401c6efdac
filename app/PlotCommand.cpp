// `hbf plot ROWS.csv --out DIR`: the Benchmark dock's charts, as PNG, from the per-trial rows of
// `hbf bench --csv` (docs/cli.md; read by bench::readTrialsCsv). `hbf bench --plot DIR` runs it in
// a child process. Qt Charts needs a QApplication; with no display it uses Qt's offscreen platform
// (charts need no GL).
#include "Cli.h"
#include "Commands.h"

#include "BenchmarkCharts.h"
#include "bench/BenchmarkReport.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>

#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace hbf::cli {
namespace {

// The rows by problem, in first-seen order of the problems.
std::vector<std::pair<std::string, std::vector<bench::Trial>>> byProblem(
    std::vector<bench::Trial> trials) {
    std::vector<std::pair<std::string, std::vector<bench::Trial>>> out;
    std::map<std::string, std::size_t> index;
    for (bench::Trial& t : trials) {
        const auto [it, added] = index.emplace(t.problem, out.size());
        if (added) out.push_back({t.problem, {}});
        out[it->second].second.push_back(std::move(t));
    }
    return out;
}

}  // namespace

int runPlot(int& argc, char** argv, const QStringList& args) {
    const QString cmd = QStringLiteral("plot");
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Chart the rows of hbf bench --csv as PNG: success rate per heuristic, a "
                       "runtime histogram and states visited, one folder per problem."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("ROWS"), QStringLiteral("hbf bench --csv file"));
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Folder for the PNG files."),
                                 QStringLiteral("DIR"));
    parser.addOption(out);
    if (!parser.parse(args)) {
        printError(cmd, parser.errorText());
        return kExitBadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        printOut(parser.helpText());
        return kExitOk;
    }
    if (parser.positionalArguments().size() != 1 || !parser.isSet(out)) {
        printError(cmd, QStringLiteral("usage: hbf plot ROWS.csv --out DIR"));
        return kExitBadInput;
    }
    std::vector<std::pair<std::string, std::vector<bench::Trial>>> problems;
    try {
        problems =
            byProblem(bench::readTrialsCsv(parser.positionalArguments().front().toStdString()));
    } catch (const std::exception& e) {  // io::LocatedError, io::FileError: file, line, field
        printError(cmd, QString::fromUtf8(e.what()));
        return kExitBadInput;
    }
    // Charts are drawn in software: no display is needed.
    if (!haveDisplay()) setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    const QDir dir(parser.value(out));
    for (const auto& [problem, rows] : problems) {
        QString error;
        const QStringList written = gui::writeBenchmarkCharts(
            rows, dir.filePath(QString::fromStdString(problem)), QSize(900, 560), &error);
        if (!error.isEmpty()) {
            printError(cmd, error);
            return kExitInternalError;
        }
        for (const QString& f : written) printOut(f + QLatin1Char('\n'));
    }
    return kExitOk;
}

}  // namespace hbf::cli
