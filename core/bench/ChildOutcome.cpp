#include "bench/ChildOutcome.h"

#include "io/FileIo.h"
#include "io/JsonReader.h"

#include <sys/wait.h>

#include <cmath>
#include <cstring>
#include <exception>

namespace hbf::bench {
namespace {

// The last line(s) of a child's stderr for a message: at most kMessageTail bytes.
constexpr std::size_t kMessageTail = 400;

std::string tail(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    if (text.size() > kMessageTail) text = "..." + text.substr(text.size() - kMessageTail);
    return text;
}

void appendStderr(Trial& t, const ChildExit& exit) {
    const std::string err = tail(exit.err);
    if (!err.empty()) t.message += ": " + err;
}

std::int64_t integerOf(const io::JsonValue* object, const char* key) {
    const io::JsonValue* v = object ? object->find(key) : nullptr;
    return v && v->isNumber() ? static_cast<std::int64_t>(v->numberValue()) : -1;
}

double numberOf(const io::JsonValue* object, const char* key) {
    const io::JsonValue* v = object ? object->find(key) : nullptr;
    return v && v->isNumber() ? v->numberValue() : Trial::kNoValue;
}

std::string stringOf(const io::JsonValue& object, const char* key) {
    const io::JsonValue* v = object.find(key);
    return v && v->isString() ? v->stringValue() : std::string();
}

// True when the child died or exited with a code outside `hbf plan`'s 0 / 1 (the trial is done).
bool recordAbnormalExit(Trial& t, const ChildExit& exit, double timeoutS) {
    if (exit.killed) {
        t.status = TrialStatus::Killed;
        t.message = "no answer " + std::to_string(static_cast<int>(std::lround(exit.wallS))) +
                    " s after a " + std::to_string(timeoutS) + " s budget: killed";
        return true;
    }
    if (WIFSIGNALED(exit.waitStatus)) {
        const int signal = WTERMSIG(exit.waitStatus);
        t.status = TrialStatus::Crash;
        t.message = "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
        appendStderr(t, exit);
        return true;
    }
    const int code = WIFEXITED(exit.waitStatus) ? WEXITSTATUS(exit.waitStatus) : -1;
    if (code == kPlanSolved || code == kPlanNotSolved) return false;
    t.status = code == kPlanInternalError || code == kPlanBadInput ? TrialStatus::Error
                                                                   : TrialStatus::Crash;
    t.message = "hbf plan exited with code " + std::to_string(code);
    appendStderr(t, exit);
    return true;
}

// The JSON summary on stdout, or a null value when there is none.
io::JsonValue summaryOf(const std::string& out) {
    try {
        io::JsonValue v = io::parseJson(out);
        if (v.isObject() && v.find("status") && v.find("status")->isString()) return v;
    } catch (const std::exception&) {
    }
    return {};
}

void recordSummary(Trial& t, const io::JsonValue& o, const ChildExit& exit) {
    const std::string status = stringOf(o, "status");
    const std::optional<TrialStatus> parsed = parseTrialStatus(status);
    t.status = parsed && *parsed != TrialStatus::Pending ? *parsed : TrialStatus::Error;
    t.timeS = numberOf(&o, "time_s");
    t.length = integerOf(&o, "length");
    t.visited = integerOf(&o, "visited");
    t.expanded = integerOf(&o, "expanded");
    const io::JsonValue* stats = o.find("statistics");
    t.samples = integerOf(stats, "samples_tried");
    t.collisionChecks = integerOf(stats, "collision_checks");
    const double motion = numberOf(stats, "motion_planning_s");
    if (!std::isnan(motion) && t.timeS > 0) t.motionShare = motion / t.timeS;
    if (const io::JsonValue* params = o.find("params"); params && params->isObject()) {
        for (const io::JsonValue& p : params->children()) {
            if (!p.isString()) continue;
            t.params += (t.params.empty() ? "" : " ") + p.key() + "=" + p.stringValue();
        }
    }
    const int code = WEXITSTATUS(exit.waitStatus);
    if (t.status == TrialStatus::Solved && code != kPlanSolved) {
        // hbf plan's own check refused its plan: keep it loud.
        t.status = TrialStatus::Invalid;
        t.message = "hbf plan reported its plan invalid: " + tail(exit.err);
    } else if (t.status != TrialStatus::Solved) {
        t.message = status == toString(t.status)
                        ? stringOf(o, "why")
                        : "hbf plan printed an unknown status '" + status + "'";
    }
}

}  // namespace

void recordChildOutcome(Trial& t, const ChildExit& exit, double timeoutS) {
    t.wallS = exit.wallS;
    if (recordAbnormalExit(t, exit, timeoutS)) {
        t.timeS = exit.wallS;
        return;
    }
    const io::JsonValue summary = summaryOf(exit.out);
    if (summary.isNull()) {
        t.status = TrialStatus::Error;
        t.timeS = exit.wallS;
        t.message = "hbf plan exited with code " + std::to_string(WEXITSTATUS(exit.waitStatus)) +
                    " but printed no JSON summary";
        return;
    }
    recordSummary(t, summary, exit);
}

void writeEvidence(const std::string& folder, std::size_t index, const ChildExit& exit) {
    const std::string stem = folder + "/trial" + std::to_string(index);
    try {
        io::writeFileAtomically(stem + ".out", exit.out);
        io::writeFileAtomically(stem + ".err", exit.err);
    } catch (const std::exception&) {
    }
}

}  // namespace hbf::bench
