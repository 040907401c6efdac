#include "bench/BenchmarkReport.h"

#include "io/FileIo.h"
#include "io/JsonValue.h"
#include "io/JsonWriter.h"
#include "io/LocatedError.h"

#include <charconv>
#include <cmath>
#include <iterator>
#include <sstream>
#include <variant>

namespace hbf::bench {

namespace {

constexpr int kCsvDigits = 10;  // significant digits of a CSV number
constexpr std::uintmax_t kMaxCsvBytes = 64u << 20;

std::string fixed(double x, int decimals) {
    if (std::isnan(x)) return "-";
    char text[64];
    const auto r = std::to_chars(text, text + sizeof text, x, std::chars_format::fixed, decimals);
    return std::string(text, r.ptr);
}

std::string general(double x, int digits) {
    char text[64];
    const auto r = std::to_chars(text, text + sizeof text, x, std::chars_format::general, digits);
    return std::string(text, r.ptr);
}

std::string pad(const std::string& s, int width) {  // < 0: left-aligned
    const std::size_t w = static_cast<std::size_t>(std::abs(width));
    if (s.size() >= w) return s;
    const std::string fill(w - s.size(), ' ');
    return width < 0 ? s + fill : fill + s;
}

std::string tableLine(const std::string& problem, const std::string& heuristic,
                      const std::string& success, const std::string& runtime,
                      const std::string& length, const std::string& visited,
                      const std::string& notes) {
    std::string line = pad(problem, -22) + " " + pad(heuristic, -5) + " " + pad(success, 8) + " " +
                       pad(runtime, 18) + " " + pad(length, 14) + " " + pad(visited, 15);
    if (!notes.empty()) line += " " + notes;
    return line + "\n";
}

std::string cellLine(const CellSummary& c) {
    std::string notes;
    if (c.invalid) notes += std::to_string(c.invalid) + " INVALID";
    if (c.failed) {
        if (!notes.empty()) notes += ' ';
        notes += std::to_string(c.failed) + " crashed/hung/error";
    }
    return tableLine(c.problem, c.heuristic, fixed(100.0 * c.successRate(), 0) + " %",
                     fixed(c.timeMedian, 3) + " (" + fixed(c.timeMad, 3) + ")",
                     fixed(c.lengthMedian, 1) + " (" + fixed(c.lengthMad, 1) + ")",
                     fixed(c.visitedMedian, 1) + " (" + fixed(c.visitedMad, 1) + ")", notes);
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) {
        if (!s.empty()) s += ',';
        s += n;
    }
    return s;
}

}  // namespace

std::string formatTable(const BenchmarkConfig& config, const BenchmarkResult& result) {
    std::string text = tableLine("problem", "heur", "success", "runtime s (MAD)", "length (MAD)",
                                 "visited (MAD)", "notes");
    for (const CellSummary& c : result.summary) text += cellLine(c);
    const std::uint64_t lastSeed =
        config.seedBase + static_cast<std::uint64_t>(config.trialsPerCell) - 1;
    text += std::to_string(result.trials.size()) + " trials of " + general(config.timeoutS, 6) +
            " s budget (search " + joined(config.searches) + ", seeds " +
            std::to_string(config.seedBase) + ".." + std::to_string(lastSeed) + ", " +
            std::to_string(config.jobs) + " at a time), " + fixed(result.wallS, 1) + " s in all";
    if (result.cancelled) text += ", cancelled";
    return text + "\n";
}

