#include "ParamEditor.h"

#include "Settings.h"
#include "planio/ParamCatalogue.h"
#include "planio/ProblemFile.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace hbf::gui {

namespace {

const QString kSettingsGroup = QStringLiteral("plannerParameters");
const QColor kBadValue(255, 190, 190);

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

// "manip.ik.restarts" -> "manip": the owner a parameter is grouped under.
std::string prefixOf(const std::string& name) {
    return name.substr(0, name.find('.'));
}

}  // namespace

ParamEditor::ParamEditor(QWidget* parent)
    : QWidget(parent), params_(planio::allParams()), defaults_(planio::allParams()) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    toggle_ = new QToolButton(this);
    toggle_->setObjectName(QStringLiteral("paramToggle"));
    toggle_->setCheckable(true);
    toggle_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    toggle_->setArrowType(Qt::RightArrow);
    toggle_->setAutoRaise(true);
    toggle_->setToolTip(
        tr("The declared tuning parameters of the search and the tabletop domain "
           "(hbf plan --list-params)"));
    layout->addWidget(toggle_);
    body_ = new QWidget(this);
    auto* bodyLayout = new QVBoxLayout(body_);
    bodyLayout->setContentsMargins(0, 0, 0, 0);
    tree_ = new QTreeWidget(body_);
    tree_->setObjectName(QStringLiteral("paramTree"));
    tree_->setHeaderLabels({tr("Name"), tr("Value"), tr("Unit"), tr("Range"), tr("Default"), {}});
    tree_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                           QAbstractItemView::SelectedClicked);
    tree_->setUniformRowHeights(true);
    tree_->setMinimumHeight(160);
    bodyLayout->addWidget(tree_, 1);
    auto* bar = new QHBoxLayout;
    status_ = new QLabel(body_);
    status_->setObjectName(QStringLiteral("paramStatus"));
    status_->setWordWrap(true);
    resetAll_ = new QPushButton(tr("Reset all"), body_);
    resetAll_->setObjectName(QStringLiteral("paramResetAll"));
    resetAll_->setToolTip(tr("Every parameter back to its default"));
    bar->addWidget(status_, 1);
    bar->addWidget(resetAll_);
    bodyLayout->addLayout(bar);
    layout->addWidget(body_, 1);

    buildTree();
    setBaseline(planio::runParams(scene::SceneKind::Tabletop, {}));
    restore();
    connect(toggle_, &QToolButton::toggled, this, &ParamEditor::setExpanded);
    connect(resetAll_, &QPushButton::clicked, this, &ParamEditor::resetAll);
    connect(tree_, &QTreeWidget::itemChanged, this, &ParamEditor::onItemChanged);
    setExpanded(false);
}

// One top-level item a prefix (search.*, manip.*), one child a parameter, in declaration order.
void ParamEditor::buildTree() {
    const QSignalBlocker block(tree_);
    std::map<std::string, QTreeWidgetItem*> groups;
    for (const ParamSpec& spec : params_.specs()) {
        const std::string prefix = prefixOf(spec.name);
        QTreeWidgetItem*& group = groups[prefix];
        if (!group) {
            group = new QTreeWidgetItem(tree_, {qs(prefix) + QStringLiteral(".*")});
            group->setFlags(Qt::ItemIsEnabled);
            group->setFirstColumnSpanned(true);
            group->setExpanded(true);
        }
        auto* item = new QTreeWidgetItem(group);
        item->setData(NameColumn, Qt::UserRole, qs(spec.name));
        item->setText(NameColumn, qs(spec.name.substr(prefix.size() + 1)));
        item->setText(UnitColumn, qs(spec.unit));
        item->setText(RangeColumn, qs(ParamSet::rangeText(spec)));
        const QString tip = QStringLiteral("%1 (%2)\n%3")
                                .arg(qs(spec.name), qs(toString(spec.type)), qs(spec.description));
        for (int c = NameColumn; c <= DefaultColumn; ++c) item->setToolTip(c, tip);
        rows_[spec.name] = item;
        auto* button = new QToolButton(tree_);
        button->setText(tr("Reset"));
        button->setAutoRaise(true);
        button->setToolTip(tr("Back to the default"));
        const std::string name = spec.name;
        connect(button, &QToolButton::clicked, this, [this, name] { reset(name); });
        tree_->setItemWidget(item, ResetColumn, button);
        resets_[spec.name] = button;
    }
    tree_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    tree_->header()->setStretchLastSection(false);
}

