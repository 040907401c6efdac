#include "scene/SceneWriter.h"

#include "io/FileIo.h"
#include "io/JsonValue.h"
#include "io/JsonWriter.h"
#include "scene/SceneError.h"

#include <system_error>

namespace hbf::scene {

namespace {

using io::JsonValue;
namespace fs = std::filesystem;

JsonValue numbers(std::initializer_list<double> values) {
    JsonValue a = JsonValue::array();
    for (double v : values) a.push(JsonValue::number(v));
    return a;
}

JsonValue numbers(const std::vector<double>& values) {
    JsonValue a = JsonValue::array();
    for (double v : values) a.push(JsonValue::number(v));
    return a;
}

JsonValue str(const std::string& s) {
    return JsonValue::string(s);
}

JsonValue pose(const ScenePose& p) {
    JsonValue o = JsonValue::object();
    o.set("xyz", numbers({p.xyz().x(), p.xyz().y(), p.xyz().z()}));
    if (p.form() == ScenePose::Form::Quaternion) {
        const Eigen::Vector4d& q = p.wxyz();
        o.set("quat", numbers({q(0), q(1), q(2), q(3)}));
    } else if (!p.rpy().isZero(0.0) || std::signbit(p.rpy().x()) || std::signbit(p.rpy().y()) ||
               std::signbit(p.rpy().z())) {
        o.set("rpy", numbers({p.rpy().x(), p.rpy().y(), p.rpy().z()}));
    }
    return o;
}

JsonValue color(const Color& c) {
    return numbers({c.r, c.g, c.b, c.a});
}

JsonValue shape(const ShapeSpec& spec) {
    const geometry::Shape& s = spec.shape;
    JsonValue o = JsonValue::object();
    o.set("type", str(geometry::toString(s.kind)));
    switch (s.kind) {
        case geometry::ShapeKind::Box:
            o.set("size", numbers({s.size.x(), s.size.y(), s.size.z()}));
            break;
        case geometry::ShapeKind::Cylinder:
        case geometry::ShapeKind::Capsule:
            o.set("radius", JsonValue::number(s.radius));
            o.set("length", JsonValue::number(s.length));
            break;
        case geometry::ShapeKind::Sphere:
            o.set("radius", JsonValue::number(s.radius));
            break;
        case geometry::ShapeKind::Mesh:
            o.set("path", str(s.meshPath));
            if (spec.meshScale != Eigen::Vector3d::Ones()) {
                o.set("scale",
                      numbers({spec.meshScale.x(), spec.meshScale.y(), spec.meshScale.z()}));
            }
            break;
    }
    return o;
}

JsonValue capabilities(const RobotCapabilities& c) {
    JsonValue caps = JsonValue::object();
    caps.set("grasp", JsonValue::boolean(c.grasp));
    caps.set("push", JsonValue::boolean(c.push));
    JsonValue dirs = JsonValue::array();
    for (const GraspDirection d : c.graspDirections) dirs.push(str(toString(d)));
    caps.set("grasp_directions", std::move(dirs));
    caps.set("articulated", JsonValue::boolean(c.articulated));
    if (c.fingerGap) caps.set("finger_gap", JsonValue::number(*c.fingerGap));
    return caps;
}

JsonValue toJson(const Scene& scene) {
    JsonValue root = JsonValue::object();
    root.set("version", JsonValue::integer(Scene::kFormatVersion));
    root.set("kind", str("tabletop"));
    if (!scene.name.empty()) root.set("name", str(scene.name));
    if (!scene.description.empty()) root.set("description", str(scene.description));
    JsonValue units = JsonValue::object();
    units.set("length", str("m"));
    units.set("angle", str("rad"));
    root.set("units", std::move(units));

    JsonValue robot = JsonValue::object();
    if (!scene.robot.model.empty()) robot.set("model", str(scene.robot.model));
    if (!scene.robot.urdf.empty()) robot.set("urdf", str(scene.robot.urdf));
    robot.set("base", pose(scene.robot.base));
    robot.set("initial", numbers(scene.robot.initial));
    if (scene.robot.home) robot.set("home", numbers(*scene.robot.home));
    if (scene.robot.capabilities)
        robot.set("capabilities", capabilities(*scene.robot.capabilities));
    root.set("robot", std::move(robot));

    JsonValue fixtures = JsonValue::array();
    for (const Fixture& f : scene.fixtures) {
        JsonValue o = JsonValue::object();
        o.set("id", str(f.id));
        o.set("role", str(toString(f.role)));
        o.set("shape", shape(f.shape));
        o.set("pose", pose(f.pose));
        o.set("color", color(f.color));
        fixtures.push(std::move(o));
    }
    root.set("fixtures", std::move(fixtures));

    JsonValue regions = JsonValue::array();
    for (const Region& r : scene.regions) {
        JsonValue o = JsonValue::object();
        o.set("id", str(r.id));
        o.set("role", str(toString(r.role)));
        if (!r.fixture.empty()) o.set("fixture", str(r.fixture));
        JsonValue box = JsonValue::object();
        if (r.kind == Region::Kind::Area) {
            box.set("min", numbers({r.min.x(), r.min.y()}));
            box.set("max", numbers({r.max.x(), r.max.y()}));
            o.set("area", std::move(box));
        } else {
            box.set("min", numbers({r.min.x(), r.min.y(), r.min.z()}));
            box.set("max", numbers({r.max.x(), r.max.y(), r.max.z()}));
            o.set("volume", std::move(box));
        }
        o.set("color", color(r.color));
        regions.push(std::move(o));
    }
    root.set("regions", std::move(regions));

    JsonValue objects = JsonValue::array();
    for (const MovableObject& m : scene.objects) {
        JsonValue o = JsonValue::object();
        o.set("id", str(m.id));
        o.set("shape", shape(m.shape));
        o.set("pose", pose(m.pose));
        o.set("color", color(m.color));
        if (m.cleaned || m.cooked) {
            JsonValue a = JsonValue::object();
            if (m.cleaned) a.set("cleaned", JsonValue::boolean(*m.cleaned));
            if (m.cooked) a.set("cooked", JsonValue::boolean(*m.cooked));
            o.set("attributes", std::move(a));
        }
        objects.push(std::move(o));
    }
    root.set("objects", std::move(objects));

    JsonValue goal = JsonValue::array();
    for (const GoalConstraint& g : scene.goal) {
        JsonValue o = JsonValue::object();
        o.set("type", str(toString(g.type)));
        if (!g.object.empty()) o.set("object", str(g.object));
        if (g.type == GoalConstraint::Type::InRegion) o.set("region", str(g.region));
        if (g.type == GoalConstraint::Type::On) o.set("base", str(g.base));
        goal.push(std::move(o));
    }
    root.set("goal", std::move(goal));

    const PlannerSettings& p = scene.planner;
    if (!p.empty()) {
        JsonValue o = JsonValue::object();
        if (p.search) o.set("search", str(*p.search));
        if (p.heuristic) o.set("heuristic", str(*p.heuristic));
        if (p.seed) o.set("seed", JsonValue::unsignedInteger(*p.seed));
        if (p.timeoutS) o.set("timeout_s", JsonValue::number(*p.timeoutS));
        if (p.maxIterations) o.set("max_iterations", JsonValue::unsignedInteger(*p.maxIterations));
        if (!p.params.empty()) {
            JsonValue params = JsonValue::object();
            for (const SceneParam& param : p.params) {
                params.set(param.name, param.boolean ? JsonValue::boolean(param.value != 0.0)
                                                     : JsonValue::number(param.value));
            }
            o.set("params", std::move(params));
        }
        root.set("planner", std::move(o));
    }
    return root;
}

fs::path absoluteNormal(const fs::path& p) {
    std::error_code ec;
    const fs::path a = fs::absolute(p.empty() ? fs::path(".") : p, ec);
    return (ec ? p : a).lexically_normal();
}

// The path `written` (relative to `from`) as seen from `to`; empty when it would leave `to`.
std::string rebase(const std::string& written, const fs::path& from, const fs::path& to) {
    const fs::path target = (from / written).lexically_normal();
    const fs::path rel = target.lexically_relative(to);
    if (rel.empty() || *rel.begin() == "..") return {};
    return rel.generic_string();
}

}  // namespace

std::string serializeScene(const Scene& scene) {
    return io::writeJson(toJson(scene));
}

void saveScene(const Scene& scene, const fs::path& file) {
    const std::string name = file.string();
    const Scene* toWrite = &scene;
    Scene moved;
    if (!scene.baseDir.empty()) {
        const fs::path from = absoluteNormal(scene.baseDir);
        const fs::path to =
            absoluteNormal(file.has_parent_path() ? file.parent_path() : fs::path("."));
        if (from != to) {
            moved = scene;
            moved.baseDir = to;
            auto fix = [&](std::string& path, const std::string& field) {
                if (path.empty()) return;
                const std::string rebased = rebase(path, from, to);
                if (rebased.empty()) {
                    throw SceneError(name, 0, 0, field,
                                     "'" + path +
                                         "' would be outside the folder the scene is saved to (" +
                                         to.string() + "); copy it there first");
                }
                path = rebased;
            };
            fix(moved.robot.urdf, "robot.urdf");
            for (std::size_t i = 0; i < moved.fixtures.size(); ++i) {
                if (moved.fixtures[i].shape.shape.kind == geometry::ShapeKind::Mesh) {
                    fix(moved.fixtures[i].shape.shape.meshPath,
                        "fixtures[" + std::to_string(i) + "].shape.path");
                }
            }
            for (std::size_t i = 0; i < moved.objects.size(); ++i) {
                if (moved.objects[i].shape.shape.kind == geometry::ShapeKind::Mesh) {
                    fix(moved.objects[i].shape.shape.meshPath,
                        "objects[" + std::to_string(i) + "].shape.path");
                }
            }
            toWrite = &moved;
        }
    }
    const std::string text = serializeScene(*toWrite);
    try {
        io::writeFileAtomically(file, text);
    } catch (const io::FileError& e) {
        const std::string what = e.what();
        const std::string prefix = name + ": ";
        throw SceneError(name, 0, 0, "",
                         what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
    }
}

}  // namespace hbf::scene
