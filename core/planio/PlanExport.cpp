#include "planio/PlanExport.h"

#include "manipulation/ManipulationPayload.h"
#include "manipulation/ManipulationWorld.h"
#include "planio/MotionFields.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <stdexcept>

namespace hbf::planio {
namespace {

PlanPose toPlanPose(const geometry::Pose& pose) {
    PlanPose p;
    const Eigen::Vector3d t = pose.translation();
    p.xyz = {t.x(), t.y(), t.z()};
    Eigen::Quaterniond q(pose.rotation());
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();  // one canonical sign, as the scene writer does
    p.quat = {q.w(), q.x(), q.y(), q.z()};
    return p;
}

std::vector<double> toVector(const Eigen::VectorXd& q) { return {q.data(), q.data() + q.size()}; }

PlanMotion toMotion(const manipulation::ManipulationPayload& p,
                    const manipulation::ManipulationWorld& w) {
    PlanMotion m;
    m.kind = manipulation::toString(p.kind);
    const auto has = [&](std::string_view f) {
        const auto& fields = motionFields(m.kind);
        return std::find(fields.begin(), fields.end(), f) != fields.end();
    };
    const auto objectName = [&](int o) -> std::string {
        if (o < 0 || o >= w.objectCount())
            throw std::invalid_argument("a " + m.kind + " action names object index " +
                                        std::to_string(o) + " (the scene has " +
                                        std::to_string(w.objectCount()) + ")");
        return w.object(o).id;
    };
    if (has("object")) m.object = objectName(p.object);
    if (has("base")) m.base = objectName(p.base);
    if (has("region")) m.region = w.region(p.region).id;
    if (has("held")) {
        if (!p.held) throw std::invalid_argument("a " + m.kind + " action without a grasp");
        m.held = PlanGrasp{objectName(p.held->object), toPlanPose(p.held->grasp)};
    }
    if (has("object_before")) m.objectBefore = toPlanPose(p.objectBefore);
    if (has("object_after")) m.objectAfter = toPlanPose(p.objectAfter);
    if (has("path")) {
        for (const Eigen::VectorXd& q : p.path) m.path.push_back(toVector(q));
    }
    if (has("object_path")) {
        for (const geometry::Pose& pose : p.objectPath) m.objectPath.push_back(toPlanPose(pose));
    }
    return m;
}

}  // namespace

PlanFile exportPlan(const planner::Problem& problem, const planner::Result& result,
                    const planner::PlannerOptions& options, const PlanOrigin& origin,
                    const manipulation::ManipulationWorld* world) {
    PlanFile f;
    f.scenePath = origin.scenePath;
    f.sceneKind = origin.sceneKind;
    f.sceneName = problem.name;
    f.sceneHash = origin.sceneHash;
    f.settings.heuristic = planner::toString(options.heuristic);
    f.settings.search = planner::toString(options.search);
    f.settings.seed = options.seed;
    f.settings.timeoutS = origin.timeoutS;
    f.settings.maxIterations = origin.maxIterations;
    if (const auto greedy = options.explicitValue("search.greedy_growth"))
        f.settings.greedyGrowth = *greedy != 0.0;  // absent: the domain's preset decides
    f.settings.params = origin.params;
    f.status = planner::toString(result.status);
    f.cost = result.cost;
    const planner::SearchStatistics& s = result.stats;
    const auto d = [](std::int64_t x) { return static_cast<double>(x); };
    f.statistics = {{"visited", d(s.statesVisited)},
                    {"expanded", d(s.statesExpanded)},
                    {"expansions", d(s.expansions)},
                    {"generated", d(s.statesGenerated)},
                    {"successors", d(s.successors)},
                    {"dead_ends", d(s.deadEnds)},
                    {"sampler_calls", d(s.samplerCalls)},
                    {"samples_tried", d(s.samplesTried)},
                    {"samples_accepted", d(s.samplesAccepted)},
                    {"graph_constraints", d(s.graphConstraints)},
                    {"graph_actions", d(s.graphActions)},
                    {"graph_edges", d(s.graphEdges)}};
    // Wall-clock quantities (names ending in "_s", e.g. motion_planning_s) stay out of the file:
    // it is a function of the scene, the settings and the seed, so one seed gives the same bytes
    // (docs/reliability.md). They are on `hbf plan --json`'s stdout.
    for (const auto& kv : origin.extraStatistics) {
        const std::string& k = kv.first;
        if (k.size() >= 2 && k.compare(k.size() - 2, 2, "_s") == 0) continue;
        f.statistics.push_back(kv);
    }

    if (!result.solved()) return f;
    for (const planner::Action& a : result.plan) {
        PlanAction pa;
        pa.name = a.name;
        pa.actionTemplate = a.actionTemplate >= 0 && a.actionTemplate < problem.numTemplates()
                                ? problem.actionTemplate(a.actionTemplate).name
                                : std::string();
        pa.args = a.args;
        pa.cost = a.cost;
        if (world) {
            const auto* p = dynamic_cast<const manipulation::ManipulationPayload*>(a.payload.get());
            if (!p)
                throw std::invalid_argument("action '" + a.name +
                                            "' carries no manipulation payload");
            pa.motion = toMotion(*p, *world);
        } else {
            for (const planner::Effect& e : a.effects) {
                const planner::Variable& v = problem.variable(e.var);
                pa.effects.push_back({v.name, v.values.label(e.value)});
            }
        }
        f.actions.push_back(std::move(pa));
    }
    return f;
}

}  // namespace hbf::planio
