#include "BackwardSearchPanel.h"

#include "EntityId.h"
#include "PlannerRunner.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QSortFilterProxyModel>
#include <QStackedWidget>
#include <QStandardItemModel>
#include <QTreeView>
#include <QVBoxLayout>

#include <algorithm>
#include <vector>

namespace hbf::gui {

namespace {
constexpr int kEntityRole = Qt::UserRole + 1;

bool namesToken(const QString& text, const std::string& id) {
    if (id.empty()) return false;
    const QString token = QRegularExpression::escape(QString::fromStdString(id));
    // Ids are words: "A" must not match inside "InRegion".
    const QRegularExpression re(QStringLiteral("(^|[^A-Za-z0-9_])%1($|[^A-Za-z0-9_])").arg(token));
    return re.match(text).hasMatch();
}
}  // namespace

BackwardSearchPanel::BackwardSearchPanel(QWidget* parent) : QWidget(parent) {
    createModels();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(createModeBar());
    counts_ = new QLabel(tr("No search yet: the relaxed connectivity graph (constraints and the "
                            "actions achieving them) grows here while the planner runs."),
                         this);
    counts_->setObjectName(QStringLiteral("backwardSearchCounts"));
    counts_->setWordWrap(true);
    layout->addWidget(counts_);
    stack_ = new QStackedWidget(this);
    stack_->addWidget(createGraphView());
    stack_->addWidget(createFailurePage());
    layout->addWidget(stack_, 1);
    connectViews();
}

void BackwardSearchPanel::createModels() {
    model_ = new BackwardSearchModel(this);
    proxy_ = new QSortFilterProxyModel(this);
    proxy_->setSourceModel(model_);
    proxy_->setRecursiveFilteringEnabled(true);  // a match keeps its ancestors visible
    // Node texts never change once inserted: restyling (reachability, thousands of rows a batch)
    // must not re-run the recursive filter on every changed row; inserted rows are still filtered.
    proxy_->setDynamicSortFilter(false);
    proxy_->setFilterCaseSensitivity(Qt::CaseInsensitive);
    proxy_->setFilterKeyColumn(BackwardSearchModel::Node);
    failure_ = new QStandardItemModel(this);
    failure_->setHorizontalHeaderLabels({tr("what blocks the goal"), tr("count")});
}

// The mode drop-down (whole graph / why it failed) and the filter box.
QHBoxLayout* BackwardSearchPanel::createModeBar() {
    auto* bar = new QHBoxLayout;
    modeBox_ = new QComboBox(this);
    modeBox_->setObjectName(QStringLiteral("backwardSearchMode"));
    modeBox_->addItem(tr("Whole graph"));
    modeBox_->addItem(tr("Why it failed"));
    modeBox_->setToolTip(tr("The whole relaxed connectivity graph, or only what keeps the goal "
                            "unreachable"));
    filter_ = new QLineEdit(this);
    filter_->setObjectName(QStringLiteral("backwardSearchFilter"));
    filter_->setPlaceholderText(tr("Filter nodes…"));
    filter_->setClearButtonEnabled(true);
    bar->addWidget(modeBox_);
    bar->addWidget(filter_, 1);
    return bar;
}

QTreeView* BackwardSearchPanel::createGraphView() {
    graphView_ = new QTreeView(stack_);
    graphView_->setObjectName(QStringLiteral("backwardSearchTree"));
    graphView_->setModel(proxy_);
    graphView_->setUniformRowHeights(true);  // lets the view skip measuring 10,000s of rows
    graphView_->setSelectionMode(QAbstractItemView::SingleSelection);
    QHeaderView* header = graphView_->header();
    header->setStretchLastSection(false);
    header->setSectionResizeMode(BackwardSearchModel::Node, QHeaderView::Stretch);
    header->setSectionResizeMode(BackwardSearchModel::Status, QHeaderView::Interactive);
    header->setSectionResizeMode(BackwardSearchModel::Count, QHeaderView::Interactive);
    header->resizeSection(BackwardSearchModel::Status, 80);
    header->resizeSection(BackwardSearchModel::Count, 40);
    return graphView_;
}

// The "Why it failed" page: a heading and the report's tree.
QWidget* BackwardSearchPanel::createFailurePage() {
    auto* page = new QWidget(stack_);
    auto* layout = new QVBoxLayout(page);
    layout->setContentsMargins(0, 0, 0, 0);
    failureHeading_ = new QLabel(tr("Nothing to report: run the planner; if it ends without a plan "
                                    "(or while it is paused) this shows what blocks the goal."),
                                 page);
    failureHeading_->setObjectName(QStringLiteral("failureHeading"));
    failureHeading_->setWordWrap(true);
    failureView_ = new QTreeView(page);
    failureView_->setObjectName(QStringLiteral("failureTree"));
    failureView_->setModel(failure_);
    failureView_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    failureView_->header()->setStretchLastSection(false);
    failureView_->header()->setSectionResizeMode(0, QHeaderView::Stretch);
    layout->addWidget(failureHeading_);
    layout->addWidget(failureView_);
    return page;
}

void BackwardSearchPanel::connectViews() {
    filterTimer_.setSingleShot(true);
    filterTimer_.setInterval(200);  // typing a word filters once, not once per key
    connect(filter_, &QLineEdit::textChanged, &filterTimer_, qOverload<>(&QTimer::start));
    connect(&filterTimer_, &QTimer::timeout, this, [this] {
        proxy_->setFilterFixedString(filter_->text());
        if (!filter_->text().isEmpty()) graphView_->expandToDepth(1);
    });
    connect(modeBox_, &QComboBox::currentIndexChanged, this, [this](int index) {
        stack_->setCurrentIndex(index);
        filter_->setEnabled(index == 0);
        if (index == 1 && !haveFinalDiagnosis_) refreshFailureFromModel();
    });
    connect(model_, &BackwardSearchModel::countsChanged, this, &BackwardSearchPanel::updateCounts);
    // A reset (a move in the history) closes every node: the view's own slot runs first (it was
    // connected by setModel), then this one opens again the nodes that were open and are shown.
    connect(graphView_, &QTreeView::expanded, this, [this](const QModelIndex& i) {
        expanded_.insert(model_->keyOf(proxy_->mapToSource(i)));
    });
    connect(graphView_, &QTreeView::collapsed, this, [this](const QModelIndex& i) {
        expanded_.erase(model_->keyOf(proxy_->mapToSource(i)));
    });
    connect(proxy_, &QAbstractItemModel::modelReset, this, &BackwardSearchPanel::restoreExpanded);
    connect(proxy_, &QAbstractItemModel::rowsInserted, this, &BackwardSearchPanel::onRowsInserted);
    connect(graphView_->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) {
                const QModelIndex source = proxy_->mapToSource(current);
                emit nodeSelected(model_->kindAt(source), model_->idAt(source));
            });
    connect(failureView_->selectionModel(), &QItemSelectionModel::currentChanged, this,
            [this](const QModelIndex& current) {
                // A row without an entity of its own (a sampler) shows its constraint's.
                for (QModelIndex i = current.siblingAtColumn(0); i.isValid(); i = i.parent()) {
                    const QString entity = failure_->data(i, kEntityRole).toString();
                    if (!entity.isEmpty()) {
                        emit entityRequested(entity);
                        return;
                    }
                }
            });
}

