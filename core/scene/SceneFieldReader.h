#pragma once

// Internal to the scene loader (SceneLoader.cpp): the readers of one file's values — scalars,
// poses, colours, shapes, joints, robot capabilities — each checking its value and throwing a
// SceneError that names the file, line, column and field.
#include "io/JsonValue.h"
#include "io/NumberFormat.h"
#include "scene/Color.h"
#include "scene/RobotCapabilities.h"
#include "scene/SceneError.h"
#include "scene/SceneLoader.h"
#include "scene/ScenePose.h"
#include "scene/ShapeSpec.h"
#include "util/Suggest.h"

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hbf::scene::detail {

using io::JsonValue;
namespace fs = std::filesystem;

inline std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}
inline std::string index(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
}
inline std::string num(double v) {
    return io::formatDouble(v);
}

inline std::string quotedList(const std::vector<std::string>& names) {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i) s += i + 1 == names.size() ? " or " : ", ";
        s += "'" + names[i] + "'";
    }
    return s;
}


// The value readers of one file; SceneLoader.cpp's Loader walks the file's structure with them.
class FieldReader {
  public:
    FieldReader(std::string file, fs::path baseDir, const SceneLoadOptions& options)
        : file_(std::move(file)), baseDir_(std::move(baseDir)), options_(options) {}

    [[noreturn]] void fail(io::SourcePos pos, const std::string& path,
                           const std::string& message) const {
        throw SceneError(file_, pos.line, pos.column, path, message);
    }
    [[noreturn]] void fail(const JsonValue& at, const std::string& path,
                           const std::string& message) const {
        fail(at.pos(), path, message);
    }

    // An object with a fixed set of keys: the constructor refuses a non-object and unknown keys.
    class Obj {
      public:
        Obj(const FieldReader& l, const JsonValue& v, std::string path, std::vector<std::string> allowed,
            const std::string& what)
            : l_(l), v_(v), path_(std::move(path)), allowed_(std::move(allowed)) {
            if (!v.isObject())
                l.fail(v, path_,
                       "must be " + what + " (an object), got " + io::describeType(v.type()));
            for (const JsonValue& member : v.children()) {
                if (std::find(allowed_.begin(), allowed_.end(), member.key()) != allowed_.end())
                    continue;
                std::string message = "unknown key '" + member.key() + "'";
                const std::string guess = closestName(member.key(), allowed_);
                if (!guess.empty()) {
                    message += " (did you mean '" + guess + "'?)";
                } else {
                    message += " (" + what + " has " + quotedList(allowed_) + ")";
                }
                l.fail(member.keyPos(), join(path_, member.key()), message);
            }
        }
        const JsonValue* opt(const std::string& key) const { return v_.find(key); }
        const JsonValue& req(const std::string& key) const {
            const JsonValue* m = v_.find(key);
            if (!m) l_.fail(v_, path_, "missing required field '" + key + "'");
            return *m;
        }
        std::string at(const std::string& key) const { return join(path_, key); }
        const JsonValue& value() const { return v_; }
        const std::string& path() const { return path_; }

      private:
        const FieldReader& l_;
        const JsonValue& v_;
        std::string path_;
        std::vector<std::string> allowed_;
    };

    // ---- scalars -------------------------------------------------------------------------------

    double number(const JsonValue& v, const std::string& path) const;

    double coordinate(const JsonValue& v, const std::string& path) const;

    double size(const JsonValue& v, const std::string& path) const;

    std::uint64_t unsignedInteger(const JsonValue& v, const std::string& path,
                                  std::uint64_t min) const;

    bool boolean(const JsonValue& v, const std::string& path) const;

    const std::string& string(const JsonValue& v, const std::string& path) const;

    std::string choice(const JsonValue& v, const std::string& path,
                       const std::vector<std::string>& names) const;

    std::string identifier(const JsonValue& v, const std::string& path) const;

    const JsonValue& array(const JsonValue& v, const std::string& path,
                           const std::string& what) const;

    // An array of exactly n numbers, each checked by `check`.
    template <typename Check>
    std::vector<double> numbers(const JsonValue& v, const std::string& path, std::size_t n,
                                Check check) const {
        const std::string what = "an array of " + std::to_string(n) + " numbers";
        array(v, path, what);
        if (v.size() != n) fail(v, path, "must be " + what + ", got " + std::to_string(v.size()));
        std::vector<double> out;
        for (std::size_t i = 0; i < n; ++i) out.push_back(check(v[i], index(path, i)));
        return out;
    }

    Eigen::Vector3d point3(const JsonValue& v, const std::string& path) const;

    // ---- structures ----------------------------------------------------------------------------

    ScenePose pose(const JsonValue& v, const std::string& path) const;

    Color color(const JsonValue& v, const std::string& path) const;

    // A path relative to the scene's folder that must stay inside it and name an existing file.
    fs::path file(const JsonValue& v, const std::string& path,
                  const std::vector<std::string>& extensions, std::uintmax_t maxBytes) const;

    ShapeSpec shape(const JsonValue& v, const std::string& path) const;

    std::vector<double> joints(const JsonValue& v, const std::string& path) const;

    // robot.capabilities: every field optional, the others the model's (built-in or URDF default).
    RobotCapabilities capabilities(const JsonValue& v, const std::string& path,
                                   RobotCapabilities c) const;


  protected:
    std::string file_;
    fs::path baseDir_;
    const SceneLoadOptions& options_;
};

}  // namespace hbf::scene::detail
