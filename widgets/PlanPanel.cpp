#include "PlanPanel.h"

#include "SceneView.h"
#include "manipulation/TabletopProblem.h"
#include "planio/PlanExport.h"
#include "planio/PlanReader.h"
#include "planio/PlanWriter.h"
#include "planio/SceneHash.h"

#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QSplitter>
#include <QVBoxLayout>

#include <cmath>

namespace hbf::gui {

namespace {
const QStringList kHidden{QStringLiteral("robot"), QStringLiteral("object/")};
QString clockText(double s) {
    return QStringLiteral("%1 s").arg(s, 0, 'f', 1);
}
}  // namespace

PlanPanel::PlanPanel(SceneView* view, QWidget* parent) : QWidget(parent), view_(view) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    // Side by side: the dock is wide and low at the bottom of the window.
    auto* split = new QSplitter(Qt::Horizontal, this);
    list_ = new QListWidget(split);
    list_->setObjectName(QStringLiteral("planList"));
    details_ = new QPlainTextEdit(split);
    details_->setObjectName(QStringLiteral("planDetails"));
    details_->setReadOnly(true);
    details_->setPlaceholderText(tr("Select an action: its planner name and values show here."));
    split->addWidget(list_);
    split->addWidget(details_);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
    layout->addWidget(split, 1);
    layout->addLayout(createPlaybackBar());
    layout->addLayout(createExportBar());
    timer_.setInterval(kTickMs);
    connect(&timer_, &QTimer::timeout, this, &PlanPanel::tick);
    exportTimer_.setInterval(0);
    connect(&exportTimer_, &QTimer::timeout, this, &PlanPanel::exportTick);
    connectPlayback();
    connectExport();
    clear();
}

// Play, Step, Stop, the scrubber, the clock and the speed.
QHBoxLayout* PlanPanel::createPlaybackBar() {
    auto* bar = new QHBoxLayout;
    auto button = [this, bar](const QString& text, const QString& name, const QString& tip) {
        auto* b = new QPushButton(text, this);
        b->setObjectName(name);
        b->setToolTip(tip);
        bar->addWidget(b);
        return b;
    };
    play_ =
        button(tr("Play"), QStringLiteral("planPlay"), tr("Play the plan in the 3D view (Space)"));
    step_ =
        button(tr("Step"), QStringLiteral("planStep"), tr("Jump to the start of the next action"));
    stop_ = button(tr("Stop"), QStringLiteral("planStop"), tr("Back to the scene being edited"));
    scrub_ = new QSlider(Qt::Horizontal, this);
    scrub_->setObjectName(QStringLiteral("planScrub"));
    scrub_->setToolTip(tr("Drag to any moment of the plan"));
    bar->addWidget(scrub_, 1);
    timeLabel_ = new QLabel(clockText(0), this);
    timeLabel_->setObjectName(QStringLiteral("planTime"));
    bar->addWidget(timeLabel_);
    speedBox_ = new QComboBox(this);
    speedBox_->setObjectName(QStringLiteral("planSpeed"));
    for (double f : {0.25, 0.5, 1.0, 2.0, 4.0}) speedBox_->addItem(QStringLiteral("%1×").arg(f), f);
    speedBox_->setCurrentIndex(2);
    speedBox_->setToolTip(tr("Playback speed"));
    bar->addWidget(speedBox_);
    return bar;
}

// Export Plan…, Export Frames… and the frame rate of the frames.
QHBoxLayout* PlanPanel::createExportBar() {
    auto* bar = new QHBoxLayout;
    exportJson_ = new QPushButton(tr("Export Plan…"), this);
    exportJson_->setObjectName(QStringLiteral("planExportJson"));
    exportJson_->setToolTip(tr("Write the plan file (docs/plan-format.md)"));
    exportFrames_ = new QPushButton(tr("Export Frames…"), this);
    exportFrames_->setObjectName(QStringLiteral("planExportFrames"));
    exportFrames_->setToolTip(tr("Write the animation as numbered PNG frames"));
    fps_ = new QSpinBox(this);
    fps_->setObjectName(QStringLiteral("planFps"));
    fps_->setRange(1, 60);
    fps_->setValue(10);
    fps_->setSuffix(tr(" fps"));
    bar->addWidget(exportJson_);
    bar->addWidget(exportFrames_);
    bar->addWidget(fps_);
    bar->addStretch(1);
    return bar;
}