std::vector<std::pair<std::string, double>> ParamEditor::settings() const {
    std::vector<std::pair<std::string, double>> out;
    for (const ParamSpec& spec : params_.specs()) {
        if (isChanged(spec.name)) out.emplace_back(spec.name, params_.value(spec.name));
    }
    return out;
}

void ParamEditor::setBaseline(ParamSet next) {
    // A value at the old default follows the new one; a value the user changed stays.
    for (const ParamSpec& spec : params_.specs()) {
        if (!isChanged(spec.name)) (void)params_.set(spec.name, next.value(spec.name));
    }
    defaults_ = std::move(next);
    refreshAll();
}

void ParamEditor::refreshRow(const std::string& name) {
    QTreeWidgetItem* item = rows_.at(name);
    const ParamSpec& spec = *params_.find(name);
    const bool changed = isChanged(name);
    const QString error = this->error(name);
    const QSignalBlocker block(tree_);
    Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (spec.type == ParamType::Boolean) {
        item->setText(ValueColumn, {});
        item->setCheckState(ValueColumn, params_.flag(name) ? Qt::Checked : Qt::Unchecked);
        if (!locked_) flags |= Qt::ItemIsUserCheckable;
    } else {
        if (error.isEmpty()) item->setText(ValueColumn, qs(params_.format(name)));
        if (!locked_) flags |= Qt::ItemIsEditable;
    }
    item->setFlags(flags);
    item->setText(DefaultColumn, qs(defaults_.format(name)));
    QFont font = item->font(NameColumn);
    font.setBold(changed);
    item->setFont(NameColumn, font);
    item->setFont(ValueColumn, font);
    item->setBackground(ValueColumn, error.isEmpty() ? QBrush() : QBrush(kBadValue));
    item->setToolTip(ValueColumn, error.isEmpty() ? item->toolTip(NameColumn) : error);
    resets_.at(name)->setEnabled(!locked_ && (changed || !error.isEmpty()));
}

void ParamEditor::refreshAll() {
    int changed = 0;
    for (const auto& [name, item] : rows_) {
        refreshRow(name);
        if (isChanged(name)) ++changed;
    }
    toggle_->setText(changed ? tr("Parameters (%n changed)", nullptr, changed) : tr("Parameters"));
    resetAll_->setEnabled(!locked_ && (changed > 0 || !errors_.empty()));
    if (!errors_.empty())
        status_->setText(errors_.begin()->second);
    else if (locked_)
        status_->setText(tr("Locked while the planner runs."));
    else
        status_->setText(tr("%n parameter(s) changed from the default", nullptr, changed));
}

void ParamEditor::onItemChanged(QTreeWidgetItem* item, int column) {
    if (column != ValueColumn) return;
    const std::string name = item->data(NameColumn, Qt::UserRole).toString().toStdString();
    const ParamSpec* spec = params_.find(name);
    if (!spec) return;
    if (locked_) {  // cannot happen through the view (the cell is read only), only through code
        refreshAll();
        return;
    }
    const QString text =
        spec->type == ParamType::Boolean
            ? (item->checkState(ValueColumn) == Qt::Checked ? QStringLiteral("true")
                                                            : QStringLiteral("false"))
            : item->text(ValueColumn).trimmed();
    (void)setValue(name, text);
}