namespace {

// The per-trial columns, in CSV order: one table for the CSV header, the CSV cells, the reader and
// the JSON rows. A value that does not exist (a NaN time, a -1 counter) is an empty cell or null.
using Member = std::variant<std::string Trial::*, std::uint64_t Trial::*, TrialStatus Trial::*,
                            double Trial::*, std::int64_t Trial::*>;
struct Column {
    const char* name;
    Member member;
};
const Column kColumns[] = {
    {"problem", &Trial::problem},
    {"heuristic", &Trial::heuristic},
    {"search", &Trial::search},
    {"seed", &Trial::seed},
    {"status", &Trial::status},
    {"time_s", &Trial::timeS},
    {"length", &Trial::length},
    {"visited", &Trial::visited},
    {"expanded", &Trial::expanded},
    {"samples", &Trial::samples},
    {"collision_checks", &Trial::collisionChecks},
    {"motion_share", &Trial::motionShare},
    {"wall_s", &Trial::wallS},
    {"params", &Trial::params},
};
constexpr int kCsvColumns = static_cast<int>(std::size(kColumns));

template <typename... F>
struct Overload : F... {
    using F::operator()...;
};
template <typename... F>
Overload(F...) -> Overload<F...>;

std::string csvCell(const Trial& t, const Column& c) {
    return std::visit(Overload{[&](std::string Trial::*m) { return t.*m; },
                               [&](std::uint64_t Trial::*m) { return std::to_string(t.*m); },
                               [&](TrialStatus Trial::*m) { return std::string(toString(t.*m)); },
                               [&](double Trial::*m) {
                                   return std::isnan(t.*m) ? std::string()
                                                           : general(t.*m, kCsvDigits);
                               },
                               [&](std::int64_t Trial::*m) {
                                   return t.*m < 0 ? std::string() : std::to_string(t.*m);
                               }},
                      c.member);
}

io::JsonValue jsonCell(const Trial& t, const Column& c) {
    return std::visit(
        Overload{[&](std::string Trial::*m) { return io::JsonValue::string(t.*m); },
                 [&](std::uint64_t Trial::*m) { return io::JsonValue::unsignedInteger(t.*m); },
                 [&](TrialStatus Trial::*m) { return io::JsonValue::string(toString(t.*m)); },
                 [&](double Trial::*m) {
                     return std::isnan(t.*m) ? io::JsonValue::null() : io::JsonValue::number(t.*m);
                 },
                 [&](std::int64_t Trial::*m) {
                     return t.*m < 0 ? io::JsonValue::null() : io::JsonValue::integer(t.*m);
                 }},
        c.member);
}

}  // namespace

const std::string& trialsCsvHeader() {
    static const std::string header = [] {
        std::string h;
        for (const Column& c : kColumns) {
            if (!h.empty()) h += ',';
            h += c.name;
        }
        return h;
    }();
    return header;
}

std::string trialsCsv(const std::vector<Trial>& trials) {
    std::string csv = trialsCsvHeader() + "\n";
    for (const Trial& t : trials) {
        for (int c = 0; c < kCsvColumns; ++c) {
            if (c) csv += ',';
            csv += csvCell(t, kColumns[c]);
        }
        csv += '\n';
    }
    return csv;
}

namespace {

std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> fields(1);
    for (char ch : line) {
        if (ch == ',')
            fields.emplace_back();
        else
            fields.back() += ch;
    }
    return fields;
}

// One CSV row being read; an error names the file, the line, the cell's column and its field.
class CsvRow {
  public:
    CsvRow(const std::string& path, std::uint32_t line, std::vector<std::string> fields)
        : path_(path), line_(line), fields_(std::move(fields)) {}

    void readInto(Trial& t, int column) const {
        const std::string& f = fields_[std::size_t(column)];
        std::visit(
            Overload{[&](std::string Trial::*m) { t.*m = f; },
                     [&](std::uint64_t Trial::*m) { t.*m = number<std::uint64_t>(column, 0); },
                     [&](TrialStatus Trial::*m) {
                         const std::optional<TrialStatus> s = parseTrialStatus(f);
                         if (!s) fail(column, "unknown status '" + f + "'");
                         t.*m = *s;
                     },
                     [&](double Trial::*m) { t.*m = number<double>(column, Trial::kNoValue); },
                     [&](std::int64_t Trial::*m) { t.*m = number<std::int64_t>(column, -1); }},
            kColumns[column].member);
    }

  private:
    template <typename T>
    T number(int column, T empty) const {
        const std::string& f = fields_[std::size_t(column)];
        if (f.empty()) return empty;
        T v{};
        const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
        if (r.ec != std::errc() || r.ptr != f.data() + f.size())
            fail(column, "'" + f + "' is not a number");
        return v;
    }

