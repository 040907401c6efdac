#include "planio/PlanCheck.h"

#include "manipulation/ManipulationPlanValidator.h"
#include "planio/PlanFileError.h"
#include "planio/PlanReader.h"
#include "planio/PlanReplay.h"
#include "planner/model/PlanValidator.h"

namespace hbf::planio {

const char* toString(PlanCheckStatus status) {
    switch (status) {
        case PlanCheckStatus::Valid:
            return "valid";
        case PlanCheckStatus::Invalid:
            return "invalid";
        case PlanCheckStatus::BadPlanFile:
            return "bad plan file";
        case PlanCheckStatus::SceneMismatch:
            return "scene mismatch";
    }
    return "?";
}

PlanCheckResult checkPlanFile(LoadedProblem& scene, const std::string& planPath) {
    PlanFile plan;
    try {
        plan = loadPlan(planPath);
    } catch (const PlanFileError& e) {
        return {PlanCheckStatus::BadPlanFile, -1, 0, e.what()};
    }
    return checkPlan(scene, plan, planPath);
}

PlanCheckResult checkPlan(LoadedProblem& scene, const PlanFile& plan, const std::string& planName) {
    PlanCheckResult r;
    r.length = plan.actions.size();
    if (plan.sceneKind != scene.kind) {
        r.status = PlanCheckStatus::SceneMismatch;
        r.message = planName + ": scene.kind: the plan is for a " + plan.sceneKind +
                    " problem, but " + scene.path + " is a " + scene.kind + " problem";
        return r;
    }
    if (plan.sceneHash != scene.hash) {
        r.status = PlanCheckStatus::SceneMismatch;
        r.message = planName + ": scene.hash: the plan was made for another scene ('" +
                    plan.scenePath + "', " + plan.sceneHash + "), not for " + scene.path + " (" +
                    scene.hash + "): the scene file differs or was edited";
        return r;
    }
    if (plan.status != "solved") {
        r.status = PlanCheckStatus::Invalid;
        r.message =
            planName + ": status: the file holds no plan (the run ended '" + plan.status + "')";
        return r;
    }
    std::vector<planner::Action> actions;
    try {
        actions = scene.world() ? replayTabletop(plan, *scene.world(), planName)
                                : replayDiscrete(plan, *scene.problem, planName);
    } catch (const PlanFileError& e) {
        // The plan is well-formed but one step does not fit this scene.
        r.status = PlanCheckStatus::Invalid;
        const std::string prefix = "actions[";
        const std::string& f = e.field();
        if (f.rfind(prefix, 0) == 0) r.failedStep = std::stoi(f.substr(prefix.size()));
        r.message = e.what();
        return r;
    }
    const planner::ValidationReport report =
        scene.world() ? manipulation::ManipulationPlanValidator(*scene.world()).validate(actions)
                      : planner::PlanValidator(*scene.problem).validate(actions);
    if (report.valid) {
        r.status = PlanCheckStatus::Valid;
        r.message = report.message;
        return r;
    }
    r.status = PlanCheckStatus::Invalid;
    r.failedStep = report.failedStep;
    std::string where = planName;
    if (report.failedStep >= 0 && report.failedStep < static_cast<int>(plan.actions.size())) {
        const PlanAction& a = plan.actions[static_cast<std::size_t>(report.failedStep)];
        if (a.pos.line > 0)
            where += ":" + std::to_string(a.pos.line) + ":" + std::to_string(a.pos.column);
        where += ": actions[" + std::to_string(report.failedStep) + "]";
    }
    r.message = where + ": " + report.message;
    return r;
}

}  // namespace hbf::planio