void PlanPanel::connectPlayback() {
    connect(play_, &QPushButton::clicked, this, &PlanPanel::togglePlay);
    connect(step_, &QPushButton::clicked, this, &PlanPanel::stepForward);
    connect(stop_, &QPushButton::clicked, this, &PlanPanel::stopPlayback);
    connect(scrub_, &QSlider::valueChanged, this, [this](int ms) {
        if (std::lround(time_ * 1000) != ms) seek(ms / 1000.0);
    });
    connect(speedBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { setSpeed(speedBox_->itemData(i).toDouble()); });
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
        showDetails(row);
        if (!animation_ || row < 0 || row >= animation_->actionCount()) return;
        if (animation_->actionAt(time_) != row) seek(animation_->actionStart(row));
    });
}

void PlanPanel::connectExport() {
    connect(exportJson_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Export Plan"), QDir::home().filePath(QStringLiteral("plan.json")),
            tr("Plan files (*.json)"));
        if (path.isEmpty()) return;
        const QString why = exportJson(path);
        if (!why.isEmpty()) {
            emit message(tr("cannot export the plan: %1").arg(why));
            QMessageBox::critical(this, tr("Cannot export the plan"), why);
        }
    });
    connect(exportFrames_, &QPushButton::clicked, this, [this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Export Frames To"), QDir::homePath());
        if (dir.isEmpty()) return;
        QString why;
        if (!exportFrames(dir, fps_->value(), &why))
            QMessageBox::critical(this, tr("Cannot export frames"), why);
    });
    connect(this, &PlanPanel::framesExported, this,
            [this](int, const QString&, const QString& error) {
                if (!error.isEmpty()) emit message(tr("frame export stopped: %1").arg(error));
            });
}

PlanPanel::~PlanPanel() {
    showPlayback(false);
}

QPushButton* PlanPanel::button(const QString& objectName) const {
    return findChild<QPushButton*>(objectName);
}

void PlanPanel::clear(const QString& text) {
    pause();
    exportTimer_.stop();
    showPlayback(false);
    layer_.reset();
    animation_.reset();
    result_.reset();
    resultScene_.reset();
    resultProblem_.reset();
    source_ = {};
    time_ = 0;
    words_.clear();
    details_->clear();
    list_->clear();
    list_->addItem(text.isEmpty() ? tr("No plan yet: run the planner (F5); its plan is listed and "
                                       "played here.")
                                  : text);
    updateControls();
}

void PlanPanel::setResult(const planner::Result& result, std::shared_ptr<const scene::Scene> scene,
                          PlanSource source) {
    clear();
    result_ = std::make_unique<planner::Result>(result);
    resultScene_ = scene;
    source_ = std::move(source);
    list_->clear();
    if (!result.solved()) {
        list_->addItem(
            tr("No plan: %1").arg(QString::fromLatin1(planner::toString(result.status))));
        updateControls();
        return;
    }
    if (scene) {
        std::vector<std::shared_ptr<const planner::ActionPayload>> payloads;
        std::vector<std::string> names;
        for (const planner::Action& a : result.plan) {
            payloads.push_back(a.payload);
            names.push_back(a.name);
        }
        try {
            animation_ =
                std::make_unique<PlanAnimation>(scene, std::move(payloads), std::move(names));
            layer_ = std::make_unique<PlaybackLayer>(*animation_);
        } catch (const std::exception& e) {
            animation_.reset();
            emit message(tr("the plan cannot be animated: %1").arg(QString::fromUtf8(e.what())));
        }
    }
    words_ = describeResult();
    std::vector<std::string> names;
    for (const planner::Action& a : result.plan) names.push_back(a.name);
    fillList(names);
    updateControls();
}

// The run's plan in words, from its plan file as exportPlan makes it (the problem rebuilt from the
// run's scene, or by the run's factory); empty, with a message, when it cannot be made.
std::vector<planio::ActionWords> PlanPanel::describeResult() {
    try {
        if (resultScene_) {
            resultProblem_ = std::make_unique<manipulation::TabletopProblem>(
                manipulation::buildTabletopProblem(*resultScene_));
            const manipulation::ManipulationWorld& world = resultProblem_->domain->world();
            return planio::describePlan(
                planio::exportPlan(*resultProblem_->problem, *result_, source_.options, {}, &world),
                &world);
        }
        if (source_.factory) {
            const std::unique_ptr<planner::Problem> problem = source_.factory();
            return planio::describePlan(
                planio::exportPlan(*problem, *result_, source_.options, {}));
        }
    } catch (const std::exception& e) {
        emit message(tr("the plan cannot be put in words: %1").arg(QString::fromUtf8(e.what())));
    }
    return {};
}