    [[noreturn]] void fail(int column, const std::string& message) const {
        std::uint32_t at = 1;
        for (int c = 0; c < column; ++c)
            at += static_cast<std::uint32_t>(fields_[std::size_t(c)].size() + 1);
        throw io::LocatedError(path_, line_, at, kColumns[column].name, message);
    }

    const std::string& path_;
    std::uint32_t line_;
    std::vector<std::string> fields_;
};

Trial readRow(const CsvRow& row) {
    Trial t;
    for (int c = 0; c < kCsvColumns; ++c) row.readInto(t, c);
    return t;
}

}  // namespace

std::vector<Trial> readTrialsCsv(const std::string& path) {
    std::istringstream in(io::readFileLimited(path, kMaxCsvBytes));
    std::vector<Trial> trials;
    std::string line;
    std::uint32_t number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (number == 1) {
            if (line != trialsCsvHeader())
                throw io::LocatedError(
                    path, 1, 1, "header",
                    "not the rows of hbf bench --csv (expected '" + trialsCsvHeader() + "')");
            continue;
        }
        if (line.empty()) continue;
        std::vector<std::string> fields = splitCsvLine(line);
        if (fields.size() != std::size(kColumns))
            throw io::LocatedError(path, number, 1, "",
                                   "expected " + std::to_string(std::size(kColumns)) +
                                       " fields, got " + std::to_string(fields.size()));
        trials.push_back(readRow(CsvRow(path, number, std::move(fields))));
    }
    if (trials.empty()) throw io::LocatedError(path, 0, 0, "", "no trial rows");
    return trials;
}

namespace {

io::JsonValue jsonNumber(double x) {
    return std::isnan(x) ? io::JsonValue::null() : io::JsonValue::number(x);
}

io::JsonValue trialJson(const BenchmarkConfig& config, const Trial& t) {
    io::JsonValue o = io::JsonValue::object();
    for (const Column& c : kColumns) o.set(c.name, jsonCell(t, c));
    o.set("file", io::JsonValue::string(config.files.at(t.file)));
    if (!t.message.empty()) o.set("message", io::JsonValue::string(t.message));
    return o;
}

io::JsonValue cellJson(const CellSummary& c) {
    io::JsonValue o = io::JsonValue::object();
    o.set("problem", io::JsonValue::string(c.problem));
    o.set("heuristic", io::JsonValue::string(c.heuristic));
    o.set("search", io::JsonValue::string(c.search));
    o.set("trials", io::JsonValue::integer(c.trials));
    o.set("successes", io::JsonValue::integer(c.successes));
    o.set("success_rate", io::JsonValue::number(c.successRate()));
    o.set("invalid", io::JsonValue::integer(c.invalid));
    o.set("failed", io::JsonValue::integer(c.failed));
    o.set("time_s_median", jsonNumber(c.timeMedian));
    o.set("time_s_mad", jsonNumber(c.timeMad));
    o.set("length_median", jsonNumber(c.lengthMedian));
    o.set("length_mad", jsonNumber(c.lengthMad));
    o.set("visited_median", jsonNumber(c.visitedMedian));
    o.set("visited_mad", jsonNumber(c.visitedMad));
    return o;
}

}  // namespace

std::string benchmarkJson(const BenchmarkConfig& config, const BenchmarkResult& result) {
    io::JsonValue root = io::JsonValue::object();
    root.set("trials_per_cell", io::JsonValue::integer(config.trialsPerCell));
    root.set("timeout_s", io::JsonValue::number(config.timeoutS));
    root.set("grace_s", io::JsonValue::number(config.grace()));
    root.set("jobs", io::JsonValue::integer(config.jobs));
    root.set("seed_base", io::JsonValue::unsignedInteger(config.seedBase));
    root.set("cancelled", io::JsonValue::boolean(result.cancelled));
    io::JsonValue trials = io::JsonValue::array();
    for (const Trial& t : result.trials) trials.push(trialJson(config, t));
    root.set("trials", std::move(trials));
    io::JsonValue summary = io::JsonValue::array();
    for (const CellSummary& c : result.summary) summary.push(cellJson(c));
    root.set("summary", std::move(summary));
    return io::writeJson(root);
}

}  // namespace hbf::bench