std::optional<QString> ParamEditor::setValue(const std::string& name, const QString& text) {
    if (!params_.find(name)) return tr("unknown parameter '%1'").arg(qs(name));
    if (locked_) return tr("the parameters are locked while the planner runs");
    if (const auto why = params_.set(name, text.toStdString())) {
        errors_[name] = qs(*why);
        {
            const QSignalBlocker block(tree_);
            rows_.at(name)->setText(ValueColumn, text);  // what was typed stays, in red
        }
        refreshAll();
        return errors_[name];
    }
    errors_.erase(name);
    applied();
    return std::nullopt;
}

void ParamEditor::reset(const std::string& name) {
    if (locked_ || !params_.find(name)) return;
    errors_.erase(name);
    (void)params_.set(name, defaults_.value(name));
    applied();
}

void ParamEditor::resetAll() {
    if (locked_) return;
    errors_.clear();
    params_ = defaults_;
    applied();
}

void ParamEditor::applied() {
    refreshAll();
    save();
    emit changed();
}

bool ParamEditor::isChanged(const std::string& name) const {
    return params_.value(name) != defaults_.value(name);
}

QString ParamEditor::error(const std::string& name) const {
    const auto it = errors_.find(name);
    return it == errors_.end() ? QString() : it->second;
}

void ParamEditor::applySearchOptions(planner::PlannerOptions& options) const {
    for (const ParamSpec& spec : params_.specs()) {
        if (prefixOf(spec.name) == "search") (void)options.set(spec.name, params_.value(spec.name));
    }
}

QStringList ParamEditor::setArguments() const {
    QStringList out;
    for (const ParamSpec& spec : params_.specs()) {
        if (isChanged(spec.name))
            out << QStringLiteral("%1=%2").arg(qs(spec.name), qs(params_.format(spec.name)));
    }
    return out;
}

void ParamEditor::setLocked(bool locked) {
    if (locked == locked_) return;
    locked_ = locked;
    if (locked) errors_.clear();  // a refused text is not kept through a run
    refreshAll();
}

void ParamEditor::setExpanded(bool expanded) {
    {
        const QSignalBlocker block(toggle_);
        toggle_->setChecked(expanded);
    }
    toggle_->setArrowType(expanded ? Qt::DownArrow : Qt::RightArrow);
    body_->setVisible(expanded);
}

bool ParamEditor::isExpanded() const {
    return toggle_->isChecked();
}

QTreeWidgetItem* ParamEditor::row(const std::string& name) const {
    const auto it = rows_.find(name);
    return it == rows_.end() ? nullptr : it->second;
}

QToolButton* ParamEditor::resetButton(const std::string& name) const {
    const auto it = resets_.find(name);
    return it == resets_.end() ? nullptr : it->second;
}

// The changed values only, by name, as text: a default that changes in a later version applies,
// and a value stored for a parameter that no longer exists or fits is dropped with a message.
void ParamEditor::save() const {
    const auto settings = openSettings();
    settings->remove(kSettingsGroup);
    settings->beginGroup(kSettingsGroup);
    for (const ParamSpec& spec : params_.specs()) {
        if (isChanged(spec.name)) settings->setValue(qs(spec.name), qs(params_.format(spec.name)));
    }
    settings->endGroup();
}

void ParamEditor::restore() {
    const auto settings = openSettings();
    settings->beginGroup(kSettingsGroup);
    QStringList dropped;
    for (const QString& key : settings->childKeys()) {
        const QString text = settings->value(key).toString();
        if (const auto why = params_.set(key.toStdString(), text.toStdString()))
            dropped << QString::fromStdString(*why);
    }
    settings->endGroup();
    refreshAll();
    if (dropped.isEmpty()) return;
    save();
    // After the constructor, when the owner has connected message().
    QTimer::singleShot(0, this, [this, dropped] {
        for (const QString& why : dropped)
            emit message(tr("a saved planner parameter was dropped: %1").arg(why));
    });
}

}  // namespace hbf::gui
