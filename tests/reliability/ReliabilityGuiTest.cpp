// The window's side of issue 7 (docs/reliability.md): File > Open shows the loader's own error for
// every file of the invalid-input corpus (and keeps the current scene); an autosaved edit survives
// a SIGKILL of the process that made it and is recovered exactly.
#include "Autosave.h"
#include "AutosaveHelper.h"
#include "EntityId.h"
#include "MainWindow.h"
#include "PlannerPanel.h"
#include "PlannerRunner.h"
#include "SceneDocument.h"
#include "scene/SceneWriter.h"

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>
#include <map>
#include <random>
#include <thread>

using namespace hbf::gui;

namespace {
// H_0 does not solve p6 (docs/benchmarks.md): with it a run on p6 lasts until it is cancelled or
// its time limit (H_FF solves p6 in well under a second now).
void chooseHeuristicZero(hbf::gui::PlannerPanel* panel) {
    auto* box = panel->findChild<QComboBox*>(QStringLiteral("plannerHeuristic"));
    QVERIFY(box);
    box->setCurrentIndex(box->findData(int(hbf::planner::HeuristicKind::Zero)));
    QCOMPARE(panel->options().heuristic, hbf::planner::HeuristicKind::Zero);
}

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

    // SIGKILL at random instants across a sequence of autosaves (hbf_autosave_helper --loop forks a
    // saver child that saves generation after generation, and kills it when the test says):
    // whatever the instant, what is left is no copy (killed before the first save completed) or
    // exactly one copy naming the original file and holding exactly one generation's edit, never
    // older than the last save that had returned; nothing else is left but hidden temporaries of
    // the atomic write. HBF_AUTOSAVE_KILLS sets the count (default 60).
    void autosaveSurvivesSigkillAtRandomInstants() {
        const QString scenePath = source(QStringLiteral("scenes/examples/push_cabinet.json"));
        const int kills = qEnvironmentVariableIntValue("HBF_AUTOSAVE_KILLS") > 0
                              ? qEnvironmentVariableIntValue("HBF_AUTOSAVE_KILLS")
                              : 60;
        const auto clean = [] { QDir(Autosave::autosaveDirectory()).removeRecursively(); };
        clean();
        QProcess helper;
        helper.setProgram(QStringLiteral(HBF_AUTOSAVE_HELPER));
        helper.setArguments({scenePath, QStringLiteral("--loop")});
        helper.start();
        QVERIFY(helper.waitForStarted(5000));
        const auto reply = [&helper](const QByteArray& command) {
            if (!command.isEmpty()) {
                helper.write(command + '\n');
                helper.waitForBytesWritten(5000);
            }
            while (!helper.canReadLine()) {
                if (!helper.waitForReadyRead(20000)) return QByteArray("(no answer)");
            }
            return helper.readLine().trimmed();
        };
        QCOMPARE(reply(QByteArray()), QByteArray("ready"));

        // The pace of the sequence: the time from the fork until 5 saves have returned (the first
        // one, in a fresh child, costs more than the later ones). Kill uniformly within that time
        // (and 20 % more), so the instants fall before the first save and in every phase of the
        // first few.
        const QByteArray timed = reply("time 5");
        QVERIFY2(timed.startsWith("timed "), timed.constData());
        const double windowUs = 1.2 * timed.mid(6).toDouble() / 1e3;
        clean();

        std::mt19937 rng(7);
        std::uniform_real_distribution<double> instant(0, windowUs);
        std::map<int, int> byCompleted;  // saves returned before the kill -> kills
        int newerThanReported = 0;
        QElapsedTimer total;
        total.start();
        for (int k = 0; k < kills; ++k) {
            const QByteArray answer = reply("kill " + QByteArray::number(qint64(instant(rng))));
            QVERIFY2(answer.startsWith("killed "), answer.constData());
            const int reported = answer.mid(7).toInt();
            ++byCompleted[std::min(reported, 5)];

            const QList<Autosave::Recovery> pending = Autosave::pending();
            QVERIFY2(pending.size() <= 1, qPrintable(QString::number(pending.size())));
            if (reported > 0) QCOMPARE(pending.size(), 1);
            for (const QString& entry :
                 QDir(Autosave::autosaveDirectory()).entryList(QDir::Files | QDir::Hidden)) {
                const bool copy = !pending.isEmpty() &&
                                  entry == QFileInfo(pending.front().autosaveFile).fileName();
                QVERIFY2(copy || (entry.startsWith(QLatin1Char('.')) && entry.contains(".tmp-")),
                         qPrintable(entry));
            }
            if (!pending.isEmpty()) {
                QCOMPARE(pending.front().originalFile, scenePath);
                std::unique_ptr<SceneDocument> recovered(Autosave::recover(pending.front()));
                QVERIFY(recovered->isModified());
                const auto* a = recovered->scene().findObject("A");
                QVERIFY(a != nullptr);
                const int generation = hbf::test::generationOf(a->pose.xyz().x());
                // The save in progress at the kill may have been renamed into place unreported.
                QVERIFY2(generation == reported || generation == reported + 1,
                         qPrintable(QStringLiteral("generation %1, reported %2")
                                        .arg(generation)
                                        .arg(reported)));
                if (generation > reported) ++newerThanReported;
                SceneDocument expected(SceneDocument::readFile(scenePath), scenePath);
                QVERIFY(expected.renameEntity(EntityId::object("B"), QStringLiteral("B_moved")));
                QVERIFY(expected.setPose(EntityId::object("A"),
                                         hbf::test::generationPosition(generation),
                                         Eigen::Vector3d(0, 0, 0.3)));
                QCOMPARE(QString::fromStdString(hbf::scene::serializeScene(recovered->scene())),
                         QString::fromStdString(hbf::scene::serializeScene(expected.scene())));
            }
            clean();
        }
        helper.closeWriteChannel();
        QVERIFY(helper.waitForFinished(5000));
        QString histogram;
        for (const auto& [saves, count] : byCompleted) {
            histogram +=
                QStringLiteral(" %1%2:%3").arg(saves).arg(saves == 5 ? "+" : "").arg(count);
        }
        qInfo(
            "%d SIGKILLs in %lld ms (instants uniform over %.2f ms after the fork); kills by saves "
            "returned before the kill:%s; copy one newer than that: %d",
            kills, static_cast<long long>(total.elapsed()), windowUs / 1e3, qPrintable(histogram),
            newerThanReported);
        QVERIFY2(kills < 20 || (byCompleted.count(0) > 0 && byCompleted.size() >= 3),
                 "the instants did not spread over the sequence");
    }

