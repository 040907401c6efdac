#pragma once

#include <QObject>
#include <QStringList>

namespace hbf::gui {

// The most recently opened scene files, newest first, kept in the settings (key "recentFiles").
class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int kMaxFiles = 8;

    explicit RecentFiles(QObject* parent = nullptr);

    QStringList files() const { return files_; }
    // Moves (or adds) an absolute path to the front and persists the list.
    void add(const QString& path);
    void remove(const QString& path);
    void clear();

signals:
    void changed();

private:
    void store();

    QStringList files_;
};

}  // namespace hbf::gui