void BackwardSearchPanel::attach(PlannerRunner* runner) {
    runner_ = runner;
    connect(runner, &PlannerRunner::started, this, [this] {
        clear();
        failureHeading_->setText(tr("The run is going: pause it to see what blocks the goal so far."));
    });
    connect(runner, &PlannerRunner::eventsReady, model_, &BackwardSearchModel::addEvents);
    connect(runner, &PlannerRunner::stateChanged, this, [this](PlannerRunner::RunState state) {
        if (state == PlannerRunner::RunState::Paused && mode() == Mode::WhyFailed) refreshFailureFromModel();
    });
    connect(runner, &PlannerRunner::finished, this, [this](const planner::Result& r) {
        if (r.solved()) {
            haveFinalDiagnosis_ = true;
            failure_->removeRows(0, failure_->rowCount());
            failureSummary_.clear();
            failureHeading_->setText(tr("The run found a plan: nothing blocks the goal."));
            setMode(Mode::Graph);  // "why it failed" opened for an earlier run has nothing to say
            return;
        }
        if (r.status == planner::PlanStatus::Cancelled || r.status == planner::PlanStatus::Error) {
            // No diagnosis is made for these; what the view saw is still worth a look.
            haveFinalDiagnosis_ = false;
            if (mode() == Mode::WhyFailed) refreshFailureFromModel();
            return;
        }
        haveFinalDiagnosis_ = true;
        showDiagnosis(r.diagnosis, tr("The run ended without a plan (%1).")
                                       .arg(QString::fromLatin1(planner::toString(r.status))));
        setMode(Mode::WhyFailed);
    });
}

