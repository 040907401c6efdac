#include "scene/SceneFieldReader.h"

#include "io/FileIo.h"
#include "io/JsonReader.h"
#include "io/NumberFormat.h"
#include "scene/SceneError.h"
#include "scene/SceneLimits.h"
#include "util/Suggest.h"
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <system_error>
#include <utility>

namespace hbf::scene::detail {

double FieldReader::number(const JsonValue& v, const std::string& path) const {
    if (!v.isNumber()) fail(v, path, "must be a number, got " + io::describeType(v.type()));
    return v.numberValue();  // finite: the parser refuses NaN, Infinity and overflow
}

double FieldReader::coordinate(const JsonValue& v, const std::string& path) const {
    const double x = number(v, path);
    if (std::abs(x) > SceneLimits::kMaxExtent) {
        fail(v, path, "must be within ±" + num(SceneLimits::kMaxExtent) + " m, got " + num(x));
    }
    return x;
}

double FieldReader::size(const JsonValue& v, const std::string& path) const {
    const double x = number(v, path);
    if (x <= 0) fail(v, path, "must be positive, got " + num(x));
    if (x < SceneLimits::kMinSize)
        fail(v, path, "must be at least " + num(SceneLimits::kMinSize) + " m, got " + num(x));
    if (x > SceneLimits::kMaxExtent)
        fail(v, path, "must be at most " + num(SceneLimits::kMaxExtent) + " m, got " + num(x));
    return x;
}

std::uint64_t FieldReader::unsignedInteger(const JsonValue& v, const std::string& path,
                              std::uint64_t min) const {
    if (!v.isNumber() || !v.isIntegerToken()) {
        fail(v, path,
             "must be a whole number, got " +
                 (v.isNumber() ? v.numberToken() : io::describeType(v.type())));
    }
    const std::string& t = v.numberToken();
    if (!t.empty() && t[0] == '-' && t != "-0") fail(v, path, "must not be negative, got " + t);
    std::uint64_t out = 0;
    const char* begin = t.data() + (t[0] == '-' ? 1 : 0);
    const auto r = std::from_chars(begin, t.data() + t.size(), out);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
        fail(v, path, "must be at most 18446744073709551615, got " + t);
    }
    if (out < min) fail(v, path, "must be at least " + std::to_string(min) + ", got " + t);
    return out;
}

bool FieldReader::boolean(const JsonValue& v, const std::string& path) const {
    if (!v.isBool()) fail(v, path, "must be true or false, got " + io::describeType(v.type()));
    return v.boolValue();
}

const std::string& FieldReader::string(const JsonValue& v, const std::string& path) const {
    if (!v.isString()) fail(v, path, "must be a string, got " + io::describeType(v.type()));
    return v.stringValue();
}

std::string FieldReader::choice(const JsonValue& v, const std::string& path,
                   const std::vector<std::string>& names) const {
    const std::string& s = string(v, path);
    if (std::find(names.begin(), names.end(), s) != names.end()) return s;
    std::string message = "unknown value '" + s + "'";
    const std::string guess = closestName(s, names);
    message += guess.empty() ? " (expected " + quotedList(names) + ")"
                             : " (did you mean '" + guess + "'?)";
    fail(v, path, message);
}

std::string FieldReader::identifier(const JsonValue& v, const std::string& path) const {
    const std::string& s = string(v, path);
    const auto ok = [](char c, bool first) {
        const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
        return first ? alpha : alpha || (c >= '0' && c <= '9') || c == '-' || c == '.';
    };
    bool valid = !s.empty() && s.size() <= SceneLimits::kMaxIdLength;
    for (std::size_t i = 0; valid && i < s.size(); ++i) valid = ok(s[i], i == 0);
    if (!valid) {
        fail(v, path,
             "'" + s +
                 "' is not a valid id (a letter or '_' first, then letters, digits, '_', '-', "
                 "'.'; at most " +
                 std::to_string(SceneLimits::kMaxIdLength) + " characters)");
    }
    return s;
}

