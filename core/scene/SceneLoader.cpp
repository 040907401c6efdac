#include "scene/SceneLoader.h"

#include "scene/SceneFieldReader.h"

#include "io/FileIo.h"
#include "io/JsonReader.h"
#include "io/NumberFormat.h"
#include "scene/SceneError.h"
#include "scene/SceneLimits.h"
#include "util/Suggest.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

namespace hbf::scene {

namespace {

using detail::index;
using detail::join;
using detail::num;
using detail::quotedList;
using io::JsonValue;
namespace fs = std::filesystem;

// Walks the JSON tree of one file; every check that fails throws a SceneError at a value.
class Loader : public detail::FieldReader {
  public:
    using FieldReader::FieldReader;

    RobotSpec robot(const JsonValue& v, const std::string& path) const {
        Obj o(*this, v, path, {"model", "urdf", "base", "initial", "home", "capabilities"},
              "a robot");
        RobotSpec r;
        const JsonValue* model = o.opt("model");
        const JsonValue* urdf = o.opt("urdf");
        if (model && urdf)
            fail(urdf->keyPos(), o.at("urdf"), "give either 'model' or 'urdf', not both");
        if (!model && !urdf)
            fail(v, path, "missing required field 'model' (a built-in robot) or 'urdf' (a file)");
        if (model) r.model = choice(*model, o.at("model"), builtInRobotModels());
        if (urdf) {
            r.urdfFile = file(*urdf, o.at("urdf"), {"urdf"}, SceneLimits::kMaxFileBytes);
            r.urdf = urdf->stringValue();
        }
        if (const JsonValue* c = o.opt("capabilities"))
            r.capabilities = capabilities(*c, o.at("capabilities"), r.effectiveCapabilities());
        if (const JsonValue* base = o.opt("base")) r.base = pose(*base, o.at("base"));
        const JsonValue& initial = o.req("initial");
        r.initial = joints(initial, o.at("initial"));
        const JsonValue* home = o.opt("home");
        if (home) {
            r.home = joints(*home, o.at("home"));
            if (r.home->size() != r.initial.size()) {
                fail(*home, o.at("home"),
                     "must have as many values as 'initial' (" + std::to_string(r.initial.size()) +
                         "), got " + std::to_string(r.home->size()));
            }
        }
        if (options_.robotJointCount) {
            std::optional<std::size_t> n;
            const JsonValue& source = model ? *model : *urdf;
            try {
                n = options_.robotJointCount(r);
            } catch (const std::exception& e) {
                fail(source, o.at(model ? "model" : "urdf"),
                     "cannot load the robot: " + std::string(e.what()));
            }
            if (n && *n != r.initial.size()) {
                const std::string who =
                    r.model.empty() ? "'" + r.urdf + "'" : "the " + r.model + " robot";
                fail(initial, o.at("initial"),
                     who + " has " + std::to_string(*n) + " joints, got " +
                         std::to_string(r.initial.size()) + " values");
            }
        }
        return r;
    }

    // Ids share one namespace across fixtures, regions and objects, so a reference is unambiguous.
    void claimId(const std::string& id, const JsonValue& at, const std::string& path) {
        const auto [it, inserted] = ids_.emplace(id, std::make_pair(path, at.pos()));
        if (!inserted) {
            fail(at, path,
                 "duplicate id '" + id + "' (already used by " +
                     it->second.first.substr(0, it->second.first.rfind('.')) + " at line " +
                     std::to_string(it->second.second.line) + ")");
        }
    }

