#include "EntityId.h"
#include "GoalsPanel.h"
#include "MainWindow.h"
#include "PlannerPanel.h"
#include "SceneDocument.h"
#include "SceneGraph.h"
#include "SceneRenderer.h"
#include "SurfaceFormat.h"
#include "scene/SceneError.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QComboBox>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <osg/NodeVisitor>

using hbf::gui::EntityId;
using hbf::gui::GoalsPanel;
using hbf::gui::SceneDocument;
namespace scene = hbf::scene;

namespace {

QString pushCabinet() { return QStringLiteral(HBF_SOURCE_DIR "/scenes/examples/push_cabinet.json"); }

void choose(QComboBox* box, const QString& text) {
    const int i = box->findText(text);
    QVERIFY2(i >= 0, qPrintable(text));
    box->setCurrentIndex(i);
}

bool hasTaggedNode(osg::Node* root, const std::string& entity) {
    struct Find : osg::NodeVisitor {
        std::string id;
        bool found = false;
        Find() : osg::NodeVisitor(TRAVERSE_ALL_CHILDREN) {}
        void apply(osg::Node& n) override {
            if (hbf::gui::entityOf(&n) == id) found = true;
            traverse(n);
        }
    } find;
    find.id = entity;
    root->accept(find);
    return find.found;
}

}  // namespace

class GoalsPanelTest : public QObject {
    Q_OBJECT
private slots:
    void addsAndRemovesGoalsFromSceneChoicesUndoably() {
        SceneDocument doc(SceneDocument::readFile(pushCabinet()), pushCabinet());
        GoalsPanel panel;
        panel.setDocument(&doc);
        QAbstractItemModelTester tester(panel.list()->model(),
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        QCOMPARE(panel.list()->count(), 1);
        QCOMPARE(panel.list()->item(0)->text(), QStringLiteral("1. A in region cabinet"));

        // The choices come from the scene: objects A and B; for "on", B and the fixtures.
        QCOMPARE(panel.objectChoice()->count(), 2);
        choose(panel.typeChoice(), QStringLiteral("object on object"));
        choose(panel.objectChoice(), QStringLiteral("B"));
        QVERIFY(panel.targetChoice()->isVisibleTo(&panel));
        QVERIFY(panel.targetChoice()->findText(QStringLiteral("B")) < 0);  // not on itself
        QVERIFY(panel.targetChoice()->findText(QStringLiteral("table")) >= 0);
        choose(panel.targetChoice(), QStringLiteral("A"));
        panel.addButton()->click();
        QVERIFY2(panel.lastError().isEmpty(), qPrintable(panel.lastError()));
        QCOMPARE(doc.scene().goal.size(), std::size_t(2));
        QCOMPARE(doc.scene().goal[1], scene::GoalConstraint::on("B", "A"));
        QCOMPARE(panel.list()->count(), 2);
        QCOMPARE(doc.selection(), EntityId::goal(1));
        QCOMPARE(panel.list()->currentRow(), 1);

        // Robot at home: the pusher scene has a home configuration; the goal needs no object.
        choose(panel.typeChoice(), QStringLiteral("robot at home"));
        QVERIFY(!panel.targetChoice()->isVisibleTo(&panel));
        panel.addButton()->click();
        QCOMPARE(doc.scene().goal.size(), std::size_t(3));
        QCOMPARE(doc.scene().goal[2].type, scene::GoalConstraint::Type::RobotAtHome);

        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(panel.list()->count(), 1);
        doc.undoStack()->redo();
        QCOMPARE(panel.list()->count(), 2);

        // Remove the selected goal; undo brings it back.
        panel.list()->setCurrentRow(0);
        QCOMPARE(doc.selection(), EntityId::goal(0));
        panel.removeButton()->click();
        QCOMPARE(doc.scene().goal.size(), std::size_t(1));
        QCOMPARE(doc.scene().goal[0], scene::GoalConstraint::on("B", "A"));
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().goal[0], scene::GoalConstraint::inRegion("A", "cabinet"));
    }

    void refusesWhatTheLoaderWouldRefuse() {
        SceneDocument doc(SceneDocument::readFile(pushCabinet()));
        GoalsPanel panel;
        panel.setDocument(&doc);
        const int steps = doc.undoStack()->count();
        // A repeat of goal 1.
        choose(panel.typeChoice(), QStringLiteral("object in region"));
        choose(panel.objectChoice(), QStringLiteral("A"));
        choose(panel.targetChoice(), QStringLiteral("cabinet"));
        panel.addButton()->click();
        QVERIFY(panel.lastError().contains(QStringLiteral("goal 1 already says that")));
        // The pusher cannot hold; nothing cleans without a sink.
        choose(panel.typeChoice(), QStringLiteral("holding object"));
        panel.addButton()->click();
        QVERIFY(panel.lastError().contains(QStringLiteral("pusher")));
        choose(panel.typeChoice(), QStringLiteral("object cleaned"));
        panel.addButton()->click();
        QVERIFY(panel.lastError().contains(QStringLiteral("sink")));
        QCOMPARE(doc.undoStack()->count(), steps);
        QString why;
        QVERIFY(!doc.addGoal(scene::GoalConstraint::on("A", "A"), &why));
        QVERIFY(why.contains(QStringLiteral("itself")));
        QVERIFY(!doc.addGoal(scene::GoalConstraint::inRegion("A", "nowhere"), &why));
        QVERIFY(why.contains(QStringLiteral("nowhere")));
    }

    void aGoalWhoseObjectWasDeletedIsFlaggedAndRefused() {
        QTemporaryDir dir;
        hbf::gui::MainWindow window;
        window.setPrompts({.unsavedChanges = [](const QString&) { return QMessageBox::Discard; },
                           .error = [](const QString&, const QString&) {},
                           .recover = {},
                           .saveFileName = {}});
        QSignalSpy opened(&window, &hbf::gui::MainWindow::documentOpened);
        window.openFile(pushCabinet());
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        SceneDocument* doc = window.document();
        GoalsPanel* panel = window.goalsPanel();
        QVERIFY(window.plannerPanel()->hasProblem());
        QVERIFY(panel->list()->item(0)->icon().isNull());

        QVERIFY(doc->removeEntity(EntityId::object("A")));
        QCOMPARE(panel->list()->count(), 1);
        QListWidgetItem* item = panel->list()->item(0);
        QVERIFY(!item->icon().isNull());
        QVERIFY(item->toolTip().contains(QStringLiteral("object 'A' no longer exists")));
        // The planner refuses it with the reason; so does saving.
        QVERIFY(!window.plannerPanel()->hasProblem());
        bool refused = false;
        try {
            doc->save(dir.filePath(QStringLiteral("x.json")));
        } catch (const scene::SceneError& e) {
            refused = QString::fromUtf8(e.what()).contains(QStringLiteral("goal 1 (A in region cabinet)"));
        }
        QVERIFY(refused);
        // Selecting the flagged goal and redrawing never crash; it has no marker to draw.
        panel->list()->setCurrentRow(0);
        QCOMPARE(doc->selection(), EntityId::goal(0));
        hbf::gui::SceneRenderer renderer;
        QVERIFY(!hasTaggedNode(renderer.build(doc->scene()), "goal/0"));
        // Removing the goal (or undoing the delete) makes the scene plannable again.
        doc->undoStack()->undo();
        QVERIFY(window.plannerPanel()->hasProblem());
        QVERIFY(panel->list()->item(0)->icon().isNull());
        QVERIFY(hasTaggedNode(renderer.build(doc->scene()), "goal/0"));
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    GoalsPanelTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "GoalsPanelTest.moc"
