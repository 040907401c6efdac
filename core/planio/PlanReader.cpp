#include "planio/PlanReader.h"

#include "io/FileIo.h"
#include "io/JsonReader.h"
#include "planio/MotionFields.h"
#include "planio/ParamCatalogue.h"
#include "planio/PlanFileError.h"
#include "util/Suggest.h"

#include <cmath>
#include <initializer_list>

namespace hbf::planio {
namespace {

using io::JsonValue;

const char* const kStatuses[] = {"solved", "timeout", "cancelled", "infeasible", "error"};

class Reader {
  public:
    explicit Reader(std::string file) : file_(std::move(file)) {}

    [[noreturn]] void fail(io::SourcePos pos, const std::string& field,
                           const std::string& message) const {
        throw PlanFileError(file_, pos.line, pos.column, field, message);
    }

    void expectType(const JsonValue& v, JsonValue::Type type, const std::string& field,
                    const char* what = nullptr) const {
        if (v.type() == type) return;
        fail(v.pos(), field,
             std::string("must be ") + (what ? what : io::describeType(type).c_str()) + ", got " +
                 io::describeType(v.type()));
    }

    // The object's keys must all be known; the required ones present.
    void checkKeys(const JsonValue& obj, const std::string& field,
                   std::initializer_list<const char*> known,
                   std::initializer_list<const char*> required) const {
        expectType(obj, JsonValue::Type::Object, field, "an object");
        std::vector<std::string> names(known.begin(), known.end());
        for (const JsonValue& m : obj.children()) {
            bool ok = false;
            for (const std::string& n : names) ok = ok || n == m.key();
            if (ok) continue;
            std::string message = "unknown key '" + m.key() + "'";
            const std::string near = closestName(m.key(), names);
            if (!near.empty()) message += " (did you mean '" + near + "'?)";
            fail(m.keyPos(), join(field, m.key()), message);
        }
        for (const char* r : required) {
            if (!obj.find(r))
                fail(obj.pos(), field, std::string("missing required field '") + r + "'");
        }
    }

    static std::string join(const std::string& field, const std::string& key) {
        return field.empty() ? key : field + "." + key;
    }
    static std::string index(const std::string& field, std::size_t i) {
        return field + "[" + std::to_string(i) + "]";
    }

    std::string string(const JsonValue& v, const std::string& field, bool nonEmpty = true) const {
        expectType(v, JsonValue::Type::String, field);
        if (nonEmpty && v.stringValue().empty()) fail(v.pos(), field, "must not be empty");
        return v.stringValue();
    }

    double number(const JsonValue& v, const std::string& field) const {
        expectType(v, JsonValue::Type::Number, field);
        return v.numberValue();  // the parser refuses NaN, Infinity and overflow
    }

    double nonNegative(const JsonValue& v, const std::string& field) const {
        const double x = number(v, field);
        if (x < 0) fail(v.pos(), field, "must not be negative, got " + v.numberToken());
        return x;
    }

    std::int64_t integer(const JsonValue& v, const std::string& field) const {
        expectType(v, JsonValue::Type::Number, field);
        if (!v.isIntegerToken())
            fail(v.pos(), field, "must be a whole number, got " + v.numberToken());
        try {
            std::size_t used = 0;
            const long long x = std::stoll(v.numberToken(), &used);
            if (used == v.numberToken().size()) return x;
        } catch (const std::exception&) {
        }
        fail(v.pos(), field, "integer out of range: " + v.numberToken());
    }

    std::uint64_t unsignedInteger(const JsonValue& v, const std::string& field) const {
        expectType(v, JsonValue::Type::Number, field);
        if (!v.isIntegerToken())
            fail(v.pos(), field, "must be a whole number, got " + v.numberToken());
        if (v.numberToken().front() == '-')
            fail(v.pos(), field, "must not be negative, got " + v.numberToken());
        try {
            std::size_t used = 0;
            const unsigned long long x = std::stoull(v.numberToken(), &used);
            if (used == v.numberToken().size()) return x;
        } catch (const std::exception&) {
        }
        fail(v.pos(), field, "integer out of range: " + v.numberToken());
    }

    // planner.params: each a declared parameter, its value checked against the declaration.
    void readParams(const JsonValue& v, PlanSettings& settings) const {
        expectType(v, JsonValue::Type::Object, "planner.params", "an object");
        ParamSet check = declaredParams();
        for (const JsonValue& m : v.children()) {
            const std::string field = join("planner.params", m.key());
            const double value = m.isBool() ? (m.boolValue() ? 1.0 : 0.0) : number(m, field);
            if (const auto error = check.set(m.key(), value)) fail(m.pos(), field, *error);
            settings.params.emplace_back(m.key(), value);
        }
    }