const JsonValue& FieldReader::array(const JsonValue& v, const std::string& path,
                       const std::string& what) const {
    if (!v.isArray()) fail(v, path, "must be " + what + ", got " + io::describeType(v.type()));
    return v;
}

Eigen::Vector3d FieldReader::point3(const JsonValue& v, const std::string& path) const {
    const auto x = numbers(
        v, path, 3, [&](const JsonValue& e, const std::string& p) { return coordinate(e, p); });
    return {x[0], x[1], x[2]};
}

ScenePose FieldReader::pose(const JsonValue& v, const std::string& path) const {
    Obj o(*this, v, path, {"xyz", "rpy", "quat"}, "a pose");
    const Eigen::Vector3d xyz = point3(o.req("xyz"), o.at("xyz"));
    const JsonValue* rpy = o.opt("rpy");
    const JsonValue* quat = o.opt("quat");
    if (rpy && quat)
        fail(quat->keyPos(), o.at("quat"), "give either 'rpy' or 'quat', not both");
    if (quat) {
        const auto q =
            numbers(*quat, o.at("quat"), 4, [&](const JsonValue& e, const std::string& p) {
                const double x = number(e, p);
                if (std::abs(x) > 1e3)
                    fail(e, p, "quaternion components must be within ±1000, got " + num(x));
                return x;
            });
        const Eigen::Vector4d wxyz(q[0], q[1], q[2], q[3]);
        if (wxyz.norm() < SceneLimits::kMinQuaternionNorm) {
            fail(*quat, o.at("quat"),
                 "zero quaternion: a rotation needs a non-zero [w, x, y, z] (identity is [1, "
                 "0, 0, 0])");
        }
        return ScenePose::fromQuaternion(xyz, wxyz);
    }
    if (rpy) {
        const auto a =
            numbers(*rpy, o.at("rpy"), 3, [&](const JsonValue& e, const std::string& p) {
                const double x = number(e, p);
                if (std::abs(x) > SceneLimits::kMaxAngle) {
                    fail(e, p,
                         "must be within ±2π (angles are radians, not degrees), got " + num(x));
                }
                return x;
            });
        return ScenePose::fromRpy(xyz, {a[0], a[1], a[2]});
    }
    return ScenePose::fromRpy(xyz);
}

Color FieldReader::color(const JsonValue& v, const std::string& path) const {
    array(v, path, "an array of 3 or 4 numbers in [0, 1] (RGB or RGBA)");
    if (v.size() != 3 && v.size() != 4) {
        fail(v, path,
             "must be an array of 3 or 4 numbers in [0, 1] (RGB or RGBA), got " +
                 std::to_string(v.size()));
    }
    double c[4] = {0, 0, 0, 1};
    for (std::size_t i = 0; i < v.size(); ++i) {
        c[i] = number(v[i], index(path, i));
        if (c[i] < 0 || c[i] > 1)
            fail(v[i], index(path, i), "must be within [0, 1], got " + num(c[i]));
    }
    return {c[0], c[1], c[2], c[3]};
}

