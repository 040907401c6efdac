#pragma once

#include <QDateTime>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include <string>

namespace hbf::gui {

class SceneDocument;

// Keeps a copy of a modified document on disk so that a crash loses at most one interval of work.
// Each copy is one file in autosaveDirectory(), NAME-HASH.hbf-autosave, written in one atomic step
// (io::writeFileAtomically): a short header naming the file it belongs to and the folder its
// relative paths resolve against, then the scene's canonical text. A SIGKILL at any instant leaves
// the previous copy or the new one, never a copy without its origin (docs/reliability.md). Copies
// are removed when the document is saved or closed cleanly, so any left behind at start-up are from
// a session that died. Copies of the older two-file format (NAME-HASH.json and
// NAME-HASH.json.origin) are still offered for recovery; a .json whose .origin was never written is
// offered as untitled.
class Autosave : public QObject {
    Q_OBJECT
  public:
    struct Recovery {
        QString autosaveFile;  // the copy
        QString originalFile;  // "" for an untitled scene
        QString baseDir;       // where its relative mesh and URDF paths resolve
        QDateTime saved;
    };

    explicit Autosave(QObject* parent = nullptr);
    ~Autosave() override;

    // Under the settings' folder when HBF_SETTINGS_ISOLATED=1 (tests), else the user's app data.
    static QString autosaveDirectory();
    // Copies left by earlier sessions, newest first.
    static QList<Recovery> pending();
    // Reads a copy back as a document marked modified (its file path is the original's). Throws
    // scene::SceneError when the copy cannot be read.
    static SceneDocument* recover(const Recovery& recovery, QObject* parent = nullptr);
    static void discard(const Recovery& recovery);

    void setDocument(SceneDocument* document);
    void setInterval(int milliseconds);
    int interval() const { return timer_.interval(); }
    // Writes the copy now if the document is modified (the timer calls this).
    void saveNow();
    // Removes this session's copy.
    void clear();
    QString currentFile() const { return file_; }

    // The one-file format: header and scene text. Exposed for the tests.
    static QByteArray encode(const QString& originalFile, const QString& baseDir,
                             const std::string& sceneText);
    // Reads a header written by encode(); false when `bytes` is not one (then the copy is ignored).
    static bool decodeHeader(const QByteArray& bytes, QString* originalFile, QString* baseDir,
                             qsizetype* textOffset);

  private:
    QString fileFor(const QString& documentPath) const;
    void removeCopy(const QString& file);

    QPointer<SceneDocument> document_;
    QTimer timer_;
    QString file_;
};

}  // namespace hbf::gui
