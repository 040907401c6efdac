#include "blocksworld/BlocksWorldDomain.h"

#include "planner/model/Sampler.h"

#include <map>
#include <set>
#include <stdexcept>

namespace hbf::blocksworld {

using namespace hbf::planner;

BlocksWorldSpec restackSpec(int blocks, int height) {
    if (blocks < 1 || height < 1 || height > blocks) {
        throw std::invalid_argument("restack: need 1 <= height <= blocks (got " +
                                    std::to_string(blocks) + "/" + std::to_string(height) + ")");
    }
    BlocksWorldSpec spec;
    spec.name = "restack-" + std::to_string(blocks) + "-" + std::to_string(height);
    auto name = [](int i) { return std::string("b").append(std::to_string(i + 1)); };
    std::vector<std::string> tower;
    for (int i = 0; i < height; ++i) tower.push_back(name(i));
    spec.initial.push_back(tower);
    for (int i = height; i < blocks; ++i) spec.initial.push_back({name(i)});
    spec.goal.push_back(std::vector<std::string>(tower.rbegin(), tower.rend()));
    return spec;
}

namespace {

// Variable and value ids of one blocks-world problem, shared by its samplers.
struct Layout {
    int n = 0;
    std::vector<std::string> names;
    std::vector<VarId> on, clear;
    VarId holding = kNoId;
    std::vector<ValueId> onTable, onHeld;
    std::vector<std::vector<ValueId>>
        onBlock;  // onBlock[b][c]: value "c" of on(b); kNoId for b == c
    ValueId clearNo = kNoId, clearYes = kNoId;
    ValueId holdingNone = kNoId;
    std::vector<ValueId> holdingBlock;
    TemplateId pick = kNoId, place = kNoId, unstack = kNoId, stack = kNoId;
    // var id -> (0 on, 1 clear, 2 holding; block index)
    std::vector<std::pair<int, int>> varRole;
};

// "f(a)" / "f(a, b)". Built with append: GCC 12 warns falsely (-Wrestrict) on `"f(" + a + ")"`.
std::string callName(const char* f, const std::string& a, const std::string* b = nullptr) {
    std::string out(f);
    out.append("(").append(a);
    if (b) out.append(", ").append(*b);
    out.append(")");
    return out;
}

std::string varName(const char* f, const std::string& a) {
    return callName(f, a);
}

Action makePick(Problem& p, const Layout& l, int b) {
    ConstraintRegistry& r = p.constraints();
    Action a;
    a.actionTemplate = l.pick;
    a.name = callName("pick", l.names[b]);
    a.args = {b};
    a.preconditions = {r.equality(l.on[b], l.onTable[b]), r.equality(l.clear[b], l.clearYes),
                       r.equality(l.holding, l.holdingNone)};
    a.effects = {{l.on[b], l.onHeld[b]}, {l.holding, l.holdingBlock[b]}};
    return a;
}

Action makePlace(Problem& p, const Layout& l, int b) {
    ConstraintRegistry& r = p.constraints();
    Action a;
    a.actionTemplate = l.place;
    a.name = callName("place", l.names[b]);
    a.args = {b};
    a.preconditions = {r.equality(l.holding, l.holdingBlock[b])};
    a.effects = {{l.on[b], l.onTable[b]}, {l.holding, l.holdingNone}};
    return a;
}

Action makeUnstack(Problem& p, const Layout& l, int b, int c) {
    ConstraintRegistry& r = p.constraints();
    Action a;
    a.actionTemplate = l.unstack;
    a.name = callName("unstack", l.names[b], &l.names[c]);
    a.args = {b, c};
    a.preconditions = {r.equality(l.on[b], l.onBlock[b][c]), r.equality(l.clear[b], l.clearYes),
                       r.equality(l.holding, l.holdingNone)};
    a.effects = {{l.on[b], l.onHeld[b]}, {l.holding, l.holdingBlock[b]}, {l.clear[c], l.clearYes}};
    return a;
}

Action makeStack(Problem& p, const Layout& l, int b, int c) {
    ConstraintRegistry& r = p.constraints();
    Action a;
    a.actionTemplate = l.stack;
    a.name = callName("stack", l.names[b], &l.names[c]);
    a.args = {b, c};
    a.preconditions = {r.equality(l.holding, l.holdingBlock[b]),
                       r.equality(l.clear[c], l.clearYes)};
    a.effects = {{l.on[b], l.onBlock[b][c]}, {l.holding, l.holdingNone}, {l.clear[c], l.clearNo}};
    return a;
}

// Every achiever of one fact, in one batch (a discrete sampler has nothing to sample).
class AchieverSampler final : public Sampler {
  public:
    AchieverSampler(std::shared_ptr<const Layout> layout, VarId var, ValueId value)
        : layout_(std::move(layout)), var_(var), value_(value) {}

