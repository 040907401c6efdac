#include "manipulation/PathChecks.h"

#include "manipulation/ManipulationDomain.h"

#include <algorithm>
#include <cmath>

namespace hbf::manipulation {

std::string callName(const char* f, std::initializer_list<std::string> args) {
    std::string out(f);
    out.append("(");
    bool first = true;
    for (const std::string& a : args) {
        if (!first) out.append(", ");
        out.append(a);
        first = false;
    }
    out.append(")");
    return out;
}

double checkResolution(const ManipulationWorld& w) {
    return w.motionPlanner().certifiedResolution();
}

std::vector<collision::ObjectPlacement> objectsIn(const ManipulationDomain& d,
                                                  const planner::State& s, int exclude) {
    std::vector<collision::ObjectPlacement> out;
    for (int o = 0; o < d.world().objectCount(); ++o) {
        if (o == exclude) continue;
        const auto p = d.pose(o, s[d.layout().pose[static_cast<size_t>(o)]]);
        if (p) out.push_back({o, *p});
    }
    return out;
}

// The name of what the robot hits at q ("table", "B"), or "itself".
std::string blockerAt(const ManipulationWorld& w, const Eigen::VectorXd& q,
                      const std::optional<collision::Attachment>& held,
                      std::span<const collision::ObjectPlacement> objects) {
    const auto contacts = w.collision().robotContacts(q, held, objects);
    for (const auto& c : contacts) {
        if (c.b.kind == collision::BodyKind::Fixture || c.b.kind == collision::BodyKind::Object) {
            return w.collision().bodyName(c.b);
        }
    }
    return "itself";
}

// Whether the straight segment a-b is free of fixtures, self-collision and the given objects, at

bool segmentFree(const ManipulationWorld& w, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                 const std::optional<collision::Attachment>& held,
                 std::span<const collision::ObjectPlacement> objects, std::string* blocker) {
    for (const Eigen::VectorXd* end : {&a, &b}) {
        if (!w.robot().withinLimits(*end, 1e-9)) {
            if (blocker) *blocker = blockerAt(w, *end, held, objects);
            return false;
        }
    }
    const double res = checkResolution(w);
    const collision::SegmentCheck r = w.collision().checkSegment(a, b, held, objects, res, true);
    if (r.free) return true;
    if (blocker) {
        const int steps = std::max(1, int(std::ceil((b - a).norm() / res)));
        const Eigen::VectorXd q =
            r.hitSample >= steps ? b : a + (b - a) * (double(r.hitSample) / steps);
        *blocker = blockerAt(w, q, held, objects);
    }
    return false;
}

bool pathFree(const ManipulationWorld& w, const std::vector<Eigen::VectorXd>& path,
              const std::optional<collision::Attachment>& held,
              std::span<const collision::ObjectPlacement> objects) {
    for (size_t i = 0; i + 1 < path.size(); ++i) {
        if (!segmentFree(w, path[i], path[i + 1], held, objects)) return false;
    }
    return true;
}

std::shared_ptr<const LazySweep> sweepOf(const ManipulationDomain& d,
                                         const std::vector<Eigen::VectorXd>& path,
                                         const std::optional<collision::Attachment>& held) {
    return std::make_shared<const LazySweep>(d.worldPtr(), path, checkResolution(d.world()), held);
}

}  // namespace hbf::manipulation
