#include "manipulation/TabletopProblem.h"

#include "manipulation/ManipulationSamplers.h"
#include "manipulation/TabletopPlanningProblem.h"

#include <stdexcept>

namespace hbf::manipulation {

TabletopProblem buildTabletopProblem(const scene::Scene& scene, const ManipulationParams& params) {
    TabletopProblem out;
    auto problem = std::make_unique<TabletopPlanningProblem>();
    TabletopPlanningProblem& p = *problem;
    out.problem = std::move(problem);
    p.name = scene.name.empty() ? "tabletop" : scene.name;
    auto world = ManipulationWorld::create(scene, params);
    out.domain = std::make_shared<ManipulationDomain>(world, p);
    p.attach(world, out.domain->countersPtr());
    ManipulationDomain& d = *out.domain;
    auto object = [&](const std::string& id) {
        const int o = world->objectIndex(id);
        if (o < 0)
            throw std::invalid_argument("scene '" + scene.name + "': goal names unknown object '" +
                                        id + "'");
        return o;
    };
    for (const scene::GoalConstraint& g : scene.goal) {
        using T = scene::GoalConstraint::Type;
        switch (g.type) {
            case T::InRegion: {
                const int r = world->regionIndex(g.region);
                if (r < 0)
                    throw std::invalid_argument("scene '" + scene.name +
                                                "': goal names unknown region '" + g.region + "'");
                p.addGoal(d.inRegion(object(g.object), r));
                break;
            }
            case T::On: {
                if (const int b = world->objectIndex(g.base); b >= 0) {
                    p.addGoal(d.onObject(object(g.object), b));
                } else if (const int f = world->fixtureIndex(g.base); f >= 0) {
                    p.addGoal(d.onFixture(object(g.object), f));
                } else {
                    throw std::invalid_argument("scene '" + scene.name +
                                                "': goal 'on' names unknown base '" + g.base + "'");
                }
                break;
            }
            case T::Holding:
                p.addGoal(d.holding(object(g.object)));
                break;
            case T::HandEmpty:
                p.addGoal(d.handEmpty());
                break;
            case T::RobotAtHome:
                p.addGoal(d.atConfig(d.layout().homeConfig));
                break;
            case T::Cleaned:
                p.addGoal(d.attribute(d.layout().cleaned, object(g.object)));
                break;
            case T::Cooked:
                p.addGoal(d.attribute(d.layout().cooked, object(g.object)));
                break;
        }
    }
    registerSamplers(out.domain);
    p.setPreset(tabletopPreset());
    p.check();
    return out;
}

planner::OptionPreset tabletopPreset() {
    // Greedy growth (stop growing once the goal is reachable): the tabletop samplers are expensive
    // and never exhaust, and full growth spends the whole sampling budget at every expansion
    // (docs/algorithm.md, choice 6, gives the measurements).
    return {"tabletop", {{"search.greedy_growth", "true"}}};
}

std::unique_ptr<planner::Problem> buildProblem(const scene::Scene& scene,
                                               const ManipulationParams& params) {
    return buildTabletopProblem(scene, params).problem;
}

}  // namespace hbf::manipulation
