#include "LogPanel.h"

#include <QDateTime>
#include <QHBoxLayout>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace hbf::gui {

namespace {
// A long session must not grow the log without bound.
constexpr int kMaxLines = 5000;
}

LogPanel::LogPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    text_ = new QPlainTextEdit(this);
    text_->setReadOnly(true);
    text_->setMaximumBlockCount(kMaxLines);
    text_->setLineWrapMode(QPlainTextEdit::NoWrap);
    text_->setPlaceholderText(tr("Nothing logged yet: opening, saving and planning report here."));
    layout->addWidget(text_);
    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    auto* clearButton = new QPushButton(tr("Clear"), this);
    connect(clearButton, &QPushButton::clicked, this, &LogPanel::clear);
    buttons->addWidget(clearButton);
    layout->addLayout(buttons);
}

void LogPanel::append(Level level, const QString& message) {
    const QString stamp = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
    QString prefix;
    if (level == Level::Warning) prefix = tr("warning: ");
    if (level == Level::Error) prefix = tr("error: ");
    text_->appendPlainText(QStringLiteral("%1  %2%3").arg(stamp, prefix, message));
    lines_ = std::min(lines_ + 1, kMaxLines);
}

QString LogPanel::text() const { return text_->toPlainText(); }
int LogPanel::lineCount() const { return lines_; }

void LogPanel::clear() {
    text_->clear();
    lines_ = 0;
}

}  // namespace hbf::gui
