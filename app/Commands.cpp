#include "Commands.h"

#include "Cli.h"

#include <cstdlib>

namespace hbf::cli {

const std::vector<Command>& commands() {
    static const std::vector<Command> table = {
#ifdef HBF_WITH_GUI
        {"gui", "Open the workbench window (the default), optionally on a scene file", true, &runGui},
        {"render", "Draw a scene, or a plan's animation frames, as PNG (needs a display)", true, &runRender},
        {"plot", "Chart the rows of hbf bench --csv as PNG (no display needed)", true, &runPlot},
#endif
        {"plan", "Plan with HBF on a problem file (headless) and print the outcome", false, &runPlan},
        {"validate", "Check scene or problem files and print a one-line summary of each", false, &runValidate},
        {"bench", "Benchmark: repeated trials in child processes, the paper's table, CSV / JSON rows", false, &runBench},
    };
    return table;
}

bool haveDisplay() {
    for (const char* var : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) {
        const char* value = std::getenv(var);
        if (value && *value) return true;
    }
    return false;
}

bool requireDisplay(const QString& command, const QString& why) {
    if (haveDisplay()) return true;
    printError(command, QStringLiteral("no display (DISPLAY is not set): %1").arg(why));
    return false;
}

const Command* findCommand(const QString& name) {
    for (const Command& c : commands()) {
        if (name == QLatin1String(c.name)) return &c;
    }
    return nullptr;
}

}  // namespace hbf::cli
