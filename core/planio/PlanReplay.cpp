#include "planio/PlanReplay.h"

#include "manipulation/ManipulationPayload.h"
#include "manipulation/ManipulationWorld.h"
#include "planio/PlanFileError.h"
#include "planner/model/Control.h"
#include "planner/model/Sampler.h"
#include "util/Random.h"

#include <Eigen/Geometry>

#include <memory>

namespace hbf::planio {
namespace {

// A discrete sampler that has not exhausted after this many batches does not enumerate its
// achievers; re-grounding gives up on it rather than loop.
constexpr int kMaxBatches = 64;

geometry::Pose toPose(const PlanPose& p) {
    const Eigen::Quaterniond q(p.quat[0], p.quat[1], p.quat[2], p.quat[3]);
    return geometry::makePose(Eigen::Vector3d(p.xyz[0], p.xyz[1], p.xyz[2]), q);
}

class StepError {
  public:
    StepError(std::string field, std::string message)
        : field_(std::move(field)), message_(std::move(message)) {}
    const std::string& field() const { return field_; }
    const std::string& message() const { return message_; }

  private:
    std::string field_;
    std::string message_;
};

[[noreturn]] void failStep(const std::string& fileName, const PlanAction& a, std::size_t i,
                           const StepError& e) {
    const std::string field = "actions[" + std::to_string(i) + "]" +
                              (e.field().empty() ? std::string() : "." + e.field());
    throw PlanFileError(fileName, a.pos.line, a.pos.column, field,
                        "step " + std::to_string(i + 1) + " (" + a.name + "): " + e.message());
}

manipulation::ManipulationActionKind kindOf(const std::string& name) {
    using K = manipulation::ManipulationActionKind;
    for (K k : {K::Move, K::MoveHolding, K::Pick, K::Place, K::Push, K::Stack, K::Clean, K::Cook}) {
        if (name == manipulation::toString(k)) return k;
    }
    throw StepError("motion.kind", "unknown action kind '" + name + "'");
}

}  // namespace

std::vector<planner::Action> replayTabletop(const PlanFile& plan,
                                            const manipulation::ManipulationWorld& world,
                                            const std::string& fileName) {
    std::vector<planner::Action> out;
    const long dof = world.initialConfiguration().size();
    for (std::size_t i = 0; i < plan.actions.size(); ++i) {
        const PlanAction& pa = plan.actions[i];
        try {
            if (!pa.motion) throw StepError("", "a tabletop action needs its motion");
            const PlanMotion& m = *pa.motion;
            auto payload = std::make_shared<manipulation::ManipulationPayload>();
            payload->kind = kindOf(m.kind);
            const auto objectIndex = [&](const std::string& id, const char* field) {
                if (id.empty()) return -1;
                const int o = world.objectIndex(id);
                if (o < 0) throw StepError(std::string("motion.") + field, "unknown object '" + id + "' in this scene");
                return o;
            };
            payload->object = objectIndex(m.object, "object");
            payload->base = objectIndex(m.base, "base");
            if (!m.region.empty()) {
                payload->region = world.regionIndex(m.region);
                if (payload->region < 0)
                    throw StepError("motion.region", "unknown region '" + m.region + "' in this scene");
            }
            if (m.held)
                payload->held = collision::Attachment{objectIndex(m.held->object, "held.object"),
                                                      toPose(m.held->grasp)};
            if (m.objectBefore) payload->objectBefore = toPose(*m.objectBefore);
            if (m.objectAfter) payload->objectAfter = toPose(*m.objectAfter);
            for (std::size_t k = 0; k < m.path.size(); ++k) {
                const auto& q = m.path[k];
                if (static_cast<long>(q.size()) != dof)
                    throw StepError("motion.path[" + std::to_string(k) + "]",
                                    "a configuration of " + std::to_string(q.size()) +
                                        " joint values; the robot has " + std::to_string(dof));
                payload->path.push_back(
                    Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
            }
            for (const PlanPose& p : m.objectPath) payload->objectPath.push_back(toPose(p));
            planner::Action a;
            a.id = static_cast<planner::ActionId>(i);
            a.name = pa.name;
            a.args = pa.args;
            a.cost = pa.cost;
            a.payload = std::move(payload);
            out.push_back(std::move(a));
        } catch (const StepError& e) {
            failStep(fileName, pa, i, e);
        }
    }
    return out;
}

std::vector<planner::Action> replayDiscrete(const PlanFile& plan, planner::Problem& problem,
                                            const std::string& fileName) {
    std::vector<planner::Action> out;
    Rng rng(0);  // discrete samplers enumerate; nothing is drawn
    planner::Control control;
    control.start();
    for (std::size_t i = 0; i < plan.actions.size(); ++i) {
        const PlanAction& pa = plan.actions[i];
        try {
            if (pa.effects.empty()) throw StepError("effects", "a discrete action needs its effects");
            std::vector<planner::Effect> effects;
            for (std::size_t k = 0; k < pa.effects.size(); ++k) {
                const PlanEffect& e = pa.effects[k];
                const std::string field = "effects[" + std::to_string(k) + "]";
                const planner::VarId var = problem.findVariable(e.variable);
                if (var == planner::kNoId)
                    throw StepError(field + ".variable", "unknown variable '" + e.variable + "'");
                const planner::ValueId value = problem.variable(var).values.findLabel(e.value);
                if (value == planner::kNoId)
                    throw StepError(field + ".value", "variable '" + e.variable +
                                                          "' has no value '" + e.value + "'");
                effects.push_back({var, value});
            }
            planner::TemplateId tmpl = planner::kNoId;
            for (planner::TemplateId t = 0; t < problem.numTemplates(); ++t) {
                if (problem.actionTemplate(t).name == pa.actionTemplate) tmpl = t;
            }
            if (tmpl == planner::kNoId)
                throw StepError("template", "unknown action template '" + pa.actionTemplate + "'");

            const planner::ConstraintId c =
                problem.constraints().equality(effects.front().var, effects.front().value);
            const planner::State& s0 = problem.initialState();
            auto samplers = problem.samplers().create(c, problem.constraints().get(c), problem);
            const planner::Action* found = nullptr;
            std::vector<planner::Action> batchActions;
            for (auto& sampler : samplers) {
                planner::SamplerContext ctx{problem, s0, 0, rng, control};
                for (int b = 0; b < kMaxBatches && !found; ++b) {
                    planner::SampleBatch batch = sampler->next(ctx);
                    for (planner::Action& a : batch.actions) {
                        if (a.actionTemplate == tmpl && a.args == pa.args && a.effects == effects) {
                            batchActions.push_back(std::move(a));
                            found = &batchActions.back();
                            break;
                        }
                    }
                    if (batch.exhausted()) break;
                }
                if (found) break;
            }
            if (!found)
                throw StepError("", "the domain has no " + pa.actionTemplate +
                                        " action with these arguments and effects");
            planner::Action a = *found;  // the domain's action, its name included
            a.id = static_cast<planner::ActionId>(i);
            out.push_back(std::move(a));
        } catch (const StepError& e) {
            failStep(fileName, pa, i, e);
        }
    }
    return out;
}

}  // namespace hbf::planio