    std::string name() const override { return "blocksworld-achievers"; }

    SampleBatch next(SamplerContext& ctx) override {
        SampleBatch batch;
        batch.status = SampleStatus::Exhausted;
        const Layout& l = *layout_;
        Problem& p = ctx.problem;
        const auto [role, b] = l.varRole[static_cast<size_t>(var_)];
        auto& out = batch.actions;
        if (role == 0) {
            if (value_ == l.onTable[b]) {
                out.push_back(makePlace(p, l, b));
            } else if (value_ == l.onHeld[b]) {
                out.push_back(makePick(p, l, b));
                for (int c = 0; c < l.n; ++c) {
                    if (c != b) out.push_back(makeUnstack(p, l, b, c));
                }
            } else {
                for (int c = 0; c < l.n; ++c) {
                    if (c != b && l.onBlock[b][c] == value_) out.push_back(makeStack(p, l, b, c));
                }
            }
        } else if (role == 1) {
            for (int c = 0; c < l.n; ++c) {
                if (c == b) continue;
                out.push_back(value_ == l.clearYes ? makeUnstack(p, l, c, b)
                                                   : makeStack(p, l, c, b));
            }
        } else {
            if (value_ == l.holdingNone) {
                for (int c = 0; c < l.n; ++c) {
                    out.push_back(makePlace(p, l, c));
                    for (int d = 0; d < l.n; ++d) {
                        if (d != c) out.push_back(makeStack(p, l, c, d));
                    }
                }
            } else {
                for (int c = 0; c < l.n; ++c) {
                    if (l.holdingBlock[c] != value_) continue;
                    out.push_back(makePick(p, l, c));
                    for (int d = 0; d < l.n; ++d) {
                        if (d != c) out.push_back(makeUnstack(p, l, c, d));
                    }
                }
            }
        }
        batch.stats.accept(static_cast<std::int64_t>(out.size()));
        return batch;
    }

