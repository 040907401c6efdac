// The Planner dock's parameter editor (ParamEditor): generated from the declaration, checked
// against it, changed values marked and reset, locked during a run, kept in the app settings, and
// passed into the run as `hbf plan --set` passes them (same settings and seed, same plan).
#include "MainWindow.h"
#include "ParamEditor.h"
#include "PlannerPanel.h"
#include "Settings.h"
#include "SurfaceFormat.h"
#include "planio/ParamCatalogue.h"
#include "planio/PlanExport.h"
#include "planio/ProblemFile.h"
#include "planner/Planner.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QToolButton>
#include <QTreeWidget>
#include <QtTest>

using hbf::gui::MainWindow;
using hbf::gui::ParamEditor;

namespace {

const QString kP4 = QStringLiteral(HBF_SOURCE_DIR "/scenes/paper/p4_stacking.json");

// The headless plan of `hbf plan FILE --seed N --set ...` (app/PlanCommand.cpp's steps).
hbf::planio::PlanFile headlessPlan(const QString& file, std::uint64_t seed,
                                   const QStringList& sets) {
    hbf::ParamSet params = hbf::planio::allParams();
    hbf::planner::PlannerOptions options;
    options.seed = seed;
    hbf::planio::ParamSettings settings;
    for (const QString& s : sets) {
        const auto error = params.assign(s.toStdString());
        if (error) qFatal("%s", error->c_str());
        const std::string name = s.section(QLatin1Char('='), 0, 0).toStdString();
        settings.emplace_back(name, params.value(name));
        if (name.rfind("search.", 0) == 0) (void)options.set(name, params.value(name));
    }
    const hbf::planio::LoadedProblem loaded =
        hbf::planio::loadProblemFile(file.toStdString(), settings);
    hbf::planner::Control control;
    control.setTimeLimit(60);
    const hbf::planner::Result r = hbf::planner::Planner(options).solve(*loaded.problem, control);
    if (!r.solved()) qFatal("the headless run did not solve");
    return hbf::planio::exportPlan(*loaded.problem, r, options, {}, loaded.world());
}

}  // namespace

class ParamEditorTest : public QObject {
    Q_OBJECT

  private slots:
    void init() {
        ParamEditor editor;
        editor.resetAll();  // the settings are shared by every test of this process
    }

    void everyDeclaredParameterIsARowUnderItsPrefix() {
        ParamEditor editor;
        const hbf::ParamSet all = hbf::planio::allParams();
        QCOMPARE(editor.tree()->topLevelItemCount(), 2);
        QCOMPARE(editor.tree()->topLevelItem(0)->text(0), QStringLiteral("search.*"));
        QCOMPARE(editor.tree()->topLevelItem(1)->text(0), QStringLiteral("manip.*"));
        int rows = 0;
        for (int g = 0; g < editor.tree()->topLevelItemCount(); ++g)
            rows += editor.tree()->topLevelItem(g)->childCount();
        QCOMPARE(rows, int(all.specs().size()));
        for (const hbf::ParamSpec& spec : all.specs()) {
            QTreeWidgetItem* row = editor.row(spec.name);
            QVERIFY2(row, spec.name.c_str());
            QVERIFY(row->toolTip(ParamEditor::NameColumn)
                        .contains(QString::fromStdString(spec.description)));
            QCOMPARE(row->text(ParamEditor::UnitColumn), QString::fromStdString(spec.unit));
            QCOMPARE(row->text(ParamEditor::RangeColumn),
                     QString::fromStdString(hbf::ParamSet::rangeText(spec)));
            if (spec.type != hbf::ParamType::Boolean) {
                QCOMPARE(row->text(ParamEditor::ValueColumn),
                         QString::fromStdString(editor.defaults().format(spec.name)));
            }
            QVERIFY(!editor.isChanged(spec.name));
        }
        // The tabletop preset is the default a row compares against: greedy growth on.
        QVERIFY(editor.defaults().flag("search.greedy_growth"));
        QCOMPARE(editor.row("search.greedy_growth")->checkState(ParamEditor::ValueColumn),
                 Qt::Checked);
        // A blocksworld problem's preset is the declared defaults: the unchanged row follows it.
        editor.setBaseline(hbf::planio::runParams(hbf::scene::SceneKind::Blocksworld, {}));
        QVERIFY(!editor.params().flag("search.greedy_growth"));
        QVERIFY(!editor.isChanged("search.greedy_growth"));
    }

