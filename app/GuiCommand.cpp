// `hbf gui [FILE]`: the workbench window, optionally on a scene, and the unattended runs that make
// the screenshots in the docs (docs/gui.md, "Command line").
#include "Cli.h"
#include "Commands.h"

#include "MainWindow.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "SceneDocument.h"
#include "SceneView.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QFileInfo>
#include <QMessageBox>
#include <QPixmap>
#include <QTimer>

#include <optional>

namespace hbf::cli {
namespace {

const QString kCommand = QStringLiteral("gui");

// What the command line asks `hbf gui` to do, every value checked that can be checked without the
// window (dock names and entity ids are checked once the window and the scene exist).
struct GuiArguments {
    QString file;  // empty: the window opens on an untitled scene
    QString select;
    bool screenshot = false;
    QString screenshotFile;
    bool run = false;
    bool exitWhenDone = false;
    double playAt = -1;       // < 0: not given
    int screenshotAtMs = -1;  // < 0: not given
    QString exportPlan;
    QStringList raise;

    // Nothing may ask a question: the run is a screenshot or ends by itself.
    bool unattended() const { return screenshot || exitWhenDone; }
};

// The options `hbf gui` declares (docs/gui.md lists them).
struct GuiOptions {
    QCommandLineOption screenshot{
        QStringList{QStringLiteral("screenshot")},
        QStringLiteral("Save a PNG of the window once it has drawn, then exit."),
        QStringLiteral("out.png")};
    QCommandLineOption select{
        QStringList{QStringLiteral("select")},
        QStringLiteral("Select an entity once the scene is open (e.g. object/A, robot)."),
        QStringLiteral("entity")};
    QCommandLineOption run{
        QStringList{QStringLiteral("run")},
        QStringLiteral("Run the planner on FILE once it is open; with --screenshot, the "
                       "screenshot is taken when the run ends, then the window exits.")};
    QCommandLineOption exitWhenDone{
        QStringList{QStringLiteral("exit-when-done")},
        QStringLiteral("With --run: quit when the run ends (after the screenshot, if "
                       "any); exit code 0 solved, 1 not solved, as hbf plan.")};
    QCommandLineOption playAt{
        QStringList{QStringLiteral("play-at")},
        QStringLiteral("With --run: once solved, show the plan's animation at this time "
                       "(seconds) before the screenshot."),
        QStringLiteral("SECONDS")};
    QCommandLineOption raise{
        QStringList{QStringLiteral("raise")},
        QStringLiteral("Bring these docks to the front (comma-separated object names, "
                       "e.g. backwardSearchDock,planDock)."),
        QStringLiteral("docks")};
    QCommandLineOption screenshotAt{
        QStringList{QStringLiteral("screenshot-at")},
        QStringLiteral(
            "With --run and --screenshot: pause the run this many milliseconds in and take the "
            "screenshot of the live search then (instead of at the end), then exit."),
        QStringLiteral("ms")};
    QCommandLineOption exportPlan{
        QStringList{QStringLiteral("export-plan")},
        QStringLiteral("With --run: once solved, write the plan file (as the Plan dock's "
                       "Export Plan does)."),
        QStringLiteral("plan.json")};

