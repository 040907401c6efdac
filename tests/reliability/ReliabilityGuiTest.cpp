// The window's side of issue 7 (docs/reliability.md): File > Open shows the loader's own error for
// every file of the invalid-input corpus (and keeps the current scene); an autosaved edit survives
// a SIGKILL of the process that made it and is recovered exactly.
#include "Autosave.h"
#include "EntityId.h"
#include "MainWindow.h"
#include "PlannerPanel.h"
#include "PlannerRunner.h"
#include "SceneDocument.h"
#include "scene/SceneWriter.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>

using namespace hbf::gui;

namespace {
QString source(const QString& relative) {
    return QStringLiteral(HBF_SOURCE_DIR "/") + relative;
}
}  // namespace

class ReliabilityGuiTest : public QObject {
    Q_OBJECT
  private slots:
    void openDialogShowsTheLoadersError_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("expected");
        const QString bad = QStringLiteral("tests/data/scenes/invalid/");
        const auto row = [&](const char* name, const char* expected) {
            QTest::newRow(name) << source(bad + QLatin1String(name) + QStringLiteral(".json"))
                                << QString::fromUtf8(expected);
        };
        row("nan", "nan.json:14:88: objects[1].pose.xyz[0]: ");
        row("infinity", "infinity.json:14:93: objects[1].pose.xyz[1]: ");
        row("zero_quaternion", "zero_quaternion.json:14:112: objects[1].pose.quat: ");
        row("negative_size", "negative_size.json:15:57: objects[2].shape.size[1]: ");
        row("nan_size", "nan_size.json:6:75: fixtures[0].shape.size[1]: ");
        row("huge_extent", "huge_extent.json:14:88: objects[1].pose.xyz[0]: ");
        row("huge_size", "huge_size.json:6:75: fixtures[0].shape.size[1]: ");
        row("duplicate_id", "duplicate_id.json:15:12: objects[2].id: ");
        row("unknown_key", "(did you mean 'color'?)");
        row("unknown_object", "unknown_object.json:17:44: goal[0].object: ");
        row("unknown_region", "(did you mean 'goal_area'?)");
        row("missing_mesh", "missing_mesh.json:15:51: objects[2].shape.path: ");
        row("mesh_escapes_folder", "leads outside the scene's folder");
        row("deep_nesting", "nesting deeper than 64 levels");
        QTest::newRow("mesh_crashes_importer")
            << source(QStringLiteral("tests/data/mesh_crashers/ply_header/scene.json"))
            << QStringLiteral("the importer crashed reading this file");
        // Too big to commit: made here. 10,000 levels of nesting, and a 100 MB (sparse) file.
        const QString deep = scratch_.filePath(QStringLiteral("deep_nesting_10000.json"));
        QFile d(deep);
        QVERIFY(d.open(QIODevice::WriteOnly));
        d.write("{\n  \"version\": 1,\n  \"name\": " + QByteArray(10000, '[') +
                QByteArray(10000, ']') + "\n}\n");
        d.close();
        QTest::newRow("deep_nesting_10000")
            << deep << QStringLiteral("deep_nesting_10000.json:3:74: name[0][0]");
        const QString huge = scratch_.filePath(QStringLiteral("huge_100mb.json"));
        QFile h(huge);
        QVERIFY(h.open(QIODevice::WriteOnly) && h.resize(100 * 1024 * 1024));
        h.close();
        QTest::newRow("huge_100mb")
            << huge
            << QStringLiteral("huge_100mb.json: file too large (104857600 bytes; the limit is");
    }
    void openDialogShowsTheLoadersError() {
        QFETCH(QString, file);
        QFETCH(QString, expected);
        MainWindow window;
        QStringList shown;
        MainWindow::Prompts prompts;
        prompts.error = [&](const QString&, const QString& text) { shown << text; };
        window.setPrompts(prompts);
        const QString before =
            QString::fromStdString(hbf::scene::serializeScene(window.document()->scene()));
        QSignalSpy failed(&window, &MainWindow::openFailed);
        QVERIFY(window.openFile(file));
        QTRY_COMPARE_WITH_TIMEOUT(failed.count(), 1, 10000);
        const QString message = failed.at(0).at(1).toString();
        QVERIFY2(message.contains(expected), qPrintable(message));
        QCOMPARE(shown, QStringList{message});
        // The current scene stays.
        QCOMPARE(QString::fromStdString(hbf::scene::serializeScene(window.document()->scene())),
                 before);
    }

    void autosaveRecoversTheExactEditAfterSigkill() {
        const QString scenePath = source(QStringLiteral("scenes/examples/push_cabinet.json"));
        QProcess helper;
        helper.setProgram(QStringLiteral(HBF_AUTOSAVE_HELPER));
        helper.setArguments({scenePath});
        helper.start();
        QVERIFY(helper.waitForStarted(5000));
        QTRY_VERIFY_WITH_TIMEOUT(helper.canReadLine(), 20000);
        const QString line = QString::fromUtf8(helper.readLine()).trimmed();
        QVERIFY2(line.startsWith(QStringLiteral("autosaved /")), qPrintable(line));
        ::kill(static_cast<pid_t>(helper.processId()), SIGKILL);
        QVERIFY(helper.waitForFinished(5000));
        QCOMPARE(helper.exitStatus(), QProcess::CrashExit);

        // What the edit should give, made here the same way.
        SceneDocument expected(SceneDocument::readFile(scenePath), scenePath);
        QVERIFY(expected.setPose(EntityId::object("A"), Eigen::Vector3d(0.123456789, -0.0625, 0.8),
                                 Eigen::Vector3d(0, 0, 0.3)));
        QVERIFY(expected.renameEntity(EntityId::object("B"), QStringLiteral("B_moved")));

        const QList<Autosave::Recovery> pending = Autosave::pending();
        QCOMPARE(pending.size(), 1);
        QCOMPARE(pending.front().originalFile, scenePath);
        std::unique_ptr<SceneDocument> recovered(Autosave::recover(pending.front()));
        QVERIFY(recovered->isModified());
        QCOMPARE(recovered->filePath(), scenePath);
        QCOMPARE(QString::fromStdString(hbf::scene::serializeScene(recovered->scene())),
                 QString::fromStdString(hbf::scene::serializeScene(expected.scene())));
        Autosave::discard(pending.front());
        QVERIFY(Autosave::pending().isEmpty());
    }

    // Closing the window while the planner runs on p6 (sampling, IK, motion planning): from
    // close() to the window's destructor returning, the worker thread joined, within 1 s.
    void closingMidRunReturnsWithinOneSecond() {
        auto* window = new MainWindow;
        MainWindow::Prompts prompts;
        prompts.unsavedChanges = [](const QString&) { return QMessageBox::Discard; };
        prompts.error = [](const QString&, const QString& text) { qWarning() << text; };
        window->setPrompts(prompts);
        QSignalSpy opened(window, &MainWindow::documentOpened);
        QVERIFY(window->openFile(source(QStringLiteral("scenes/paper/p6_separate.json"))));
        QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 20000);
        QVERIFY(window->plannerPanel()->hasProblem());
        window->plannerPanel()->run();
        QTRY_VERIFY_WITH_TIMEOUT(window->plannerPanel()->runner()->isActive(), 5000);
        QTest::qWait(1500);
        QVERIFY2(window->plannerPanel()->runner()->isActive(), "the run ended before the close");
        QElapsedTimer timer;
        timer.start();
        QVERIFY(window->close());
        delete window;
        const qint64 ms = timer.elapsed();
        qInfo("closed mid-run in %lld ms", static_cast<long long>(ms));
        QVERIFY2(ms < 1000, qPrintable(QStringLiteral("%1 ms").arg(ms)));
    }

  private:
    QTemporaryDir scratch_;
};

int main(int argc, char** argv) {
    // Settings and autosaves in a folder of this run, shared with the helper process (the
    // per-process isolation of HBF_SETTINGS_ISOLATED would hide the helper's copy).
    QTemporaryDir home;
    qputenv("XDG_DATA_HOME", home.filePath(QStringLiteral("data")).toLocal8Bit());
    qputenv("XDG_CONFIG_HOME", home.filePath(QStringLiteral("config")).toLocal8Bit());
    qunsetenv("HBF_SETTINGS_ISOLATED");
    QApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("hbf"));
    QCoreApplication::setOrganizationName(QStringLiteral("HBF Workbench"));
    ReliabilityGuiTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "ReliabilityGuiTest.moc"
