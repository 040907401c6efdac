#include "Cli.h"
#include "Commands.h"

#include "MainWindow.h"
#include "SurfaceFormat.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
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
    if (!parser.parse(args)) {
        printError(QStringLiteral("gui"), parser.errorText());
        return kExitBadInput;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        printOut(parser.helpText());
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
    window.setScenePath(path);
    window.show();
    int status = kExitOk;
    if (parser.isSet(screenshot)) {
        const QString out = parser.value(screenshot);
        // Wait for the 3D view's first frame, then grab the whole window (the GL view included).
        QObject::connect(window.sceneView(), &hbf::gui::SceneView::frameRendered, &window, [&window, out, &status] {
            QTimer::singleShot(200, &window, [&window, out, &status] {
                if (!window.grab().save(out, "PNG")) {
                    printError(QStringLiteral("gui"), QStringLiteral("%1: cannot write the screenshot").arg(out));
                    status = kExitBadInput;
                }
                QApplication::quit();
            });
        }, Qt::SingleShotConnection);
    }
    const int code = QApplication::exec();
    return code != 0 ? code : status;
}

}  // namespace hbf::cli
