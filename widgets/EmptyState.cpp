#include "EmptyState.h"

#include <QLabel>
#include <QVBoxLayout>

namespace hbf::gui {

EmptyState::EmptyState(const QString& title, const QString& explanation, QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("emptyState"));
    auto* layout = new QVBoxLayout(this);
    layout->addStretch(1);
    title_ = new QLabel(title, this);
    title_->setAlignment(Qt::AlignCenter);
    QFont bold = title_->font();
    bold.setBold(true);
    title_->setFont(bold);
    title_->setEnabled(false);  // drawn in the palette's disabled (grey) text colour
    explanation_ = new QLabel(explanation, this);
    explanation_->setAlignment(Qt::AlignCenter);
    explanation_->setWordWrap(true);
    explanation_->setEnabled(false);
    layout->addWidget(title_);
    layout->addWidget(explanation_);
    layout->addStretch(2);
}

QString EmptyState::title() const { return title_->text(); }
QString EmptyState::explanation() const { return explanation_->text(); }
void EmptyState::setExplanation(const QString& text) { explanation_->setText(text); }

}  // namespace hbf::gui
