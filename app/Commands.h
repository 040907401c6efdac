#pragma once

#include <QStringList>

#include <vector>

namespace hbf::cli {

// One sub-command of `hbf`. `args` holds "hbf <name>" followed by the command's own arguments (so
// it can be handed to QCommandLineParser as it is). Headless commands run inside a QCoreApplication
// that main() creates; GUI commands parse their arguments first and create their QApplication
// themselves from argc/argv, so that `--help` and argument errors never need a display.
struct Command {
    const char* name;
    const char* summary;
    bool needsGui;
    int (*run)(int& argc, char** argv, const QStringList& args);
};

// Every sub-command, in the order `hbf --help` lists them.
const std::vector<Command>& commands();
const Command* findCommand(const QString& name);

// Sub-command entry points (one file each).
int runGui(int& argc, char** argv, const QStringList& args);
int runRender(int& argc, char** argv, const QStringList& args);
int runPlot(int& argc, char** argv, const QStringList& args);
int runPlan(int& argc, char** argv, const QStringList& args);
int runValidate(int& argc, char** argv, const QStringList& args);
int runBench(int& argc, char** argv, const QStringList& args);

// True when a window system is reachable (DISPLAY, WAYLAND_DISPLAY, or an explicit
// QT_QPA_PLATFORM).
bool haveDisplay();
// For a command that draws: true when haveDisplay(), else prints "no display (DISPLAY is not set):
// WHY" for `command` and returns false (the caller returns kExitBadInput).
bool requireDisplay(const QString& command, const QString& why);

}  // namespace hbf::cli