fs::path FieldReader::file(const JsonValue& v, const std::string& path,
              const std::vector<std::string>& extensions, std::uintmax_t maxBytes) const {
    const std::string& s = string(v, path);
    if (s.empty()) fail(v, path, "must not be empty");
    if (std::any_of(s.begin(), s.end(),
                    [](char c) { return static_cast<unsigned char>(c) < 0x20; })) {
        fail(v, path, "a file path must not contain control characters");
    }
    const fs::path rel(s);
    if (rel.is_absolute() || rel.has_root_name()) {
        fail(v, path, "'" + s + "' must be relative to the scene's folder, not absolute");
    }
    const fs::path normal = rel.lexically_normal();
    if (!normal.empty() && *normal.begin() == "..") {
        fail(v, path,
             "'" + s +
                 "' leads outside the scene's folder; keep referenced files in it or below it");
    }
    std::string ext = rel.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (!ext.empty()) ext.erase(0, 1);
    if (std::find(extensions.begin(), extensions.end(), ext) == extensions.end()) {
        fail(v, path,
             "'" + s + "' has an unsupported file type (accepted: " + quotedList(extensions) +
                 ")");
    }
    const fs::path full = (baseDir_ / normal).lexically_normal();
    std::error_code ec;
    const fs::file_status st = fs::status(full, ec);
    if (!fs::exists(st))
        fail(v, path, "'" + s + "' not found (looked for " + full.string() + ")");
    if (!fs::is_regular_file(st)) fail(v, path, "'" + s + "' is not a regular file");
    // A symbolic link may still lead out of the folder.
    const fs::path realBase =
        fs::weakly_canonical(baseDir_.empty() ? fs::path(".") : baseDir_, ec);
    const fs::path realFile = fs::weakly_canonical(full, ec);
    const fs::path inside = realFile.lexically_relative(realBase);
    if (ec || inside.empty() || *inside.begin() == "..") {
        fail(v, path, "'" + s + "' resolves (through a link) outside the scene's folder");
    }
    const std::uintmax_t bytes = fs::file_size(full, ec);
    if (!ec && bytes > maxBytes) {
        fail(v, path,
             "'" + s + "' is too large (" + std::to_string(bytes) + " bytes; the limit is " +
                 std::to_string(maxBytes) + ")");
    }
    return full;
}

ShapeSpec FieldReader::shape(const JsonValue& v, const std::string& path) const {
    if (!v.isObject())
        fail(v, path, "must be a shape (an object), got " + io::describeType(v.type()));
    const JsonValue* typeValue = v.find("type");
    if (!typeValue)
        fail(v, path, "missing required field 'type' (box, cylinder, sphere, capsule or mesh)");
    const std::string type = choice(*typeValue, join(path, "type"),
                                    {"box", "cylinder", "sphere", "capsule", "mesh"});
    ShapeSpec spec;
    if (type == "box") {
        Obj o(*this, v, path, {"type", "size"}, "a box shape");
        const auto s =
            numbers(o.req("size"), o.at("size"), 3,
                    [&](const JsonValue& e, const std::string& p) { return size(e, p); });
        spec.shape = geometry::Shape::box(s[0], s[1], s[2]);
    } else if (type == "cylinder" || type == "capsule") {
        Obj o(*this, v, path, {"type", "radius", "length"}, "a " + type + " shape");
        const double r = size(o.req("radius"), o.at("radius"));
        const double len = size(o.req("length"), o.at("length"));
        spec.shape = type == "cylinder" ? geometry::Shape::cylinder(r, len)
                                        : geometry::Shape::capsule(r, len);
    } else if (type == "sphere") {
        Obj o(*this, v, path, {"type", "radius"}, "a sphere shape");
        spec.shape = geometry::Shape::sphere(size(o.req("radius"), o.at("radius")));
    } else {
        Obj o(*this, v, path, {"type", "path", "scale"}, "a mesh shape");
        const JsonValue& pathValue = o.req("path");
        if (const JsonValue* scale = o.opt("scale")) {
            auto check = [&](const JsonValue& e, const std::string& p) {
                const double x = number(e, p);
                if (x <= 0) fail(e, p, "must be positive, got " + num(x));
                if (x < SceneLimits::kMinMeshScale || x > SceneLimits::kMaxMeshScale) {
                    fail(e, p, "must be within [1e-06, 1e+06], got " + num(x));
                }
                return x;
            };
            if (scale->isNumber()) {
                spec.meshScale = Eigen::Vector3d::Constant(check(*scale, o.at("scale")));
            } else {
                const auto s = numbers(*scale, o.at("scale"), 3, check);
                spec.meshScale = {s[0], s[1], s[2]};
            }
        }
        spec.meshFile =
            file(pathValue, o.at("path"), {"stl", "obj", "ply", "dae", "gltf", "glb"},
                 SceneLimits::kMaxMeshBytes);
        std::shared_ptr<const geometry::TriangleMesh> mesh;
        if (options_.meshImporter) {
            std::shared_ptr<const geometry::TriangleMesh> raw;
            try {
                raw = options_.meshImporter(spec.meshFile);
            } catch (const std::exception& e) {
                fail(pathValue, o.at("path"), "cannot read mesh: " + std::string(e.what()));
            }
            if (!raw || raw->triangles.empty())
                fail(pathValue, o.at("path"), "the mesh has no triangles");
            auto scaled = std::make_shared<geometry::TriangleMesh>(*raw);
            for (auto& p : scaled->vertices) p = p.cwiseProduct(spec.meshScale);
            mesh = std::move(scaled);
        }
        spec.shape = geometry::Shape::fromMesh(std::move(mesh), pathValue.stringValue());
    }
    return spec;
}

