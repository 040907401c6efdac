#include "Autosave.h"
#include "EntityId.h"
#include "MainWindow.h"
#include "PropertiesPanel.h"
#include "RecentFiles.h"
#include "SceneDocument.h"
#include "SceneTreeModel.h"
#include "SceneView.h"
#include "SurfaceFormat.h"
#include "scene/SceneError.h"
#include "scene/SceneWriter.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QDir>
#include <QDirIterator>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTreeView>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

using hbf::gui::EntityId;
using hbf::gui::MainWindow;
using hbf::gui::SceneDocument;
namespace scene = hbf::scene;
namespace geometry = hbf::geometry;

namespace {

QString sourcePath(const QString& relative) {
    return QDir(QStringLiteral(HBF_SOURCE_DIR)).filePath(relative);
}

QString pushCabinet() { return sourcePath(QStringLiteral("scenes/examples/push_cabinet.json")); }

// Checks that undo gives back exactly the scene before the edit, and redo the one after it.
void checkUndoRedo(SceneDocument& doc, const std::function<bool()>& edit, const char* what) {
    const scene::Scene before = doc.scene();
    const int index = doc.undoStack()->index();
    QVERIFY2(edit(), what);
    const scene::Scene after = doc.scene();
    QVERIFY2(!(after == before), what);
    QCOMPARE(doc.undoStack()->index(), index + 1);
    QVERIFY(doc.isModified());
    doc.undoStack()->undo();
    QVERIFY2(doc.scene() == before, what);
    doc.undoStack()->redo();
    QVERIFY2(doc.scene() == after, what);
}

}  // namespace

class SceneDocumentTest : public QObject {
    Q_OBJECT
private slots:
    void everyEditKindUndoesAndRedoes() {
        SceneDocument doc(SceneDocument::readFile(pushCabinet()), pushCabinet());
        QVERIFY(!doc.isModified());
        const scene::Scene original = doc.scene();
        const QString a = EntityId::object("A");
        QString added;
        checkUndoRedo(doc, [&] { return !(added = doc.addObject(geometry::ShapeKind::Box)).isEmpty(); }, "add box");
        QCOMPARE(doc.selection(), added);
        checkUndoRedo(doc, [&] { return !doc.addObject(geometry::ShapeKind::Cylinder).isEmpty(); }, "add cylinder");
        checkUndoRedo(doc, [&] { return !doc.addObject(geometry::ShapeKind::Sphere).isEmpty(); }, "add sphere");
        checkUndoRedo(doc, [&] { return !doc.duplicateEntity(a).isEmpty(); }, "duplicate");
        checkUndoRedo(doc, [&] { return doc.renameEntity(EntityId::object("B"), QStringLiteral("blocker")); }, "rename");
        checkUndoRedo(doc, [&] { return doc.setPose(a, {0.1, 0.2, 0.77}, {0, 0, 0.5}); }, "move");
        checkUndoRedo(doc, [&] { return doc.setColor(a, {0.1, 0.9, 0.1, 1}); }, "recolour");
        scene::ShapeSpec bigger = doc.scene().findObject("A")->shape;
        bigger.shape.size *= 2;
        checkUndoRedo(doc, [&] { return doc.setShape(a, bigger); }, "resize");
        checkUndoRedo(doc, [&] {
            return doc.setRegionBounds(EntityId::region("cabinet"), {0.3, -0.2, 0}, {0.6, 0.2, 0});
        }, "region bounds");
        checkUndoRedo(doc, [&] { return doc.removeEntity(EntityId::object("C") ) || doc.removeEntity(added); }, "delete");
        checkUndoRedo(doc, [&] { return doc.setPose(EntityId::robot(), {0, 0.1, 0.74}, {0, 0, 0}); }, "move robot");
        // Undo everything: back to the file as read, and clean.
        while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
        QVERIFY(doc.scene() == original);
        QVERIFY(!doc.isModified());
    }

