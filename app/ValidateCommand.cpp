// `hbf validate FILE...`: loads each problem file with every check the planner relies on and
// prints one line per file; see docs/cli.md. Plan re-validation (--plan) comes with the plan
// format.
#include "Cli.h"
#include "Commands.h"

#include "blocksworld/BlocksWorldLoader.h"
#include "scene/RobotJointCount.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"

#include <QCommandLineParser>

#include <cstddef>
#include <string>

namespace hbf::cli {

namespace {

QString count(std::size_t n, const char* singular, const char* plural) {
    return QStringLiteral("%1 %2").arg(n).arg(QString::fromLatin1(n == 1 ? singular : plural));
}

QString quoted(const std::string& name) {
    return name.empty() ? QString() : QStringLiteral(" \"%1\"").arg(QString::fromStdString(name));
}

// One file: its summary line, or throws the loader's error.
QString validateFile(const std::string& path) {
    if (scene::detectSceneKind(path) == scene::SceneKind::Blocksworld) {
        const blocksworld::BlocksWorldSpec spec = blocksworld::BlocksWorldLoader::loadFile(path);
        std::size_t blocks = 0;
        for (const auto& stack : spec.initial) blocks += stack.size();
        return QStringLiteral("blocksworld problem%1: %2, %3")
            .arg(quoted(spec.name), count(blocks, "block", "blocks"),
                 count(spec.goal.size(), "goal stack", "goal stacks"));
    }
    const scene::Scene s = scene::loadScene(path, scene::fullLoadOptions());
    const std::string robot = s.robot.model.empty() ? s.robot.urdf : s.robot.model;
    return QStringLiteral("tabletop scene%1: robot %2 (%3), %4, %5, %6, %7")
        .arg(quoted(s.name), QString::fromStdString(robot),
             count(s.robot.initial.size(), "joint", "joints"),
             count(s.fixtures.size(), "fixture", "fixtures"),
             count(s.regions.size(), "region", "regions"),
             count(s.objects.size(), "object", "objects"),
             count(s.goal.size(), "goal constraint", "goal constraints"));
}

}  // namespace

int runValidate(int& /*argc*/, char** /*argv*/, const QStringList& args) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Check scene or problem files (tabletop scenes and blocksworld problems) "
                       "the way `hbf plan` and the "
                       "window load them. Prints one line per valid file on stdout and the first "
                       "error of each invalid "
                       "file on stderr, as FILE:LINE:COLUMN: FIELD: MESSAGE.\n"
                       "Exit code 0 when every file is valid, 2 when any is not."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("Scene or problem file(s)."),
                                 QStringLiteral("FILE..."));
    if (!parser.parse(args)) {
        printError(QStringLiteral("validate"), parser.errorText());
        return kExitBadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        printOut(commandHelp(parser, QStringLiteral("validate")));
        return kExitOk;
    }
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty()) {
        printError(QStringLiteral("validate"),
                   QStringLiteral("expected a FILE (see hbf validate --help)"));
        return kExitBadInput;
    }
    bool allValid = true;
    for (const QString& file : files) {
        const std::string path = file.toStdString();
        try {
            printOut(QStringLiteral("%1: OK: %2\n").arg(file, validateFile(path)));
        } catch (const scene::SceneError& e) {
            printError(QStringLiteral("validate"), QString::fromStdString(e.what()));
            allValid = false;
        } catch (const blocksworld::ProblemFileError& e) {
            printError(QStringLiteral("validate"), QString::fromStdString(e.what()));
            allValid = false;
        }
    }
    return allValid ? kExitOk : kExitBadInput;
}

}  // namespace hbf::cli
