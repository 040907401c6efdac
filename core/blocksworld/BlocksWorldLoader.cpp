#include "blocksworld/BlocksWorldLoader.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <sstream>

namespace hbf::blocksworld {
namespace {

using nlohmann::json;

std::string baseName(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Byte offset (1-based, as nlohmann reports it) -> line and column (1-based).
std::pair<int, int> lineColumn(const std::string& text, std::size_t byte) {
    int line = 1, column = 1;
    const std::size_t end = std::min(byte > 0 ? byte - 1 : 0, text.size());
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

json parseJson(const std::string& text, const std::string& source) {
    try {
        return json::parse(text);
    } catch (const json::parse_error& e) {
        const auto [line, column] = lineColumn(text, e.byte);
        std::string what = e.what();
        // nlohmann's text starts with "[json.exception.parse_error.101] parse error at line ...,
        // column ...: "; keep only the reason.
        if (auto pos = what.find(": "); pos != std::string::npos) {
            if (auto pos2 = what.find(": ", pos + 2); pos2 != std::string::npos)
                what = what.substr(pos2 + 2);
            else
                what = what.substr(pos + 2);
        }
        throw ProblemFileError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                                   ": JSON syntax error: " + what,
                               source, line, column);
    }
}

[[noreturn]] void fieldError(const std::string& source, const std::string& field,
                             const std::string& what) {
    throw ProblemFileError(source + ": field '" + field + "': " + what, source);
}

std::string typeName(const json& j) {
    return j.type_name();
}

std::vector<std::vector<std::string>> readStacks(const json& root, const std::string& field,
                                                 const std::string& source, bool required) {
    std::vector<std::vector<std::string>> out;
    auto it = root.find(field);
    if (it == root.end()) {
        if (required)
            fieldError(source, field,
                       "missing (a list of stacks, each a list of block names bottom to top)");
        return out;
    }
    if (!it->is_array())
        fieldError(source, field, "must be a list of stacks, not " + typeName(*it));
    for (std::size_t i = 0; i < it->size(); ++i) {
        const json& stack = (*it)[i];
        const std::string sf = field + "[" + std::to_string(i) + "]";
        if (!stack.is_array())
            fieldError(source, sf, "must be a list of block names, not " + typeName(stack));
        if (stack.empty()) fieldError(source, sf, "an empty stack");
        std::vector<std::string> names;
        for (std::size_t k = 0; k < stack.size(); ++k) {
            const json& b = stack[k];
            const std::string bf = sf + "[" + std::to_string(k) + "]";
            if (!b.is_string())
                fieldError(source, bf, "a block name must be a string, not " + typeName(b));
            const std::string name = b.get<std::string>();
            if (name.empty()) fieldError(source, bf, "a block name must not be empty");
            if (name == "table" || name == "held" || name == "none") {
                fieldError(source, bf, "'" + name + "' is reserved and cannot name a block");
            }
            names.push_back(name);
        }
        out.push_back(std::move(names));
    }
    return out;
}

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
    const json root = parseJson(text, source);
    if (!root.is_object())
        throw ProblemFileError(
            source + ": the top level must be a JSON object, not " + typeName(root), source);
    auto it = root.find("kind");
    if (it == root.end()) return {};
    if (!it->is_string()) fieldError(source, "kind", "must be a string, not " + typeName(*it));
    return it->get<std::string>();
}

BlocksWorldSpec BlocksWorldLoader::parse(const std::string& text, const std::string& source) {
    const json root = parseJson(text, source);
    if (!root.is_object())
        throw ProblemFileError(
            source + ": the top level must be a JSON object, not " + typeName(root), source);
    static const std::set<std::string> known = {"kind", "name", "description", "initial", "goal"};
    for (auto it = root.begin(); it != root.end(); ++it) {
        if (!known.count(it.key()))
            fieldError(source, it.key(),
                       "unknown field (expected kind, name, description, initial, goal)");
    }
    auto kind = root.find("kind");
    if (kind == root.end()) fieldError(source, "kind", "missing (must be \"blocksworld\")");
    if (!kind->is_string() || kind->get<std::string>() != "blocksworld") {
        fieldError(source, "kind", "must be \"blocksworld\", not " + kind->dump());
    }
    BlocksWorldSpec spec;
    if (auto name = root.find("name"); name != root.end()) {
        if (!name->is_string())
            fieldError(source, "name", "must be a string, not " + typeName(*name));
        spec.name = name->get<std::string>();
    } else {
        spec.name = baseName(source);
        if (auto dot = spec.name.rfind(".json");
            dot != std::string::npos && dot + 5 == spec.name.size())
            spec.name.resize(dot);
    }
    if (auto d = root.find("description"); d != root.end() && !d->is_string()) {
        fieldError(source, "description", "must be a string, not " + typeName(*d));
    }
    spec.initial = readStacks(root, "initial", source, true);
    spec.goal = readStacks(root, "goal", source, true);

    std::set<std::string> blocks;
    std::size_t count = 0;
    for (std::size_t i = 0; i < spec.initial.size(); ++i) {
        for (std::size_t k = 0; k < spec.initial[i].size(); ++k) {
            const std::string& b = spec.initial[i][k];
            if (!blocks.insert(b).second) {
                fieldError(
                    source, "initial[" + std::to_string(i) + "][" + std::to_string(k) + "]",
                    "block '" + b + "' appears twice (every block appears once in 'initial')");
            }
            ++count;
        }
    }
    if (count == 0) fieldError(source, "initial", "has no blocks");
    if (count > static_cast<std::size_t>(kMaxBlocks)) {
        fieldError(source, "initial",
                   std::to_string(count) + " blocks; at most " + std::to_string(kMaxBlocks) +
                       " are supported");
    }
    std::set<std::string> inGoal;
    for (std::size_t i = 0; i < spec.goal.size(); ++i) {
        for (std::size_t k = 0; k < spec.goal[i].size(); ++k) {
            const std::string& b = spec.goal[i][k];
            const std::string f = "goal[" + std::to_string(i) + "][" + std::to_string(k) + "]";
            if (!blocks.count(b)) fieldError(source, f, "block '" + b + "' is not in 'initial'");
            if (!inGoal.insert(b).second)
                fieldError(source, f, "block '" + b + "' appears twice in 'goal'");
        }
    }
    return spec;
}

BlocksWorldSpec BlocksWorldLoader::loadFile(const std::string& path) {
    return parse(readFile(path), path);
}

}  // namespace hbf::blocksworld
