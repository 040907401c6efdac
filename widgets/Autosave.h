#pragma once

#include <QDateTime>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

namespace hbf::gui {

class SceneDocument;

// Keeps a copy of a modified document on disk so that a crash loses at most one interval of work.
// The copy (the scene's canonical text) and a small ".origin" note (the file it belongs to and the
// folder its relative paths resolve against) live in autosaveDirectory(); they are removed when the
// document is saved or closed cleanly, so any left behind at start-up are from a session that died.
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

private:
    QString fileFor(const QString& documentPath) const;

    QPointer<SceneDocument> document_;
    QTimer timer_;
    QString file_;
};

}  // namespace hbf::gui