    Scene load(const JsonValue& root) {
        if (!root.isObject())
            fail(root, "", "a scene must be a JSON object, got " + io::describeType(root.type()));
        if (sceneKindOf(root, file_) == SceneKind::Blocksworld) {
            fail(*root.find("kind"), "kind",
                 "this is a blocksworld problem, not a tabletop scene (load it with the "
                 "blocksworld loader)");
        }
        const JsonValue* version = root.find("version");
        if (!version)
            fail(root, "",
                 "missing required field 'version' (this build reads version " +
                     std::to_string(Scene::kFormatVersion) + ")");
        if (!version->isNumber() || !version->isIntegerToken() ||
            version->numberValue() != Scene::kFormatVersion) {
            fail(*version, "version",
                 "unsupported format version " +
                     (version->isNumber() ? version->numberToken()
                                          : io::describeType(version->type())) +
                     " (this build reads version " + std::to_string(Scene::kFormatVersion) + ")");
        }
        Obj top(*this, root, "",
                {"version", "kind", "name", "description", "units", "robot", "fixtures", "regions",
                 "objects", "goal", "planner"},
                "a scene");
        Scene scene;
        scene.baseDir = baseDir_;
        if (const JsonValue* name = top.opt("name")) scene.name = string(*name, "name");
        if (const JsonValue* d = top.opt("description"))
            scene.description = string(*d, "description");
        if (const JsonValue* units = top.opt("units")) {
            Obj u(*this, *units, "units", {"length", "angle"}, "units");
            choice(u.req("length"), "units.length", {"m"});
            choice(u.req("angle"), "units.angle", {"rad"});
        }
        scene.robot = robot(top.req("robot"), "robot");

        if (const JsonValue* fixtures = top.opt("fixtures")) {
            array(*fixtures, "fixtures", "an array of fixtures");
            for (std::size_t i = 0; i < fixtures->size(); ++i) {
                const std::string p = index("fixtures", i);
                Obj o(*this, (*fixtures)[i], p, {"id", "role", "shape", "pose", "color"},
                      "a fixture");
                Fixture f;
                const JsonValue& id = o.req("id");
                f.id = identifier(id, o.at("id"));
                claimId(f.id, id, o.at("id"));
                if (const JsonValue* role = o.opt("role")) {
                    const std::string r =
                        choice(*role, o.at("role"), {"table", "wall", "shelf", "obstacle"});
                    f.role = r == "table"   ? FixtureRole::Table
                             : r == "wall"  ? FixtureRole::Wall
                             : r == "shelf" ? FixtureRole::Shelf
                                            : FixtureRole::Obstacle;
                }
                f.shape = shape(o.req("shape"), o.at("shape"));
                f.pose = pose(o.req("pose"), o.at("pose"));
                if (const JsonValue* c = o.opt("color")) f.color = color(*c, o.at("color"));
                scene.fixtures.push_back(std::move(f));
            }
        }

        if (const JsonValue* regions = top.opt("regions")) {
            array(*regions, "regions", "an array of regions");
            for (std::size_t i = 0; i < regions->size(); ++i) {
                scene.regions.push_back(region((*regions)[i], index("regions", i), scene));
            }
        }

        if (const JsonValue* objects = top.opt("objects")) {
            array(*objects, "objects", "an array of objects");
            for (std::size_t i = 0; i < objects->size(); ++i) {
                const std::string p = index("objects", i);
                Obj o(*this, (*objects)[i], p, {"id", "shape", "pose", "color", "attributes"},
                      "an object");
                MovableObject m;
                const JsonValue& id = o.req("id");
                m.id = identifier(id, o.at("id"));
                claimId(m.id, id, o.at("id"));
                m.shape = shape(o.req("shape"), o.at("shape"));
                m.pose = pose(o.req("pose"), o.at("pose"));
                if (const JsonValue* c = o.opt("color")) m.color = color(*c, o.at("color"));
                if (const JsonValue* a = o.opt("attributes")) {
                    Obj attrs(*this, *a, o.at("attributes"), {"cleaned", "cooked"}, "attributes");
                    if (const JsonValue* c = attrs.opt("cleaned"))
                        m.cleaned = boolean(*c, attrs.at("cleaned"));
                    if (const JsonValue* c = attrs.opt("cooked"))
                        m.cooked = boolean(*c, attrs.at("cooked"));
                }
                scene.objects.push_back(std::move(m));
            }
        }

        goal(top.req("goal"), scene);
        if (const JsonValue* p = top.opt("planner")) scene.planner = planner(*p);
        return scene;
    }

