// hbf: the HBF Workbench executable. `hbf` or `hbf gui [FILE]` opens the window; every other
// sub-command is headless and never needs a display (docs/cli.md).
#include "Cli.h"
#include "Commands.h"

#include "util/Version.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <exception>
#include <memory>

namespace {

using namespace hbf::cli;

QString topLevelHelp() {
    QString text = QStringLiteral(
        "Usage: hbf [COMMAND] [OPTIONS] [ARGS]\n"
        "HBF Workbench %1 — Hybrid Backward-Forward task and motion planning.\n\n"
        "Commands:\n")
                       .arg(QString::fromUtf8(hbf::versionString()));
    for (const Command& c : commands()) {
        text += QStringLiteral("  %1  %2\n").arg(QString::fromLatin1(c.name).leftJustified(10), QString::fromLatin1(c.summary));
    }
    text += QStringLiteral(
        "\nWith no command, `hbf` opens the window (as `hbf gui`); `hbf FILE` opens FILE in it.\n"
        "`hbf COMMAND --help` describes one command.\n\n"
        "Options:\n"
        "  -h, --help     Show this help.\n"
        "  -v, --version  Show the version.\n\n"
        "Exit codes: 0 success, 1 not solved, 2 bad input, 3 internal error (docs/cli.md).\n");
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    QStringList rest;
    for (int i = 2; i < argc; ++i) rest << QString::fromLocal8Bit(argv[i]);
    const QString first = argc > 1 ? QString::fromLocal8Bit(argv[1]) : QString();

    if (first == QLatin1String("--help") || first == QLatin1String("-h") || first == QLatin1String("help")) {
        if (first == QLatin1String("help") && !rest.isEmpty()) {
            const Command* c = findCommand(rest.front());
            if (!c) {
                printError({}, QStringLiteral("unknown command '%1' (see hbf --help)").arg(rest.front()));
                return kExitBadInput;
            }
            std::unique_ptr<QCoreApplication> app;
            if (!c->needsGui) app = std::make_unique<QCoreApplication>(argc, argv);
            return c->run(argc, argv, {QStringLiteral("hbf %1").arg(c->name), QStringLiteral("--help")});
        }
        printOut(topLevelHelp());
        return kExitOk;
    }
    if (first == QLatin1String("--version") || first == QLatin1String("-v")) {
        printOut(QStringLiteral("hbf %1\n").arg(QString::fromUtf8(hbf::versionString())));
        return kExitOk;
    }

    const Command* command = findCommand(first);
    QStringList args{QStringLiteral("hbf %1").arg(first)};
    if (command) {
        args << rest;
    } else if (first.isEmpty() || !first.startsWith(QLatin1Char('-'))) {
        // `hbf` or `hbf FILE`: the window.
        command = findCommand(QStringLiteral("gui"));
        args = QStringList{QStringLiteral("hbf gui")};
        if (!first.isEmpty()) args << first << rest;
        if (!command) {
            printError({}, first.isEmpty() ? QStringLiteral("this build has no GUI; see hbf --help")
                                           : QStringLiteral("unknown command '%1' (see hbf --help)").arg(first));
            return kExitBadInput;
        }
    } else {
        printError({}, QStringLiteral("unknown option '%1' (see hbf --help)").arg(first));
        return kExitBadInput;
    }

    try {
        if (command->needsGui) return command->run(argc, argv, args);
        QCoreApplication app(argc, argv);
        QCoreApplication::setApplicationName(QStringLiteral("hbf"));
        QCoreApplication::setOrganizationName(QStringLiteral("HBF Workbench"));
        QCoreApplication::setApplicationVersion(QString::fromUtf8(hbf::versionString()));
        return command->run(argc, argv, args);
    } catch (const std::exception& e) {
        printError(QString::fromLatin1(command->name), QStringLiteral("internal error: %1").arg(QString::fromUtf8(e.what())));
        return kExitInternalError;
    } catch (...) {
        printError(QString::fromLatin1(command->name), QStringLiteral("internal error: unknown exception"));
        return kExitInternalError;
    }
}