    bool boolean(const JsonValue& v, const std::string& field) const {
        expectType(v, JsonValue::Type::Bool, field, "true or false");
        return v.boolValue();
    }

    template <std::size_t N>
    std::string oneOf(const JsonValue& v, const std::string& field,
                      const char* const (&names)[N]) const {
        return oneOf(v, field, std::vector<std::string>(std::begin(names), std::end(names)));
    }

    std::string oneOf(const JsonValue& v, const std::string& field,
                      const std::vector<std::string>& all) const {
        const std::string s = string(v, field);
        for (const std::string& n : all) {
            if (n == s) return s;
        }
        std::string message = "unknown value '" + s + "'";
        const std::string near = closestName(s, all);
        if (!near.empty()) message += " (did you mean '" + near + "'?)";
        std::string list;
        for (const std::string& n : all) list += (list.empty() ? "" : ", ") + n;
        fail(v.pos(), field, message + "; expected one of " + list);
    }

    std::vector<double> numberArray(const JsonValue& v, const std::string& field,
                                    std::size_t size) const {
        expectType(v, JsonValue::Type::Array, field, "an array of numbers");
        if (size && v.size() != size)
            fail(v.pos(), field,
                 "must have " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
        std::vector<double> out;
        for (std::size_t i = 0; i < v.size(); ++i) out.push_back(number(v[i], index(field, i)));
        return out;
    }

    PlanPose pose(const JsonValue& v, const std::string& field) const {
        checkKeys(v, field, {"xyz", "quat"}, {"xyz", "quat"});
        PlanPose p;
        const auto xyz = numberArray(*v.find("xyz"), join(field, "xyz"), 3);
        const JsonValue& jq = *v.find("quat");
        const auto quat = numberArray(jq, join(field, "quat"), 4);
        std::copy(xyz.begin(), xyz.end(), p.xyz.begin());
        std::copy(quat.begin(), quat.end(), p.quat.begin());
        const double norm = std::sqrt(quat[0] * quat[0] + quat[1] * quat[1] + quat[2] * quat[2] +
                                      quat[3] * quat[3]);
        if (!(norm >= 1e-6)) fail(jq.pos(), join(field, "quat"), "zero quaternion (norm < 1e-6)");
        return p;
    }

    PlanMotion motion(const JsonValue& v, const std::string& field) const {
        checkKeys(v, field,
                  {"kind", "object", "base", "region", "held", "object_before", "object_after",
                   "path", "object_path"},
                  {"kind"});
        PlanMotion m;
        std::vector<std::string> kinds(motionKinds().begin(), motionKinds().end());
        m.kind = oneOf(*v.find("kind"), join(field, "kind"), kinds);
        const auto& fields = motionFields(m.kind);
        for (const JsonValue& member : v.children()) {
            if (member.key() == "kind") continue;
            bool belongs = false;
            for (std::string_view f : fields) belongs = belongs || f == member.key();
            if (!belongs)
                fail(member.keyPos(), join(field, member.key()),
                     "'" + member.key() + "' does not belong to a " + m.kind + " action");
        }
        for (std::string_view f : fields) {
            if (!v.find(f))
                fail(v.pos(), field,
                     "missing required field '" + std::string(f) + "' (a " + m.kind + " action)");
        }
        if (const JsonValue* o = v.find("object")) m.object = string(*o, join(field, "object"));
        if (const JsonValue* o = v.find("base")) m.base = string(*o, join(field, "base"));
        if (const JsonValue* o = v.find("region")) m.region = string(*o, join(field, "region"));
        if (const JsonValue* h = v.find("held")) {
            const std::string hf = join(field, "held");
            checkKeys(*h, hf, {"object", "grasp"}, {"object", "grasp"});
            m.held = PlanGrasp{string(*h->find("object"), join(hf, "object")),
                               pose(*h->find("grasp"), join(hf, "grasp"))};
        }
        if (const JsonValue* p = v.find("object_before"))
            m.objectBefore = pose(*p, join(field, "object_before"));
        if (const JsonValue* p = v.find("object_after"))
            m.objectAfter = pose(*p, join(field, "object_after"));
        if (const JsonValue* p = v.find("path")) {
            const std::string pf = join(field, "path");
            expectType(*p, JsonValue::Type::Array, pf, "an array of configurations");
            if (p->size() == 0) fail(p->pos(), pf, "must have at least one configuration");
            for (std::size_t i = 0; i < p->size(); ++i) {
                const std::string qf = index(pf, i);
                m.path.push_back(numberArray((*p)[i], qf, 0));
                if (m.path.back().empty() || m.path.back().size() > PlanLimits::kMaxJoints)
                    fail((*p)[i].pos(), qf,
                         "a configuration must have 1 to " +
                             std::to_string(PlanLimits::kMaxJoints) + " joint values, got " +
                             std::to_string(m.path.back().size()));
                if (m.path.back().size() != m.path.front().size())
                    fail((*p)[i].pos(), qf,
                         "must have as many joint values as " + index(pf, 0) + " (" +
                             std::to_string(m.path.front().size()) + "), got " +
                             std::to_string(m.path.back().size()));
            }
        }
        if (const JsonValue* p = v.find("object_path")) {
            const std::string pf = join(field, "object_path");
            expectType(*p, JsonValue::Type::Array, pf, "an array of poses");
            if (p->size() != m.path.size())
                fail(p->pos(), pf,
                     "must have one pose per waypoint of 'path' (" + std::to_string(m.path.size()) +
                         "), got " + std::to_string(p->size()));
            for (std::size_t i = 0; i < p->size(); ++i)
                m.objectPath.push_back(pose((*p)[i], index(pf, i)));
        }
        return m;
    }

    PlanAction action(const JsonValue& v, const std::string& field, bool tabletop) const {
        checkKeys(v, field, {"name", "template", "args", "cost", "effects", "motion"},
                  {"name", "template", "args", "cost"});
        PlanAction a;
        a.pos = v.pos();
        a.name = string(*v.find("name"), join(field, "name"));
        a.actionTemplate = string(*v.find("template"), join(field, "template"));
        const JsonValue& args = *v.find("args");
        expectType(args, JsonValue::Type::Array, join(field, "args"), "an array of integers");
        for (std::size_t i = 0; i < args.size(); ++i)
            a.args.push_back(integer(args[i], index(join(field, "args"), i)));
        a.cost = nonNegative(*v.find("cost"), join(field, "cost"));
        if (const JsonValue* e = v.find("effects")) {
            const std::string ef = join(field, "effects");
            expectType(*e, JsonValue::Type::Array, ef, "an array");
            for (std::size_t i = 0; i < e->size(); ++i) {
                const std::string f = index(ef, i);
                checkKeys((*e)[i], f, {"variable", "value"}, {"variable", "value"});
                a.effects.push_back({string(*(*e)[i].find("variable"), join(f, "variable")),
                                     string(*(*e)[i].find("value"), join(f, "value"))});
            }
        }
        const JsonValue* m = v.find("motion");
        if (tabletop && !m)
            fail(v.pos(), field, "missing required field 'motion' (a tabletop plan)");
        if (!tabletop && m)
            fail(m->pos(), join(field, "motion"), "a blocksworld plan has no motions");
        if (!tabletop && a.effects.empty())
            fail(v.pos(), field, "missing required field 'effects' (a blocksworld plan)");
        if (m) a.motion = motion(*m, join(field, "motion"));
        return a;
    }

    PlanFile plan(const JsonValue& root) const {
        if (!root.isObject())
            fail(root.pos(), "",
                 "a plan must be a JSON object, got " + io::describeType(root.type()));
        // The format first: a scene (or any other JSON file) given as a plan is told so, rather
        // than about its first unknown key.
        const JsonValue* formatMember = root.find("format");
        if (!formatMember)
            fail(root.pos(), "",
                 "not a plan file: missing required field 'format' (\"" +
                     std::string(PlanFile::kFormat) + "\")");
        const JsonValue& format = *formatMember;
        if (format.isString() && format.stringValue() != PlanFile::kFormat)
            fail(format.pos(), "format",
                 "not a plan file: expected \"" + std::string(PlanFile::kFormat) + "\", got \"" +
                     format.stringValue() + "\"");
        checkKeys(root, "",
                  {"format", "version", "scene", "planner", "status", "length", "cost",
                   "statistics", "actions"},
                  {"format", "version"});
        if (string(format, "format") != PlanFile::kFormat)
            fail(format.pos(), "format",
                 "not a plan file: expected \"" + std::string(PlanFile::kFormat) + "\", got \"" +
                     format.stringValue() + "\"");
        const JsonValue& version = *root.find("version");
        const std::int64_t ver = integer(version, "version");
        if (ver != PlanFile::kVersion)
            fail(version.pos(), "version",
                 "unsupported plan format version " + std::to_string(ver) +
                     " (this build reads version " + std::to_string(PlanFile::kVersion) + ")");
        for (const char* r :
             {"scene", "planner", "status", "length", "cost", "statistics", "actions"}) {
            if (!root.find(r))
                fail(root.pos(), "", std::string("missing required field '") + r + "'");
        }

        PlanFile p;
        const JsonValue& scene = *root.find("scene");
        checkKeys(scene, "scene", {"path", "kind", "name", "hash"},
                  {"path", "kind", "name", "hash"});
        p.scenePath = string(*scene.find("path"), "scene.path");
        static const char* const kKinds[] = {"tabletop", "blocksworld"};
        p.sceneKind = oneOf(*scene.find("kind"), "scene.kind", kKinds);
        p.sceneName = string(*scene.find("name"), "scene.name", false);
        const JsonValue& hash = *scene.find("hash");
        p.sceneHash = string(hash, "scene.hash");
        if (!validHash(p.sceneHash))
            fail(hash.pos(), "scene.hash",
                 "'" + p.sceneHash + "' is not a scene hash (\"fnv1a64:\" and 16 hex digits)");

        const JsonValue& planner = *root.find("planner");
        checkKeys(planner, "planner",
                  {"heuristic", "search", "seed", "timeout_s", "max_iterations", "greedy_growth",
                   "params"},
                  {"heuristic", "search", "seed"});
        static const char* const kHeuristics[] = {"ff", "zero", "add", "max"};
        static const char* const kSearches[] = {"gbfs", "hill"};
        p.settings.heuristic = oneOf(*planner.find("heuristic"), "planner.heuristic", kHeuristics);
        p.settings.search = oneOf(*planner.find("search"), "planner.search", kSearches);
        p.settings.seed = unsignedInteger(*planner.find("seed"), "planner.seed");
        if (const JsonValue* t = planner.find("timeout_s")) {
            p.settings.timeoutS = number(*t, "planner.timeout_s");
            if (!(*p.settings.timeoutS > 0))
                fail(t->pos(), "planner.timeout_s", "must be positive, got " + t->numberToken());
        }
        if (const JsonValue* n = planner.find("max_iterations")) {
            p.settings.maxIterations = integer(*n, "planner.max_iterations");
            if (*p.settings.maxIterations < 0)
                fail(n->pos(), "planner.max_iterations",
                     "must not be negative, got " + n->numberToken());
        }
        if (const JsonValue* g = planner.find("greedy_growth"))
            p.settings.greedyGrowth = boolean(*g, "planner.greedy_growth");
        if (const JsonValue* params = planner.find("params")) readParams(*params, p.settings);

        p.status = oneOf(*root.find("status"), "status", kStatuses);
        p.cost = nonNegative(*root.find("cost"), "cost");
        const JsonValue& stats = *root.find("statistics");
        expectType(stats, JsonValue::Type::Object, "statistics", "an object");
        for (const JsonValue& m : stats.children())
            p.statistics.emplace_back(m.key(), number(m, join("statistics", m.key())));

        const JsonValue& actions = *root.find("actions");
        expectType(actions, JsonValue::Type::Array, "actions", "an array");
        const bool tabletop = p.sceneKind == "tabletop";
        for (std::size_t i = 0; i < actions.size(); ++i)
            p.actions.push_back(action(actions[i], index("actions", i), tabletop));
        const JsonValue& length = *root.find("length");
        const std::int64_t n = integer(length, "length");
        if (n != static_cast<std::int64_t>(p.actions.size()))
            fail(length.pos(), "length",
                 "says " + std::to_string(n) + " actions, but 'actions' has " +
                     std::to_string(p.actions.size()));
        if (p.status != "solved" && !p.actions.empty())
            fail(actions.pos(), "actions", "a plan with status '" + p.status + "' has no actions");
        return p;
    }

    static bool validHash(const std::string& h) {
        if (h.size() != 24 || h.rfind("fnv1a64:", 0) != 0) return false;
        for (std::size_t i = 8; i < h.size(); ++i) {
            const char c = h[i];
            if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
        }
        return true;
    }

  private:
    std::string file_;
};

}  // namespace

PlanFile parsePlan(std::string_view text, const std::string& fileName) {
    io::JsonLimits limits;
    limits.maxDepth = PlanLimits::kMaxDepth;
    limits.maxValues = PlanLimits::kMaxValues;
    io::JsonValue root;
    try {
        root = io::parseJson(text, limits);
    } catch (const io::JsonSyntaxError& e) {
        throw PlanFileError(fileName, e.pos().line, e.pos().column, e.path(), e.message());
    }
    return Reader(fileName).plan(root);
}

PlanFile loadPlan(const std::filesystem::path& path) {
    std::string text;
    try {
        text = io::readFileLimited(path, PlanLimits::kMaxFileBytes);
    } catch (const io::FileError& e) {
        // FileError's text already starts with the path.
        std::string what = e.what();
        const std::string prefix = path.string() + ": ";
        if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
        throw PlanFileError(path.string(), 0, 0, "", what);
    }
    return parsePlan(text, path.string());
}

}  // namespace hbf::planio
