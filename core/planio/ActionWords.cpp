#include "planio/ActionWords.h"

#include "geometry/Pose.h"
#include "manipulation/ManipulationWorld.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

namespace hbf::planio {
namespace {

// A grasp whose approach axis is within this angle of straight down is a top grasp, within it of
// the horizontal a side grasp; anything between is diagonal. Wide enough for IK's tolerance and
// an object resting on a slightly tilted pose, narrow enough that a 45-degree grasp is diagonal.
constexpr double kGraspAxisSlack = 10.0 * std::numbers::pi / 180.0;
// A push that turns the object by more than this is said to turn it.
constexpr double kTurnWorthSaying = 5.0 * std::numbers::pi / 180.0;
// Two configurations this close in every joint are the same (the start of the plan).
constexpr double kSameConfiguration = 1e-9;

std::string number(double v, int decimals) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    return buffer;
}

std::string degrees(double radians) {
    return number(radians * 180.0 / std::numbers::pi, 0) + "°";
}

geometry::Pose toPose(const PlanPose& p) {
    return geometry::makePose(Eigen::Vector3d(p.xyz[0], p.xyz[1], p.xyz[2]),
                              Eigen::Quaterniond(p.quat[0], p.quat[1], p.quat[2], p.quat[3]));
}

std::string poseText(const PlanPose& p) {
    // Built with append: GCC 12 warns falsely (-Wrestrict) on `"(" + number(...)`.
    std::string out("(");
    out.append(number(p.xyz[0], 3)).append(", ").append(number(p.xyz[1], 3)).append(", ");
    out.append(number(p.xyz[2], 3)).append(") m, yaw ");
    return out.append(degrees(geometry::yawOf(toPose(p))));
}

// "top grasp", "side grasp from -x", "diagonal grasp from +y": the tool's z axis (its approach
// axis) in the world, with the object at `object` and held by `grasp` (object in tool frame).
std::string graspWords(const PlanPose& object, const PlanPose& grasp) {
    const geometry::Pose tool = toPose(object) * toPose(grasp).inverse();
    const Eigen::Vector3d axis = tool.linear().col(2).normalized();
    const double down = std::acos(std::clamp(-axis.z(), -1.0, 1.0));  // 0: straight down
    if (down <= kGraspAxisSlack) return "top grasp";
    // The hand comes from the side opposite to where it points.
    const std::string from = " from " + planeDirection(-axis.x(), -axis.y());
    if (std::abs(down - std::numbers::pi / 2) <= kGraspAxisSlack) return "side grasp" + from;
    return "diagonal grasp" + from;
}

// Where an object at `pose` is, for "Place A in R": the smallest region it is in, else the support
// fixture it rests on, else its position. `world` may be null (positions only).
std::string placeWords(const manipulation::ManipulationWorld* world, const std::string& object,
                       const PlanPose& pose) {
    const std::string at = "at (" + number(pose.xyz[0], 2) + ", " + number(pose.xyz[1], 2) + ")";
    const int o = world ? world->objectIndex(object) : -1;
    if (o < 0) return at;
    const geometry::Pose p = toPose(pose);
    const scene::Scene& scene = world->scene();
    std::optional<std::pair<double, std::string>> best;  // (area, region id)
    for (int r = 0; r < static_cast<int>(scene.regions.size()); ++r) {
        if (!world->inRegion(o, p, r)) continue;
        const Eigen::Vector3d size = scene.regionBox(world->region(r)).sizes();
        const double area = size.x() * size.y();
        if (!best || area < best->first) best = std::make_pair(area, world->region(r).id);
    }
    if (best) return "in " + best->second;
    if (const int f = world->supportUnder(o, p); f >= 0)
        return "on " + scene.fixtures.at(static_cast<std::size_t>(f)).id;
    return at;
}

bool sameConfiguration(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (std::abs(a[i] - b[i]) > kSameConfiguration) return false;
    }
    return true;
}

