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

class Failure {
  public:
    explicit Failure(std::string what) : what_(std::move(what)) {}
    const std::string& what() const { return what_; }

  private:
    std::string what_;
};

// The world as the plan leaves it, step by step: each step checks its action against the state and
// applies it, or throws a Failure that says what is wrong.
class PlanSimulation {
  public:
    PlanSimulation(const ManipulationWorld& w, double resolution) : w_(w), res_(resolution) {
        q_ = w.initialConfiguration();
        for (int o = 0; o < w.objectCount(); ++o) {
            poses_.push_back(w.initialPose(o));
            cleaned_.push_back(w.object(o).cleaned.value_or(false));
            cooked_.push_back(w.object(o).cooked.value_or(false));
        }
    }

    void step(const planner::Action& a) {
        const auto* p = dynamic_cast<const ManipulationPayload*>(a.payload.get());
        if (!p) throw Failure("carries no manipulation payload");
        switch (p->kind) {
            case ManipulationActionKind::Move:
            case ManipulationActionKind::MoveHolding:
                return move(*p);
            case ManipulationActionKind::Pick:
                return pick(*p);
            case ManipulationActionKind::Place:
            case ManipulationActionKind::Stack:
                return place(*p);
            case ManipulationActionKind::Push:
                return push(*p);
            case ManipulationActionKind::Clean:
            case ManipulationActionKind::Cook:
                return attribute(*p);
        }
    }

    bool holds(const scene::GoalConstraint& g) const {
        const ManipulationWorld& w = w_;
        using T = scene::GoalConstraint::Type;
        const int o = g.object.empty() ? -1 : w.objectIndex(g.object);
        const bool isHeld = o >= 0 && held_ && held_->object == o;
        switch (g.type) {
            case T::InRegion:
                return !isHeld &&
                       w.inRegion(o, poses_[static_cast<size_t>(o)], w.regionIndex(g.region));
            case T::On: {
                const int b = w.objectIndex(g.base);
                if (isHeld)
                    return false;
                else if (b >= 0)
                    return !(held_ && held_->object == b) &&
                           w.restsOnObject(o, poses_[static_cast<size_t>(o)], b,
                                           poses_[static_cast<size_t>(b)]);
                else
                    return w.supportUnder(o, poses_[static_cast<size_t>(o)]) ==
                           w.fixtureIndex(g.base);
            }
            case T::Holding:
                return isHeld;
            case T::HandEmpty:
                return !held_.has_value();
            case T::RobotAtHome:
                return (q_ - w.homeConfiguration()).norm() <= kConfigTolerance;
            case T::Cleaned:
                return cleaned_[static_cast<size_t>(o)];
            case T::Cooked:
                return cooked_[static_cast<size_t>(o)];
        }
        return false;
    }

  private:
    // The objects at their poses, but the held one and `exclude`.
    std::vector<collision::ObjectPlacement> placements(int exclude) const {
        std::vector<collision::ObjectPlacement> out;
        for (size_t o = 0; o < poses_.size(); ++o) {
            const int oi = static_cast<int>(o);
            if (oi == exclude || (held_ && held_->object == oi)) continue;
            out.push_back({oi, poses_[o]});
        }
        return out;
    }