    Region region(const JsonValue& v, const std::string& path, const Scene& scene) {
        Obj o(*this, v, path, {"id", "role", "fixture", "area", "volume", "color"}, "a region");
        Region r;
        const JsonValue& id = o.req("id");
        r.id = identifier(id, o.at("id"));
        claimId(r.id, id, o.at("id"));
        if (const JsonValue* role = o.opt("role")) {
            const std::string s = choice(*role, o.at("role"), {"plain", "sink", "stove"});
            r.role = s == "sink"    ? RegionRole::Sink
                     : s == "stove" ? RegionRole::Stove
                                    : RegionRole::Plain;
        }
        const JsonValue* area = o.opt("area");
        const JsonValue* volume = o.opt("volume");
        if (area && volume)
            fail(volume->keyPos(), o.at("volume"), "give either 'area' or 'volume', not both");
        if (!area && !volume)
            fail(v, path,
                 "missing required field 'area' (a rectangle on a fixture) or 'volume' (a box)");
        const Fixture* fixture = nullptr;
        const JsonValue* fixtureValue = o.opt("fixture");
        if (fixtureValue) {
            r.fixture = identifier(*fixtureValue, o.at("fixture"));
            fixture = scene.findFixture(r.fixture);
            if (!fixture)
                fail(*fixtureValue, o.at("fixture"), unknownReference(r.fixture, "fixture", scene));
        } else if (area) {
            fail(v, path,
                 "missing required field 'fixture' (the fixture whose top the area lies on)");
        }
        const std::size_t dims = area ? 2 : 3;
        const std::string boxPath = o.at(area ? "area" : "volume");
        Obj box(*this, area ? *area : *volume, boxPath, {"min", "max"},
                area ? "an area" : "a volume");
        const auto check = [&](const JsonValue& e, const std::string& p) {
            return coordinate(e, p);
        };
        const auto lo = numbers(box.req("min"), box.at("min"), dims, check);
        const auto hi = numbers(box.req("max"), box.at("max"), dims, check);
        for (std::size_t k = 0; k < dims; ++k) {
            if (!(hi[k] > lo[k])) {
                fail(box.req("max")[k], index(box.at("max"), k),
                     "must be greater than min[" + std::to_string(k) + "] (" + num(lo[k]) +
                         "), got " + num(hi[k]));
            }
            r.min[static_cast<Eigen::Index>(k)] = lo[k];
            r.max[static_cast<Eigen::Index>(k)] = hi[k];
        }
        r.kind = area ? Region::Kind::Area : Region::Kind::Volume;
        // An area must lie on its fixture's top, or no placement could ever satisfy it.
        if (area &&
            (fixture->shape.shape.kind != geometry::ShapeKind::Mesh || fixture->shape.shape.mesh)) {
            const Eigen::AlignedBox3d b =
                fixture->shape.shape.worldBounds(fixture->pose.isometry());
            constexpr double tol = 1e-9;
            if (lo[0] < b.min().x() - tol || lo[1] < b.min().y() - tol ||
                hi[0] > b.max().x() + tol || hi[1] > b.max().y() + tol) {
                fail(*area, boxPath,
                     "the rectangle [" + num(lo[0]) + ", " + num(lo[1]) + "]–[" + num(hi[0]) +
                         ", " + num(hi[1]) + "] extends beyond the top of fixture '" + r.fixture +
                         "' ([" + num(b.min().x()) + ", " + num(b.min().y()) + "]–[" +
                         num(b.max().x()) + ", " + num(b.max().y()) + "])");
            }
        }
        if (const JsonValue* c = o.opt("color")) r.color = color(*c, o.at("color"));
        return r;
    }

