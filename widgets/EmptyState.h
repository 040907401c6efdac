#pragma once

#include <QWidget>

class QLabel;

namespace hbf::gui {

// What a dock shows while it has nothing to show: a title and one sentence saying what will appear
// here and what makes it appear. Never fake data.
class EmptyState : public QWidget {
    Q_OBJECT
public:
    EmptyState(const QString& title, const QString& explanation, QWidget* parent = nullptr);

    QString title() const;
    QString explanation() const;
    void setExplanation(const QString& text);

private:
    QLabel* title_ = nullptr;
    QLabel* explanation_ = nullptr;
};

}  // namespace hbf::gui