    void checkPath(const std::vector<Eigen::VectorXd>& path,
                   const std::optional<collision::Attachment>& held, int exclude,
                   const char* what) const {
        const collision::CollisionWorld& cw = w_.collision();
        const auto objects = placements(exclude);
        for (const Eigen::VectorXd& q : motion::Trajectory(path).densify(res_)) {
            if (!w_.robot().withinLimits(q, 1e-9))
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
    }
    void startsHere(const ManipulationPayload& p) const {
        if (p.path.empty()) throw Failure("no configurations");
        if ((p.path.front() - q_).norm() > kConfigTolerance)
            throw Failure("does not start at the robot's configuration");
    }
    static bool sameGrasp(const collision::Attachment& a, const collision::Attachment& b) {
        return a.object == b.object &&
               geometry::approxEqual(a.grasp, b.grasp, kPoseTolerance, kPoseTolerance);
    }
    bool resting(int o, const geometry::Pose& p) const {
        if (w_.supportUnder(o, p) >= 0) return true;
        for (int b = 0; b < w_.objectCount(); ++b) {
            if (b != o && !(held_ && held_->object == b) &&
                w_.restsOnObject(o, p, b, poses_[static_cast<size_t>(b)]))
                return true;
        }
        return false;
    }

    void move(const ManipulationPayload& p) {
        startsHere(p);
        const bool holding = p.kind == ManipulationActionKind::MoveHolding;
        if (holding != held_.has_value())
            throw Failure(holding ? "the hand is empty" : "the hand is not empty");
        if (holding && (!p.held || !sameGrasp(*p.held, *held_)))
            throw Failure("carries a different object or grasp");
        checkPath(p.path, held_, -1, "the motion");
        q_ = p.path.back();
    }

    void pick(const ManipulationPayload& p) {
        startsHere(p);
        if (held_) throw Failure("the hand is not empty");
        if (!p.held || p.held->object != p.object) throw Failure("has no grasp of its object");
        const geometry::Pose inHand = w_.toolPose(q_) * p.held->grasp;
        if (!geometry::approxEqual(inHand, poses_[static_cast<size_t>(p.object)], kPoseTolerance,
                                   kPoseTolerance)) {
            throw Failure("the grasp does not meet " + w_.object(p.object).id + " where it is");
        }
        checkPath({q_}, std::nullopt, -1, "the pick configuration");
        for (int b = 0; b < w_.objectCount(); ++b) {
            if (b != p.object && w_.restsOnObject(b, poses_[static_cast<size_t>(b)], p.object,
                                                  poses_[static_cast<size_t>(p.object)])) {
                throw Failure(w_.object(b).id + " rests on " + w_.object(p.object).id);
            }
        }
        held_ = p.held;
    }

    void place(const ManipulationPayload& p) {
        startsHere(p);
        if (!held_ || held_->object != p.object)
            throw Failure("does not hold " + w_.object(p.object).id);
        if (!p.held || !sameGrasp(*p.held, *held_))
            throw Failure("releases with a different grasp");
        const geometry::Pose released = w_.toolPose(q_) * held_->grasp;
        if (!geometry::approxEqual(released, p.objectAfter, kPoseTolerance, kPoseTolerance)) {
            throw Failure("the object is not released where the plan says");
        }
        held_.reset();
        const auto others = placements(p.object);
        const auto hits = w_.collision().objectContacts(p.object, p.objectAfter, others, true);
        if (!hits.empty())
            throw Failure(w_.object(p.object).id + " placed into " +
                          w_.collision().bodyName(hits.front()));
        if (!resting(p.object, p.objectAfter))
            throw Failure(w_.object(p.object).id + " is not resting on a support");
        if (p.kind == ManipulationActionKind::Stack &&
            !w_.restsOnObject(p.object, p.objectAfter, p.base,
                              poses_[static_cast<size_t>(p.base)])) {
            throw Failure(w_.object(p.object).id + " is not on " + w_.object(p.base).id);
        }
        poses_[static_cast<size_t>(p.object)] = p.objectAfter;
    }

    void push(const ManipulationPayload& p) {
        startsHere(p);
        if (held_) throw Failure("the hand is not empty");
        const size_t o = static_cast<size_t>(p.object);
        if (p.objectPath.size() != p.path.size())
            throw Failure("object path and robot path differ in length");
        if (!geometry::approxEqual(p.objectPath.front(), poses_[o], kPoseTolerance,
                                   kPoseTolerance)) {
            throw Failure("does not start at " + w_.object(p.object).id + "'s pose");
        }
        for (size_t k = 0; k + 1 < p.path.size(); ++k) {
            const std::vector<Eigen::VectorXd> seg{p.path[k], p.path[k + 1]};
            if (geometry::approxEqual(p.objectPath[k], p.objectPath[k + 1], kPoseTolerance,
                                      kPoseTolerance)) {
                poses_[o] = p.objectPath[k];
                checkPath(seg, std::nullopt, -1, "the approach");
                continue;
            }
            const collision::Attachment att{p.object,
                                            w_.toolPose(p.path[k]).inverse() * p.objectPath[k]};
            if (!geometry::approxEqual(w_.toolPose(p.path[k + 1]) * att.grasp, p.objectPath[k + 1],
                                       kPoseTolerance, kPoseTolerance)) {
                throw Failure("the pushed object does not follow the pusher");
            }
            checkPath(seg, att, p.object, "the push");
        }
        poses_[o] = p.objectAfter;
        if (!resting(p.object, poses_[o]))
            throw Failure(w_.object(p.object).id + " is pushed off its support");
        q_ = p.path.back();
    }

    void attribute(const ManipulationPayload& p) {
        const size_t o = static_cast<size_t>(p.object);
        const bool cook = p.kind == ManipulationActionKind::Cook;
        const auto role = cook ? scene::RegionRole::Stove : scene::RegionRole::Sink;
        if (p.region < 0 || p.region >= static_cast<int>(w_.scene().regions.size()) ||
            w_.region(p.region).role != role) {
            throw Failure(cook ? "is not at a stove" : "is not at a sink");
        }
        if ((held_ && held_->object == p.object) || !w_.inRegion(p.object, poses_[o], p.region)) {
            throw Failure(w_.object(p.object).id + " is not standing in " + w_.region(p.region).id);
        }
        if (cook && !cleaned_[o]) throw Failure(w_.object(p.object).id + " is not clean");
        (cook ? cooked_ : cleaned_)[o] = true;
    }

    const ManipulationWorld& w_;
    double res_;
    Eigen::VectorXd q_;
    std::optional<collision::Attachment> held_;
    std::vector<geometry::Pose> poses_;
    std::vector<bool> cleaned_, cooked_;
};

}  // namespace

planner::ValidationReport ManipulationPlanValidator::validate(
    const std::vector<planner::Action>& plan) const {
    PlanSimulation sim(world_, resolution());
    planner::ValidationReport report;
    for (size_t i = 0; i < plan.size(); ++i) {
        try {
            sim.step(plan[i]);
        } catch (const Failure& f) {
            report.valid = false;
            report.failedStep = static_cast<int>(i);
            report.message =
                "step " + std::to_string(i + 1) + " (" + plan[i].name + "): " + f.what();
            return report;
        }
    }
    for (const scene::GoalConstraint& g : world_.scene().goal) {
        if (!sim.holds(g)) {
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
