#include "blocksworld/BlocksWorldLoader.h"

#include "io/JsonReader.h"
#include "io/JsonValue.h"
#include "io/LocatedError.h"

#include <fstream>
#include <set>
#include <sstream>

namespace hbf::blocksworld {
namespace {

using io::JsonValue;

std::string baseName(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// One error at one place of the file: "file:line:column: field: message", as the scene loader's.
[[noreturn]] void fail(const std::string& source, io::SourcePos pos, const std::string& field,
                       const std::string& message) {
    const io::LocatedError located(source, pos.line, pos.column, field, message);
    throw ProblemFileError(located.what(), source, static_cast<int>(pos.line),
                           static_cast<int>(pos.column));
}

JsonValue parseDocument(const std::string& text, const std::string& source) {
    try {
        return io::parseJson(text);
    } catch (const io::JsonSyntaxError& e) {
        fail(source, e.pos(), e.path(), "malformed JSON: " + e.message());
    }
}

// The document's top-level object.
JsonValue parseObject(const std::string& text, const std::string& source) {
    JsonValue root = parseDocument(text, source);
    if (!root.isObject()) {
        fail(source, root.pos(), "",
             "the top level must be a JSON object, not " + io::describeType(root.type()));
    }
    return root;
}

// A block name as written, with where it was written.
struct BlockName {
    std::string name;
    io::SourcePos pos;
};
using Stacks = std::vector<std::vector<BlockName>>;

class SpecReader {
  public:
    SpecReader(const JsonValue& root, const std::string& source) : root_(root), source_(source) {}

    BlocksWorldSpec read() {
        requireKnownFields();
        requireKind();
        BlocksWorldSpec spec;
        spec.name = name();
        if (const JsonValue* d = root_.find("description"); d != nullptr && !d->isString())
            fail(source_, d->pos(), "description", "must be a string, not " + typeName(*d));
        const Stacks initial = stacks("initial");
        const Stacks goal = stacks("goal");
        requireConsistent(initial, goal);
        spec.initial = namesOf(initial);
        spec.goal = namesOf(goal);
        return spec;
    }

  private:
    static std::string typeName(const JsonValue& v) { return io::describeType(v.type()); }

    void requireKnownFields() const {
        static const std::set<std::string> known = {"kind", "name", "description", "initial",
                                                    "goal"};
        for (const JsonValue& member : root_.children()) {
            if (!known.count(member.key()))
                fail(source_, member.keyPos(), member.key(),
                     "unknown field (expected kind, name, description, initial, goal)");
        }
    }

    void requireKind() const {
        const JsonValue* kind = root_.find("kind");
        if (kind == nullptr)
            fail(source_, root_.pos(), "kind", "missing (must be \"blocksworld\")");
        if (!kind->isString() || kind->stringValue() != "blocksworld") {
            const std::string got =
                kind->isString() ? "\"" + kind->stringValue() + "\"" : typeName(*kind);
            fail(source_, kind->pos(), "kind", "must be \"blocksworld\", not " + got);
        }
    }

    // "name", or the file's name without ".json".
    std::string name() const {
        if (const JsonValue* name = root_.find("name"); name != nullptr) {
            if (!name->isString())
                fail(source_, name->pos(), "name", "must be a string, not " + typeName(*name));
            return name->stringValue();
        }
        std::string fromFile = baseName(source_);
        if (auto dot = fromFile.rfind(".json");
            dot != std::string::npos && dot + 5 == fromFile.size())
            fromFile.resize(dot);
        return fromFile;
    }

    Stacks stacks(const std::string& field) const {
        Stacks out;
        const JsonValue* list = root_.find(field);
        if (list == nullptr) {
            fail(source_, root_.pos(), field,
                 "missing (a list of stacks, each a list of block names bottom to top)");
        }
        if (!list->isArray())
            fail(source_, list->pos(), field, "must be a list of stacks, not " + typeName(*list));
        for (std::size_t i = 0; i < list->size(); ++i) {
            const JsonValue& stack = (*list)[i];
            const std::string sf = field + "[" + std::to_string(i) + "]";
            if (!stack.isArray())
                fail(source_, stack.pos(), sf,
                     "must be a list of block names, not " + typeName(stack));
            if (stack.size() == 0) fail(source_, stack.pos(), sf, "an empty stack");
            std::vector<BlockName> names;
            for (std::size_t k = 0; k < stack.size(); ++k)
                names.push_back(blockName(stack[k], sf + "[" + std::to_string(k) + "]"));
            out.push_back(std::move(names));
        }
        return out;
    }

    BlockName blockName(const JsonValue& b, const std::string& field) const {
        if (!b.isString())
            fail(source_, b.pos(), field, "a block name must be a string, not " + typeName(b));
        const std::string& name = b.stringValue();
        if (name.empty()) fail(source_, b.pos(), field, "a block name must not be empty");
        if (name == "table" || name == "held" || name == "none")
            fail(source_, b.pos(), field, "'" + name + "' is reserved and cannot name a block");
        return {name, b.pos()};
    }

    // Every block once in `initial`, within the limit; `goal` names only those, each once.
    void requireConsistent(const Stacks& initial, const Stacks& goal) const {
        std::set<std::string> blocks;
        std::size_t count = 0;
        for (std::size_t i = 0; i < initial.size(); ++i) {
            for (std::size_t k = 0; k < initial[i].size(); ++k) {
                const BlockName& b = initial[i][k];
                if (!blocks.insert(b.name).second) {
                    fail(source_, b.pos, element("initial", i, k),
                         "block '" + b.name +
                             "' appears twice (every block appears once in 'initial')");
                }
                ++count;
            }
        }
        const io::SourcePos initialPos = root_.find("initial")->pos();
        if (count == 0) fail(source_, initialPos, "initial", "has no blocks");
        if (count > static_cast<std::size_t>(BlocksWorldLoader::kMaxBlocks)) {
            fail(source_, initialPos, "initial",
                 std::to_string(count) + " blocks; at most " +
                     std::to_string(BlocksWorldLoader::kMaxBlocks) + " are supported");
        }
        std::set<std::string> inGoal;
        for (std::size_t i = 0; i < goal.size(); ++i) {
            for (std::size_t k = 0; k < goal[i].size(); ++k) {
                const BlockName& b = goal[i][k];
                if (!blocks.count(b.name))
                    fail(source_, b.pos, element("goal", i, k),
                         "block '" + b.name + "' is not in 'initial'");
                if (!inGoal.insert(b.name).second)
                    fail(source_, b.pos, element("goal", i, k),
                         "block '" + b.name + "' appears twice in 'goal'");
            }
        }
    }

    static std::string element(const std::string& field, std::size_t i, std::size_t k) {
        return field + "[" + std::to_string(i) + "][" + std::to_string(k) + "]";
    }

    static std::vector<std::vector<std::string>> namesOf(const Stacks& stacks) {
        std::vector<std::vector<std::string>> out;
        for (const auto& stack : stacks) {
            std::vector<std::string> names;
            for (const BlockName& b : stack) names.push_back(b.name);
            out.push_back(std::move(names));
        }
        return out;
    }

    const JsonValue& root_;
    const std::string& source_;
};

}  // namespace

std::string BlocksWorldLoader::readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ProblemFileError(path + ": no such file or not readable", path);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw ProblemFileError(path + ": read error", path);
    return buffer.str();
}

std::string BlocksWorldLoader::peekKind(const std::string& text, const std::string& source) {
    const JsonValue root = parseObject(text, source);
    const JsonValue* kind = root.find("kind");
    if (kind == nullptr) return {};
    if (!kind->isString())
        fail(source, kind->pos(), "kind",
             "must be a string, not " + io::describeType(kind->type()));
    return kind->stringValue();
}

BlocksWorldSpec BlocksWorldLoader::parse(const std::string& text, const std::string& source) {
    const JsonValue root = parseObject(text, source);
    return SpecReader(root, source).read();
}

BlocksWorldSpec BlocksWorldLoader::loadFile(const std::string& path) {
    return parse(readFile(path), path);
}

}  // namespace hbf::blocksworld
