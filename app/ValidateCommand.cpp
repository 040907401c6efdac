// `hbf validate FILE...`: loads each problem file with every check the planner relies on and
// prints one line per file; `hbf validate FILE --plan PLAN` re-validates a plan file against its
// scene independently of the planner (planio::checkPlanFile); see docs/cli.md.
#include "Cli.h"
#include "Commands.h"

#include "blocksworld/BlocksWorldLoader.h"
#include "manipulation/InitialStateCheck.h"
#include "manipulation/ManipulationWorld.h"
#include "planio/PlanCheck.h"
#include "planio/ProblemFile.h"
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
    // Loaded once, as `hbf plan` loads it: the scene (problemLoadOptions()) and its world, whose
    // initial state is checked (the robot's collisions, overlaps, resting), each finding a line on
    // stderr ("hbf validate: FILE: warning|error: what", naming the bodies).
    const planio::LoadedProblem loaded = planio::loadProblemFile(path);
    const scene::Scene& s = loaded.world()->scene();
    const std::string robot = s.robot.model.empty() ? s.robot.urdf : s.robot.model;
    for (const manipulation::SceneFinding& f : manipulation::checkInitialState(*loaded.world())) {
        printError(QStringLiteral("validate"),
                   QStringLiteral("%1: %2: %3")
                       .arg(QString::fromStdString(path), QString::fromLatin1(toString(f.severity)),
                            QString::fromStdString(f.message)));
    }
    return QStringLiteral("tabletop scene%1: robot %2 (%3), %4, %5, %6, %7")
        .arg(quoted(s.name), QString::fromStdString(robot),
             count(s.robot.initial.size(), "joint", "joints"),
             count(s.fixtures.size(), "fixture", "fixtures"),
             count(s.regions.size(), "region", "regions"),
             count(s.objects.size(), "object", "objects"),
             count(s.goal.size(), "goal constraint", "goal constraints"));
}

// `--plan`: exit 0 valid, 1 invalid (which step and why), 2 bad plan file / scene mismatch / bad
// scene.
int validatePlan(const QString& sceneFile, const QString& planFile) {
    const QString cmd = QStringLiteral("validate");
    planio::LoadedProblem scene;
    try {
        scene = planio::loadProblemFile(sceneFile.toStdString());
    } catch (const blocksworld::ProblemFileError& e) {
        printError(cmd, QString::fromStdString(e.what()));
        return kExitBadInput;
    }
    const planio::PlanCheckResult r = planio::checkPlanFile(scene, planFile.toStdString());
    switch (r.status) {
        case planio::PlanCheckStatus::Valid:
            printOut(
                QStringLiteral("%1: valid plan for %2: %3 actions re-validated independently\n")
                    .arg(planFile, sceneFile)
                    .arg(r.length));
            return kExitOk;
        case planio::PlanCheckStatus::Invalid:
            printError(cmd,
                       QStringLiteral("invalid plan: %1").arg(QString::fromStdString(r.message)));
            return kExitNotSolved;
        case planio::PlanCheckStatus::SceneMismatch:
            printError(cmd,
                       QStringLiteral("scene mismatch: %1").arg(QString::fromStdString(r.message)));
            return kExitBadInput;
        case planio::PlanCheckStatus::BadPlanFile:
            printError(cmd, QString::fromStdString(r.message));
            return kExitBadInput;
    }
    return kExitInternalError;
}

}  // namespace

int runValidate(int& /*argc*/, char** /*argv*/, const QStringList& args) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Check scene or problem files (tabletop scenes and blocksworld problems) "
        "the way `hbf plan` and the "
        "window load them. Prints one line per valid file on stdout and the first "
        "error of each invalid "
        "file on stderr, as FILE:LINE:COLUMN: FIELD: MESSAGE.\n"
        "Exit code 0 when every file is valid, 2 when any is not.\n"
        "With --plan PLAN (one FILE): re-validate the plan file independently of the "
        "planner; exit 0 valid, 1 invalid (the step and why), 2 bad plan file or a "
        "plan for another scene."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("Scene or problem file(s)."),
                                 QStringLiteral("FILE..."));
    const QCommandLineOption plan(
        QStringLiteral("plan"),
        QStringLiteral("Re-validate this plan file (docs/plan-format.md) against FILE."),
        QStringLiteral("plan.json"));
    parser.addOption(plan);
    if (const auto done = parseArguments(parser, args, QStringLiteral("validate"))) return *done;
    const QStringList files = parser.positionalArguments();
    if (files.isEmpty()) {
        printError(QStringLiteral("validate"),
                   QStringLiteral("expected a FILE (see hbf validate --help)"));
        return kExitBadInput;
    }
    if (parser.isSet(plan)) {
        if (files.size() != 1) {
            printError(
                QStringLiteral("validate"),
                QStringLiteral("--plan needs exactly one scene FILE, got %1").arg(files.size()));
            return kExitBadInput;
        }
        return validatePlan(files.front(), parser.value(plan));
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
