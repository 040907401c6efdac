#include "Cli.h"
#include "Commands.h"

#include "MainWindow.h"
#include "PlannerPanel.h"
#include "SceneDocument.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QCommandLineParser>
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
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Scene file to open (optional)."),
                                 QStringLiteral("[FILE]"));
    const QCommandLineOption screenshot(QStringList{QStringLiteral("screenshot")},
                                        QStringLiteral("Save a PNG of the window once it has drawn, then exit."),
                                        QStringLiteral("out.png"));
    parser.addOption(screenshot);
    const QCommandLineOption select(QStringList{QStringLiteral("select")},
                                    QStringLiteral("Select an entity once the scene is open (e.g. object/A, robot)."),
                                    QStringLiteral("entity"));
    parser.addOption(select);
    const QCommandLineOption run(QStringList{QStringLiteral("run")},
                                 QStringLiteral("Run the planner on FILE once it is open; with --screenshot, the "
                                                "screenshot is taken when the run ends, then the window exits."));
    parser.addOption(run);
    if (!parser.parse(args)) {
        printError(QStringLiteral("gui"), parser.errorText());
        return kExitBadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        printOut(commandHelp(parser, QStringLiteral("gui")));
        return kExitOk;
    }
    const QStringList files = parser.positionalArguments();
    if (files.size() > 1) {
        printError(QStringLiteral("gui"), QStringLiteral("expected at most one FILE, got %1").arg(files.size()));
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
        printError(QStringLiteral("gui"),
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
    if (screenshotMode) {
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
        QObject::connect(window.sceneView(), &hbf::gui::SceneView::frameRendered, &window, [&window, out, &status] {
            QTimer::singleShot(200, &window, [&window, out, &status] {
                if (!window.grab().save(out, "PNG")) {
                    printError(QStringLiteral("gui"), QStringLiteral("%1: cannot write the screenshot").arg(out));
                    status = kExitBadInput;
                }
                window.close();
                QApplication::quit();
            });
        }, Qt::SingleShotConnection);
        window.sceneView()->update();
    };
    if (parser.isSet(run) && path.isEmpty()) {
        printError(QStringLiteral("gui"), QStringLiteral("--run needs a FILE to plan"));
        return kExitBadInput;
    }
    if (!path.isEmpty()) {
        const QString entity = parser.value(select);
        const bool runPlanner = parser.isSet(run);
        QObject::connect(&window, &hbf::gui::MainWindow::documentOpened, &window,
                         [&window, &status, entity, runPlanner, screenshotMode, takeScreenshot] {
            if (!entity.isEmpty()) {
                if (!window.document()->hasEntity(entity)) {
                    printError(QStringLiteral("gui"), QStringLiteral("--select: no entity '%1' in the scene").arg(entity));
                    status = kExitBadInput;
                }
                window.document()->setSelection(entity);
            }
            if (runPlanner) {
                hbf::gui::PlannerPanel* planner = window.plannerPanel();
                if (!planner->hasProblem()) {
                    printError(QStringLiteral("gui"), QStringLiteral("--run: nothing to plan in this file"));
                    QApplication::exit(kExitBadInput);
                    return;
                }
                if (screenshotMode) {
                    QObject::connect(planner, &hbf::gui::PlannerPanel::finished, &window, takeScreenshot,
                                     Qt::SingleShotConnection);
                }
                planner->run();
            } else if (screenshotMode) {
                takeScreenshot();
            }
        });
        if (screenshotMode) {
            QObject::connect(&window, &hbf::gui::MainWindow::openFailed, &window, [] { QApplication::exit(kExitBadInput); });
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