    void renameFollowsReferencesAndRefusesBadNames() {
        SceneDocument doc(SceneDocument::readFile(pushCabinet()));
        doc.setSelection(EntityId::object("A"));
        QVERIFY(doc.renameEntity(EntityId::object("A"), QStringLiteral("red_block")));
        QCOMPARE(doc.scene().goal.front().object, std::string("red_block"));
        QCOMPARE(doc.selection(), EntityId::object("red_block"));
        QVERIFY(doc.renameEntity(EntityId::fixture("table"), QStringLiteral("bench")));
        QCOMPARE(doc.scene().regions.front().fixture, std::string("bench"));
        QString why;
        QVERIFY(!doc.renameEntity(EntityId::object("B"), QStringLiteral("bench"), &why));
        QVERIFY2(why.contains(QStringLiteral("already used")), qPrintable(why));
        QVERIFY(!doc.renameEntity(EntityId::object("B"), QStringLiteral("9lives"), &why));
        QVERIFY2(why.contains(QStringLiteral("not a valid id")), qPrintable(why));
        QVERIFY(!doc.renameEntity(EntityId::robot(), QStringLiteral("r2"), &why));
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().goal.front().object, std::string("A"));
        QCOMPARE(doc.selection(), EntityId::object("A"));
    }

    void deletingAGoalsObjectFlagsTheGoalUntilUndone() {
        SceneDocument doc(SceneDocument::readFile(pushCabinet()));
        QCOMPARE(doc.scene().goal.size(), std::size_t(1));
        QVERIFY(doc.goalIssues().isEmpty());
        QVERIFY(doc.removeEntity(EntityId::object("A")));
        // The goal stays (the Goals dock flags it) and says what is missing.
        QCOMPARE(doc.scene().goal.size(), std::size_t(1));
        QVERIFY(doc.goalIssue(0).contains(QStringLiteral("'A' no longer exists")));
        QVERIFY(doc.undoStack()->text(0).contains(QStringLiteral("goal")));
        // Deleting the table takes the region lying on it; the goal about that region is flagged.
        doc.undoStack()->undo();
        QVERIFY(doc.goalIssue(0).isEmpty());
        QVERIFY(doc.removeEntity(EntityId::fixture("table")));
        QVERIFY(doc.scene().regions.empty());
        QVERIFY(doc.goalIssue(0).contains(QStringLiteral("region 'cabinet'")));
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().regions.size(), std::size_t(1));
        QVERIFY(doc.goalIssues().isEmpty());
        QVERIFY(!doc.removeEntity(EntityId::robot()));
    }

    // A resize grows an object from its bottom: one resting on the table stays resting, for every
    // shape kind the window adds and for a turned box.
    void resizingAnObjectKeepsItsBottom() {
        SceneDocument doc(SceneDocument::readFile(pushCabinet()), pushCabinet());
        const QString a = EntityId::object("A");
        const auto bottom = [&] {
            const scene::MovableObject& o = *doc.scene().findObject("A");
            return o.shape.shape.worldBounds(o.pose.isometry()).min().z();
        };
        const double before = bottom();
        for (const double yaw : {0.0, 0.7}) {
            const Eigen::Vector3d xyz = doc.scene().findObject("A")->pose.xyz();
            if (yaw != 0.0) QVERIFY(doc.setPose(a, xyz, {0, 0, yaw}));
            scene::ShapeSpec bigger = doc.scene().findObject("A")->shape;
            bigger.shape.size *= 1.7;
            QVERIFY(doc.setShape(a, bigger));
            QVERIFY(std::abs(bottom() - before) < 1e-12);
            scene::ShapeSpec smaller = doc.scene().findObject("A")->shape;
            smaller.shape.size *= 0.5;
            QVERIFY(doc.setShape(a, smaller));
            QVERIFY(std::abs(bottom() - before) < 1e-12);
        }
        scene::ShapeSpec cylinder = doc.scene().findObject("A")->shape;
        cylinder.shape = geometry::Shape::cylinder(0.04, 0.2);
        QVERIFY(doc.setShape(a, cylinder));
        QVERIFY(std::abs(bottom() - before) < 1e-12);
        // One undo step restores size and height together.
        doc.undoStack()->undo();
        QVERIFY(std::abs(bottom() - before) < 1e-12);
        QCOMPARE(doc.scene().findObject("A")->shape.shape.kind, geometry::ShapeKind::Box);
    }

    void typingIntoOneFieldIsOneUndoStep() {
        SceneDocument doc(SceneDocument::readFile(pushCabinet()));
        const QString a = EntityId::object("A");
        for (int i = 1; i <= 5; ++i) QVERIFY(doc.setPose(a, {0.01 * i, 0, 0.77}, {0, 0, 0}));
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY(doc.setColor(a, {0, 0, 1, 1}));
        QCOMPARE(doc.undoStack()->count(), 2);
        QVERIFY(!doc.setPose(a, {0.05, 0, 0.77}, {0, 0, 0}));  // no change, no step
        QVERIFY(!doc.setPose(QStringLiteral("object/nothing"), {0, 0, 0}, {0, 0, 0}));
    }

    void treeModelIsConsistentThroughEdits() {
        SceneDocument doc(SceneDocument::readFile(pushCabinet()));
        hbf::gui::SceneTreeModel model;
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        model.setDocument(&doc);
        QCOMPARE(model.rowCount(), 4);
        QCOMPARE(model.rowCount(model.index(hbf::gui::SceneTreeModel::ObjectsRow, 0)), 2);
        for (const QString& entity : doc.entities()) {
            const QModelIndex index = model.indexOf(entity);
            QVERIFY2(index.isValid(), qPrintable(entity));
            QCOMPARE(model.entityAt(index), entity);
        }
        const QString box = doc.addObject(geometry::ShapeKind::Box);
        QCOMPARE(model.rowCount(model.index(hbf::gui::SceneTreeModel::ObjectsRow, 0)), 3);
        QVERIFY(model.indexOf(box).isValid());
        doc.setPose(box, {0.2, 0.2, 0.8}, {0, 0, 0});
        doc.duplicateEntity(EntityId::fixture("cabinet_back"));
        doc.removeEntity(EntityId::region("cabinet"));
        QCOMPARE(model.rowCount(model.index(hbf::gui::SceneTreeModel::RegionsRow, 0)), 0);
        // Renaming in the tree is an undoable rename.
        const QModelIndex b = model.indexOf(EntityId::object("B"));
        QVERIFY(model.flags(b).testFlag(Qt::ItemIsEditable));
        QVERIFY(model.setData(b, QStringLiteral("blocker")));
        QVERIFY(doc.scene().findObject("blocker"));
        QSignalSpy refused(&model, &hbf::gui::SceneTreeModel::renameRefused);
        QVERIFY(!model.setData(model.indexOf(EntityId::object("blocker")), QStringLiteral("A")));
        QCOMPARE(refused.count(), 1);
        while (doc.undoStack()->canUndo()) doc.undoStack()->undo();
        QCOMPARE(model.rowCount(model.index(hbf::gui::SceneTreeModel::ObjectsRow, 0)), 2);
        model.setDocument(nullptr);
        QCOMPARE(model.rowCount(), 0);
    }

    void saveAndReopenGiveTheSameScene() {
        QTemporaryDir dir;
        SceneDocument doc(SceneDocument::readFile(pushCabinet()), pushCabinet());
        doc.addObject(geometry::ShapeKind::Cylinder);
        doc.setPose(EntityId::object("A"), {-0.2, 0.1, 0.77}, {0, 0, 0.3});
        doc.setColor(EntityId::object("B"), {0.3, 0.3, 0.9, 0.8});
        QSignalSpy path(&doc, &SceneDocument::filePathChanged);
        const QString file = dir.filePath(QStringLiteral("edited.json"));
        doc.save(file);
        QVERIFY(!doc.isModified());
        QCOMPARE(path.count(), 1);
        QCOMPARE(doc.filePath(), file);
        const scene::Scene reread = SceneDocument::readFile(file);
        QVERIFY(reread == doc.scene());
        // Every bundled scene survives a save and reopen unchanged.
        QDirIterator it(sourcePath(QStringLiteral("scenes")), {QStringLiteral("*.json")}, QDir::Files,
                        QDirIterator::Subdirectories);
        int count = 0;
        while (it.hasNext()) {
            const QString original = it.next();
            if (scene::detectSceneKind(original.toStdString()) != scene::SceneKind::Tabletop) continue;
            SceneDocument bundled(SceneDocument::readFile(original), original);
            const QString copy = dir.filePath(QStringLiteral("copy.json"));
            bundled.save(copy);
            QVERIFY2(SceneDocument::readFile(copy) == bundled.scene(), qPrintable(original));
            ++count;
        }
        QVERIFY(count >= 6);
    }

    void saveFailureNamesTheFileAndKeepsTheDocumentModified() {
        SceneDocument doc(SceneDocument::readFile(pushCabinet()), pushCabinet());
        doc.addObject(geometry::ShapeKind::Box);
        try {
            doc.save(QStringLiteral("/nonexistent-folder/x.json"));
            QFAIL("saving into a missing folder succeeded");
        } catch (const scene::SceneError& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("/nonexistent-folder/x.json")), e.what());
        }
        QVERIFY(doc.isModified());
        QCOMPARE(doc.filePath(), pushCabinet());
    }

    void autosaveIsRecoveredAfterACrash() {
        for (const auto& r : hbf::gui::Autosave::pending()) hbf::gui::Autosave::discard(r);
        SceneDocument doc(SceneDocument::readFile(pushCabinet()), pushCabinet());
        hbf::gui::Autosave autosave;
        autosave.setDocument(&doc);
        autosave.saveNow();  // clean: nothing written
        QVERIFY(hbf::gui::Autosave::pending().isEmpty());
        doc.addObject(geometry::ShapeKind::Sphere);
        autosave.saveNow();
        QVERIFY(hbf::gui::Autosave::autosaveDirectory().startsWith(QDir::tempPath()));
        const auto pending = hbf::gui::Autosave::pending();
        QCOMPARE(pending.size(), 1);
        QCOMPARE(pending.front().originalFile, pushCabinet());
        std::unique_ptr<SceneDocument> recovered(hbf::gui::Autosave::recover(pending.front()));
        QVERIFY(recovered->scene() == doc.scene());
        QVERIFY(recovered->isModified());
        QCOMPARE(recovered->filePath(), pushCabinet());
        // Undoing back to the saved state removes the copy: nothing left to recover.
        doc.undoStack()->undo();
        QVERIFY(hbf::gui::Autosave::pending().isEmpty());
    }

    void windowOpensShowsLoaderErrorsAndAsksBeforeLosingChanges() {
        MainWindow window;
        QStringList errors;
        int asked = 0;
        QMessageBox::StandardButton answer = QMessageBox::Cancel;
        MainWindow::Prompts prompts;
        prompts.error = [&](const QString&, const QString& text) { errors << text; };
        prompts.unsavedChanges = [&](const QString&) {
            ++asked;
            return answer;
        };
        window.setPrompts(prompts);
        window.show();
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        QSignalSpy failed(&window, &MainWindow::openFailed);
        QVERIFY(window.openFile(pushCabinet()));
        QTRY_COMPARE(opened.count(), 1);
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("push_cabinet.json")));
        QVERIFY(!window.isWindowModified());
        QCOMPARE(window.recentFiles()->files().front(), QFileInfo(pushCabinet()).absoluteFilePath());

        // A broken file: its error, naming file:line, in a dialog and the log; the scene stays.
        const QString bad = sourcePath(QStringLiteral("tests/data/scenes/invalid/bad_id.json"));
        QVERIFY(window.openFile(bad));
        QTRY_COMPARE(failed.count(), 1);
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors.front().contains(QStringLiteral("bad_id.json:")), qPrintable(errors.front()));
        QVERIFY2(QRegularExpression(QStringLiteral("bad_id\\.json:\\d+:\\d+: ")).match(errors.front()).hasMatch(),
                 qPrintable(errors.front()));
        QVERIFY(window.logPanel()->text().contains(QStringLiteral("bad_id.json")));
        QCOMPARE(window.document()->filePath(), pushCabinet());

        // Unsaved changes: the modified marker, and a question before they are lost.
        window.document()->addObject(geometry::ShapeKind::Box);
        QVERIFY(window.isWindowModified());
        SceneDocument* before = window.document();
        answer = QMessageBox::Cancel;
        QVERIFY(!window.newScene());
        QCOMPARE(asked, 1);
        QCOMPARE(window.document(), before);
        answer = QMessageBox::Discard;
        QVERIFY(window.newScene());
        QCOMPARE(asked, 2);
        QVERIFY(window.document() != before);
        QVERIFY(!window.isWindowModified());
        QVERIFY(window.windowTitle().startsWith(QStringLiteral("untitled")));
        // Closing without changes does not ask.
        window.close();
        QCOMPARE(asked, 2);
    }

    void treeAndViewSelectionsFollowEachOther() {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(pushCabinet());
        QTRY_COMPARE(opened.count(), 1);
        SceneDocument* doc = window.document();
        // Tree -> document -> 3D view.
        const QModelIndex b = window.sceneTreeModel()->indexOf(EntityId::object("B"));
        window.sceneTree()->scrollTo(b);
        QTest::mouseClick(window.sceneTree()->viewport(), Qt::LeftButton, Qt::NoModifier,
                          window.sceneTree()->visualRect(b).center());
        QCOMPARE(doc->selection(), EntityId::object("B"));
        QCOMPARE(window.sceneView()->selectedEntity(), EntityId::object("B"));
        // 3D view click -> document -> tree.
        hbf::gui::SceneView* view = window.sceneView();
        QSignalSpy frames(view, &hbf::gui::SceneView::frameRendered);
        view->requestFrame();
        QTRY_VERIFY(frames.count() >= 1);
        const auto* a = doc->scene().findObject("A");
        const Eigen::Vector3d p = a->pose.isometry().translation();
        const QPoint at = view->project(osg::Vec3d(p.x(), p.y(), p.z())).toPoint();
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, at);
        QCOMPARE(doc->selection(), EntityId::object("A"));
        QCOMPARE(window.sceneTree()->currentIndex(), window.sceneTreeModel()->indexOf(EntityId::object("A")));
        // The Properties panel edits the selection; undo brings the old value back into the field.
        hbf::gui::PropertiesPanel* properties = window.propertiesPanel();
        QDoubleSpinBox* x = properties->field(QStringLiteral("x"));
        QVERIFY(x);
        QCOMPARE(x->value(), p.x());
        x->setValue(0.0);
        QCOMPARE(doc->scene().findObject("A")->pose.isometry().translation().x(), 0.0);
        QVERIFY(window.isWindowModified());
        window.action(QStringLiteral("editUndo"))->trigger();
        QCOMPARE(properties->field(QStringLiteral("x"))->value(), p.x());
        QVERIFY(!window.isWindowModified());
        properties->applyColor(QColor(0, 255, 0));
        QCOMPARE(doc->scene().findObject("A")->color.g, 1.0);
        // Menu actions: delete and duplicate act on the selection.
        window.action(QStringLiteral("editDuplicate"))->trigger();
        QCOMPARE(doc->selection(), EntityId::object("A_1"));
        window.action(QStringLiteral("editDelete"))->trigger();
        QVERIFY(!doc->scene().findObject("A_1"));
        QVERIFY(doc->selection().isEmpty());
        MainWindow::Prompts prompts;
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        window.setPrompts(prompts);
        window.close();
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    SceneDocumentTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "SceneDocumentTest.moc"
