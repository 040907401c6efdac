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
#include <optional>

namespace hbf::cli {
namespace {

const QString kCommand = QStringLiteral("render");
const QString kDescription = QStringLiteral(
    "Draw a scene, or the frames of a plan's animation, as PNG files with the workbench's 3D view. "
    "Without --plan: DIR/scene.png. With --plan: DIR/frame_00000.png, ... (the robot follows its "
    "trajectories, held objects the hand, pushed objects slide). Needs a display (run it under "
    "xvfb-run on a machine without one).\n"
    "Exit codes: 0 written, 2 bad input (no display, unreadable scene or plan, plan for another "
    "scene), 3 an image could not be written.");

// What the command line asks `hbf render` to do, every value checked.
struct RenderArguments {
    QString file;
    std::optional<QString> plan;
    QString outDir;
    double fps = 10;
    double at = -1;  // < 0: every frame
    QSize size;
};

// The options `hbf render` declares.
struct RenderOptions {
    QCommandLineOption out{QStringList{QStringLiteral("out"), QStringLiteral("o")},
                           QStringLiteral("Folder for the PNG files (created if needed)."),
                           QStringLiteral("DIR")};
    QCommandLineOption plan{
        QStringLiteral("plan"),
        QStringLiteral("A plan file of FILE (hbf plan --out): render its animation."),
        QStringLiteral("plan.json")};
    QCommandLineOption fps{QStringLiteral("fps"),
                           QStringLiteral("Frames per second of playback time (default 10)."),
                           QStringLiteral("N"), QStringLiteral("10")};
    QCommandLineOption at{
        QStringLiteral("at"),
        QStringLiteral("Only the frame at this playback time (seconds), as DIR/frame.png."),
        QStringLiteral("SECONDS")};
    QCommandLineOption size{QStringLiteral("size"),
                            QStringLiteral("Image size in pixels (default 1280x800)."),
                            QStringLiteral("WxH"), QStringLiteral("1280x800")};

    void addTo(QCommandLineParser& parser) const {
        for (const QCommandLineOption* o : {&out, &plan, &fps, &at, &size}) parser.addOption(*o);
    }
};

// The files named on the command line: false after printing the first that is missing.
bool readFiles(const QCommandLineParser& parser, const RenderOptions& o, RenderArguments& a) {
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) {
        printError(
            kCommand,
            QStringLiteral("expected one FILE, got %1 (see hbf render --help)").arg(files.size()));
        return false;
    }
    if (!parser.isSet(o.out)) {
        printError(kCommand, QStringLiteral("--out DIR is required"));
        return false;
    }
    a.file = files.front();
    a.outDir = parser.value(o.out);
    if (!QFileInfo::exists(a.file)) {
        printError(kCommand, QStringLiteral("%1: no such file").arg(a.file));
        return false;
    }
    if (parser.isSet(o.plan)) {
        a.plan = parser.value(o.plan);
        if (!QFileInfo::exists(*a.plan)) {
            printError(kCommand, QStringLiteral("%1: no such file").arg(*a.plan));
            return false;
        }
    }
    return true;
}

// Parses and checks the command line into `a`, then that there is a display: nullopt, or the exit
// code to return now (--help, or a bad value or no display, printed).
std::optional<int> parseRenderArguments(const QStringList& args, RenderArguments& a) {
    QCommandLineParser parser;
    describeCommand(parser, kDescription, QStringLiteral("FILE"),
                    QStringLiteral("Tabletop scene file."), QStringLiteral("FILE"));
    const RenderOptions o;
    o.addTo(parser);
    if (const auto done = parseArguments(parser, args, kCommand)) return *done;
    if (!readFiles(parser, o, a)) return kExitBadInput;
    const auto rate =
        numberOption<double>(parser, o.fps, kCommand, QStringLiteral("a frame rate in (0, 120]"),
                             [](double f) { return f > 0 && f <= 120; });
    if (!rate) return kExitBadInput;
    a.fps = *rate;
    const auto at = playbackTimeOption(parser, o.at, kCommand);
    if (!at) return kExitBadInput;
    a.at = *at;
    if (a.at >= 0 && !a.plan) {
        printError(kCommand, QStringLiteral("--at needs --plan"));
        return kExitBadInput;
    }
    const QRegularExpressionMatch m =
        QRegularExpression(QStringLiteral("^(\\d{2,5})x(\\d{2,5})$")).match(parser.value(o.size));
    if (!m.hasMatch()) {
        printError(kCommand,
                   QStringLiteral("--size: '%1' is not WIDTHxHEIGHT").arg(parser.value(o.size)));
        return kExitBadInput;
    }
    a.size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
    if (!requireDisplay(kCommand, QStringLiteral("rendering needs one; run it as xvfb-run -a hbf "
                                                 "render ...")))
        return kExitBadInput;
    return std::nullopt;
}

// The tabletop scene of FILE, or nullptr after printing why there is none to draw.
std::shared_ptr<const scene::Scene> readScene(const QString& path) {
    try {
        if (scene::detectSceneKind(path.toStdString()) == scene::SceneKind::Blocksworld) {
            printError(
                kCommand,
                QStringLiteral("%1: a blocksworld problem has no 3D scene to render").arg(path));
            return nullptr;
        }
        return std::make_shared<const scene::Scene>(gui::SceneDocument::readFile(path));
    } catch (const std::exception& e) {
        printError(kCommand, QString::fromUtf8(e.what()));
        return nullptr;
    }
}

// The 3D view drawing one scene off-screen-sized, and the PNG files it writes into one folder.
class FrameWriter {
  public:
    FrameWriter(const scene::Scene& scene, const QSize& size, QString dir) : dir_(std::move(dir)) {
        view_.resize(size);
        view_.show();
        view_.setContent(renderer_.build(scene));
        view_.fitToScene();
        QApplication::processEvents();
    }