std::vector<double> FieldReader::joints(const JsonValue& v, const std::string& path) const {
    array(v, path, "an array of joint values");
    if (v.size() == 0) fail(v, path, "must have at least one joint value");
    if (v.size() > SceneLimits::kMaxJoints) {
        fail(v, path,
             "has " + std::to_string(v.size()) + " values; the limit is " +
                 std::to_string(SceneLimits::kMaxJoints));
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double x = number(v[i], index(path, i));
        if (std::abs(x) > SceneLimits::kMaxJointValue) {
            fail(v[i], index(path, i),
                 "must be within ±" + num(SceneLimits::kMaxJointValue) + ", got " + num(x));
        }
        out.push_back(x);
    }
    return out;
}

RobotCapabilities FieldReader::capabilities(const JsonValue& v, const std::string& path,
                               RobotCapabilities c) const {
    Obj o(*this, v, path, {"grasp", "push", "grasp_directions", "articulated", "finger_gap"},
          "robot capabilities");
    if (const JsonValue* g = o.opt("grasp")) c.grasp = boolean(*g, o.at("grasp"));
    if (const JsonValue* p = o.opt("push")) c.push = boolean(*p, o.at("push"));
    if (const JsonValue* a = o.opt("articulated"))
        c.articulated = boolean(*a, o.at("articulated"));
    const JsonValue* dirs = o.opt("grasp_directions");
    if (dirs) {
        const std::string at = o.at("grasp_directions");
        if (!dirs->isArray())
            fail(*dirs, at,
                 "must be a list of 'top', 'side', 'diagonal', got " +
                     io::describeType(dirs->type()));
        c.graspDirections.clear();
        for (std::size_t i = 0; i < dirs->size(); ++i) {
            const std::string name = choice((*dirs)[i], index(at, i), graspDirectionNames());
            const auto d = static_cast<GraspDirection>(
                std::find(graspDirectionNames().begin(), graspDirectionNames().end(), name) -
                graspDirectionNames().begin());
            if (std::find(c.graspDirections.begin(), c.graspDirections.end(), d) !=
                c.graspDirections.end())
                fail((*dirs)[i], index(at, i), "'" + name + "' is listed twice");
            c.graspDirections.push_back(d);
        }
    }
    if (!c.grasp && dirs && dirs->size() > 0)
        fail(*dirs, o.at("grasp_directions"),
             "a robot that cannot grasp has no grasp directions");
    if (!c.grasp) c.graspDirections.clear();
    if (c.grasp && c.graspDirections.empty())
        fail(dirs ? *dirs : v, dirs ? o.at("grasp_directions") : path,
             "a robot that grasps needs at least one grasp direction");
    if (const JsonValue* f = o.opt("finger_gap")) {
        const double gap = number(*f, o.at("finger_gap"));
        if (!(gap > 0.0) || gap > 1.0)
            fail(*f, o.at("finger_gap"),
                 "must be more than 0 and at most 1 m, got " + num(gap));
        c.fingerGap = gap;
    }
    return c;
}

}  // namespace hbf::scene::detail