std::vector<planio::ActionWords> PlanPanel::describePlanFile(const scene::Scene& scene,
                                                             const std::string& planFile) {
    const manipulation::TabletopProblem tp = manipulation::buildTabletopProblem(scene);
    return planio::describePlan(planio::loadPlan(planFile), &tp.domain->world());
}

void PlanPanel::setAnimation(std::unique_ptr<PlanAnimation> animation,
                             std::vector<planio::ActionWords> words) {
    clear();
    animation_ = std::move(animation);
    list_->clear();
    if (!animation_) return;
    layer_ = std::make_unique<PlaybackLayer>(*animation_);
    if (static_cast<int>(words.size()) == animation_->actionCount()) words_ = std::move(words);
    std::vector<std::string> names;
    for (int i = 0; i < animation_->actionCount(); ++i) names.push_back(animation_->actionName(i));
    fillList(names);
    updateControls();
}

// One row an action: its words (its planner name when there are none), with the raw name and
// values and its moment in the animation as the tooltip.
void PlanPanel::fillList(const std::vector<std::string>& names) {
    const bool inWords = words_.size() == names.size();
    for (std::size_t i = 0; i < names.size(); ++i) {
        const std::string& text = inWords ? words_[i].text : names[i];
        auto* item = new QListWidgetItem(
            QStringLiteral("%1. %2").arg(i + 1).arg(QString::fromStdString(text)), list_);
        QString tip = QString::fromStdString(inWords ? words_[i].details : names[i]);
        const int a = static_cast<int>(i);
        if (animation_ && a < animation_->actionCount())
            tip += QLatin1Char('\n') + tr("starts at %1, lasts %2")
                                           .arg(clockText(animation_->actionStart(a)),
                                                clockText(animation_->actionDuration(a)));
        item->setToolTip(tip);
    }
}

void PlanPanel::showDetails(int row) {
    if (row >= 0 && row < static_cast<int>(words_.size()))
        details_->setPlainText(
            QString::fromStdString(words_[static_cast<std::size_t>(row)].details));
    else if (row >= 0 && row < list_->count())
        details_->setPlainText(list_->item(row)->toolTip());
    else
        details_->clear();
}

void PlanPanel::updateControls() {
    const bool anim = animation_ != nullptr;
    play_->setEnabled(anim);
    step_->setEnabled(anim);
    stop_->setEnabled(anim && showing_);
    scrub_->setEnabled(anim);
    exportFrames_->setEnabled(anim && !exportTimer_.isActive());
    fps_->setEnabled(anim);
    exportJson_->setEnabled(result_ && result_->solved());
    play_->setText(isPlaying() ? tr("Pause") : tr("Play"));
    const double total = anim ? animation_->duration() : 0.0;
    {
        const QSignalBlocker block(scrub_);
        scrub_->setRange(0, static_cast<int>(std::lround(total * 1000)));
        scrub_->setValue(static_cast<int>(std::lround(time_ * 1000)));
    }
    timeLabel_->setText(anim ? QStringLiteral("%1 / %2").arg(clockText(time_), clockText(total))
                             : clockText(0));
}

void PlanPanel::showPlayback(bool on) {
    if (on == showing_ || !view_) return;
    if (on && !layer_) return;
    showing_ = on;
    if (on) {
        view_->addLayer(layer_->node());
        view_->setHiddenEntityPrefixes(kHidden);
    } else {
        if (layer_) view_->removeLayer(layer_->node());
        view_->setHiddenEntityPrefixes({});
    }
}

void PlanPanel::applyFrame() {
    if (!animation_ || !layer_ || !view_) return;
    showPlayback(true);
    const PlanFrame f = animation_->frameAt(time_);
    layer_->apply(f);
    if (f.action >= 0 && list_->currentRow() != f.action) {
        const QSignalBlocker block(list_);
        list_->setCurrentRow(f.action);
        showDetails(f.action);
    }
    view_->requestFrame();
    updateControls();
    emit timeChanged(time_);
}

void PlanPanel::play() {
    if (!animation_) return;
    if (time_ >= animation_->duration()) time_ = 0;  // play again from the start
    clock_.start();
    timer_.start();
    applyFrame();
}

void PlanPanel::pause() {
    timer_.stop();
    if (play_) updateControls();
}

void PlanPanel::togglePlay() {
    if (isPlaying())
        pause();
    else
        play();
}

void PlanPanel::tick() {
    if (!animation_) {
        pause();
        return;
    }
    const double dt = double(clock_.nsecsElapsed()) / 1e9;
    clock_.restart();
    time_ = std::min(animation_->duration(), time_ + dt * speed_);
    if (time_ >= animation_->duration()) timer_.stop();
    applyFrame();
}