    gui::SceneView& view() { return view_; }
    QString path(const QString& name) const { return QDir(dir_).filePath(name); }

    // Writes the view's next frame as DIR/name; false after printing why it could not.
    bool save(const QString& name) {
        const QImage image = view_.grabFramebuffer();
        const QString file = path(name);
        if (image.isNull() || !image.save(file, "PNG")) {
            printError(kCommand, QStringLiteral("%1: cannot write the image").arg(file));
            return false;
        }
        return true;
    }

  private:
    QString dir_;
    gui::SceneView view_;
    gui::SceneRenderer renderer_;
};

// One picture of a plan at --at, or every frame of it at --fps.
int renderAnimation(FrameWriter& writer, const gui::PlanAnimation& animation,
                    const RenderArguments& a) {
    gui::PlaybackLayer layer(animation);
    writer.view().addLayer(layer.node());
    writer.view().setHiddenEntityPrefixes({QStringLiteral("robot"), QStringLiteral("object/")});
    if (a.at >= 0) {
        layer.apply(animation.frameAt(a.at));
        if (!writer.save(QStringLiteral("frame.png"))) return kExitInternalError;
        printOut(QStringLiteral("%1\n").arg(writer.path(QStringLiteral("frame.png"))));
        return kExitOk;
    }
    const int count = static_cast<int>(std::floor(animation.duration() * a.fps + 1e-9)) + 1;
    for (int k = 0; k < count; ++k) {
        layer.apply(animation.frameAt(k / a.fps));
        if (!writer.save(QStringLiteral("frame_%1.png").arg(k, 5, 10, QLatin1Char('0'))))
            return kExitInternalError;
    }
    printOut(QStringLiteral("%1 frames (%2 s of plan at %3 fps) written to %4\n")
                 .arg(count)
                 .arg(animation.duration(), 0, 'f', 2)
                 .arg(a.fps)
                 .arg(a.outDir));
    return kExitOk;
}

}  // namespace

int runRender(int& argc, char** argv, const QStringList& args) {
    RenderArguments a;
    if (const auto done = parseRenderArguments(args, a)) return *done;
    const std::shared_ptr<const scene::Scene> scene = readScene(a.file);
    if (!scene) return kExitBadInput;

    gui::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    std::unique_ptr<gui::PlanAnimation> animation;
    if (a.plan) {
        try {
            animation = gui::loadPlanAnimation(scene, a.file.toStdString(), a.plan->toStdString());
        } catch (const std::exception& e) {
            printError(kCommand, QString::fromUtf8(e.what()));
            return kExitBadInput;
        }
    }
    if (!QDir().mkpath(a.outDir)) {
        printError(kCommand, QStringLiteral("%1: cannot create the folder").arg(a.outDir));
        return kExitInternalError;
    }
    FrameWriter writer(*scene, a.size, a.outDir);
    if (animation) return renderAnimation(writer, *animation, a);
    if (!writer.save(QStringLiteral("scene.png"))) return kExitInternalError;
    printOut(QStringLiteral("%1\n").arg(writer.path(QStringLiteral("scene.png"))));
    return kExitOk;
}

}  // namespace hbf::cli
