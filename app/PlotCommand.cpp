// `hbf plot ROWS.csv --out DIR`: the Benchmark dock's charts, as PNG, from the per-trial rows of
// `hbf bench --csv` (docs/cli.md). `hbf bench --plot DIR` runs it in a child process. Qt Charts
// needs a QApplication; with no display it uses Qt's offscreen platform (charts need no GL).
#include "Cli.h"
#include "Commands.h"

#include "BenchmarkCharts.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFile>

#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace hbf::cli {
namespace {

// The columns `hbf bench --csv` writes (the header must match: a file from elsewhere is refused).
const char* const kHeader =
    "problem,heuristic,search,seed,status,time_s,length,visited,expanded,samples,"
    "collision_checks,motion_share,wall_s";

struct CsvError {
    QString message;
};

// Rows by problem, in first-seen order of the problems.
std::vector<std::pair<QString, std::vector<gui::TrialRow>>> readRows(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        throw CsvError{QStringLiteral("%1: cannot open: %2").arg(path, file.errorString())};
    std::vector<std::pair<QString, std::vector<gui::TrialRow>>> out;
    std::map<QString, std::size_t> index;
    int line = 0;
    while (!file.atEnd()) {
        const QString text = QString::fromUtf8(file.readLine()).trimmed();
        ++line;
        if (line == 1) {
            if (text != QLatin1String(kHeader))
                throw CsvError{QStringLiteral("%1:1: header: not the rows of hbf bench --csv "
                                              "(expected '%2')")
                                   .arg(path, QLatin1String(kHeader))};
            continue;
        }
        if (text.isEmpty()) continue;
        const QStringList f = text.split(QLatin1Char(','));
        if (f.size() != 13)
            throw CsvError{QStringLiteral("%1:%2: expected 13 fields, got %3")
                               .arg(path)
                               .arg(line)
                               .arg(f.size())};
        auto number = [&](int column, const char* name) {
            bool ok = false;
            const double v = f[column].toDouble(&ok);
            if (f[column].isEmpty()) return 0.0;  // not measured (e.g. a crashed trial)
            if (!ok)
                throw CsvError{QStringLiteral("%1:%2: %3: '%4' is not a number")
                                   .arg(path)
                                   .arg(line)
                                   .arg(QLatin1String(name), f[column])};
            return v;
        };
        gui::TrialRow r;
        r.heuristic = f[1];
        r.seed = static_cast<std::uint64_t>(number(3, "seed"));
        r.status = f[4];
        r.solved = r.status == QLatin1String("solved");
        r.seconds = number(5, "time_s");
        r.visited = static_cast<std::int64_t>(number(7, "visited"));
        r.expanded = static_cast<std::int64_t>(number(8, "expanded"));
        auto [it, added] = index.emplace(f[0], out.size());
        if (added) out.push_back({f[0], {}});
        out[it->second].second.push_back(r);
    }
    if (out.empty()) throw CsvError{QStringLiteral("%1: no trial rows").arg(path)};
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
    std::vector<std::pair<QString, std::vector<gui::TrialRow>>> problems;
    try {
        problems = readRows(parser.positionalArguments().front());
    } catch (const CsvError& e) {
        printError(cmd, e.message);
        return kExitBadInput;
    }
    // Charts are drawn in software: no display is needed.
    if (!haveDisplay()) setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    const QDir dir(parser.value(out));
    for (const auto& [problem, rows] : problems) {
        QString error;
        const QStringList written =
            gui::writeBenchmarkCharts(rows, dir.filePath(problem), QSize(900, 560), &error);
        if (!error.isEmpty()) {
            printError(cmd, error);
            return kExitInternalError;
        }
        for (const QString& f : written) printOut(f + QLatin1Char('\n'));
    }
    return kExitOk;
}

}  // namespace hbf::cli