// The words of one tabletop action, with the plan around it for a move's purpose.
class TabletopWords {
  public:
    TabletopWords(const PlanFile& plan, const manipulation::ManipulationWorld* world)
        : plan_(plan), world_(world) {
        for (const PlanAction& a : plan.actions) {
            if (a.motion && !a.motion->path.empty()) {
                start_ = a.motion->path.front();
                break;
            }
        }
    }

    std::string text(std::size_t i) const {
        const PlanMotion& m = *plan_.actions[i].motion;
        const std::string& k = m.kind;
        if (k == "move") return move(i);
        if (k == "move_holding") return carry(i);
        if (k == "pick") return "Pick " + m.object + grasp(m, m.objectBefore);
        if (k == "place" && m.objectAfter)
            return "Place " + m.object + " " + placeWords(world_, m.object, *m.objectAfter);
        if (k == "stack") return "Stack " + m.object + " on " + m.base;
        if (k == "push") return push(m);
        if (k == "clean") return "Clean " + m.object + " in " + m.region;
        if (k == "cook") return "Cook " + m.object + " on " + m.region;
        return plan_.actions[i].name;
    }

  private:
    const PlanMotion* motionAt(std::size_t i) const {
        return i < plan_.actions.size() && plan_.actions[i].motion ? &*plan_.actions[i].motion
                                                                   : nullptr;
    }

    static std::string grasp(const PlanMotion& m, const std::optional<PlanPose>& object) {
        if (!m.held || !object) return {};
        return " (" + graspWords(*object, m.held->grasp) + ")";
    }

    std::string move(std::size_t i) const {
        const PlanMotion& m = *motionAt(i);
        if (i > 0 && !m.path.empty() && sameConfiguration(m.path.back(), start_))
            return "Move back to the start";
        if (const PlanMotion* next = motionAt(i + 1)) {
            if (next->kind == "pick") return "Move to grasp " + next->object;
            if (next->kind == "push") return "Move to push " + next->object;
        }
        return "Move";
    }

    std::string carry(std::size_t i) const {
        const PlanMotion& m = *motionAt(i);
        const std::string object = m.held ? m.held->object : m.object;
        if (const PlanMotion* next = motionAt(i + 1)) {
            if (next->kind == "place" && next->objectAfter) {
                // "in goal" -> "to goal", "at (x, y)" -> "to (x, y)"
                const std::string place = placeWords(world_, next->object, *next->objectAfter);
                return "Carry " + object + " to " + place.substr(place.find(' ') + 1);
            }
            if (next->kind == "stack") return "Carry " + object + " over " + next->base;
        }
        return "Carry " + object;
    }

    std::string push(const PlanMotion& m) const {
        if (!m.objectBefore || !m.objectAfter) return "Push " + m.object;
        const double dx = m.objectAfter->xyz[0] - m.objectBefore->xyz[0];
        const double dy = m.objectAfter->xyz[1] - m.objectBefore->xyz[1];
        std::string out = "Push " + m.object + " " + lengthText(std::hypot(dx, dy)) + " towards " +
                          planeDirection(dx, dy);
        const double turn = std::remainder(
            geometry::yawOf(toPose(*m.objectAfter)) - geometry::yawOf(toPose(*m.objectBefore)),
            2 * std::numbers::pi);
        if (std::abs(turn) > kTurnWorthSaying) out += ", turning it " + degrees(std::abs(turn));
        const std::string before = placeWords(world_, m.object, *m.objectBefore);
        const std::string after = placeWords(world_, m.object, *m.objectAfter);
        if (after.rfind("in ", 0) == 0 && after != before) out += " (into " + after.substr(3) + ")";
        return out;
    }

    const PlanFile& plan_;
    const manipulation::ManipulationWorld* world_;
    std::vector<double> start_;  // the robot's configuration when the plan begins
};

