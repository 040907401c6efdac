#pragma once

#include "BackwardSearchModel.h"
#include "GhostLayer.h"

#include <QObject>

#include <memory>

class QAbstractItemView;

namespace hbf::gui {

class ApproximatePlanModel;
class BackwardSearchPanel;
class ForwardSearchModel;
class PlannerPanel;
class SceneView;

// Ties the search views' selections to the ghosts in the 3D view: a backward-search
// action shows its sampled values, a constraint the values of its achievers, an approximate-plan
// action its own, a forward-search state the whole state (and pins that state's relaxed plan in
// the Approximate plan dock). The ghosts draw the run's scene, taken when the run starts, so a
// scene edited, replaced or re-run mid-way never pairs one run's values with another's scene.
class GhostController : public QObject {
    Q_OBJECT
public:
    // Most achievers drawn for one selected constraint: beyond this the ghosts are a blur.
    static constexpr int kMaxAchieverGhosts = 8;

    GhostController(PlannerPanel* planner, BackwardSearchPanel* backward,
                    ForwardSearchModel* forward, QAbstractItemView* forwardView,
                    ApproximatePlanModel* approximate, QAbstractItemView* approximateView,
                    SceneView* view, QObject* parent = nullptr);
    ~GhostController() override;

    GhostLayer* layer() const { return layer_.get(); }

    void showBackwardNode(BackwardSearchModel::Kind kind, std::int32_t id);
    void showForwardState(planner::StateId state);
    void showAction(planner::ActionId id);
    void clear();
    // Clears the ghosts and drops the run's scene (another scene was opened).
    void forgetRun();

signals:
    // After every change: how many robot and object ghosts are drawn (the status bar's legend).
    void ghostsChanged(int robots, int objects);

private:
    void drawn();

    PlannerPanel* planner_;
    BackwardSearchPanel* backward_;
    ForwardSearchModel* forward_;
    ApproximatePlanModel* approximate_;
    SceneView* view_;
    std::unique_ptr<GhostLayer> layer_;
};

}  // namespace hbf::gui
