// `hbf render FILE [--plan plan.json] --out DIR`: PNG images of a scene, or the frames of a plan's
// animation, drawn by the workbench's 3D view (docs/gui.md). Needs a display (xvfb-run is fine).
#include "Cli.h"
#include "Commands.h"

#include "PlanAnimation.h"
#include "SceneDocument.h"
#include "SceneRenderer.h"
#include "SceneView.h"
#include "SurfaceFormat.h"
#include "scene/SceneLoader.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QRegularExpression>

#include <cmath>
#include <memory>

namespace hbf::cli {

int runRender(int& argc, char** argv, const QStringList& args) {
    const QString cmd = QStringLiteral("render");
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Draw a scene, or the frames of a plan's animation, as PNG files with the workbench's 3D "
        "view. Without --plan: DIR/scene.png. With --plan: DIR/frame_00000.png, ... (the robot "
        "follows its trajectories, held objects the hand, pushed objects slide). Needs a display "
        "(run it under xvfb-run on a machine without one).\n"
        "Exit codes: 0 written, 2 bad input (no display, unreadable scene or plan, plan for "
        "another "
        "scene), 3 an image could not be written."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Tabletop scene file."),
                                 QStringLiteral("FILE"));
    const QCommandLineOption out(QStringList{QStringLiteral("out"), QStringLiteral("o")},
                                 QStringLiteral("Folder for the PNG files (created if needed)."),
                                 QStringLiteral("DIR"));
    const QCommandLineOption plan(
        QStringList{QStringLiteral("plan")},
        QStringLiteral("A plan file of FILE (hbf plan --out): render its animation."),
        QStringLiteral("plan.json"));
    const QCommandLineOption fps(QStringList{QStringLiteral("fps")},
                                 QStringLiteral("Frames per second of playback time (default 10)."),
                                 QStringLiteral("N"), QStringLiteral("10"));
    const QCommandLineOption at(
        QStringList{QStringLiteral("at")},
        QStringLiteral("Only the frame at this playback time (seconds), as DIR/frame.png."),
        QStringLiteral("SECONDS"));
    const QCommandLineOption size(QStringList{QStringLiteral("size")},
                                  QStringLiteral("Image size in pixels (default 1280x800)."),
                                  QStringLiteral("WxH"), QStringLiteral("1280x800"));
    parser.addOption(out);
    parser.addOption(plan);
    parser.addOption(fps);
    parser.addOption(at);
    parser.addOption(size);
    if (const auto done = parseArguments(parser, args, cmd)) return *done;
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) {
        printError(
            cmd,
            QStringLiteral("expected one FILE, got %1 (see hbf render --help)").arg(files.size()));
        return kExitBadInput;
    }
    if (!parser.isSet(out)) {
        printError(cmd, QStringLiteral("--out DIR is required"));
        return kExitBadInput;
    }
    const QString path = files.front();
    if (!QFileInfo::exists(path)) {
        printError(cmd, QStringLiteral("%1: no such file").arg(path));
        return kExitBadInput;
    }
    if (parser.isSet(plan) && !QFileInfo::exists(parser.value(plan))) {
        printError(cmd, QStringLiteral("%1: no such file").arg(parser.value(plan)));
        return kExitBadInput;
    }
    const auto rateArg =
        numberOption<double>(parser, fps, cmd, QStringLiteral("a frame rate in (0, 120]"),
                             [](double f) { return f > 0 && f <= 120; });
    if (!rateArg) return kExitBadInput;
    const double rate = *rateArg;
    double atTime = -1;
    if (parser.isSet(at)) {
        const auto t = numberOption<double>(parser, at, cmd, QStringLiteral("a time in seconds"),
                                            [](double s) { return !(s < 0); });
        if (!t) return kExitBadInput;
        atTime = *t;
        if (!parser.isSet(plan)) {
            printError(cmd, QStringLiteral("--at needs --plan"));
            return kExitBadInput;
        }
    }
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("^(\\d{2,5})x(\\d{2,5})$")).match(parser.value(size));
    if (!m.hasMatch()) {
        printError(cmd, QStringLiteral("--size: '%1' is not WIDTHxHEIGHT").arg(parser.value(size)));
        return kExitBadInput;
    }
    const QSize imageSize(m.captured(1).toInt(), m.captured(2).toInt());
    if (!haveDisplay()) {
        printError(cmd,
                   QStringLiteral("no display (DISPLAY is not set): rendering needs one; run it as "
                                  "xvfb-run -a hbf render ..."));
        return kExitBadInput;
    }
    std::shared_ptr<const scene::Scene> scene;
    try {
        if (scene::detectSceneKind(path.toStdString()) == scene::SceneKind::Blocksworld) {
            printError(
                cmd,
                QStringLiteral("%1: a blocksworld problem has no 3D scene to render").arg(path));
            return kExitBadInput;
        }
        scene = std::make_shared<const scene::Scene>(gui::SceneDocument::readFile(path));
    } catch (const std::exception& e) {
        printError(cmd, QString::fromUtf8(e.what()));
        return kExitBadInput;
    }

    gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    std::unique_ptr<gui::PlanAnimation> animation;
    if (parser.isSet(plan)) {
        try {
            animation =
                gui::loadPlanAnimation(scene, path.toStdString(), parser.value(plan).toStdString());
        } catch (const std::exception& e) {
            printError(cmd, QString::fromUtf8(e.what()));
            return kExitBadInput;
        }
    }
    const QString dir = parser.value(out);
    if (!QDir().mkpath(dir)) {
        printError(cmd, QStringLiteral("%1: cannot create the folder").arg(dir));
        return kExitInternalError;
    }
    gui::SceneView view;
    view.resize(imageSize);
    view.show();
    gui::SceneRenderer renderer;
    view.setContent(renderer.build(*scene));
    view.fitToScene();
    QApplication::processEvents();
    auto save = [&](const QString& name) {
        const QImage image = view.grabFramebuffer();
        const QString file = QDir(dir).filePath(name);
        if (image.isNull() || !image.save(file, "PNG")) {
            printError(cmd, QStringLiteral("%1: cannot write the image").arg(file));
            return false;
        }
        return true;
    };
    if (!animation) {
        if (!save(QStringLiteral("scene.png"))) return kExitInternalError;
        printOut(QStringLiteral("%1\n").arg(QDir(dir).filePath(QStringLiteral("scene.png"))));
        return kExitOk;
    }
    gui::PlaybackLayer layer(*animation);
    view.addLayer(layer.node());
    view.setHiddenEntityPrefixes({QStringLiteral("robot"), QStringLiteral("object/")});
    if (atTime >= 0) {
        layer.apply(animation->frameAt(atTime));
        if (!save(QStringLiteral("frame.png"))) return kExitInternalError;
        printOut(QStringLiteral("%1\n").arg(QDir(dir).filePath(QStringLiteral("frame.png"))));
        return kExitOk;
    }
    const int count = static_cast<int>(std::floor(animation->duration() * rate + 1e-9)) + 1;
    for (int k = 0; k < count; ++k) {
        layer.apply(animation->frameAt(k / rate));
        if (!save(QStringLiteral("frame_%1.png").arg(k, 5, 10, QLatin1Char('0'))))
            return kExitInternalError;
    }
    printOut(QStringLiteral("%1 frames (%2 s of plan at %3 fps) written to %4\n")
                 .arg(count)
                 .arg(animation->duration(), 0, 'f', 2)
                 .arg(rate)
                 .arg(dir));
    return kExitOk;
}

}  // namespace hbf::cli
