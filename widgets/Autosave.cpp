#include "Autosave.h"

#include "SceneDocument.h"
#include "Settings.h"
#include "io/FileIo.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "scene/SceneWriter.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <QUrl>

#include <algorithm>

namespace hbf::gui {

namespace {
constexpr int kDefaultIntervalMs = 30'000;
const QString kSuffix = QStringLiteral(".hbf-autosave");
const QByteArray kMagic = QByteArrayLiteral("HBF-AUTOSAVE 1\n");
// The older two-file format (before the copy and its origin were one file).
const QString kOldSuffix = QStringLiteral(".json");
const QString kOldOrigin = QStringLiteral(".origin");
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
    const QString key = documentPath.isEmpty() ? QStringLiteral("untitled-%1-%2")
                                                     .arg(QCoreApplication::applicationPid())
                                                     .arg(reinterpret_cast<quintptr>(this), 0, 16)
                                               : QFileInfo(documentPath).absoluteFilePath();
    const QString hash = QString::fromLatin1(
        QCryptographicHash::hash(key.toUtf8(), QCryptographicHash::Sha1).toHex().left(12));
    const QString stem = documentPath.isEmpty() ? QStringLiteral("untitled")
                                                : QFileInfo(documentPath).completeBaseName();
    return autosaveDirectory() + QLatin1Char('/') + stem + QLatin1Char('-') + hash + kSuffix;
}

QByteArray Autosave::encode(const QString& originalFile, const QString& baseDir,
                            const std::string& sceneText) {
    // Percent-encoded, so that a path with a newline cannot break the header.
    QByteArray out = kMagic;
    out += "origin " + QUrl::toPercentEncoding(originalFile) + '\n';
    out += "base " + QUrl::toPercentEncoding(baseDir) + '\n';
    out += '\n';
    out += QByteArray::fromStdString(sceneText);
    return out;
}

bool Autosave::decodeHeader(const QByteArray& bytes, QString* originalFile, QString* baseDir,
                            qsizetype* textOffset) {
    if (!bytes.startsWith(kMagic)) return false;
    qsizetype at = kMagic.size();
    const auto field = [&](const QByteArray& name, QString* value) {
        const qsizetype end = bytes.indexOf('\n', at);
        if (end < 0 || !bytes.mid(at, end - at).startsWith(name + ' ')) return false;
        *value =
            QUrl::fromPercentEncoding(bytes.mid(at + name.size() + 1, end - at - name.size() - 1));
        at = end + 1;
        return true;
    };
    if (!field("origin", originalFile) || !field("base", baseDir)) return false;
    if (at >= bytes.size() || bytes[at] != '\n') return false;
    *textOffset = at + 1;
    return true;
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

void Autosave::setInterval(int milliseconds) {
    timer_.setInterval(milliseconds);
}

void Autosave::saveNow() {
    if (!document_ || !document_->isModified()) return;
    const QString path = fileFor(document_->filePath());
    QDir().mkpath(QFileInfo(path).absolutePath());
    // One file, one atomic replace: the origin can never be missing or belong to another copy.
    const QByteArray bytes =
        encode(document_->filePath(), QString::fromStdString(document_->scene().baseDir.string()),
               scene::serializeScene(document_->scene()));
    try {
        io::writeFileAtomically(std::filesystem::path(QFile::encodeName(path).toStdString()),
                                std::string_view(bytes.constData(), std::size_t(bytes.size())));
    } catch (const io::FileError&) {
        return;  // the previous copy (if any) stays; the next interval tries again
    }
    if (!file_.isEmpty() && file_ != path) removeCopy(file_);
    file_ = path;
}

void Autosave::removeCopy(const QString& file) {
    QFile::remove(file);
    if (file.endsWith(kOldSuffix)) QFile::remove(file + kOldOrigin);
}

void Autosave::clear() {
    if (file_.isEmpty()) return;
    removeCopy(file_);
    file_.clear();
}

QList<Autosave::Recovery> Autosave::pending() {
    QList<Recovery> out;
    const QDir dir(autosaveDirectory());
    for (const QFileInfo& info : dir.entryInfoList(
             {QLatin1Char('*') + kSuffix, QLatin1Char('*') + kOldSuffix}, QDir::Files)) {
        Recovery r;
        r.autosaveFile = info.absoluteFilePath();
        r.saved = info.lastModified();
        if (r.autosaveFile.endsWith(kSuffix)) {
            QFile file(r.autosaveFile);
            if (!file.open(QIODevice::ReadOnly)) continue;
            qsizetype offset = 0;
            // The header is a few paths long; its end is within the first 64 kB.
            if (!decodeHeader(file.read(64 * 1024), &r.originalFile, &r.baseDir, &offset)) continue;
        } else {
            // The older format: the copy's origin in a second file. A SIGKILL between the two
            // writes left a copy without one: offered as an untitled scene rather than lost.
            QFile origin(r.autosaveFile + kOldOrigin);
            if (origin.open(QIODevice::ReadOnly)) {
                const QStringList lines =
                    QString::fromUtf8(origin.readAll()).split(QLatin1Char('\n'));
                r.originalFile = lines.value(0);
                r.baseDir = lines.value(1);
            }
        }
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
    const QByteArray bytes = file.readAll();
    qsizetype offset = 0;
    if (recovery.autosaveFile.endsWith(kSuffix)) {
        QString originalFile, baseDir;
        if (!decodeHeader(bytes, &originalFile, &baseDir, &offset)) {
            throw scene::SceneError(recovery.autosaveFile.toStdString(), 0, 0, "",
                                    "not an autosaved copy (its header is missing or damaged)");
        }
    }
    const std::string name = recovery.originalFile.isEmpty() ? recovery.autosaveFile.toStdString()
                                                             : recovery.originalFile.toStdString();
    scene::Scene scene = scene::parseScene(
        std::string_view(bytes.constData() + offset, std::size_t(bytes.size() - offset)), name,
        std::filesystem::path(recovery.baseDir.toStdString()), SceneDocument::loadOptions());
    auto* document = new SceneDocument(std::move(scene), recovery.originalFile, parent);
    document->markRecovered();
    return document;
}

void Autosave::discard(const Recovery& recovery) {
    QFile::remove(recovery.autosaveFile);
    if (recovery.autosaveFile.endsWith(kOldSuffix))
        QFile::remove(recovery.autosaveFile + kOldOrigin);
}

}  // namespace hbf::gui