    void addTo(QCommandLineParser& parser) const {
        for (const QCommandLineOption* o : {&screenshot, &select, &run, &exitWhenDone, &playAt,
                                            &raise, &screenshotAt, &exportPlan})
            parser.addOption(*o);
    }
};

// The options that only make sense together: false after printing the first that does not fit.
bool readRunOptions(const QCommandLineParser& parser, const GuiOptions& o, GuiArguments& a) {
    if ((a.exitWhenDone || parser.isSet(o.playAt) || parser.isSet(o.exportPlan)) && !a.run) {
        printError(kCommand,
                   QStringLiteral("--exit-when-done, --play-at and --export-plan need --run"));
        return false;
    }
    if (parser.isSet(o.screenshotAt)) {
        bool ok = false;
        a.screenshotAtMs = parser.value(o.screenshotAt).toInt(&ok);
        if (!ok || a.screenshotAtMs < 0 || !a.run || !a.screenshot) {
            printError(kCommand, QStringLiteral("--screenshot-at needs a time in milliseconds, "
                                                "--run and --screenshot"));
            return false;
        }
    }
    const auto playAt = playbackTimeOption(parser, o.playAt, kCommand);
    if (!playAt) return false;
    a.playAt = *playAt;
    if (a.run && a.file.isEmpty()) {
        printError(kCommand, QStringLiteral("--run needs a FILE to plan"));
        return false;
    }
    return true;
}

// Parses and checks the command line into `a`, then that there is a display: nullopt, or the exit
// code to return now (--help, or a bad value or no display, printed).
std::optional<int> parseGuiArguments(const QStringList& args, GuiArguments& a) {
    QCommandLineParser parser;
    describeCommand(parser, QStringLiteral("Open the HBF Workbench window."),
                    QStringLiteral("FILE"), QStringLiteral("Scene file to open (optional)."),
                    QStringLiteral("[FILE]"));
    const GuiOptions o;
    o.addTo(parser);
    if (const auto done = parseArguments(parser, args, kCommand)) return *done;
    const QStringList files = parser.positionalArguments();
    if (files.size() > 1) {
        printError(kCommand, QStringLiteral("expected at most one FILE, got %1").arg(files.size()));
        return kExitBadInput;
    }
    if (!files.isEmpty()) {
        a.file = files.front();
        if (!QFileInfo::exists(a.file)) {
            printError(kCommand, QStringLiteral("%1: no such file").arg(a.file));
            return kExitBadInput;
        }
    }
    a.select = parser.value(o.select);
    a.screenshot = parser.isSet(o.screenshot);
    a.screenshotFile = parser.value(o.screenshot);
    a.run = parser.isSet(o.run);
    a.exitWhenDone = parser.isSet(o.exitWhenDone);
    a.exportPlan = parser.value(o.exportPlan);
    a.raise = parser.value(o.raise).split(QLatin1Char(','), Qt::SkipEmptyParts);
    if (!readRunOptions(parser, o, a)) return kExitBadInput;
    if (!requireDisplay(kCommand, QStringLiteral("the workbench needs one; run it under xvfb-run, "
                                                 "or use the headless commands (hbf --help)")))
        return kExitBadInput;
    return std::nullopt;
}

// Drives the window for the command line: opens FILE, selects, runs the planner, takes the
// screenshot and quits, as the arguments ask. Lives as long as the event loop runs.
class GuiSession {
  public:
    GuiSession(gui::MainWindow& window, const GuiArguments& a) : window_(window), a_(a) {}

    // The exit code when the event loop returned 0: a problem met on the way, or "not solved".
    int status() const { return status_; }

    void installUnattendedPrompts() {
        gui::MainWindow::Prompts prompts;
        prompts.error = [this](const QString&, const QString& text) {
            printError(kCommand, text);
            status_ = kExitBadInput;
        };
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        window_.setPrompts(prompts);
    }

    // Brings the --raise docks to the front; false after printing a name that is no dock.
    bool raiseDocks() {
        for (const QString& name : a_.raise) {
            QDockWidget* d = window_.dock(name.trimmed());
            if (!d) {
                printError(kCommand, QStringLiteral("--raise: no dock '%1'").arg(name));
                return false;
            }
            d->show();
            d->raise();
        }
        return true;
    }

    void start() {
        if (a_.file.isEmpty()) {
            if (a_.screenshot)
                takeScreenshot();
            else
                QTimer::singleShot(0, &window_, [this] { window_.offerRecovery(); });
            return;
        }
        QObject::connect(&window_, &gui::MainWindow::documentOpened, &window_,
                         [this] { onDocumentOpened(); });
        if (a_.unattended()) {
            QObject::connect(&window_, &gui::MainWindow::openFailed, &window_,
                             [] { QApplication::exit(kExitBadInput); });
        }
        window_.openFile(a_.file);
    }