    std::string unknownReference(const std::string& id, const std::string& wanted,
                                 const Scene& scene) const {
        const auto it = ids_.find(id);
        if (it != ids_.end()) {
            const std::string& p = it->second.first;
            const std::string what = p.rfind("fixtures", 0) == 0  ? "a fixture"
                                     : p.rfind("regions", 0) == 0 ? "a region"
                                                                  : "an object";
            return "'" + id + "' is " + what + ", not " +
                   (wanted == "object" ? "a movable object" : "a " + wanted);
        }
        std::vector<std::string> candidates;
        if (wanted == "fixture" || wanted == "object or fixture")
            for (const auto& f : scene.fixtures) candidates.push_back(f.id);
        if (wanted == "region")
            for (const auto& r : scene.regions) candidates.push_back(r.id);
        if (wanted == "object" || wanted == "object or fixture")
            for (const auto& m : scene.objects) candidates.push_back(m.id);
        std::string message = "unknown " + wanted + " '" + id + "'";
        const std::string guess = closestName(id, candidates);
        if (!guess.empty()) message += " (did you mean '" + guess + "'?)";
        return message;
    }

    void goal(const JsonValue& v, Scene& scene) {
        array(v, "goal", "an array of goal constraints");
        if (v.size() == 0) fail(v, "goal", "must have at least one constraint");
        static const std::vector<std::string> types = {
            "in_region", "on", "holding", "hand_empty", "robot_at_home", "cleaned", "cooked"};
        for (std::size_t i = 0; i < v.size(); ++i) {
            const std::string p = index("goal", i);
            const JsonValue& c = v[i];
            if (!c.isObject())
                fail(c, p,
                     "must be a goal constraint (an object), got " + io::describeType(c.type()));
            const JsonValue* typeValue = c.find("type");
            if (!typeValue) fail(c, p, "missing required field 'type' (" + quotedList(types) + ")");
            const std::string type = choice(*typeValue, join(p, "type"), types);
            GoalConstraint g;
            g.type = *goalTypeFromString(type);
            std::vector<std::string> keys = {"type"};
            if (type != "hand_empty" && type != "robot_at_home") keys.push_back("object");
            if (type == "in_region") keys.push_back("region");
            if (type == "on") keys.push_back("base");
            Obj o(*this, c, p, keys, "an '" + type + "' constraint");
            auto movable = [&](const std::string& key) {
                const JsonValue& ref = o.req(key);
                const std::string id = identifier(ref, o.at(key));
                if (!scene.findObject(id))
                    fail(ref, o.at(key), unknownReference(id, "object", scene));
                return id;
            };
            if (type != "hand_empty" && type != "robot_at_home") g.object = movable("object");
            if (type == "in_region") {
                const JsonValue& ref = o.req("region");
                g.region = identifier(ref, o.at("region"));
                if (!scene.findRegion(g.region))
                    fail(ref, o.at("region"), unknownReference(g.region, "region", scene));
            }
            if (type == "on") {
                const JsonValue& ref = o.req("base");
                g.base = identifier(ref, o.at("base"));
                if (!scene.findObject(g.base) && !scene.findFixture(g.base)) {
                    fail(ref, o.at("base"), unknownReference(g.base, "object or fixture", scene));
                }
                if (g.base == g.object) fail(ref, o.at("base"), "an object cannot rest on itself");
            }
            const auto hasRole = [&](RegionRole role) {
                return std::any_of(scene.regions.begin(), scene.regions.end(),
                                   [&](const Region& r) { return r.role == role; });
            };
            if (g.type == GoalConstraint::Type::Cleaned && !hasRole(RegionRole::Sink)) {
                fail(c, p,
                     "'cleaned' needs a region with role 'sink' to clean in; the scene has none");
            }
            if (g.type == GoalConstraint::Type::Cooked && !hasRole(RegionRole::Stove)) {
                fail(c, p,
                     "'cooked' needs a region with role 'stove' to cook on; the scene has none");
            }
            if (g.type == GoalConstraint::Type::RobotAtHome && !scene.robot.home) {
                fail(c, p,
                     "'robot_at_home' needs the robot's 'home' configuration; robot.home is not "
                     "given");
            }
            if (g.type == GoalConstraint::Type::Holding &&
                !scene.robot.effectiveCapabilities().grasp) {
                fail(c, p,
                     (scene.robot.model.empty() ? std::string("the robot")
                                                : "the " + scene.robot.model + " robot") +
                         " cannot hold objects");
            }
            for (std::size_t j = 0; j < scene.goal.size(); ++j) {
                const GoalConstraint& h = scene.goal[j];
                if (h == g) fail(c, p, "repeats goal[" + std::to_string(j) + "]");
                using T = GoalConstraint::Type;
                const bool handClash = (h.type == T::HandEmpty && g.type == T::Holding) ||
                                       (h.type == T::Holding && g.type == T::HandEmpty) ||
                                       (h.type == T::Holding && g.type == T::Holding);
                if (handClash)
                    fail(c, p,
                         "contradicts goal[" + std::to_string(j) + "]: the robot has one hand");
            }
            scene.goal.push_back(std::move(g));
        }
    }

