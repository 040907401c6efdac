#include "bench/BenchmarkReport.h"

#include "io/FileIo.h"
#include "io/JsonValue.h"
#include "io/JsonWriter.h"
#include "io/LocatedError.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace hbf::bench {

const char* const kTrialsCsvHeader =
    "problem,heuristic,search,seed,status,time_s,length,visited,expanded,samples,"
    "collision_checks,motion_share,wall_s";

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

std::string trialsCsv(const std::vector<Trial>& trials) {
    auto number = [](double x) { return std::isnan(x) ? std::string() : general(x, kCsvDigits); };
    auto integer = [](std::int64_t x) { return x < 0 ? std::string() : std::to_string(x); };
    std::string csv = std::string(kTrialsCsvHeader) + "\n";
    for (const Trial& t : trials) {
        csv += t.problem + "," + t.heuristic + "," + t.search + "," + std::to_string(t.seed) + "," +
               toString(t.status) + "," + number(t.timeS) + "," + integer(t.length) + "," +
               integer(t.visited) + "," + integer(t.expanded) + "," + integer(t.samples) + "," +
               integer(t.collisionChecks) + "," + number(t.motionShare) + "," + number(t.wallS) +
               "\n";
    }
    return csv;
}

namespace {

constexpr int kCsvColumns = 13;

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

// One CSV cell read as a number (`empty` when the cell is empty); the error names the column.
class CsvRow {
  public:
    CsvRow(const std::string& path, std::uint32_t line, std::vector<std::string> fields)
        : path_(path), line_(line), fields_(std::move(fields)) {}

    const std::string& text(int column) const { return fields_[std::size_t(column)]; }

    template <typename T>
    T number(int column, T empty) const {
        const std::string& f = text(column);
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
        throw io::LocatedError(path_, line_, at, columnName(column), message);
    }

    static std::string columnName(int column) {
        return splitCsvLine(kTrialsCsvHeader)[std::size_t(column)];
    }

  private:
    const std::string& path_;
    std::uint32_t line_;
    std::vector<std::string> fields_;
};

Trial readRow(const CsvRow& row) {
    Trial t;
    t.problem = row.text(0);
    t.heuristic = row.text(1);
    t.search = row.text(2);
    t.seed = row.number<std::uint64_t>(3, 0);
    const std::optional<TrialStatus> status = parseTrialStatus(row.text(4));
    if (!status) row.fail(4, "unknown status '" + row.text(4) + "'");
    t.status = *status;
    t.timeS = row.number<double>(5, Trial::kNoValue);
    t.length = row.number<std::int64_t>(6, -1);
    t.visited = row.number<std::int64_t>(7, -1);
    t.expanded = row.number<std::int64_t>(8, -1);
    t.samples = row.number<std::int64_t>(9, -1);
    t.collisionChecks = row.number<std::int64_t>(10, -1);
    t.motionShare = row.number<double>(11, Trial::kNoValue);
    t.wallS = row.number<double>(12, Trial::kNoValue);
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
            if (line != kTrialsCsvHeader)
                throw io::LocatedError(path, 1, 1, "header",
                                       std::string("not the rows of hbf bench --csv (expected '") +
                                           kTrialsCsvHeader + "')");
            continue;
        }
        if (line.empty()) continue;
        std::vector<std::string> fields = splitCsvLine(line);
        if (fields.size() != kCsvColumns)
            throw io::LocatedError(path, number, 1, "",
                                   "expected 13 fields, got " + std::to_string(fields.size()));
        trials.push_back(readRow(CsvRow(path, number, std::move(fields))));
    }
    if (trials.empty()) throw io::LocatedError(path, 0, 0, "", "no trial rows");
    return trials;
}

namespace {

io::JsonValue jsonNumber(double x) {
    return std::isnan(x) ? io::JsonValue::null() : io::JsonValue::number(x);
}
io::JsonValue jsonInteger(std::int64_t x) {
    return x < 0 ? io::JsonValue::null() : io::JsonValue::integer(x);
}

io::JsonValue trialJson(const BenchmarkConfig& config, const Trial& t) {
    io::JsonValue o = io::JsonValue::object();
    o.set("problem", io::JsonValue::string(t.problem));
    o.set("file", io::JsonValue::string(config.files.at(t.file)));
    o.set("heuristic", io::JsonValue::string(t.heuristic));
    o.set("search", io::JsonValue::string(t.search));
    o.set("seed", io::JsonValue::unsignedInteger(t.seed));
    o.set("status", io::JsonValue::string(toString(t.status)));
    o.set("time_s", jsonNumber(t.timeS));
    o.set("length", jsonInteger(t.length));
    o.set("visited", jsonInteger(t.visited));
    o.set("expanded", jsonInteger(t.expanded));
    o.set("samples", jsonInteger(t.samples));
    o.set("collision_checks", jsonInteger(t.collisionChecks));
    o.set("motion_share", jsonNumber(t.motionShare));
    o.set("wall_s", jsonNumber(t.wallS));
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
