#include "Cli.h"

#include <QByteArray>

namespace hbf::cli {

void printError(const QString& command, const QString& message) {
    const QString prefix = command.isEmpty() ? QStringLiteral("hbf: ") : QStringLiteral("hbf %1: ").arg(command);
    const QByteArray bytes = (prefix + message + QLatin1Char('\n')).toUtf8();
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stderr);
    std::fflush(stderr);
}

void printOut(const QString& text) {
    const QByteArray bytes = text.toUtf8();
    std::fwrite(bytes.constData(), 1, static_cast<size_t>(bytes.size()), stdout);
    std::fflush(stdout);
}

}  // namespace hbf::cli
