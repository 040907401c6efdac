#pragma once

#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <cstdio>

namespace hbf::cli {

// Exit codes shared by every sub-command (docs/cli.md keeps the table).
enum ExitCode : int {
    kExitOk = 0,             // success (for `plan`: solved)
    kExitNotSolved = 1,      // ran, but no plan within the budget / plan invalid
    kExitBadInput = 2,       // bad command line, unreadable or invalid file
    kExitInternalError = 3,  // a bug: an exception escaped, an invariant broke
};

// Writes one line to stderr, prefixed with "hbf: " (or "hbf <command>: ").
void printError(const QString& command, const QString& message);
void printOut(const QString& text);  // stdout, no newline added

// The parser's help text with its usage line naming the sub-command ("Usage: hbf plan [options] ...")
// rather than the executable's path, and without Qt's --help-all line.
QString commandHelp(const QCommandLineParser& parser, const QString& command);

}  // namespace hbf::cli
