#pragma once

#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <type_traits>

namespace hbf {
class ParamSet;
}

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

// Applies each --set "name=value" to the declared parameters `params`; false after printing the
// first bad one ("--set: unknown parameter ..."), which the caller turns into kExitBadInput.
bool assignSettings(const QString& command, const QStringList& settings, ParamSet& params);
void printOut(const QString& text);  // stdout, no newline added

// The parser's help text with its usage line naming the sub-command ("Usage: hbf plan [options]
// ...") rather than the executable's path, and without Qt's --help-all line.
QString commandHelp(const QCommandLineParser& parser, const QString& command);

// Sets up a sub-command's parser: its description, --help, and its positional argument (`syntax`,
// when given, is how the help shows it, e.g. "[FILE]").
void describeCommand(QCommandLineParser& parser, const QString& description,
                     const QString& argument, const QString& argumentHelp,
                     const QString& syntax = {});

// Parses a sub-command's arguments. A parse error is printed and gives kExitBadInput; --help prints
// commandHelp and gives kExitOk; otherwise nullopt: the command goes on.
std::optional<int> parseArguments(QCommandLineParser& parser, const QStringList& args,
                                  const QString& command);

// The value of a numeric option read as T (int, std::int64_t, std::uint64_t or double) and accepted
// by `valid`; otherwise prints "--NAME: 'VALUE' is not WHAT" for `command` and returns nullopt (the
// caller returns kExitBadInput).
template <typename T, typename Valid>
std::optional<T> numberOption(const QCommandLineParser& parser, const QCommandLineOption& option,
                              const QString& command, const QString& what, Valid valid) {
    const QString text = parser.value(option);
    bool ok = false;
    T v{};
    if constexpr (std::is_same_v<T, int>)
        v = text.toInt(&ok);
    else if constexpr (std::is_same_v<T, std::int64_t>)
        v = text.toLongLong(&ok);
    else if constexpr (std::is_same_v<T, std::uint64_t>)
        v = text.toULongLong(&ok);
    else if constexpr (std::is_same_v<T, double>)
        v = text.toDouble(&ok);
    else
        static_assert(!sizeof(T), "numberOption: int, std::int64_t, std::uint64_t or double");
    // A number means a finite one: "nan", "inf" and "1e999" are refused by every option.
    if constexpr (std::is_same_v<T, double>) ok = ok && std::isfinite(v);
    if (ok && valid(v)) return v;
    printError(command,
               QStringLiteral("--%1: '%2' is not %3").arg(option.names().constFirst(), text, what));
    return std::nullopt;
}

// numberOption with no condition beyond being a number of type T.
template <typename T>
std::optional<T> numberOption(const QCommandLineParser& parser, const QCommandLineOption& option,
                              const QString& command, const QString& what) {
    return numberOption<T>(parser, option, command, what, [](T) { return true; });
}

// A moment of a plan's playback (`--play-at`, `--at`): seconds >= 0, or -1 when the option is not
// given; nullopt after printing a bad value.
inline std::optional<double> playbackTimeOption(const QCommandLineParser& parser,
                                                const QCommandLineOption& option,
                                                const QString& command) {
    if (!parser.isSet(option)) return -1.0;
    return numberOption<double>(parser, option, command, QStringLiteral("a time in seconds"),
                                [](double s) { return !(s < 0); });
}

}  // namespace hbf::cli
