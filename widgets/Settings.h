#pragma once

#include <QSettings>

#include <memory>

namespace hbf::gui {

// The workbench's persistent settings (window layout, recent files, autosave). With
// HBF_SETTINGS_ISOLATED=1 in the environment (the GUI tests set it), every call returns the same
// INI file in a per-process temporary folder, so tests never read or write the user's settings
// and two windows of one test still see what the other saved.
std::unique_ptr<QSettings> openSettings();
bool settingsIsolated();

}  // namespace hbf::gui