void BackwardSearchPanel::clear() {
    expanded_.clear();
    model_->clear();
    failure_->removeRows(0, failure_->rowCount());
    failureSummary_.clear();
    haveFinalDiagnosis_ = false;
    failureHeading_->setText(tr("Nothing to report: no run of this scene yet."));
    emit nodeSelected(BackwardSearchModel::Kind::Constraint, planner::kNoId);
}

void BackwardSearchPanel::setScene(std::shared_ptr<const scene::Scene> scene) { scene_ = std::move(scene); }

BackwardSearchPanel::Mode BackwardSearchPanel::mode() const {
    return modeBox_->currentIndex() == 1 ? Mode::WhyFailed : Mode::Graph;
}

void BackwardSearchPanel::setMode(Mode mode) { modeBox_->setCurrentIndex(mode == Mode::WhyFailed ? 1 : 0); }

void BackwardSearchPanel::restoreExpanded() {
    // Parents before children: a key's ancestors were opened first (their keys are smaller).
    std::vector<std::int64_t> keys(expanded_.begin(), expanded_.end());
    std::sort(keys.begin(), keys.end());
    for (std::int64_t key : keys) {
        const QModelIndex i = proxy_->mapFromSource(model_->indexOfKey(key));
        if (i.isValid()) graphView_->expand(i);
    }
}

void BackwardSearchPanel::refreshFailureFromModel() {
    if (!model_->isLive()) {
        // The analysis needs the samplers' whole story; a past moment has only its graph.
        failure_->removeRows(0, failure_->rowCount());
        failureSummary_.clear();
        failureHeading_->setText(tr("The history shows a past expansion: move it to its end (Live) "
                                    "to see what blocks the goal."));
        return;
    }
    if (model_->reachabilityState() == planner::kNoId) {
        failure_->removeRows(0, failure_->rowCount());
        failureSummary_.clear();
        failureHeading_->setText(tr("Nothing to report yet: no state has been expanded."));
        return;
    }
    const bool paused = runner_ && runner_->state() == PlannerRunner::RunState::Paused;
    showDiagnosis(model_->diagnosis(),
                  tr("%1: what blocks the goal in state %2.")
                      .arg(paused ? tr("Paused") : tr("So far"))
                      .arg(model_->reachabilityState()));
}

QString BackwardSearchPanel::entityNamedIn(const QString& text, const scene::Scene& scene) {
    for (const scene::Region& r : scene.regions)
        if (namesToken(text, r.id)) return EntityId::region(r.id);
    for (const scene::MovableObject& o : scene.objects)
        if (namesToken(text, o.id)) return EntityId::object(o.id);
    for (const scene::Fixture& f : scene.fixtures)
        if (namesToken(text, f.id)) return EntityId::fixture(f.id);
    return {};
}

