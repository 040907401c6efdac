#include "Cli.h"

#include "util/Params.h"

#include <QByteArray>
#include <QRegularExpression>

namespace hbf::cli {

bool assignSettings(const QString& command, const QStringList& settings, ParamSet& params) {
    for (const QString& setting : settings) {
        if (const auto error = params.assign(setting.toStdString())) {
            printError(command, QStringLiteral("--set: %1").arg(QString::fromStdString(*error)));
            return false;
        }
    }
    return true;
}

void printError(const QString& command, const QString& message) {
    const QString prefix =
        command.isEmpty() ? QStringLiteral("hbf: ") : QStringLiteral("hbf %1: ").arg(command);
    const QByteArray bytes = (prefix + message + QLatin1Char('\n')).toUtf8();
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stderr);
    std::fflush(stderr);
}

void printOut(const QString& text) {
    const QByteArray bytes = text.toUtf8();
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stdout);
    std::fflush(stdout);
}

QString commandHelp(const QCommandLineParser& parser, const QString& command) {
    QString text = parser.helpText();
    const qsizetype eol = text.indexOf(QLatin1Char('\n'));
    const QString first = text.left(eol);
    const qsizetype options = first.indexOf(QLatin1String(" [options]"));
    if (first.startsWith(QLatin1String("Usage: ")) && options > 0) {
        text = QStringLiteral("Usage: hbf ") + command + first.mid(options) + text.mid(eol);
    }
    text.remove(QRegularExpression(QStringLiteral("\n *--help-all +[^\n]*")));
    return text;
}

void describeCommand(QCommandLineParser& parser, const QString& description,
                     const QString& argument, const QString& argumentHelp, const QString& syntax) {
    parser.setApplicationDescription(description);
    parser.addHelpOption();
    parser.addPositionalArgument(argument, argumentHelp, syntax);
}

std::optional<int> parseArguments(QCommandLineParser& parser, const QStringList& args,
                                  const QString& command) {
    if (!parser.parse(args)) {
        printError(command, parser.errorText());
        return kExitBadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        printOut(commandHelp(parser, command));
        return kExitOk;
    }
    return std::nullopt;
}

}  // namespace hbf::cli