std::string tabletopDetails(const PlanMotion& m) {
    std::string out = "kind " + m.kind;
    if (!m.object.empty()) out += ", object " + m.object;
    if (!m.base.empty()) out += ", on " + m.base;
    if (!m.region.empty()) out += ", region " + m.region;
    out += "\n";
    if (m.objectBefore) out += "object before: " + poseText(*m.objectBefore) + "\n";
    if (m.objectAfter) out += "object after: " + poseText(*m.objectAfter) + "\n";
    if (m.held)
        out += "grasp of " + m.held->object +
               " (object in tool frame): " + poseText(m.held->grasp) + "\n";
    if (!m.path.empty()) {
        out += "path: " + std::to_string(m.path.size()) + " configuration(s), ends at (";
        for (std::size_t j = 0; j < m.path.back().size(); ++j)
            out += (j ? ", " : "") + number(m.path.back()[j], 3);
        out += ")\n";
    }
    return out;
}

// "stack(a, b)" -> {"stack", {"a", "b"}}; nullopt when the name is not a call.
std::optional<std::pair<std::string, std::vector<std::string>>> parseCall(const std::string& s) {
    const std::size_t open = s.find('(');
    if (open == std::string::npos || s.empty() || s.back() != ')') return std::nullopt;
    std::vector<std::string> args;
    std::string arg;
    for (std::size_t i = open + 1; i + 1 < s.size(); ++i) {
        if (s[i] == ',') {
            args.push_back(arg);
            arg.clear();
        } else if (s[i] != ' ') {
            arg += s[i];
        }
    }
    if (!arg.empty()) args.push_back(arg);
    return std::make_pair(s.substr(0, open), args);
}

// A blocks-world action (blocksworld::BlocksWorldDomain's names) in words.
std::string discreteText(const PlanAction& a) {
    const auto call = parseCall(a.name);
    if (!call) return a.name;
    const auto& [f, args] = *call;
    if (f == "pick" && args.size() == 1) return "Pick up " + args[0] + " from the table";
    if (f == "place" && args.size() == 1) return "Put " + args[0] + " down on the table";
    if (f == "unstack" && args.size() == 2) return "Unstack " + args[0] + " from " + args[1];
    if (f == "stack" && args.size() == 2) return "Stack " + args[0] + " on " + args[1];
    return a.name;
}

std::string commonDetails(const PlanAction& a) {
    std::string out = a.name + "\n";
    out += "template " + (a.actionTemplate.empty() ? std::string("(none)") : a.actionTemplate);
    out += ", arguments (";
    for (std::size_t j = 0; j < a.args.size(); ++j)
        out += (j ? ", " : "") + std::to_string(a.args[j]);
    out += "), cost " + number(a.cost, 3) + "\n";
    for (const PlanEffect& e : a.effects) out += e.variable + " := " + e.value + "\n";
    return out;
}

}  // namespace

std::string planeDirection(double dx, double dy) {
    static const char* const kDirections[8] = {"+x", "+x+y", "+y", "-x+y",
                                               "-x", "-x-y", "-y", "+x-y"};
    const double sector = std::atan2(dy, dx) / (std::numbers::pi / 4);
    const int i = static_cast<int>(std::lround(sector)) & 7;  // -1 -> 7, 4 and -4 -> 4
    return kDirections[i];
}

std::string lengthText(double metres) {
    const double m = std::abs(metres);
    if (m >= 1.0) return number(metres, 2) + " m";
    if (m >= 0.01) return number(metres * 100.0, 0) + " cm";
    return number(metres * 1000.0, 0) + " mm";
}

std::vector<ActionWords> describePlan(const PlanFile& plan,
                                      const manipulation::ManipulationWorld* world) {
    std::vector<ActionWords> out;
    out.reserve(plan.actions.size());
    const TabletopWords tabletop(plan, world);
    for (std::size_t i = 0; i < plan.actions.size(); ++i) {
        const PlanAction& a = plan.actions[i];
        ActionWords w;
        w.details = commonDetails(a);
        if (a.motion) {
            w.text = tabletop.text(i);
            w.details += tabletopDetails(*a.motion);
        } else {
            w.text = discreteText(a);
        }
        if (w.details.back() == '\n') w.details.pop_back();
        out.push_back(std::move(w));
    }
    return out;
}

}  // namespace hbf::planio
