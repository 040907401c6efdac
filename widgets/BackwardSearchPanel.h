#pragma once

#include "BackwardSearchModel.h"
#include "planner/Result.h"
#include "scene/Scene.h"

#include <QTimer>
#include <QWidget>

#include <memory>
#include <unordered_set>

class QComboBox;
class QHBoxLayout;
class QLabel;
class QLineEdit;
class QSortFilterProxyModel;
class QStackedWidget;
class QStandardItemModel;
class QTreeView;

namespace hbf::gui {

class PlannerRunner;

// The Backward search dock: the relaxed connectivity graph growing live
// (BackwardSearchModel behind a recursive filter), with its counts; and the "Why it failed" mode,
// which shows only what blocks the goal — the goal constraints never reachable, the frontier of
// their backward cone, and each frontier sampler's rejections by reason. That mode opens by itself
// when a run ends without a plan; while a run is paused it shows the same analysis made on what
// the view has seen so far. When the search history shows a past expansion (SearchHistory), the
// graph is the graph of that moment; the nodes open in the view stay open across those moves.
// Selecting a node asks for its ghosts (nodeSelected); selecting a row
// of the failure report asks for the scene object or region it names (entityRequested).
class BackwardSearchPanel : public QWidget {
    Q_OBJECT
public:
    enum class Mode { Graph, WhyFailed };
    // A graph node with more children than this stays collapsed when it appears.
    static constexpr int kAutoExpandChildren = 12;

    explicit BackwardSearchPanel(QWidget* parent = nullptr);

    // Follows this runner: clears on start, grows on its batches, diagnoses on its end.
    void attach(PlannerRunner* runner);
    // The scene the run plans (to name objects and regions in the failure report); may be null.
    void setScene(std::shared_ptr<const scene::Scene> scene);
    // Forgets the run shown: an empty graph and report (a new run, or another scene opened).
    void clear();

    BackwardSearchModel* model() const { return model_; }
    QSortFilterProxyModel* proxy() const { return proxy_; }
    QStandardItemModel* failureModel() const { return failure_; }
    QTreeView* graphView() const { return graphView_; }
    QTreeView* failureView() const { return failureView_; }
    QLineEdit* filterEdit() const { return filter_; }
    Mode mode() const;
    void setMode(Mode mode);
    // The report shown in the failure mode ("" when there is nothing to report).
    QString failureSummary() const { return failureSummary_; }

    // The scene entity ("region/<id>", "object/<id>", "fixture/<id>") a text names, "" if none.
    // Regions come first: for InRegion(A, shelf) the region is what a user looks at.
    static QString entityNamedIn(const QString& text, const scene::Scene& scene);

public slots:
    void showDiagnosis(const planner::FailureDiagnosis& diagnosis, const QString& heading);

signals:
    // A graph node was selected (kind and id as in BackwardSearchModel), or none (id = -1).
    void nodeSelected(hbf::gui::BackwardSearchModel::Kind kind, std::int32_t id);
    void entityRequested(const QString& entity);

private:
    void createModels();
    QHBoxLayout* createModeBar();
    QTreeView* createGraphView();
    QWidget* createFailurePage();
    void connectViews();
    void refreshFailureFromModel();
    void onRowsInserted(const QModelIndex& parent, int first, int last);
    void updateCounts();
    void restoreExpanded();

    BackwardSearchModel* model_ = nullptr;
    QSortFilterProxyModel* proxy_ = nullptr;
    QStandardItemModel* failure_ = nullptr;
    QComboBox* modeBox_ = nullptr;
    QLineEdit* filter_ = nullptr;
    QLabel* counts_ = nullptr;
    QLabel* failureHeading_ = nullptr;
    QStackedWidget* stack_ = nullptr;
    QTreeView* graphView_ = nullptr;
    QTreeView* failureView_ = nullptr;
    QTimer filterTimer_;
    PlannerRunner* runner_ = nullptr;
    std::shared_ptr<const scene::Scene> scene_;
    QString failureSummary_;
    bool haveFinalDiagnosis_ = false;
    std::unordered_set<std::int64_t> expanded_;  // keys (BackwardSearchModel::keyOf) of open nodes
};

}  // namespace hbf::gui