    // Copies written by the older two-file format (NAME.json + NAME.json.origin) are still
    // recovered; a NAME.json whose .origin was never written is offered as an untitled scene.
    void autosaveRecoversOldFormatCopies() {
        QDir(Autosave::autosaveDirectory()).removeRecursively();
        QVERIFY(QDir().mkpath(Autosave::autosaveDirectory()));
        const QString scenePath = source(QStringLiteral("scenes/examples/push_cabinet.json"));
        SceneDocument document(SceneDocument::readFile(scenePath), scenePath);
        QVERIFY(document.renameEntity(EntityId::object("B"), QStringLiteral("B_old")));
        const QByteArray text =
            QByteArray::fromStdString(hbf::scene::serializeScene(document.scene()));
        const QString dir = Autosave::autosaveDirectory() + QLatin1Char('/');
        const auto write = [](const QString& path, const QByteArray& bytes) {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            QCOMPARE(f.write(bytes), bytes.size());
        };
        write(dir + QStringLiteral("push_cabinet-0123456789ab.json"), text);
        write(dir + QStringLiteral("push_cabinet-0123456789ab.json.origin"),
              (scenePath + QLatin1Char('\n') +
               QString::fromStdString(document.scene().baseDir.string()) + QLatin1Char('\n'))
                  .toUtf8());
        write(dir + QStringLiteral("untitled-ba9876543210.json"), text);
        // A damaged new-format copy (no header) is ignored, not offered.
        write(dir + QStringLiteral("damaged-000000000000.hbf-autosave"), text);
        const QList<Autosave::Recovery> pending = Autosave::pending();
        QCOMPARE(pending.size(), 2);
        int withOrigin = 0;
        for (const Autosave::Recovery& r : pending) {
            std::unique_ptr<SceneDocument> recovered(Autosave::recover(r));
            QVERIFY(recovered->scene() == document.scene());
            if (r.originalFile == scenePath) {
                ++withOrigin;
                QCOMPARE(recovered->filePath(), scenePath);
            } else {
                QVERIFY(r.originalFile.isEmpty());
                QVERIFY(recovered->filePath().isEmpty());
            }
            Autosave::discard(r);
        }
        QCOMPARE(withOrigin, 1);
        QVERIFY(Autosave::pending().isEmpty());
        QCOMPARE(QDir(Autosave::autosaveDirectory()).entryList(QDir::Files),
                 QStringList{QStringLiteral("damaged-000000000000.hbf-autosave")});
        QDir(Autosave::autosaveDirectory()).removeRecursively();
    }

    // The one-file format: header fields survive paths with spaces, newlines and non-ASCII.
    void autosaveHeaderRoundTrips() {
        const QString origin = QStringLiteral("/tmp/a b\nc/sc\u00e8ne %41.json");
        const QString base = QStringLiteral("/tmp/a b\nc");
        const QByteArray bytes = Autosave::encode(origin, base, "{\"version\": 1}\n");
        QString o, b;
        qsizetype offset = -1;
        QVERIFY(Autosave::decodeHeader(bytes, &o, &b, &offset));
        QCOMPARE(o, origin);
        QCOMPARE(b, base);
        QCOMPARE(bytes.mid(offset), QByteArray("{\"version\": 1}\n"));
        QVERIFY(!Autosave::decodeHeader(bytes.left(offset - 1), &o, &b, &offset));
        QVERIFY(!Autosave::decodeHeader(QByteArray("{}"), &o, &b, &offset));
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
        chooseHeuristicZero(window->plannerPanel());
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
    // On /dev/shm when there is one (as CrashSafeSaveTest): what a killed process leaves does not
    // depend on the file system, and ext4's fsyncs under a loaded machine would make the kill
    // test slow and its pace erratic.
    QTemporaryDir home(QDir(QStringLiteral("/dev/shm")).exists()
                           ? QStringLiteral("/dev/shm/hbf-reliability-gui-XXXXXX")
                           : QDir::tempPath() + QStringLiteral("/hbf-reliability-gui-XXXXXX"));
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