    PlannerSettings planner(const JsonValue& v) const {
        Obj o(*this, v, "planner",
              {"search", "heuristic", "seed", "timeout_s", "max_iterations", "params", "sampler"},
              "planner settings");
        PlannerSettings s;
        if (const JsonValue* x = o.opt("search"))
            s.search = choice(*x, o.at("search"), {"hill", "gbfs"});
        if (const JsonValue* x = o.opt("heuristic"))
            s.heuristic = choice(*x, o.at("heuristic"), {"ff", "zero", "add", "max"});
        if (const JsonValue* x = o.opt("seed")) s.seed = unsignedInteger(*x, o.at("seed"), 0);
        if (const JsonValue* x = o.opt("timeout_s")) {
            const double t = number(*x, o.at("timeout_s"));
            if (t <= 0 || t > SceneLimits::kMaxTimeoutS) {
                fail(*x, o.at("timeout_s"),
                     "must be within (0, " + num(SceneLimits::kMaxTimeoutS) + "] seconds, got " +
                         num(t));
            }
            s.timeoutS = t;
        }
        if (const JsonValue* x = o.opt("max_iterations"))
            s.maxIterations = unsignedInteger(*x, o.at("max_iterations"), 1);
        if (const JsonValue* x = o.opt("sampler")) samplerSettings(*x, o.at("sampler"), s);
        if (const JsonValue* x = o.opt("params")) params(*x, o.at("params"), s);
        return s;
    }

    // The older spelling of two declared parameters: sampler.samples_per_batch and
    // sampler.motion_resolution are manip.samples.per_batch and manip.motion.resolution.
    void samplerSettings(const JsonValue& v, const std::string& path, PlannerSettings& s) const {
        Obj so(*this, v, path, {"samples_per_batch", "motion_resolution"}, "sampler settings");
        if (const JsonValue* y = so.opt("samples_per_batch"))
            param(*y, so.at("samples_per_batch"), "manip.samples.per_batch", s);
        if (const JsonValue* y = so.opt("motion_resolution"))
            param(*y, so.at("motion_resolution"), "manip.motion.resolution", s);
    }

    // planner.params: {"name": value, ...}, each a declared parameter (checked against the
    // declaration when the caller gives one, SceneLoadOptions::declaredParams).
    void params(const JsonValue& v, const std::string& path, PlannerSettings& s) const {
        if (!v.isObject())
            fail(v, path,
                 "must be an object of declared parameters (name: value; see hbf plan "
                 "--list-params), got " +
                     io::describeType(v.type()));
        for (const JsonValue& member : v.children()) {
            const std::string at = join(path, member.key());
            if (s.findParam(member.key()))
                fail(member.keyPos(), at, "parameter '" + member.key() + "' is set twice");
            param(member, at, member.key(), s, member.keyPos());
        }
    }