void BackwardSearchPanel::showDiagnosis(const planner::FailureDiagnosis& d, const QString& heading) {
    failure_->removeRows(0, failure_->rowCount());
    QStringList lines;
    auto row = [this](const QString& text, const QVariant& count, const QColor& colour = {}) {
        auto* item = new QStandardItem(text);
        item->setToolTip(text);
        if (colour.isValid()) item->setForeground(colour);
        if (scene_) item->setData(entityNamedIn(text, *scene_), kEntityRole);
        auto* n = new QStandardItem(count.isNull() ? QString() : count.toString());
        n->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        return QList<QStandardItem*>{item, n};
    };
    const QColor red(0xc0, 0x39, 0x2b);
    for (const planner::UnreachedGoal& g : d.unreachedGoals) {
        const QString goal = QString::fromStdString(g.text);
        auto goalRow = row(tr("goal %1 is not reachable").arg(goal), {}, red);
        lines << tr("goal %1 is not reachable").arg(goal);
        for (const planner::FrontierConstraint& f : g.frontier) {
            const QString text = QString::fromStdString(f.text);
            auto fRow = row(f.samplers.empty() ? tr("%1 — no sampler for it").arg(text)
                                               : tr("%1 — %n achiever(s)", nullptr, f.achievers).arg(text),
                            {}, red);
            lines << QStringLiteral("  ") + fRow.front()->text();
            for (const planner::SamplerReport& s : f.samplers) {
                QString what = tr("sampler %1: %n call(s), ", nullptr, int(s.calls))
                                   .arg(QString::fromStdString(s.sampler)) +
                               tr("%1 tried, %2 accepted").arg(s.stats.tried).arg(s.stats.accepted);
                if (s.exhausted) what += tr(", exhausted");
                auto sRow = row(what, QVariant::fromValue(s.stats.rejectedTotal()));
                lines << QStringLiteral("    ") + what;
                for (const auto& [reason, n] : s.stats.rejected) {
                    auto rRow = row(tr("rejected: %1").arg(QString::fromStdString(reason)),
                                    QVariant::fromValue(n));
                    lines << QStringLiteral("      %1 × rejected: %2").arg(n).arg(QString::fromStdString(reason));
                    sRow.front()->appendRow(rRow);
                }
                fRow.front()->appendRow(sRow);
            }
            goalRow.front()->appendRow(fRow);
        }
        failure_->appendRow(goalRow);
    }
    if (d.unreachedGoals.empty()) {
        failure_->appendRow(row(tr("Every goal constraint is reachable in the relaxation: the forward "
                                   "search has not yet found the order that combines them."),
                                {}));
    }
    failureSummary_ = lines.join(QLatin1Char('\n'));
    failureHeading_->setText(heading);
    failureView_->expandAll();
}

void BackwardSearchPanel::onRowsInserted(const QModelIndex& parent, int first, int last) {
    // Goals and the nodes right under them open when small; a large subtree (hundreds of sampled
    // achievers) stays collapsed with its count showing, so the view stays readable and cheap.
    const int depth = [&] {
        int d = 0;
        for (QModelIndex p = parent; p.isValid(); p = p.parent()) ++d;
        return d;
    }();
    if (depth > 1) return;
    for (int r = first; r <= last; ++r) {
        const QModelIndex i = proxy_->index(r, 0, parent);
        if (proxy_->rowCount(i) <= kAutoExpandChildren) graphView_->expand(i);
    }
}

void BackwardSearchPanel::updateCounts() {
    counts_->setText(model_->countsText());
    if (mode() == Mode::WhyFailed && !haveFinalDiagnosis_ && runner_ &&
        runner_->state() == PlannerRunner::RunState::Paused) {
        refreshFailureFromModel();  // a step while paused changes what blocks
    }
}

}  // namespace hbf::gui
