#include "manipulation/InitialStateCheck.h"

#include "collision/CollisionWorld.h"
#include "io/NumberFormat.h"
#include "manipulation/ManipulationWorld.h"

#include <cmath>
#include <optional>
#include <set>

namespace hbf::manipulation {
namespace {

using collision::BodyKind;
using collision::BodyRef;
using Severity = SceneFinding::Severity;

std::string centimetres(double metres) {
    return io::formatDouble(std::round(metres * 1000.0) / 10.0) + " cm";
}

// A body as the scene names it: an object's or fixture's id, a robot link as "robot link NAME".
std::string describe(const collision::CollisionWorld& c, const BodyRef& b) {
    if (b.kind == BodyKind::Link) return "robot link " + c.bodyName(b);
    if (b.kind == BodyKind::Fixture) return "fixture " + c.bodyName(b);
    return "object " + c.bodyName(b);
}

std::string idOf(const collision::CollisionWorld& c, const BodyRef& b) {
    return b.kind == BodyKind::Link ? std::string("robot") : c.bodyName(b);
}

void checkRobot(const ManipulationWorld& w, const std::vector<collision::ObjectPlacement>& all,
                std::vector<SceneFinding>& out) {
    const collision::CollisionWorld& c = w.collision();
    if (!c.hasRobot()) return;
    std::set<std::string> named;  // a link touching one body several times is said once
    for (const collision::Contact& k : c.robotContacts(w.initialConfiguration(), {}, all)) {
        const std::string what = "robot link " + c.bodyName(k.a) + " in collision with " +
                                 describe(c, k.b) +
                                 (k.b.kind == BodyKind::Link ? " (self-collision)" : "");
        if (!named.insert(what).second) continue;
        out.push_back({Severity::Error, {"robot", idOf(c, k.b)},
                       what + " at its initial configuration"});
    }
}

void checkOverlaps(const ManipulationWorld& w, const std::vector<collision::ObjectPlacement>& all,
                   std::vector<SceneFinding>& out) {
    const collision::CollisionWorld& c = w.collision();
    for (int i = 0; i < w.objectCount(); ++i) {
        const std::vector<collision::ObjectPlacement> later(all.begin() + i + 1, all.end());
        for (const BodyRef& hit : c.objectContacts(i, w.initialPose(i), later, true)) {
            if (hit.kind == BodyKind::Fixture && w.supportUnder(i, w.initialPose(i)) < 0) continue;
            out.push_back({Severity::Error, {w.object(i).id, c.bodyName(hit)},
                           "object " + w.object(i).id + " overlaps " + describe(c, hit)});
        }
    }
}

// What is right under an object's centre: the highest support top (fixture or other object)
// below its centre, as (name, z of that top).
std::optional<std::pair<std::string, double>> surfaceUnder(const ManipulationWorld& w, int i) {
    const geometry::Pose p = w.initialPose(i);
    const Eigen::Vector2d xy = p.translation().head<2>();
    std::optional<std::pair<std::string, double>> best;
    const auto consider = [&](const std::string& name, const Eigen::AlignedBox3d& top) {
        const bool over = xy.x() >= top.min().x() && xy.x() <= top.max().x() &&
                          xy.y() >= top.min().y() && xy.y() <= top.max().y();
        if (!over || top.max().z() > p.translation().z()) return;
        if (!best || top.max().z() > best->second) best = std::pair{name, top.max().z()};
    };
    for (int f : w.supportFixtures()) consider("fixture " + w.collision().fixtureName(f), w.fixtureTopBox(f));
    for (int j = 0; j < w.objectCount(); ++j) {
        if (j != i) consider("object " + w.object(j).id, w.objectShape(j).worldBounds(w.initialPose(j)));
    }
    return best;
}

void checkResting(const ManipulationWorld& w, std::vector<SceneFinding>& out) {
    for (int i = 0; i < w.objectCount(); ++i) {
        const geometry::Pose p = w.initialPose(i);
        if (w.supportUnder(i, p) >= 0) continue;
        bool onObject = false;
        for (int j = 0; j < w.objectCount() && !onObject; ++j)
            onObject = j != i && w.restsOnObject(i, p, j, w.initialPose(j));
        if (onObject) continue;
        const std::string& id = w.object(i).id;
        const double bottom = w.objectShape(i).worldBounds(p).min().z();
        const auto under = surfaceUnder(w, i);
        if (!under) {
            out.push_back({Severity::Warning, {id},
                           "object " + id + " rests on nothing: no support surface under its centre"});
            continue;
        }
        const double gap = bottom - under->second;
        const std::string by = centimetres(std::abs(gap));
        out.push_back({Severity::Warning, {id},
                       gap > 0 ? "object " + id + " floats " + by + " above " + under->first
                               : "object " + id + " sinks " + by + " into " + under->first});
    }
}

}  // namespace

const char* toString(SceneFinding::Severity severity) {
    return severity == Severity::Error ? "error" : "warning";
}

std::vector<SceneFinding> checkInitialState(const ManipulationWorld& w) {
    std::vector<collision::ObjectPlacement> all;
    for (int i = 0; i < w.objectCount(); ++i) all.push_back({i, w.initialPose(i)});
    std::vector<SceneFinding> out;
    checkRobot(w, all, out);
    checkOverlaps(w, all, out);
    checkResting(w, out);
    return out;
}

}  // namespace hbf::manipulation
