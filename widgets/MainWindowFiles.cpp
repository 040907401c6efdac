// MainWindow's file commands: new, open (in the background), open a plan, the bundled examples,
// the recent files, save, recovery of autosaved changes and closing; and the questions they ask.
#include "MainWindow.h"

#include "Autosave.h"
#include "BenchmarkPanel.h"
#include "ParamEditor.h"
#include "PlanPanel.h"
#include "PlannerPanel.h"
#include "RecentFiles.h"
#include "SceneDocument.h"
#include "blocksworld/BlocksWorldDomain.h"
#include "blocksworld/BlocksWorldLoader.h"
#include "planio/ParamCatalogue.h"
#include "planio/ProblemFile.h"
#include "robot/RobotModel.h"
#include "scene/SceneLoader.h"

#include <QAction>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QStatusBar>
#include <QtConcurrent/QtConcurrentRun>

#include <filesystem>

namespace hbf::gui {

// What a background load hands back to the GUI thread: the scene, or the loader's message.
struct SceneLoadResult {
    std::shared_ptr<const scene::Scene> scene;
    std::shared_ptr<const blocksworld::BlocksWorldSpec> blocks;  // a blocksworld problem instead
    QString error;
};

namespace {
const QString kSceneFilter = QStringLiteral("Scene files (*.json);;All files (*)");

// The bundled scenes: scenes/ beside resources/ in the source tree (or $HBF_RESOURCES_DIR/..).
QString bundledScenesDirectory() {
    const QString resources = QString::fromStdString(robot::resourcesDirectory().string());
    return QDir(resources).absoluteFilePath(QStringLiteral("../scenes"));
}

// Reads, checks and imports the meshes of a scene file, or reads and checks a blocksworld
// problem; runs off the GUI thread.
SceneLoadResult readSceneFile(const QString& path) {
    SceneLoadResult result;
    try {
        const std::filesystem::path file(path.toStdString());
        if (scene::detectSceneKind(file) == scene::SceneKind::Blocksworld) {
            result.blocks = std::make_shared<const blocksworld::BlocksWorldSpec>(
                blocksworld::BlocksWorldLoader::loadFile(path.toStdString()));
            // Checked here, off the GUI thread, so that a bad problem fails the open.
            blocksworld::BlocksWorldDomain check(*result.blocks);
        } else {
            result.scene = std::make_shared<const scene::Scene>(SceneDocument::readFile(path));
        }
    } catch (const std::exception& e) {
        result.error = QString::fromUtf8(e.what());
    }
    return result;
}
}  // namespace

void MainWindow::installDefaultPrompts() {
    prompts_.unsavedChanges = [this](const QString& name) {
        return QMessageBox::warning(
            this, tr("Unsaved changes"),
            tr("The scene \"%1\" has unsaved changes. Save them?").arg(name),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    };
    prompts_.error = [this](const QString& title, const QString& text) {
        QMessageBox::critical(this, title, text);
    };
    prompts_.recover = [this](const QString& text) {
        return QMessageBox::question(this, tr("Recover unsaved changes"), text,
                                     QMessageBox::Yes | QMessageBox::No,
                                     QMessageBox::Yes) == QMessageBox::Yes;
    };
    prompts_.saveFileName = [this] {
        const QString start = document_ && !document_->filePath().isEmpty()
                                  ? document_->filePath()
                                  : QDir::home().filePath(QStringLiteral("scene.json"));
        return QFileDialog::getSaveFileName(this, tr("Save Scene"), start, kSceneFilter);
    };
}

void MainWindow::setPrompts(Prompts prompts) {
    if (prompts.unsavedChanges) prompts_.unsavedChanges = std::move(prompts.unsavedChanges);
    if (prompts.error) prompts_.error = std::move(prompts.error);
    if (prompts.recover) prompts_.recover = std::move(prompts.recover);
    if (prompts.saveFileName) prompts_.saveFileName = std::move(prompts.saveFileName);
}

bool MainWindow::maybeSave() {
    if (!document_ || !document_->isModified()) return true;
    switch (prompts_.unsavedChanges(document_->displayName())) {
        case QMessageBox::Save:
            return save();
        case QMessageBox::Discard:
            return true;
        default:
            return false;
    }
}

bool MainWindow::newScene() {
    if (!maybeSave()) return false;
    autosave_->clear();
    setDocument(new SceneDocument(SceneDocument::defaultScene(), {}, this));
    log(LogPanel::Level::Info, tr("new scene"));
    return true;
}

bool MainWindow::openPlan(const QString& path) {
    try {
        const QString sceneFile = document_->isModified() ? QString() : document_->filePath();
        plan_->setAnimation(
            loadPlanAnimation(std::make_shared<const scene::Scene>(document_->scene()),
                              sceneFile.toStdString(), path.toStdString()),
            PlanPanel::describePlanFile(document_->scene(), path.toStdString()));
    } catch (const std::exception& e) {
        showError(tr("Cannot open plan"), QString::fromUtf8(e.what()));
        return false;
    }
    dock(QStringLiteral("planDock"))->show();
    dock(QStringLiteral("planDock"))->raise();
    log(LogPanel::Level::Info, tr("opened plan %1").arg(path));
    return true;
}

bool MainWindow::openFile(const QString& path) {
    if (!maybeSave()) return false;
    startLoading(path, false);
    return true;
}

bool MainWindow::openCopy(const QString& path) {
    if (!maybeSave()) return false;
    startLoading(path, true);
    return true;
}

void MainWindow::startLoading(const QString& path, bool asCopy) {
    if (loader_ && loader_->isRunning()) {
        log(LogPanel::Level::Warning,
            tr("still opening %1; try again in a moment").arg(loadingPath_));
        return;
    }
    if (!loader_) {
        loader_ = new QFutureWatcher<SceneLoadResult>(this);
        connect(loader_, &QFutureWatcherBase::finished, this, &MainWindow::finishLoading);
    }
    loadingPath_ = path;
    loadingAsCopy_ = asCopy;
    statusBar()->showMessage(tr("Opening %1…").arg(path));
    // Reading, checking and importing meshes happen off the GUI thread.
    loader_->setFuture(QtConcurrent::run([path] { return readSceneFile(path); }));
}

void MainWindow::finishLoading() {
    const SceneLoadResult result = loader_->result();
    const QString path = loadingPath_;
    if (result.blocks) {
        showBlocksworldProblem(*result.blocks, path);
        return;
    }
    if (!result.scene) {
        showError(tr("Cannot open scene"), result.error);
        statusBar()->showMessage(tr("Could not open %1").arg(QFileInfo(path).fileName()), 8000);
        emit openFailed(path, result.error);
        return;
    }
    autosave_->clear();
    setDocument(new SceneDocument(*result.scene, loadingAsCopy_ ? QString() : path, this));
    // The scene's own planner settings, as `hbf plan` would take them.
    const QString unshown = planner_->applySceneSettings(result.scene->planner);
    if (!unshown.isEmpty()) log(LogPanel::Level::Warning, unshown);
    if (!loadingAsCopy_) recent_->add(path);
    log(LogPanel::Level::Info,
        loadingAsCopy_ ? tr("new scene from %1").arg(path) : tr("opened %1").arg(path));
    statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 4000);
    emit documentOpened(path);
}

// A discrete problem has no 3D scene: it goes to the Planner dock only.
void MainWindow::showBlocksworldProblem(const blocksworld::BlocksWorldSpec& spec,
                                        const QString& path) {
    forgetRun();  // the docks showed a run of another problem
    std::size_t blocks = 0;
    for (const auto& stack : spec.initial) blocks += stack.size();
    planner_->paramEditor()->setBaseline(planio::runParams(scene::SceneKind::Blocksworld, {}));
    planner_->setProblem(tr("Blocksworld problem %1 (%2): %n block(s).", nullptr, int(blocks))
                             .arg(QFileInfo(path).fileName(), QString::fromStdString(spec.name)),
                         [spec] { return blocksworld::BlocksWorldDomain(spec).makeProblem(); });
    bench_->setProblemFile(tr("Trials of blocksworld problem %1.").arg(QFileInfo(path).fileName()),
                           path);
    dock(QStringLiteral("plannerDock"))->show();
    dock(QStringLiteral("plannerDock"))->raise();
    if (!loadingAsCopy_) recent_->add(path);
    log(LogPanel::Level::Info, tr("opened blocksworld problem %1 in the Planner dock").arg(path));
    statusBar()->showMessage(tr("Opened %1 in the Planner dock").arg(QFileInfo(path).fileName()),
                             4000);
    emit documentOpened(path);
}

bool MainWindow::save() {
    commitFocusedField();  // a value typed but not yet entered is part of what is saved
    if (document_->filePath().isEmpty()) return saveAs();
    return saveTo(document_->filePath());
}

bool MainWindow::saveAs() {
    commitFocusedField();
    const QString path = prompts_.saveFileName();
    if (path.isEmpty()) return false;
    return saveTo(path);
}

bool MainWindow::saveTo(const QString& path) {
    try {
        document_->save(path);
    } catch (const std::exception& e) {
        showError(tr("Cannot save scene"), QString::fromUtf8(e.what()));
        return false;
    }
    recent_->add(path);
    autosave_->clear();
    updateTitle();
    log(LogPanel::Level::Info, tr("saved %1").arg(path));
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

void MainWindow::offerRecovery() {
    for (const Autosave::Recovery& r : Autosave::pending()) {
        const QString name = r.originalFile.isEmpty() ? tr("an untitled scene") : r.originalFile;
        const QString text =
            tr("HBF Workbench did not close normally. Unsaved changes to %1 were autosaved at "
               "%2.\n\nRecover them?")
                .arg(name, r.saved.toString(Qt::TextDate));
        if (!prompts_.recover(text)) {
            Autosave::discard(r);
            continue;
        }
        try {
            adoptDocument(Autosave::recover(r, this));
            Autosave::discard(r);
            log(LogPanel::Level::Info, tr("recovered unsaved changes to %1").arg(name));
        } catch (const std::exception& e) {
            showError(tr("Cannot recover"), QString::fromUtf8(e.what()));
        }
        return;  // one scene per window
    }
}

void MainWindow::adoptDocument(SceneDocument* document) {
    setDocument(document);
    autosave_->saveNow();
}

void MainWindow::rebuildRecentMenu() {
    recentMenu_->clear();
    const QStringList files = recent_->files();
    for (int i = 0; i < files.size(); ++i) {
        const QString& path = files[i];
        QAction* a = recentMenu_->addAction(
            QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
        a->setToolTip(path);
        a->setData(path);
        a->setObjectName(QStringLiteral("fileRecent%1").arg(i + 1));
    }
    if (files.isEmpty()) {
        recentMenu_->addAction(tr("No recent files"))->setEnabled(false);
    } else {
        recentMenu_->addSeparator();
        recentMenu_->addAction(tr("&Clear List"), recent_, &RecentFiles::clear);
    }
}

void MainWindow::chooseAndOpenFile() {
    const QString start = document_->filePath().isEmpty()
                              ? bundledScenesDirectory()
                              : QFileInfo(document_->filePath()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Scene"), start, kSceneFilter);
    if (!path.isEmpty()) openFile(path);
}

void MainWindow::chooseAndOpenPlan() {
    const QString start = document_->filePath().isEmpty()
                              ? QDir::homePath()
                              : QFileInfo(document_->filePath()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Plan"), start,
                                                      tr("Plan files (*.json);;All files (*)"));
    if (!path.isEmpty()) openPlan(path);
}

// File > New From Example, filled each time it opens: the scenes of scenes/examples and
// scenes/paper, each opened as an untitled copy.
void MainWindow::fillExamplesMenu(QMenu* examples) {
    examples->clear();
    const QDir root(bundledScenesDirectory());
    for (const QString& sub : {QStringLiteral("examples"), QStringLiteral("paper")}) {
        const QDir dir(root.filePath(sub));
        for (const QFileInfo& info :
             dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
            const QString path = info.absoluteFilePath();
            examples->addAction(sub + QLatin1Char('/') + info.fileName(), this,
                                [this, path] { openCopy(path); });
        }
    }
    if (examples->isEmpty()) examples->addAction(tr("No bundled scenes found"))->setEnabled(false);
}

void MainWindow::openRecent(QAction* action) {
    const QString path = action->data().toString();
    if (path.isEmpty()) return;
    if (!QFileInfo::exists(path)) {
        showError(tr("Cannot open scene"),
                  tr("%1: no such file (removed from the recent list)").arg(path));
        recent_->remove(path);
        return;
    }
    openFile(path);
}

// Closing asks about unsaved changes first, and waits for a scene being read.
void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    // Closed on purpose: the autosaved copy is not needed for recovery.
    autosave_->clear();
    if (loader_) loader_->waitForFinished();
    planner_->runner()->cancel();
    saveLayout();
    event->accept();
}

}  // namespace hbf::gui