    void aBadValueIsRedWithTheReasonAndNotApplied() {
        ParamEditor editor;
        QSignalSpy changed(&editor, &ParamEditor::changed);
        // Typed into the cell, as a user does.
        QTreeWidgetItem* row = editor.row("manip.ik.restarts");
        row->setText(ParamEditor::ValueColumn, QStringLiteral("0"));
        QVERIFY(editor.error("manip.ik.restarts")
                    .contains(QStringLiteral("must be an integer in [1, 1000]")));
        QCOMPARE(row->background(ParamEditor::ValueColumn).color(), QColor(255, 190, 190));
        QCOMPARE(row->toolTip(ParamEditor::ValueColumn), editor.error("manip.ik.restarts"));
        QCOMPARE(row->text(ParamEditor::ValueColumn), QStringLiteral("0"));  // kept, in red
        QCOMPARE(editor.params().integer("manip.ik.restarts"), std::int64_t(12));
        QCOMPARE(changed.count(), 0);
        // Not a number, not an integer: refused with the reason too.
        QVERIFY(editor.setValue("manip.ik.restarts", QStringLiteral("twelve")).has_value());
        QVERIFY(editor.setValue("manip.ik.restarts", QStringLiteral("2.5")).has_value());
        QCOMPARE(editor.params().integer("manip.ik.restarts"), std::int64_t(12));
        // A good value clears the red.
        QVERIFY(!editor.setValue("manip.ik.restarts", QStringLiteral("20")).has_value());
        QVERIFY(editor.error("manip.ik.restarts").isEmpty());
        QCOMPARE(row->background(ParamEditor::ValueColumn).style(), Qt::NoBrush);
        QCOMPARE(editor.params().integer("manip.ik.restarts"), std::int64_t(20));
        QCOMPARE(changed.count(), 1);
    }

    void changedValuesAreBoldWithAReset() {
        ParamEditor editor;
        QTreeWidgetItem* row = editor.row("manip.placement.relocation_radius");
        QVERIFY(!row->font(ParamEditor::NameColumn).bold());
        QVERIFY(!editor.resetButton("manip.placement.relocation_radius")->isEnabled());
        QVERIFY(!editor.setValue("manip.placement.relocation_radius", QStringLiteral("0.5")));
        QVERIFY(row->font(ParamEditor::NameColumn).bold());
        QVERIFY(row->font(ParamEditor::ValueColumn).bold());
        QVERIFY(editor.resetButton("manip.placement.relocation_radius")->isEnabled());
        // A boolean is a check box.
        QTreeWidgetItem* greedy = editor.row("search.greedy_growth");
        greedy->setCheckState(ParamEditor::ValueColumn, Qt::Unchecked);
        QVERIFY(!editor.params().flag("search.greedy_growth"));
        QVERIFY(greedy->font(ParamEditor::NameColumn).bold());
        // The window sets the open problem's baseline again after every edit: a changed value stays.
        editor.setBaseline(hbf::planio::runParams(hbf::scene::SceneKind::Tabletop, {}));
        QVERIFY(!editor.params().flag("search.greedy_growth"));
        QVERIFY(editor.isChanged("search.greedy_growth"));
        QCOMPARE(editor.setArguments(),
                 QStringList({QStringLiteral("search.greedy_growth=false"),
                              QStringLiteral("manip.placement.relocation_radius=0.5")}));
        // Its search value goes into the run's options, the way --set puts it there.
        hbf::planner::PlannerOptions options;
        editor.applySearchOptions(options);
        QCOMPARE(options.explicitValue("search.greedy_growth"), std::optional<double>(0.0));
        // Every search value is set, the unchanged ones at their (baseline) value.
        QCOMPARE(options.explicitValue("search.regeneration_penalty"),
                 std::optional<double>(editor.defaults().value("search.regeneration_penalty")));

        editor.resetButton("manip.placement.relocation_radius")->click();
        QCOMPARE(editor.params().real("manip.placement.relocation_radius"), 0.35);
        QVERIFY(!row->font(ParamEditor::NameColumn).bold());
        editor.findChild<QPushButton*>(QStringLiteral("paramResetAll"))->click();
        QVERIFY(editor.params().flag("search.greedy_growth"));
        QVERIFY(editor.setArguments().isEmpty());
    }

    void theScenesParametersAreTheBaseline() {
        ParamEditor editor;
        editor.resetAll();
        hbf::scene::PlannerSettings block;
        block.setParam("manip.ik.restarts", 7.0);
        editor.setBaseline(hbf::planio::runParams(hbf::scene::SceneKind::Tabletop, block));
        // The scene's value is the default, not a change of the user's.
        QCOMPARE(editor.params().integer("manip.ik.restarts"), std::int64_t(7));
        QVERIFY(!editor.isChanged("manip.ik.restarts"));
        QVERIFY(editor.settings().empty());
        QVERIFY(!editor.setValue("manip.ik.restarts", QStringLiteral("9")));
        const std::vector<std::pair<std::string, double>> nine{{"manip.ik.restarts", 9.0}};
        QCOMPARE(editor.settings(), nine);
        // Another baseline (the scene edited) keeps the user's value.
        block.setParam("manip.ik.restarts", 5.0);
        editor.setBaseline(hbf::planio::runParams(hbf::scene::SceneKind::Tabletop, block));
        QCOMPARE(editor.settings(), nine);
        editor.resetAll();
        QCOMPARE(editor.params().integer("manip.ik.restarts"), std::int64_t(5));
    }

