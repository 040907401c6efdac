#include "Autosave.h"

#include "SceneDocument.h"
#include "Settings.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>
#include <QTextStream>

#include <algorithm>

namespace hbf::gui {

namespace {
constexpr int kDefaultIntervalMs = 30'000;

bool writeAtomically(const QString& path, const QByteArray& bytes) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) return false;
    file.write(bytes);
    return file.commit();
}
}  // namespace

Autosave::Autosave(QObject* parent) : QObject(parent) {
    timer_.setInterval(kDefaultIntervalMs);
    connect(&timer_, &QTimer::timeout, this, &Autosave::saveNow);
    timer_.start();
}

Autosave::~Autosave() = default;

QString Autosave::autosaveDirectory() {
    QString base;
    if (settingsIsolated()) {
        base = QFileInfo(openSettings()->fileName()).absolutePath();
    } else {
        base = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
        if (base.isEmpty()) base = QDir::homePath() + QStringLiteral("/.local/share/hbf");
    }
    return base + QStringLiteral("/autosave");
}

QString Autosave::fileFor(const QString& documentPath) const {
    // One copy per scene file (named after it), and one per untitled window of this process.
    const QString key = documentPath.isEmpty()
                            ? QStringLiteral("untitled-%1-%2")
                                  .arg(QCoreApplication::applicationPid())
                                  .arg(reinterpret_cast<quintptr>(this), 0, 16)
                            : QFileInfo(documentPath).absoluteFilePath();
    const QString hash = QString::fromLatin1(
        QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha1).toHex().left(12));
    const QString stem = documentPath.isEmpty() ? QStringLiteral("untitled")
                                                : QFileInfo(documentPath).completeBaseName();
    return autosaveDirectory() + QLatin1Char('/') + stem + QLatin1Char('-') + hash +
           QStringLiteral(".json");
}

void Autosave::setDocument(SceneDocument* document) {
    clear();
    if (document_) document_->disconnect(this);
    document_ = document;
    if (document_) {
        // Saved or reverted to clean: the copy is no longer needed.
        connect(document_, &SceneDocument::modifiedChanged, this, [this](bool modified) {
            if (!modified) clear();
        });
        connect(document_, &SceneDocument::filePathChanged, this, [this] { clear(); });
    }
}

void Autosave::setInterval(int milliseconds) { timer_.setInterval(milliseconds); }

void Autosave::saveNow() {
    if (!document_ || !document_->isModified()) return;
    const QString path = fileFor(document_->filePath());
    QDir().mkpath(QFileInfo(path).absolutePath());
    const std::string text = scene::serializeScene(document_->scene());
    const QString origin = document_->filePath() + QLatin1Char('\n') +
                           QString::fromStdString(document_->scene().baseDir.string()) +
                           QLatin1Char('\n');
    if (writeAtomically(path, QByteArray::fromStdString(text)) &&
        writeAtomically(path + QStringLiteral(".origin"), origin.toUtf8())) {
        if (!file_.isEmpty() && file_ != path) {
            QFile::remove(file_);
            QFile::remove(file_ + QStringLiteral(".origin"));
        }
        file_ = path;
    }
}

void Autosave::clear() {
    if (file_.isEmpty()) return;
    QFile::remove(file_);
    QFile::remove(file_ + QStringLiteral(".origin"));
    file_.clear();
}

QList<Autosave::Recovery> Autosave::pending() {
    QList<Recovery> out;
    const QDir dir(autosaveDirectory());
    for (const QFileInfo& info : dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files)) {
        QFile origin(info.absoluteFilePath() + QStringLiteral(".origin"));
        if (!origin.open(QIODevice::ReadOnly)) continue;
        const QStringList lines = QString::fromUtf8(origin.readAll()).split(QLatin1Char('\n'));
        Recovery r;
        r.autosaveFile = info.absoluteFilePath();
        r.originalFile = lines.value(0);
        r.baseDir = lines.value(1);
        r.saved = info.lastModified();
        out.append(r);
    }
    std::sort(out.begin(), out.end(),
              [](const Recovery& a, const Recovery& b) { return a.saved > b.saved; });
    return out;
}

SceneDocument* Autosave::recover(const Recovery& recovery, QObject* parent) {
    QFile file(recovery.autosaveFile);
    if (!file.open(QIODevice::ReadOnly)) {
        throw scene::SceneError(recovery.autosaveFile.toStdString(), 0, 0, "",
                                "cannot read the autosaved copy");
    }
    const QByteArray text = file.readAll();
    const std::string name = recovery.originalFile.isEmpty() ? recovery.autosaveFile.toStdString()
                                                             : recovery.originalFile.toStdString();
    scene::Scene scene =
        scene::parseScene(std::string_view(text.constData(), std::size_t(text.size())), name,
                          std::filesystem::path(recovery.baseDir.toStdString()),
                          SceneDocument::loadOptions());
    auto* document = new SceneDocument(std::move(scene), recovery.originalFile, parent);
    document->markRecovered();
    return document;
}

void Autosave::discard(const Recovery& recovery) {
    QFile::remove(recovery.autosaveFile);
    QFile::remove(recovery.autosaveFile + QStringLiteral(".origin"));
}

}  // namespace hbf::gui