  private:
    std::shared_ptr<const Layout> layout_;
    VarId var_;
    ValueId value_;
};

}  // namespace

BlocksWorldDomain::BlocksWorldDomain(BlocksWorldSpec spec) : spec_(std::move(spec)) {
    const std::string where =
        spec_.name.empty() ? std::string("blocks world") : "blocks world '" + spec_.name + "'";
    std::set<std::string> seen;
    for (const auto& stack : spec_.initial) {
        for (const auto& b : stack) {
            if (b.empty()) throw std::invalid_argument(where + ": a block has an empty name");
            if (b == "table" || b == "held" || b == "none") {
                throw std::invalid_argument(where + ": '" + b +
                                            "' is reserved and cannot name a block");
            }
            if (!seen.insert(b).second)
                throw std::invalid_argument(where + ": block '" + b +
                                            "' appears twice in the initial state");
            blocks_.push_back(b);
        }
    }
    if (blocks_.empty()) throw std::invalid_argument(where + ": the initial state has no blocks");
    std::set<std::string> inGoal;
    for (const auto& stack : spec_.goal) {
        if (stack.empty()) throw std::invalid_argument(where + ": a goal stack is empty");
        for (const auto& b : stack) {
            if (!seen.count(b))
                throw std::invalid_argument(where + ": goal block '" + b +
                                            "' is not in the initial state");
            if (!inGoal.insert(b).second)
                throw std::invalid_argument(where + ": block '" + b +
                                            "' appears twice in the goal");
        }
    }
}

std::unique_ptr<Problem> BlocksWorldDomain::makeProblem() const {
    auto problem = std::make_unique<Problem>();
    Problem& p = *problem;
    p.name = spec_.name.empty() ? "blocksworld" : spec_.name;
    auto l = std::make_shared<Layout>();
    l->n = static_cast<int>(blocks_.size());
    l->names = blocks_;
    std::map<std::string, int> index;
    for (int i = 0; i < l->n; ++i) index[blocks_[static_cast<size_t>(i)]] = i;
    l->onTable.resize(static_cast<size_t>(l->n));
    l->onHeld.resize(static_cast<size_t>(l->n));
    l->onBlock.assign(static_cast<size_t>(l->n),
                      std::vector<ValueId>(static_cast<size_t>(l->n), kNoId));
    for (int b = 0; b < l->n; ++b) {
        const VarId v = p.addVariable(varName("on", blocks_[static_cast<size_t>(b)]));
        l->on.push_back(v);
        l->onTable[b] = p.values(v).addDiscrete("table");
        l->onHeld[b] = p.values(v).addDiscrete("held");
        for (int c = 0; c < l->n; ++c) {
            if (c != b) l->onBlock[b][c] = p.values(v).addDiscrete(blocks_[static_cast<size_t>(c)]);
        }
        l->varRole.emplace_back(0, b);
    }
    for (int b = 0; b < l->n; ++b) {
        const VarId v = p.addVariable(varName("clear", blocks_[static_cast<size_t>(b)]));
        l->clear.push_back(v);
        l->clearNo = p.values(v).addDiscrete("no");
        l->clearYes = p.values(v).addDiscrete("yes");
        l->varRole.emplace_back(1, b);
    }
    l->holding = p.addVariable("holding");
    l->holdingNone = p.values(l->holding).addDiscrete("none");
    for (int b = 0; b < l->n; ++b)
        l->holdingBlock.push_back(
            p.values(l->holding).addDiscrete(blocks_[static_cast<size_t>(b)]));
    l->varRole.emplace_back(2, -1);

    l->pick = p.addTemplate({"pick", {"b"}, "pick block b up from the table"});
    l->place = p.addTemplate({"place", {"b"}, "put the held block b on the table"});
    l->unstack = p.addTemplate({"unstack", {"b", "c"}, "pick block b up from block c"});
    l->stack = p.addTemplate({"stack", {"b", "c"}, "put the held block b on block c"});

    std::vector<ValueId> init(static_cast<size_t>(p.numVariables()), kNoId);
    for (const auto& stack : spec_.initial) {
        for (size_t k = 0; k < stack.size(); ++k) {
            const int b = index.at(stack[k]);
            init[static_cast<size_t>(l->on[b])] =
                k == 0 ? l->onTable[b] : l->onBlock[b][index.at(stack[k - 1])];
            init[static_cast<size_t>(l->clear[b])] =
                k + 1 == stack.size() ? l->clearYes : l->clearNo;
        }
    }
    init[static_cast<size_t>(l->holding)] = l->holdingNone;
    p.setInitialState(State(std::move(init)));
    for (const auto& stack : spec_.goal) {
        for (size_t k = 0; k < stack.size(); ++k) {
            const int b = index.at(stack[k]);
            p.addGoal(p.constraints().equality(
                l->on[b], k == 0 ? l->onTable[b] : l->onBlock[b][index.at(stack[k - 1])]));
        }
    }
    std::shared_ptr<const Layout> layout = l;
    p.samplers().add(
        "equality",
        [layout](ConstraintId, const Constraint& c, const Problem&) -> std::unique_ptr<Sampler> {
            const auto& eq = static_cast<const EqualityConstraint&>(c);
            return std::make_unique<AchieverSampler>(layout, eq.var(), eq.value());
        });
    return problem;
}

}  // namespace hbf::blocksworld