    void param(const JsonValue& v, const std::string& path, const std::string& name,
               PlannerSettings& s, std::optional<io::SourcePos> namePos = std::nullopt) const {
        if (!v.isNumber() && !v.isBool())
            fail(v, path, "must be a number or true/false, got " + io::describeType(v.type()));
        const double value = v.isBool() ? (v.boolValue() ? 1.0 : 0.0) : v.numberValue();
        if (const ParamSet* declared = options_.declaredParams) {
            const ParamSpec* spec = declared->find(name);
            if (spec && (spec->type == ParamType::Boolean) != v.isBool()) {
                fail(v, path,
                     "parameter '" + name + "' " +
                         (spec->type == ParamType::Boolean
                              ? "is true or false"
                              : "is a number in " + ParamSet::rangeText(*spec)) +
                         ", got " + io::describeType(v.type()));
            }
            // The declaration's own message: a did-you-mean for an unknown name (at the name), the
            // range for a value outside it (at the value).
            ParamSet check(*declared);
            if (const auto error = check.set(name, value))
                fail(!spec && namePos ? *namePos : v.pos(), path, *error);
        }
        s.setParam(name, value, v.isBool());
    }

  private:
    std::map<std::string, std::pair<std::string, io::SourcePos>> ids_;
};

io::JsonValue parseDocument(std::string_view text, const std::string& fileName) {
    io::JsonLimits limits;
    limits.maxDepth = SceneLimits::kMaxDepth;
    try {
        return io::parseJson(text, limits);
    } catch (const io::JsonSyntaxError& e) {
        throw SceneError(fileName, e.pos().line, e.pos().column, e.path(),
                         "malformed JSON: " + e.message());
    }
}

std::string displayName(const fs::path& file) {
    return file.string();
}

std::string readText(const fs::path& file) {
    try {
        return io::readFileLimited(file, SceneLimits::kMaxFileBytes);
    } catch (const io::FileError& e) {
        // The FileError message starts with the path already.
        const std::string what = e.what();
        const std::string prefix = file.string() + ": ";
        throw SceneError(displayName(file), 0, 0, "",
                         what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what);
    }
}

}  // namespace

Scene parseScene(std::string_view text, const std::string& fileName, const fs::path& baseDir,
                 const SceneLoadOptions& options) {
    const io::JsonValue root = parseDocument(text, fileName);
    Loader loader(fileName, baseDir, options);
    return loader.load(root);
}

Scene loadScene(const fs::path& file, const SceneLoadOptions& options) {
    const std::string text = readText(file);
    const fs::path base = file.has_parent_path() ? file.parent_path() : fs::path(".");
    return parseScene(text, displayName(file), base, options);
}

io::JsonValue readProblemDocument(const fs::path& file) {
    return parseDocument(readText(file), displayName(file));
}

SceneKind sceneKindOf(const io::JsonValue& document, const std::string& fileName) {
    if (!document.isObject()) return SceneKind::Tabletop;  // the loader reports the real problem
    const io::JsonValue* kind = document.find("kind");
    if (!kind) return SceneKind::Tabletop;
    if (!kind->isString()) {
        throw SceneError(fileName, kind->pos().line, kind->pos().column, "kind",
                         "must be a string ('tabletop' or 'blocksworld'), got " +
                             io::describeType(kind->type()));
    }
    if (const auto k = sceneKindFromString(kind->stringValue())) return *k;
    std::string message = "unknown kind '" + kind->stringValue() + "'";
    const std::string guess = closestName(kind->stringValue(), {"tabletop", "blocksworld"});
    message += guess.empty() ? " (expected 'tabletop' or 'blocksworld')"
                             : " (did you mean '" + guess + "'?)";
    throw SceneError(fileName, kind->pos().line, kind->pos().column, "kind", message);
}

SceneKind detectSceneKind(const fs::path& file) {
    return sceneKindOf(readProblemDocument(file), displayName(file));
}

}  // namespace hbf::scene
