#include "manipulation/ManipulationDomain.h"

#include "manipulation/CollisionFreeConstraint.h"
#include "manipulation/GraspGenerator.h"
#include "manipulation/HandContextConstraint.h"
#include "manipulation/InRegionConstraint.h"
#include "manipulation/OnConstraint.h"
#include "planner/model/Control.h"
#include "util/Random.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace hbf::manipulation {

using planner::ConstraintId;
using planner::kNoId;
using planner::ValueId;
using planner::VarId;

namespace {

const std::vector<ConfigTag> kNoTags;
const std::vector<int> kNoMotions;

std::vector<double> toData(const Eigen::VectorXd& q) {
    return {q.data(), q.data() + q.size()};
}

// "name(object)". Built with append (GCC 12 warns falsely on chains of operator+).
std::string call(const char* f, const std::string& a) {
    return std::string(f).append("(").append(a).append(")");
}

}  // namespace

ManipulationDomain::ManipulationDomain(std::shared_ptr<const ManipulationWorld> world,
                                       planner::Problem& problem)
    : world_(std::move(world)), problem_(problem) {
    declare();
}

void ManipulationDomain::declare() {
    planner::Problem& p = problem_;
    const ManipulationWorld& w = *world_;
    const int n = w.objectCount();
    ManipulationLayout& l = layout_;
    l.config = p.addVariable("q", planner::VariableKind::Continuous);
    l.holding = p.addVariable("holding");
    l.grasp = p.addVariable("grasp", planner::VariableKind::Continuous);
    for (int o = 0; o < n; ++o)
        l.pose.push_back(
            p.addVariable(call("pose", w.object(o).id), planner::VariableKind::Continuous));
    for (int o = 0; o < n; ++o) l.cleaned.push_back(p.addVariable(call("cleaned", w.object(o).id)));
    for (int o = 0; o < n; ++o) l.cooked.push_back(p.addVariable(call("cooked", w.object(o).id)));

    l.holdingNone = p.values(l.holding).addDiscrete("none");
    for (int o = 0; o < n; ++o)
        l.holdingObject.push_back(p.values(l.holding).addDiscrete(w.object(o).id));
    l.graspNone = p.values(l.grasp).addDiscrete("none");
    graspsOf_.resize(static_cast<size_t>(n));
    for (int o = 0; o < n; ++o) {
        int k = 0;
        for (const geometry::Pose& g : candidateGrasps(w, o)) {
            std::vector<double> data = poseData(g);
            data.push_back(o);  // grasps of different objects never share a value
            const ValueId id = p.values(l.grasp).addSample(
                std::move(data), w.object(o).id + "/g" + std::to_string(k++));
            grasps_[id] = GraspInfo{o, g};
            graspsOf_[static_cast<size_t>(o)].push_back(id);
        }
    }
    for (int o = 0; o < n; ++o) {
        l.poseHeld.push_back(p.values(l.pose[static_cast<size_t>(o)]).addDiscrete("held"));
    }
    for (int o = 0; o < n; ++o) {
        for (auto* vars : {&l.cleaned, &l.cooked}) {
            l.no = p.values((*vars)[static_cast<size_t>(o)]).addDiscrete("no");
            l.yes = p.values((*vars)[static_cast<size_t>(o)]).addDiscrete("yes");
        }
    }

    l.move = p.addTemplate({"Move",
                            {"q1", "q2"},
                            "move the empty hand from q1 to q2 (a motion against the fixtures)"});
    l.moveHolding =
        p.addTemplate({"MoveHolding", {"q1", "q2", "o", "g"}, "carry o in grasp g from q1 to q2"});
    l.pick = p.addTemplate({"Pick", {"q", "o", "g"}, "grasp o with g at configuration q"});
    l.place =
        p.addTemplate({"Place", {"q", "o", "g"}, "release o, held with g, at configuration q"});
    l.push = p.addTemplate(
        {"Push", {"q1", "q2", "o", "p1", "p2"}, "push o in a straight line from p1 to p2"});
    l.stack =
        p.addTemplate({"Stack", {"q", "o", "g", "base"}, "release o on top of the object base"});
    l.clean = p.addTemplate({"Clean", {"o", "sink"}, "clean o while it stands in a sink region"});
    l.cook = p.addTemplate(
        {"Cook", {"o", "stove"}, "cook the clean o while it stands in a stove region"});

    std::vector<ValueId> init(static_cast<size_t>(p.numVariables()), kNoId);
    init[static_cast<size_t>(l.config)] = addConfig(w.initialConfiguration(), ConfigTag{});
    l.homeConfig = addConfig(w.homeConfiguration(), ConfigTag{});
    init[static_cast<size_t>(l.holding)] = l.holdingNone;
    init[static_cast<size_t>(l.grasp)] = l.graspNone;
    for (int o = 0; o < n; ++o) {
        init[static_cast<size_t>(l.pose[static_cast<size_t>(o)])] = addPose(o, w.initialPose(o));
        init[static_cast<size_t>(l.cleaned[static_cast<size_t>(o)])] =
            w.object(o).cleaned.value_or(false) ? l.yes : l.no;
        init[static_cast<size_t>(l.cooked[static_cast<size_t>(o)])] =
            w.object(o).cooked.value_or(false) ? l.yes : l.no;
    }
    p.setInitialState(planner::State(std::move(init)));
}