    void valuesPersistInTheAppSettings() {
        {
            ParamEditor editor;
            QVERIFY(!editor.setValue("manip.ik.restarts", QStringLiteral("30")));
        }
        {
            ParamEditor again;
            QCOMPARE(again.params().integer("manip.ik.restarts"), std::int64_t(30));
            QVERIFY(again.isChanged("manip.ik.restarts"));
        }
        // A stored value that no longer fits the declaration is dropped, with a message.
        hbf::gui::openSettings()->setValue(QStringLiteral("plannerParameters/manip.ik.restarts"),
                                           QStringLiteral("0"));
        ParamEditor third;
        QSignalSpy messages(&third, &ParamEditor::message);
        QTRY_COMPARE(messages.count(), 1);
        QVERIFY(messages.front().front().toString().contains(QStringLiteral("manip.ik.restarts")));
        QCOMPARE(third.params().integer("manip.ik.restarts"), std::int64_t(12));
        QVERIFY(!hbf::gui::openSettings()->contains(
            QStringLiteral("plannerParameters/manip.ik.restarts")));
    }

    // An opened scene's planner block sets the dock as `hbf plan` reads it: the typed settings
    // become the dock's values, the parameters the editor's baseline (not the user's changes).
    void anOpenedScenesPlannerBlockSetsTheDock() {
        QFile in(kP4);
        QVERIFY(in.open(QIODevice::ReadOnly));
        QByteArray text = in.readAll();
        const int end = text.lastIndexOf('}');
        text = text.left(end) +
               ",\n\"planner\": {\"heuristic\": \"zero\", \"seed\": 7, \"timeout_s\": 12, "
               "\"params\": {\"manip.ik.restarts\": 9}}\n}\n";
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p4_block.json"));
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(text);
        out.close();
        // The scene's relative paths (none in p4: a built-in robot) would resolve from dir.
        MainWindow window;
        window.show();
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(path);
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        hbf::gui::PlannerPanel* planner = window.plannerPanel();
        QCOMPARE(planner->options().heuristic, hbf::planner::HeuristicKind::Zero);
        QCOMPARE(planner->options().seed, std::uint64_t(7));
        QCOMPARE(planner->findChild<QDoubleSpinBox*>(QStringLiteral("plannerTimeLimit"))->value(),
                 12.0);
        ParamEditor* editor = planner->paramEditor();
        editor->resetAll();  // the app settings are shared by every test of this process
        QCOMPARE(editor->params().integer("manip.ik.restarts"), std::int64_t(9));
        QVERIFY(!editor->isChanged("manip.ik.restarts"));
        QVERIFY(editor->settings().empty());
    }

    // Same settings and seed in the window and in `hbf plan --set`: the same plan; and the setting
    // reaches the run (the plan differs from the default's).
    void theWindowPlansAsHbfPlanSetDoes() {
        MainWindow window;
        window.show();
        QSignalSpy opened(&window, &MainWindow::documentOpened);
        window.openFile(kP4);
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 10000);
        hbf::gui::PlannerPanel* planner = window.plannerPanel();
        ParamEditor* editor = planner->paramEditor();
        QVERIFY(editor);
        QVERIFY(!editor->setValue("manip.placement.relocation_radius", QStringLiteral("0.5")));
        const QStringList sets = editor->setArguments();
        QCOMPARE(sets, QStringList(QStringLiteral("manip.placement.relocation_radius=0.5")));
        QSpinBox* seedBox = planner->findChild<QSpinBox*>(QStringLiteral("plannerSeed"));
        for (std::uint64_t seed : {1, 2}) {
            seedBox->setValue(int(seed));
            QSignalSpy finished(planner, &hbf::gui::PlannerPanel::finished);
            planner->run();
            QVERIFY(editor->isLocked());
            QVERIFY(editor->setValue("manip.ik.restarts", QStringLiteral("5")).has_value());
            QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
            QVERIFY(!editor->isLocked());
            const auto gui = finished.front().front().value<hbf::planner::Result>();
            QVERIFY(gui.solved());
            // Exported through the headless problem, so both plans are files of the same kind.
            const auto loaded =
                hbf::planio::loadProblemFile(kP4.toStdString(), planner->paramEditor()->settings());
            const auto fromGui = hbf::planio::exportPlan(*loaded.problem, gui,
                                                         planner->runOptions(), {}, loaded.world());
            const auto headless = headlessPlan(kP4, seed, sets);
            QCOMPARE(fromGui.actions.size(), headless.actions.size());
            QVERIFY2(fromGui.actions == headless.actions,
                     qPrintable(QStringLiteral("seed %1").arg(seed)));
            const auto plain = headlessPlan(kP4, seed, {});
            QVERIFY2(!(plain.actions == headless.actions),
                     "the setting should change p4's plan on these seeds");
        }
        editor->resetAll();
    }
};

int main(int argc, char** argv) {
    hbf::gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    ParamEditorTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "ParamEditorTest.moc"
