#include "GhostController.h"

#include "ApproximatePlanModel.h"
#include "BackwardSearchPanel.h"
#include "ForwardSearchModel.h"
#include "PlannerPanel.h"
#include "SceneView.h"

#include <QAbstractItemView>
#include <QItemSelectionModel>

namespace hbf::gui {

GhostController::GhostController(PlannerPanel* planner, BackwardSearchPanel* backward,
                                 ForwardSearchModel* forward, QAbstractItemView* forwardView,
                                 ApproximatePlanModel* approximate, QAbstractItemView* approximateView,
                                 SceneView* view, QObject* parent)
    : QObject(parent),
      planner_(planner),
      backward_(backward),
      forward_(forward),
      approximate_(approximate),
      view_(view),
      layer_(std::make_unique<GhostLayer>()) {
    view_->addLayer(layer_->node());
    connect(planner_->runner(), &PlannerRunner::started, this, [this] {
        layer_->setScene(planner_->runScene());
        backward_->setScene(planner_->runScene());
        drawn();
    });
    connect(backward_, &BackwardSearchPanel::nodeSelected, this, &GhostController::showBackwardNode);
    if (forwardView) {
        connect(forwardView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
                [this](const QModelIndex& current) {
                    const planner::StateExpanded* x = forward_->expansionAt(current.row());
                    showForwardState(x ? x->id : planner::kNoId);
                });
    }
    if (approximateView) {
        connect(approximateView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
                [this](const QModelIndex& current) { showAction(approximate_->actionAt(current.row())); });
    }
}

GhostController::~GhostController() = default;

void GhostController::clear() {
    layer_->clear();
    drawn();
}

void GhostController::forgetRun() {
    layer_->setScene({});
    drawn();
}

void GhostController::drawn() {
    view_->requestFrame();
    emit ghostsChanged(layer_->robotGhosts(), layer_->objectGhosts());
}

void GhostController::showBackwardNode(BackwardSearchModel::Kind kind, std::int32_t id) {
    if (id == planner::kNoId) return clear();
    if (kind == BackwardSearchModel::Kind::Action) return showAction(id);
    const BackwardSearchModel* model = backward_->model();
    const QModelIndex node = model->indexOfConstraint(id);
    std::vector<std::shared_ptr<const planner::ActionPayload>> keep;
    std::vector<const planner::ActionPayload*> payloads;
    for (int r = 0; r < model->rowCount(node) && int(payloads.size()) < kMaxAchieverGhosts; ++r) {
        auto p = model->payload(model->idAt(model->index(r, 0, node)));
        if (!p) continue;
        payloads.push_back(p.get());
        keep.push_back(std::move(p));
    }
    layer_->showActions(payloads);
    drawn();
}

void GhostController::showAction(planner::ActionId id) {
    const auto payload = backward_->model()->payload(id);
    if (payload) layer_->showAction(payload.get());
    else layer_->clear();
    drawn();
}

void GhostController::showForwardState(planner::StateId state) {
    approximate_->pinState(state);
    if (state == planner::kNoId) return clear();
    std::vector<std::shared_ptr<const planner::ActionPayload>> keep;
    std::vector<const planner::ActionPayload*> path;
    for (planner::ActionId a : forward_->actionsFromRoot(state)) {
        auto p = backward_->model()->payload(a);
        path.push_back(p.get());
        keep.push_back(std::move(p));
    }
    layer_->showState(path);
    drawn();
}

}  // namespace hbf::gui