std::vector<double> ManipulationDomain::poseData(const geometry::Pose& pose) {
    Eigen::Quaterniond q(pose.linear());
    q.normalize();
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    const Eigen::Vector3d t = pose.translation();
    return {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
}

geometry::Pose ManipulationDomain::poseFromData(const std::vector<double>& d) {
    return geometry::makePose(Eigen::Vector3d(d[0], d[1], d[2]),
                              Eigen::Quaterniond(d[3], d[4], d[5], d[6]));
}

ValueId ManipulationDomain::addConfig(const Eigen::VectorXd& q, const ConfigTag& tag) {
    planner::ValueTable& t = problem_.values(layout_.config);
    const int before = t.size();
    std::ostringstream label;
    label << "q" << before;
    // A configuration sampled for holding an object (a Place's) is its own value, apart from the
    // same joint values sampled with the hand empty (the Pick at the pose that Place makes): with
    // one shared value, the relaxation (facts never deleted) reached a Place configuration by an
    // empty-handed Move and then "placed" the object it had put down elsewhere, and the search
    // stalls on such a plan. The tag follows the joint values in the value's data;
    // config() reads the joint values only.
    std::vector<double> data = toData(q);
    if (tag.held >= 0) {
        data.push_back(static_cast<double>(tag.held));
        data.push_back(static_cast<double>(tag.grasp));
    }
    const ValueId id = t.addSample(std::move(data), label.str());
    auto& tags = tags_[id];
    if (std::find(tags.begin(), tags.end(), tag) == tags.end()) tags.push_back(tag);
    return id;
}

Eigen::VectorXd ManipulationDomain::config(ValueId q) const {
    const auto& d = problem_.variable(layout_.config).values.data(q);
    return Eigen::Map<const Eigen::VectorXd>(d.data(), world_->robot().dof());
}

const std::vector<ConfigTag>& ManipulationDomain::tagsOf(ValueId q) const {
    auto it = tags_.find(q);
    return it == tags_.end() ? kNoTags : it->second;
}

ValueId ManipulationDomain::addPose(int object, const geometry::Pose& pose) {
    planner::ValueTable& t = problem_.values(layout_.pose.at(static_cast<size_t>(object)));
    std::ostringstream label;
    label << "p" << t.size();
    return t.addSample(poseData(pose), label.str());
}

std::optional<geometry::Pose> ManipulationDomain::pose(int object, ValueId value) const {
    const auto& d =
        problem_.variable(layout_.pose.at(static_cast<size_t>(object))).values.data(value);
    if (d.empty()) return std::nullopt;
    return poseFromData(d);
}

int ManipulationDomain::heldObject(const planner::State& s) const {
    const ValueId h = s[layout_.holding];
    for (size_t o = 0; o < layout_.holdingObject.size(); ++o) {
        if (layout_.holdingObject[o] == h) return static_cast<int>(o);
    }
    return -1;
}

ConstraintId ManipulationDomain::holding(int object) {
    return problem_.constraints().equality(layout_.holding,
                                           layout_.holdingObject.at(static_cast<size_t>(object)));
}

ConstraintId ManipulationDomain::poseIs(int object, ValueId p) {
    return problem_.constraints().equality(layout_.pose.at(static_cast<size_t>(object)), p);
}

ConstraintId ManipulationDomain::inRegion(int object, int region) {
    return problem_.constraints().intern(
        std::make_unique<InRegionConstraint>(shared_from_this(), object, region));
}

ConstraintId ManipulationDomain::onFixture(int object, int fixture) {
    return problem_.constraints().intern(
        std::make_unique<OnConstraint>(shared_from_this(), object, fixture, -1));
}

ConstraintId ManipulationDomain::onObject(int object, int base) {
    return problem_.constraints().intern(
        std::make_unique<OnConstraint>(shared_from_this(), object, -1, base));
}

ConstraintId ManipulationDomain::collisionFree(int object, int motion) {
    return problem_.constraints().intern(
        std::make_unique<CollisionFreeConstraint>(shared_from_this(), object, motion));
}

ConstraintId ManipulationDomain::sweepClear(int motion) {
    return problem_.constraints().intern(
        std::make_unique<SweepClearConstraint>(shared_from_this(), motion));
}

ConstraintId ManipulationDomain::handNotIn(int object, ValueId grasp) {
    return problem_.constraints().intern(
        std::make_unique<HandNotInConstraint>(shared_from_this(), object, grasp));
}

std::vector<ConstraintId> ManipulationDomain::clearance(int motion) {
    const MotionRecord& m = motions_.at(static_cast<size_t>(motion));
    std::vector<ConstraintId> out;
    for (int o : m.blockers) out.push_back(collisionFree(o, motion));
    const int covered =
        world_->objectCount() - static_cast<int>(m.blockers.size()) - (m.moved >= 0 ? 1 : 0);
    if (covered > 0) out.push_back(sweepClear(motion));
    return out;
}

int ManipulationDomain::addMotion(MotionRecord record, const planner::State& s,
                                  std::span<const int> clearIn) {
    record.blockers.clear();
    motions_.push_back(std::move(record));
    const int id = static_cast<int>(motions_.size()) - 1;
    const size_t n = static_cast<size_t>(world_->objectCount());
    clearMemo_.resize(motions_.size() * n);
    for (int o : clearIn) {
        auto& memo = clearMemo_[static_cast<size_t>(id) * n + static_cast<size_t>(o)];
        const auto v = static_cast<size_t>(s[layout_.pose[static_cast<size_t>(o)]]);
        if (v >= memo.size()) memo.resize(v * 2 + 16, -1);
        memo[v] = 1;
    }
    MotionRecord& m = motions_.back();
    for (int o = 0; o < world_->objectCount(); ++o) {
        if (o == m.moved) continue;
        if (!poseClearOf(id, o, s[layout_.pose[static_cast<size_t>(o)]])) m.blockers.push_back(o);
    }
    return id;
}

bool ManipulationDomain::poseClearOf(int motion, int object, ValueId v) const {
    auto& memo =
        clearMemo_.at(static_cast<size_t>(motion) * static_cast<size_t>(world_->objectCount()) +
                      static_cast<size_t>(object));
    if (static_cast<size_t>(v) >= memo.size()) memo.resize(static_cast<size_t>(v) * 2 + 16, -1);
    std::int8_t& slot = memo[static_cast<size_t>(v)];
    if (slot < 0) {
        const auto p = pose(object, v);
        slot = !p || poseClearOf(motion, object, *p) ? 1 : 0;
    }
    return slot == 1;
}

bool ManipulationDomain::poseClearOf(int motion, int object, const geometry::Pose& p) const {
    for (const auto& sweep : motions_.at(static_cast<size_t>(motion)).sweeps)
        if (sweep->collides(object, p)) return false;
    return true;
}

const std::vector<int>& ManipulationDomain::motionsBetween(ValueId from, ValueId to,
                                                           const ConfigTag& tag) const {
    auto it = motionIndex_.find({from, to, tag.held, tag.grasp});
    return it == motionIndex_.end() ? kNoMotions : it->second;
}

void ManipulationDomain::rememberMotion(ValueId from, ValueId to, const ConfigTag& tag,
                                        int motion) {
    motionIndex_[{from, to, tag.held, tag.grasp}].push_back(motion);
}

std::optional<Eigen::VectorXd> ManipulationDomain::solveIk(const geometry::Pose& tool, Rng& rng,
                                                           const planner::Control& control,
                                                           int attempts) {
    const ManipulationWorld& w = *world_;
    robot::IkOptions options = w.ik().options();
    if (attempts > 0) options.maxAttempts = std::min(attempts, options.maxAttempts);
    std::vector<double> key = poseData(tool);
    if (auto it = ik_.find(key);
        it != ik_.end() && (it->second.q || it->second.attempts >= options.maxAttempts))
        return it->second.q;
    const robot::IkTarget target = !w.canGrasp() ? robot::IkTarget::position(tool.translation())
                                                 : robot::IkTarget::fullPose(tool, false);
    options.cancel = [&control] { return control.shouldStop(); };
    const robot::InverseKinematics solver(w.robot(), options);
    // Seeded from home: solutions near one configuration keep motions between them short.
    counters_->add(counters_->ikCalls);
    const robot::IkResult r = solver.solve(target, w.base(), w.homeConfiguration(), rng);
    if (r.status == robot::IkResult::Status::Cancelled) return std::nullopt;  // not cached
    std::optional<Eigen::VectorXd> out;
    if (r.solved()) out = r.q;
    ik_[std::move(key)] = IkEntry{out, options.maxAttempts};
    return out;
}

}  // namespace hbf::manipulation
