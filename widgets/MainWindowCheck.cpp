// MainWindow's live scene checks (docs/gui.md, "Scene checks"): the initial state of the open
// scene checked after every edit, as `hbf validate` checks a file.
#include "LogPanel.h"
#include "MainWindow.h"
#include "PlannerPanel.h"
#include "SceneDocument.h"
#include "SceneTreeModel.h"

#include "manipulation/InitialStateCheck.h"
#include "manipulation/ManipulationWorld.h"

#include <QLabel>
#include <QStatusBar>

#include <exception>
#include <map>

namespace hbf::gui {

void MainWindow::checkScene() {
    std::vector<manipulation::SceneFinding> findings;
    try {
        findings = manipulation::checkInitialState(*manipulation::ManipulationWorld::create(
            document_->scene()));
    } catch (const std::exception&) {
        // A scene the domain cannot model (no robot, a robot that does not load): the planner
        // and the renderer say why; there is no initial state to check.
    }
    std::map<std::string, QString> byBody;
    QStringList lines;
    int errors = 0;
    for (const manipulation::SceneFinding& f : findings) {
        const QString line = QStringLiteral("%1: %2").arg(
            QString::fromLatin1(manipulation::toString(f.severity)), QString::fromStdString(f.message));
        lines << line;
        if (f.severity == manipulation::SceneFinding::Severity::Error) ++errors;
        for (const std::string& body : f.bodies) {
            QString& text = byBody[body];
            text += (text.isEmpty() ? QString() : QStringLiteral("\n")) + line;
        }
    }
    treeModel_->setFindings(byBody);
    for (const QString& line : lines) {
        if (!sceneFindings_.contains(line))
            log(line.startsWith(QLatin1String("error")) ? LogPanel::Level::Error
                                                        : LogPanel::Level::Warning,
                tr("scene check: %1").arg(line.section(QStringLiteral(": "), 1)));
    }
    sceneFindings_ = lines;
    if (!sceneCheck_) return;
    sceneCheck_->setVisible(!lines.isEmpty());
    sceneCheck_->setText(errors > 0 ? tr("Scene: %n error(s)", nullptr, errors)
                                    : tr("Scene: %n warning(s)", nullptr, int(lines.size())));
    sceneCheck_->setStyleSheet(errors > 0 ? QStringLiteral("color: #b00020;")
                                          : QStringLiteral("color: #8a5a00;"));
    sceneCheck_->setToolTip(lines.join(QLatin1Char('\n')));
}

void MainWindow::warnIfSceneHasErrors() {
    QStringList errors;
    for (const QString& line : sceneFindings_)
        if (line.startsWith(QLatin1String("error"))) errors << line.section(QStringLiteral(": "), 1);
    if (errors.isEmpty()) return;
    const QString text =
        tr("Planning a scene whose initial state no plan can start from: %1").arg(errors.join(QStringLiteral("; ")));
    log(LogPanel::Level::Warning, text);
    statusBar()->showMessage(text, 8000);
}

}  // namespace hbf::gui
