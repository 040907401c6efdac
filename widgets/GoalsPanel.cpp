#include "GoalsPanel.h"

#include "EntityId.h"
#include "SceneDocument.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QStyle>
#include <QVBoxLayout>

namespace hbf::gui {

namespace {
using T = scene::GoalConstraint::Type;

struct TypeChoice {
    T type;
    const char* label;
};
const TypeChoice kTypes[] = {
    {T::InRegion, "object in region"},   {T::On, "object on object"}, {T::Holding, "holding object"},
    {T::HandEmpty, "hand empty"},        {T::RobotAtHome, "robot at home"},
    {T::Cleaned, "object cleaned"},      {T::Cooked, "object cooked"},
};

bool needsObject(T t) { return t != T::HandEmpty && t != T::RobotAtHome; }

// Keeps the chosen entry when the choices are refilled, so an edit elsewhere never resets the form.
void refill(QComboBox* box, const QStringList& items) {
    const QString current = box->currentText();
    QSignalBlocker block(box);
    box->clear();
    box->addItems(items);
    const int i = box->findText(current);
    box->setCurrentIndex(i >= 0 ? i : (items.isEmpty() ? -1 : 0));
}
}  // namespace

GoalsPanel::GoalsPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    list_ = new QListWidget(this);
    list_->setObjectName(QStringLiteral("goalsList"));
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    layout->addWidget(list_, 1);

    auto* form = new QFormLayout;
    type_ = new QComboBox(this);
    type_->setObjectName(QStringLiteral("goalType"));
    for (const TypeChoice& c : kTypes) type_->addItem(tr(c.label), static_cast<int>(c.type));
    object_ = new QComboBox(this);
    object_->setObjectName(QStringLiteral("goalObject"));
    target_ = new QComboBox(this);
    target_->setObjectName(QStringLiteral("goalTarget"));
    targetLabel_ = new QLabel(tr("Region"), this);
    form->addRow(tr("Goal"), type_);
    form->addRow(tr("Object"), object_);
    form->addRow(targetLabel_, target_);
    layout->addLayout(form);

    auto* buttons = new QHBoxLayout;
    add_ = new QPushButton(tr("Add Goal"), this);
    add_->setObjectName(QStringLiteral("goalAdd"));
    remove_ = new QPushButton(tr("Remove"), this);
    remove_->setObjectName(QStringLiteral("goalRemove"));
    buttons->addWidget(add_);
    buttons->addWidget(remove_);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    error_ = new QLabel(this);
    error_->setObjectName(QStringLiteral("goalError"));
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #d9534f"));
    layout->addWidget(error_);

    connect(type_, &QComboBox::currentIndexChanged, this, [this] {
        fillChoices();
        updateForm();
    });
    connect(object_, &QComboBox::currentIndexChanged, this, &GoalsPanel::fillChoices);
    connect(add_, &QPushButton::clicked, this, &GoalsPanel::addFromForm);
    connect(remove_, &QPushButton::clicked, this, &GoalsPanel::removeSelected);
    connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
        remove_->setEnabled(row >= 0);
        if (syncing_ || !document_ || row < 0) return;
        document_->setSelection(EntityId::goal(row));
    });
    refresh();
}

void GoalsPanel::setDocument(SceneDocument* document) {
    if (document_) disconnect(document_, nullptr, this, nullptr);
    document_ = document;
    if (document_) {
        connect(document_, &SceneDocument::sceneChanged, this, &GoalsPanel::refresh);
        connect(document_, &SceneDocument::selectionChanged, this, &GoalsPanel::syncSelection);
    }
    error_->clear();
    refresh();
}

QString GoalsPanel::lastError() const { return error_->text(); }

void GoalsPanel::refresh() {
    syncing_ = true;
    list_->clear();
    if (document_) {
        const auto& goals = document_->scene().goal;
        for (int i = 0; i < static_cast<int>(goals.size()); ++i) {
            auto* item = new QListWidgetItem(
                QStringLiteral("%1. %2").arg(i + 1).arg(
                    SceneDocument::describeGoal(goals[static_cast<std::size_t>(i)])),
                list_);
            const QString issue = document_->goalIssue(i);
            if (!issue.isEmpty()) {
                item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxWarning));
                item->setToolTip(tr("Cannot be planned: %1. Remove this goal, or undo the delete.")
                                     .arg(issue));
                item->setData(Qt::UserRole, issue);
            }
        }
        if (goals.empty()) {
            auto* item = new QListWidgetItem(tr("No goal yet: add one below."), list_);
            item->setFlags(Qt::NoItemFlags);
        }
    }
    syncing_ = false;
    fillChoices();
    updateForm();
    syncSelection(document_ ? document_->selection() : QString());
}

void GoalsPanel::fillChoices() {
    QStringList objects, targets;
    const T type = static_cast<T>(type_->currentData().toInt());
    if (document_) {
        const scene::Scene& s = document_->scene();
        for (const auto& o : s.objects) objects << QString::fromStdString(o.id);
        if (type == T::InRegion) {
            for (const auto& r : s.regions) targets << QString::fromStdString(r.id);
        } else if (type == T::On) {
            // Anything an object can rest on: other objects first, then the fixtures.
            for (const auto& o : s.objects) {
                if (QString::fromStdString(o.id) != object_->currentText()) {
                    targets << QString::fromStdString(o.id);
                }
            }
            for (const auto& f : s.fixtures) targets << QString::fromStdString(f.id);
        }
    }
    refill(object_, objects);
    refill(target_, targets);
}

void GoalsPanel::updateForm() {
    const T type = static_cast<T>(type_->currentData().toInt());
    object_->setEnabled(needsObject(type));
    const bool hasTarget = type == T::InRegion || type == T::On;
    target_->setVisible(hasTarget);
    targetLabel_->setVisible(hasTarget);
    targetLabel_->setText(type == T::On ? tr("Resting on") : tr("Region"));
    add_->setEnabled(document_ != nullptr);
    remove_->setEnabled(list_->currentRow() >= 0 && document_ &&
                        list_->currentRow() < static_cast<int>(document_->scene().goal.size()));
}

void GoalsPanel::syncSelection(const QString& entity) {
    const EntityId e = EntityId::parse(entity);
    syncing_ = true;
    if (e.kind == EntityId::Kind::Goal && e.goalIndex < list_->count()) {
        list_->setCurrentRow(e.goalIndex);
    } else {
        list_->setCurrentRow(-1);
        list_->clearSelection();
    }
    syncing_ = false;
    updateForm();
}

void GoalsPanel::addFromForm() {
    if (!document_) return;
    scene::GoalConstraint g;
    g.type = static_cast<T>(type_->currentData().toInt());
    if (needsObject(g.type)) g.object = object_->currentText().toStdString();
    if (g.type == T::InRegion) g.region = target_->currentText().toStdString();
    if (g.type == T::On) g.base = target_->currentText().toStdString();
    QString why;
    if (document_->addGoal(g, &why)) {
        error_->clear();
    } else {
        error_->setText(tr("Not added: %1.").arg(why));
    }
}

void GoalsPanel::removeSelected() {
    if (!document_) return;
    const int row = list_->currentRow();
    if (row >= 0 && row < static_cast<int>(document_->scene().goal.size())) {
        document_->removeGoal(row);
    }
}

}  // namespace hbf::gui
