#pragma once

#include <QWidget>

class QPlainTextEdit;

namespace hbf::gui {

// The Log dock: what the workbench did (files opened and saved, errors shown in dialogs, planner
// runs), newest last, with a time stamp. Errors are kept here after their dialog is closed.
class LogPanel : public QWidget {
    Q_OBJECT
public:
    enum class Level { Info, Warning, Error };

    explicit LogPanel(QWidget* parent = nullptr);

    void append(Level level, const QString& message);
    // The log as plain text, one line per message (tests read it).
    QString text() const;
    int lineCount() const;

public slots:
    void clear();

private:
    QPlainTextEdit* text_ = nullptr;
    int lines_ = 0;
};

}  // namespace hbf::gui