void PlanPanel::stepForward() {
    if (!animation_) return;
    pause();
    const int i = animation_->actionAt(time_);
    const double next =
        i + 1 < animation_->actionCount() ? animation_->actionStart(i + 1) : animation_->duration();
    seek(next > time_ + 1e-9 ? next : animation_->duration());
}

void PlanPanel::seek(double seconds) {
    if (!animation_) return;
    time_ = std::clamp(seconds, 0.0, animation_->duration());
    applyFrame();
}

void PlanPanel::setSpeed(double factor) {
    if (factor <= 0) return;
    speed_ = factor;
    for (int i = 0; i < speedBox_->count(); ++i) {
        if (std::abs(speedBox_->itemData(i).toDouble() - factor) < 1e-9 &&
            speedBox_->currentIndex() != i) {
            const QSignalBlocker block(speedBox_);
            speedBox_->setCurrentIndex(i);
        }
    }
}

void PlanPanel::stopPlayback() {
    pause();
    showPlayback(false);
    updateControls();
}

QString PlanPanel::exportJson(const QString& path) {
    if (!result_ || !result_->solved()) return tr("there is no plan to export");
    try {
        planio::PlanOrigin origin;
        origin.scenePath = source_.scenePath.toStdString();
        origin.sceneKind = resultScene_ ? "tabletop" : "blocksworld";
        if (source_.sceneUnmodified && !source_.scenePath.isEmpty() &&
            QFileInfo::exists(source_.scenePath))
            origin.sceneHash = planio::sceneFileHash(source_.scenePath.toStdString());
        if (source_.timeLimitSeconds > 0) origin.timeoutS = source_.timeLimitSeconds;
        if (source_.iterationLimit > 0) origin.maxIterations = source_.iterationLimit;
        planio::PlanFile file;
        if (resultScene_) {
            // The problem is rebuilt from the run's scene: the same templates, names and world.
            if (!resultProblem_)
                resultProblem_ = std::make_unique<manipulation::TabletopProblem>(
                    manipulation::buildTabletopProblem(*resultScene_));
            file = planio::exportPlan(*resultProblem_->problem, *result_, source_.options, origin,
                                      &resultProblem_->domain->world());
        } else if (source_.factory) {
            const std::unique_ptr<planner::Problem> problem = source_.factory();
            file = planio::exportPlan(*problem, *result_, source_.options, origin);
        } else {
            return tr("the problem of this plan is not known any more");
        }
        planio::savePlan(path.toStdString(), file);
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    emit message(tr("plan written to %1").arg(path));
    return {};
}

bool PlanPanel::exportFrames(const QString& dir, double fps, QString* error) {
    auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (!animation_) return fail(tr("there is no plan to animate"));
    if (exportTimer_.isActive()) return fail(tr("frames are being exported already"));
    if (fps <= 0) return fail(tr("the frame rate must be positive"));
    if (!QDir().mkpath(dir)) return fail(tr("%1: cannot create the folder").arg(dir));
    pause();
    exportDir_ = dir;
    exportFps_ = fps;
    exportFrame_ = 0;
    exportCount_ = static_cast<int>(std::floor(animation_->duration() * fps + 1e-9)) + 1;
    exportTimer_.start();
    updateControls();
    return true;
}

void PlanPanel::exportTick() {
    if (!view_ || !animation_ || exportFrame_ >= exportCount_) {
        exportTimer_.stop();
        updateControls();
        emit framesExported(exportFrame_, exportDir_,
                            animation_ ? QString() : tr("the plan went away"));
        return;
    }
    seek(exportFrame_ / exportFps_);
    const QImage image = view_->grabFramebuffer();
    const QString file =
        QDir(exportDir_)
            .filePath(QStringLiteral("frame_%1.png").arg(exportFrame_, 5, 10, QLatin1Char('0')));
    if (image.isNull() || !image.save(file, "PNG")) {
        exportTimer_.stop();
        updateControls();
        emit framesExported(exportFrame_, exportDir_, tr("%1: cannot write the frame").arg(file));
        return;
    }
    ++exportFrame_;
    if (exportFrame_ >= exportCount_) {
        exportTimer_.stop();
        updateControls();
        emit message(tr("%n frame(s) written to %1", nullptr, exportFrame_).arg(exportDir_));
        emit framesExported(exportFrame_, exportDir_, {});
    }
}

}  // namespace hbf::gui
