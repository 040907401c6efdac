#include "planio/PlanWriter.h"

#include "io/FileIo.h"
#include "io/JsonWriter.h"
#include "planio/ParamCatalogue.h"

namespace hbf::planio {
namespace {

using io::JsonValue;

JsonValue numbers(const double* data, std::size_t n) {
    JsonValue a = JsonValue::array();
    for (std::size_t i = 0; i < n; ++i) a.push(JsonValue::number(data[i]));
    return a;
}

JsonValue pose(const PlanPose& p) {
    JsonValue o = JsonValue::object();
    o.set("xyz", numbers(p.xyz.data(), p.xyz.size()));
    o.set("quat", numbers(p.quat.data(), p.quat.size()));
    return o;
}

JsonValue motion(const PlanMotion& m) {
    JsonValue o = JsonValue::object();
    o.set("kind", JsonValue::string(m.kind));
    if (!m.object.empty()) o.set("object", JsonValue::string(m.object));
    if (!m.base.empty()) o.set("base", JsonValue::string(m.base));
    if (!m.region.empty()) o.set("region", JsonValue::string(m.region));
    if (m.held) {
        JsonValue h = JsonValue::object();
        h.set("object", JsonValue::string(m.held->object));
        h.set("grasp", pose(m.held->grasp));
        o.set("held", std::move(h));
    }
    if (m.objectBefore) o.set("object_before", pose(*m.objectBefore));
    if (m.objectAfter) o.set("object_after", pose(*m.objectAfter));
    if (!m.path.empty()) {
        JsonValue path = JsonValue::array();
        for (const auto& q : m.path) path.push(numbers(q.data(), q.size()));
        o.set("path", std::move(path));
    }
    if (!m.objectPath.empty()) {
        JsonValue path = JsonValue::array();
        for (const PlanPose& p : m.objectPath) path.push(pose(p));
        o.set("object_path", std::move(path));
    }
    return o;
}

JsonValue action(const PlanAction& a) {
    JsonValue o = JsonValue::object();
    o.set("name", JsonValue::string(a.name));
    o.set("template", JsonValue::string(a.actionTemplate));
    JsonValue args = JsonValue::array();
    for (const std::int64_t x : a.args) args.push(JsonValue::integer(x));
    o.set("args", std::move(args));
    o.set("cost", JsonValue::number(a.cost));
    if (!a.effects.empty()) {
        JsonValue effects = JsonValue::array();
        for (const PlanEffect& e : a.effects) {
            JsonValue je = JsonValue::object();
            je.set("variable", JsonValue::string(e.variable));
            je.set("value", JsonValue::string(e.value));
            effects.push(std::move(je));
        }
        o.set("effects", std::move(effects));
    }
    if (a.motion) o.set("motion", motion(*a.motion));
    return o;
}

}  // namespace

std::string writePlan(const PlanFile& plan) {
    JsonValue root = JsonValue::object();
    root.set("format", JsonValue::string(PlanFile::kFormat));
    root.set("version", JsonValue::integer(PlanFile::kVersion));

    JsonValue scene = JsonValue::object();
    scene.set("path", JsonValue::string(plan.scenePath));
    scene.set("kind", JsonValue::string(plan.sceneKind));
    scene.set("name", JsonValue::string(plan.sceneName));
    scene.set("hash", JsonValue::string(plan.sceneHash));
    root.set("scene", std::move(scene));

    const PlanSettings& s = plan.settings;
    JsonValue planner = JsonValue::object();
    planner.set("heuristic", JsonValue::string(s.heuristic));
    planner.set("search", JsonValue::string(s.search));
    planner.set("seed", JsonValue::unsignedInteger(s.seed));
    if (s.timeoutS) planner.set("timeout_s", JsonValue::number(*s.timeoutS));
    if (s.maxIterations) planner.set("max_iterations", JsonValue::integer(*s.maxIterations));
    if (s.greedyGrowth) planner.set("greedy_growth", JsonValue::boolean(*s.greedyGrowth));
    if (!s.params.empty()) {
        JsonValue params = JsonValue::object();
        for (const auto& [name, value] : s.params) {
            const ParamSpec* spec = declaredParams().find(name);
            params.set(name, spec && spec->type == ParamType::Boolean
                                 ? JsonValue::boolean(value != 0.0)
                                 : JsonValue::number(value));
        }
        planner.set("params", std::move(params));
    }
    root.set("planner", std::move(planner));

    root.set("status", JsonValue::string(plan.status));
    root.set("length", JsonValue::integer(static_cast<std::int64_t>(plan.actions.size())));
    root.set("cost", JsonValue::number(plan.cost));
    JsonValue stats = JsonValue::object();
    for (const auto& [key, value] : plan.statistics) stats.set(key, JsonValue::number(value));
    root.set("statistics", std::move(stats));

    JsonValue actions = JsonValue::array();
    for (const PlanAction& a : plan.actions) actions.push(action(a));
    root.set("actions", std::move(actions));
    return writeJson(root);
}

void savePlan(const std::filesystem::path& path, const PlanFile& plan) {
    io::writeFileAtomically(path, writePlan(plan));
}

}  // namespace hbf::planio
