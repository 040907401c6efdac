#include "Cli.h"
#include "Commands.h"

#include "MainWindow.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "SceneDocument.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QFileInfo>
#include <QMessageBox>
#include <QPixmap>
#include <QTimer>

#include "SceneView.h"

namespace hbf::cli {

int runGui(int& argc, char** argv, const QStringList& args) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Open the HBF Workbench window."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("Scene file to open (optional)."),
                                 QStringLiteral("[FILE]"));
    const QCommandLineOption screenshot(
        QStringList{QStringLiteral("screenshot")},
        QStringLiteral("Save a PNG of the window once it has drawn, then exit."),
        QStringLiteral("out.png"));
    parser.addOption(screenshot);
    const QCommandLineOption select(
        QStringList{QStringLiteral("select")},
        QStringLiteral("Select an entity once the scene is open (e.g. object/A, robot)."),
        QStringLiteral("entity"));
    parser.addOption(select);
    const QCommandLineOption run(
        QStringList{QStringLiteral("run")},
        QStringLiteral("Run the planner on FILE once it is open; with --screenshot, the "
                       "screenshot is taken when the run ends, then the window exits."));
    parser.addOption(run);
    const QCommandLineOption exitWhenDone(
        QStringList{QStringLiteral("exit-when-done")},
        QStringLiteral("With --run: quit when the run ends (after the screenshot, if "
                       "any); exit code 0 solved, 1 not solved, as hbf plan."));
    parser.addOption(exitWhenDone);
    const QCommandLineOption playAt(
        QStringList{QStringLiteral("play-at")},
        QStringLiteral("With --run: once solved, show the plan's animation at this time "
                       "(seconds) before the screenshot."),
        QStringLiteral("SECONDS"));
    parser.addOption(playAt);
    const QCommandLineOption raise(
        QStringList{QStringLiteral("raise")},
        QStringLiteral("Bring these docks to the front (comma-separated object names, "
                       "e.g. backwardSearchDock,planDock)."),
        QStringLiteral("docks"));
    parser.addOption(raise);
    const QCommandLineOption screenshotAt(
        QStringList{QStringLiteral("screenshot-at")},
        QStringLiteral(
            "With --run and --screenshot: pause the run this many milliseconds in and take the "
            "screenshot of the live search then (instead of at the end), then exit."),
        QStringLiteral("ms"));
    parser.addOption(screenshotAt);
    const QCommandLineOption exportPlan(
        QStringList{QStringLiteral("export-plan")},
        QStringLiteral("With --run: once solved, write the plan file (as the Plan dock's "
                       "Export Plan does)."),
        QStringLiteral("plan.json"));
    parser.addOption(exportPlan);
    if (const auto done = parseArguments(parser, args, QStringLiteral("gui"))) return *done;
    const QStringList files = parser.positionalArguments();
    if (files.size() > 1) {
        printError(QStringLiteral("gui"),
                   QStringLiteral("expected at most one FILE, got %1").arg(files.size()));
        return kExitBadInput;
    }
    QString path;
    if (!files.isEmpty()) {
        path = files.front();
        if (!QFileInfo::exists(path)) {
            printError(QStringLiteral("gui"), QStringLiteral("%1: no such file").arg(path));
            return kExitBadInput;
        }
    }
    if (!haveDisplay()) {
        printError(
            QStringLiteral("gui"),
            QStringLiteral("no display (DISPLAY is not set): the workbench needs one; "
                           "run it under xvfb-run, or use the headless commands (hbf --help)"));
        return kExitBadInput;
    }
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("hbf"));
    QApplication::setOrganizationName(QStringLiteral("HBF Workbench"));
    hbf::gui::MainWindow window;
    window.show();
    int status = kExitOk;
    const bool screenshotMode = parser.isSet(screenshot);
    if (screenshotMode || parser.isSet(exitWhenDone)) {
        // A screenshot run is unattended: no question may block it.
        hbf::gui::MainWindow::Prompts prompts;
        prompts.error = [&status](const QString&, const QString& text) {
            printError(QStringLiteral("gui"), text);
            status = kExitBadInput;
        };
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        window.setPrompts(prompts);
    }
    auto takeScreenshot = [&window, &status, out = parser.value(screenshot)] {
        // Wait for the 3D view's next frame, then grab the whole window (the GL view included).
        QObject::connect(
            window.sceneView(), &hbf::gui::SceneView::frameRendered, &window,
            [&window, out, &status] {
                QTimer::singleShot(200, &window, [&window, out, &status] {
                    if (!window.screenshot().save(out, "PNG")) {
                        printError(QStringLiteral("gui"),
                                   QStringLiteral("%1: cannot write the screenshot").arg(out));
                        status = kExitBadInput;
                    }
                    window.close();
                    QApplication::quit();
                });
            },
            Qt::SingleShotConnection);
        window.sceneView()->requestFrame();
    };
    if ((parser.isSet(exitWhenDone) || parser.isSet(playAt) || parser.isSet(exportPlan)) &&
        !parser.isSet(run)) {
        printError(QStringLiteral("gui"),
                   QStringLiteral("--exit-when-done, --play-at and --export-plan need --run"));
        return kExitBadInput;
    }
    if (parser.isSet(screenshotAt)) {
        bool ok = false;
        const int ms = parser.value(screenshotAt).toInt(&ok);
        if (!ok || ms < 0 || !parser.isSet(run) || !screenshotMode) {
            printError(QStringLiteral("gui"),
                       QStringLiteral(
                           "--screenshot-at needs a time in milliseconds, --run and --screenshot"));
            return kExitBadInput;
        }
    }
    double playTime = -1;
    if (parser.isSet(playAt)) {
        const auto t = numberOption<double>(parser, playAt, QStringLiteral("gui"),
                                            QStringLiteral("a time in seconds"),
                                            [](double s) { return !(s < 0); });
        if (!t) return kExitBadInput;
        playTime = *t;
    }
    for (const QString& name : parser.value(raise).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        QDockWidget* d = window.dock(name.trimmed());
        if (!d) {
            printError(QStringLiteral("gui"), QStringLiteral("--raise: no dock '%1'").arg(name));
            return kExitBadInput;
        }
        d->show();
        d->raise();
    }
    if (parser.isSet(run) && path.isEmpty()) {
        printError(QStringLiteral("gui"), QStringLiteral("--run needs a FILE to plan"));
        return kExitBadInput;
    }
    if (!path.isEmpty()) {
        const QString entity = parser.value(select);
        const bool runPlanner = parser.isSet(run);
        const bool quitAfterRun = parser.isSet(exitWhenDone);
        const QString planOut = parser.value(exportPlan);
        const int screenshotMs =
            parser.isSet(screenshotAt) ? parser.value(screenshotAt).toInt() : -1;
        QObject::connect(
            &window, &hbf::gui::MainWindow::documentOpened, &window,
            [&window, &status, entity, runPlanner, screenshotMode, takeScreenshot, quitAfterRun,
             playTime, planOut, screenshotMs] {
                if (!entity.isEmpty()) {
                    if (!window.document()->hasEntity(entity)) {
                        printError(
                            QStringLiteral("gui"),
                            QStringLiteral("--select: no entity '%1' in the scene").arg(entity));
                        status = kExitBadInput;
                    }
                    window.document()->setSelection(entity);
                }
                if (runPlanner) {
                    hbf::gui::PlannerPanel* planner = window.plannerPanel();
                    if (!planner->hasProblem()) {
                        printError(QStringLiteral("gui"),
                                   QStringLiteral("--run: nothing to plan in this file"));
                        QApplication::exit(kExitBadInput);
                        return;
                    }
                    QObject::connect(
                        planner, &hbf::gui::PlannerPanel::finished, &window,
                        [&window, &status, screenshotMode, takeScreenshot, quitAfterRun, playTime,
                         planOut](const hbf::planner::Result& r) {
                            if (quitAfterRun && !r.solved() && status == kExitOk)
                                status = kExitNotSolved;
                            if (!planOut.isEmpty() && r.solved()) {
                                const QString why = window.planPanel()->exportJson(planOut);
                                if (!why.isEmpty()) {
                                    printError(QStringLiteral("gui"),
                                               QStringLiteral("--export-plan: %1").arg(why));
                                    status = kExitBadInput;
                                }
                            }
                            if (playTime >= 0 && r.solved()) {
                                hbf::gui::PlanPanel* plan = window.planPanel();
                                plan->seek(playTime);
                                window.dock(QStringLiteral("planDock"))->raise();
                            }
                            if (screenshotMode) {
                                takeScreenshot();
                            } else if (quitAfterRun) {
                                window.close();
                                QApplication::quit();
                            }
                        },
                        Qt::SingleShotConnection);
                    if (screenshotMs >= 0) {
                        // A picture of the search as it goes: pause, let the views catch up, shoot.
                        QTimer::singleShot(
                            screenshotMs, &window, [&window, planner, takeScreenshot] {
                                if (planner->runner()->state() !=
                                    hbf::gui::PlannerRunner::RunState::Running)
                                    return;
                                QObject::disconnect(planner, &hbf::gui::PlannerPanel::finished,
                                                    &window, nullptr);
                                planner->pauseOrResume();
                                QTimer::singleShot(
                                    2 * hbf::gui::PlannerRunner::kBatchIntervalMs + 50, &window,
                                    [&window, planner, takeScreenshot] {
                                        takeScreenshot();
                                        (void)planner;
                                        (void)window;
                                    });
                            });
                    }
                    planner->run();
                } else if (screenshotMode) {
                    takeScreenshot();
                }
            });
        if (screenshotMode || quitAfterRun) {
            QObject::connect(&window, &hbf::gui::MainWindow::openFailed, &window,
                             [] { QApplication::exit(kExitBadInput); });
        }
        window.openFile(path);
    } else if (screenshotMode) {
        takeScreenshot();
    } else {
        QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    }
    const int code = QApplication::exec();
    return code != 0 ? code : status;
}

}  // namespace hbf::cli
