#include "manipulation/ManipulationPlanValidator.h"

#include "manipulation/ManipulationPayload.h"
#include "motion/Trajectory.h"

#include <optional>
#include <sstream>

namespace hbf::manipulation {
namespace {

// Configurations and poses computed twice (IK solution, forward kinematics) agree to this.
constexpr double kConfigTolerance = 1e-6;
constexpr double kPoseTolerance = 1e-5;

struct SimState {
    Eigen::VectorXd q;
    std::optional<collision::Attachment> held;
    std::vector<geometry::Pose> poses;
    std::vector<bool> cleaned, cooked;
};

class Failure {
  public:
    explicit Failure(std::string what) : what_(std::move(what)) {}
    const std::string& what() const { return what_; }

  private:
    std::string what_;
};

std::vector<collision::ObjectPlacement> placements(const SimState& s, int exclude) {
    std::vector<collision::ObjectPlacement> out;
    for (size_t o = 0; o < s.poses.size(); ++o) {
        const int oi = static_cast<int>(o);
        if (oi == exclude || (s.held && s.held->object == oi)) continue;
        out.push_back({oi, s.poses[o]});
    }
    return out;
}

}  // namespace

planner::ValidationReport ManipulationPlanValidator::validate(
    const std::vector<planner::Action>& plan) const {
    const ManipulationWorld& w = world_;
    const collision::CollisionWorld& cw = w.collision();
    SimState s;
    s.q = w.initialConfiguration();
    for (int o = 0; o < w.objectCount(); ++o) {
        s.poses.push_back(w.initialPose(o));
        s.cleaned.push_back(w.object(o).cleaned.value_or(false));
        s.cooked.push_back(w.object(o).cooked.value_or(false));
    }
    const double res = resolution();
    planner::ValidationReport report;

    auto checkPath = [&](const std::vector<Eigen::VectorXd>& path,
                         const std::optional<collision::Attachment>& held, int exclude,
                         const char* what) {
        const auto objects = placements(s, exclude);
        for (const Eigen::VectorXd& q : motion::Trajectory(path).densify(res)) {
            if (!w.robot().withinLimits(q, 1e-9))
                throw Failure(std::string(what) + " leaves the joint limits");
            if (cw.robotCollides(q, held, objects)) {
                const auto contacts = cw.robotContacts(q, held, objects);
                std::string names;
                for (const auto& c : contacts) {
                    if (!names.empty()) names += ", ";
                    names += cw.bodyName(c.a) + " / " + cw.bodyName(c.b);
                }
                throw Failure(std::string(what) + " collides: " + names);
            }
        }
    };
    auto startsHere = [&](const ManipulationPayload& p) {
        if (p.path.empty()) throw Failure("no configurations");
        if ((p.path.front() - s.q).norm() > kConfigTolerance)
            throw Failure("does not start at the robot's configuration");
    };
    auto sameGrasp = [&](const collision::Attachment& a, const collision::Attachment& b) {
        return a.object == b.object &&
               geometry::approxEqual(a.grasp, b.grasp, kPoseTolerance, kPoseTolerance);
    };
    auto resting = [&](int o, const geometry::Pose& p) {
        if (w.supportUnder(o, p) >= 0) return true;
        for (int b = 0; b < w.objectCount(); ++b) {
            if (b != o && !(s.held && s.held->object == b) &&
                w.restsOnObject(o, p, b, s.poses[static_cast<size_t>(b)]))
                return true;
        }
        return false;
    };

    for (size_t i = 0; i < plan.size(); ++i) {
        const planner::Action& a = plan[i];
        try {
            const auto* p = dynamic_cast<const ManipulationPayload*>(a.payload.get());
            if (!p) throw Failure("carries no manipulation payload");
            switch (p->kind) {
                case ManipulationActionKind::Move:
                case ManipulationActionKind::MoveHolding: {
                    startsHere(*p);
                    const bool holding = p->kind == ManipulationActionKind::MoveHolding;
                    if (holding != s.held.has_value())
                        throw Failure(holding ? "the hand is empty" : "the hand is not empty");
                    if (holding && (!p->held || !sameGrasp(*p->held, *s.held)))
                        throw Failure("carries a different object or grasp");
                    checkPath(p->path, s.held, -1, "the motion");
                    s.q = p->path.back();
                    break;
                }
                case ManipulationActionKind::Pick: {
                    startsHere(*p);
                    if (s.held) throw Failure("the hand is not empty");
                    if (!p->held || p->held->object != p->object)
                        throw Failure("has no grasp of its object");
                    const geometry::Pose inHand = w.toolPose(s.q) * p->held->grasp;
                    if (!geometry::approxEqual(inHand, s.poses[static_cast<size_t>(p->object)],
                                               kPoseTolerance, kPoseTolerance)) {
                        throw Failure("the grasp does not meet " + w.object(p->object).id +
                                      " where it is");
                    }
                    checkPath({s.q}, std::nullopt, -1, "the pick configuration");
                    for (int b = 0; b < w.objectCount(); ++b) {
                        if (b != p->object &&
                            w.restsOnObject(b, s.poses[static_cast<size_t>(b)], p->object,
                                            s.poses[static_cast<size_t>(p->object)])) {
                            throw Failure(w.object(b).id + " rests on " + w.object(p->object).id);
                        }
                    }
                    s.held = p->held;
                    break;
                }
                case ManipulationActionKind::Place:
                case ManipulationActionKind::Stack: {
                    startsHere(*p);
                    if (!s.held || s.held->object != p->object)
                        throw Failure("does not hold " + w.object(p->object).id);
                    if (!p->held || !sameGrasp(*p->held, *s.held))
                        throw Failure("releases with a different grasp");
                    const geometry::Pose released = w.toolPose(s.q) * s.held->grasp;
                    if (!geometry::approxEqual(released, p->objectAfter, kPoseTolerance,
                                               kPoseTolerance)) {
                        throw Failure("the object is not released where the plan says");
                    }
                    s.held.reset();
                    const auto others = placements(s, p->object);
                    const auto hits = cw.objectContacts(p->object, p->objectAfter, others, true);
                    if (!hits.empty())
                        throw Failure(w.object(p->object).id + " placed into " +
                                      cw.bodyName(hits.front()));
                    if (!resting(p->object, p->objectAfter))
                        throw Failure(w.object(p->object).id + " is not resting on a support");
                    if (p->kind == ManipulationActionKind::Stack &&
                        !w.restsOnObject(p->object, p->objectAfter, p->base,
                                         s.poses[static_cast<size_t>(p->base)])) {
                        throw Failure(w.object(p->object).id + " is not on " +
                                      w.object(p->base).id);
                    }
                    s.poses[static_cast<size_t>(p->object)] = p->objectAfter;
                    break;
                }
                case ManipulationActionKind::Push: {
                    startsHere(*p);
                    if (s.held) throw Failure("the hand is not empty");
                    const size_t o = static_cast<size_t>(p->object);
                    if (p->objectPath.size() != p->path.size())
                        throw Failure("object path and robot path differ in length");
                    if (!geometry::approxEqual(p->objectPath.front(), s.poses[o], kPoseTolerance,
                                               kPoseTolerance)) {
                        throw Failure("does not start at " + w.object(p->object).id + "'s pose");
                    }
                    for (size_t k = 0; k + 1 < p->path.size(); ++k) {
                        const std::vector<Eigen::VectorXd> seg{p->path[k], p->path[k + 1]};
                        if (geometry::approxEqual(p->objectPath[k], p->objectPath[k + 1],
                                                  kPoseTolerance, kPoseTolerance)) {
                            s.poses[o] = p->objectPath[k];
                            checkPath(seg, std::nullopt, -1, "the approach");
                            continue;
                        }
                        const collision::Attachment att{
                            p->object, w.toolPose(p->path[k]).inverse() * p->objectPath[k]};
                        if (!geometry::approxEqual(w.toolPose(p->path[k + 1]) * att.grasp,
                                                   p->objectPath[k + 1], kPoseTolerance,
                                                   kPoseTolerance)) {
                            throw Failure("the pushed object does not follow the pusher");
                        }
                        checkPath(seg, att, p->object, "the push");
                    }
                    s.poses[o] = p->objectAfter;
                    if (!resting(p->object, s.poses[o]))
                        throw Failure(w.object(p->object).id + " is pushed off its support");
                    s.q = p->path.back();
                    break;
                }
                case ManipulationActionKind::Clean:
                case ManipulationActionKind::Cook: {
                    const size_t o = static_cast<size_t>(p->object);
                    const bool cook = p->kind == ManipulationActionKind::Cook;
                    const auto role = cook ? scene::RegionRole::Stove : scene::RegionRole::Sink;
                    if (p->region < 0 || p->region >= static_cast<int>(w.scene().regions.size()) ||
                        w.region(p->region).role != role) {
                        throw Failure(cook ? "is not at a stove" : "is not at a sink");
                    }
                    if ((s.held && s.held->object == p->object) ||
                        !w.inRegion(p->object, s.poses[o], p->region)) {
                        throw Failure(w.object(p->object).id + " is not standing in " +
                                      w.region(p->region).id);
                    }
                    if (cook && !s.cleaned[o])
                        throw Failure(w.object(p->object).id + " is not clean");
                    (cook ? s.cooked : s.cleaned)[o] = true;
                    break;
                }
            }
        } catch (const Failure& f) {
            report.valid = false;
            report.failedStep = static_cast<int>(i);
            report.message = "step " + std::to_string(i + 1) + " (" + a.name + "): " + f.what();
            return report;
        }
    }

    for (const scene::GoalConstraint& g : w.scene().goal) {
        using T = scene::GoalConstraint::Type;
        const int o = g.object.empty() ? -1 : w.objectIndex(g.object);
        const bool isHeld = o >= 0 && s.held && s.held->object == o;
        bool ok = true;
        switch (g.type) {
            case T::InRegion:
                ok = !isHeld &&
                     w.inRegion(o, s.poses[static_cast<size_t>(o)], w.regionIndex(g.region));
                break;
            case T::On: {
                const int b = w.objectIndex(g.base);
                if (isHeld)
                    ok = false;
                else if (b >= 0)
                    ok = !(s.held && s.held->object == b) &&
                         w.restsOnObject(o, s.poses[static_cast<size_t>(o)], b,
                                         s.poses[static_cast<size_t>(b)]);
                else
                    ok = w.supportUnder(o, s.poses[static_cast<size_t>(o)]) ==
                         w.fixtureIndex(g.base);
                break;
            }
            case T::Holding:
                ok = isHeld;
                break;
            case T::HandEmpty:
                ok = !s.held.has_value();
                break;
            case T::RobotAtHome:
                ok = (s.q - w.homeConfiguration()).norm() <= kConfigTolerance;
                break;
            case T::Cleaned:
                ok = s.cleaned[static_cast<size_t>(o)];
                break;
            case T::Cooked:
                ok = s.cooked[static_cast<size_t>(o)];
                break;
        }
        if (!ok) {
            report.valid = false;
            report.failedStep = static_cast<int>(plan.size());
            report.message = std::string("goal not reached: ") + scene::toString(g.type) +
                             (g.object.empty() ? "" : " " + g.object);
            return report;
        }
    }
    report.valid = true;
    report.message = "plan valid: " + std::to_string(plan.size()) + " actions";
    return report;
}

}  // namespace hbf::manipulation
