#include "Settings.h"

#include <QTemporaryDir>

namespace hbf::gui {

bool settingsIsolated() { return qEnvironmentVariableIntValue("HBF_SETTINGS_ISOLATED") == 1; }

std::unique_ptr<QSettings> openSettings() {
    if (settingsIsolated()) {
        static QTemporaryDir dir;
        return std::make_unique<QSettings>(dir.filePath(QStringLiteral("hbf-settings.ini")),
                                           QSettings::IniFormat);
    }
    return std::make_unique<QSettings>(QStringLiteral("HBF Workbench"), QStringLiteral("hbf"));
}

}  // namespace hbf::gui