  private:
    void onDocumentOpened() {
        if (!a_.select.isEmpty()) {
            if (!window_.document()->hasEntity(a_.select)) {
                printError(kCommand,
                           QStringLiteral("--select: no entity '%1' in the scene").arg(a_.select));
                status_ = kExitBadInput;
            }
            window_.document()->setSelection(a_.select);
        }
        if (a_.run)
            startRun();
        else if (a_.screenshot)
            takeScreenshot();
    }

    void startRun() {
        gui::PlannerPanel* planner = window_.plannerPanel();
        if (!planner->hasProblem()) {
            printError(kCommand, QStringLiteral("--run: nothing to plan in this file"));
            QApplication::exit(kExitBadInput);
            return;
        }
        QObject::connect(
            planner, &gui::PlannerPanel::finished, &window_,
            [this](const planner::Result& r) { onRunFinished(r); }, Qt::SingleShotConnection);
        if (a_.screenshotAtMs >= 0)
            QTimer::singleShot(a_.screenshotAtMs, &window_, [this] { shootLiveSearch(); });
        planner->run();
    }

    void onRunFinished(const planner::Result& r) {
        if (a_.exitWhenDone && !r.solved() && status_ == kExitOk) status_ = kExitNotSolved;
        if (!a_.exportPlan.isEmpty() && r.solved()) {
            const QString why = window_.planPanel()->exportJson(a_.exportPlan);
            if (!why.isEmpty()) {
                printError(kCommand, QStringLiteral("--export-plan: %1").arg(why));
                status_ = kExitBadInput;
            }
        }
        if (a_.playAt >= 0 && r.solved()) {
            window_.planPanel()->seek(a_.playAt);
            window_.dock(QStringLiteral("planDock"))->raise();
        }
        if (a_.screenshot) {
            takeScreenshot();
        } else if (a_.exitWhenDone) {
            window_.close();
            QApplication::quit();
        }
    }

    // --screenshot-at: a picture of the search as it goes. Pause, let the docks take the batches
    // already made, then shoot (the run never finishes, so its end takes no second picture).
    void shootLiveSearch() {
        gui::PlannerPanel* planner = window_.plannerPanel();
        if (planner->runner()->state() != gui::PlannerRunner::RunState::Running) return;
        QObject::disconnect(planner, &gui::PlannerPanel::finished, &window_, nullptr);
        planner->pauseOrResume();
        QTimer::singleShot(2 * gui::PlannerRunner::kBatchIntervalMs + 50, &window_,
                           [this] { takeScreenshot(); });
    }

    // Waits for the 3D view's next frame, then grabs the whole window (the GL view included),
    // saves it and quits.
    void takeScreenshot() {
        QObject::connect(
            window_.sceneView(), &gui::SceneView::frameRendered, &window_,
            [this] { QTimer::singleShot(200, &window_, [this] { saveScreenshotAndQuit(); }); },
            Qt::SingleShotConnection);
        window_.sceneView()->requestFrame();
    }

    void saveScreenshotAndQuit() {
        if (!window_.screenshot().save(a_.screenshotFile, "PNG")) {
            printError(kCommand,
                       QStringLiteral("%1: cannot write the screenshot").arg(a_.screenshotFile));
            status_ = kExitBadInput;
        }
        window_.close();
        QApplication::quit();
    }

    gui::MainWindow& window_;
    const GuiArguments& a_;
    int status_ = kExitOk;
};

}  // namespace

int runGui(int& argc, char** argv, const QStringList& args) {
    GuiArguments a;
    if (const auto done = parseGuiArguments(args, a)) return *done;
    gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("hbf"));
    QApplication::setOrganizationName(QStringLiteral("HBF Workbench"));
    gui::MainWindow window;
    window.show();
    GuiSession session(window, a);
    if (a.unattended()) session.installUnattendedPrompts();
    if (!session.raiseDocks()) return kExitBadInput;
    session.start();
    const int code = QApplication::exec();
    return code != 0 ? code : session.status();
}

}  // namespace hbf::cli
