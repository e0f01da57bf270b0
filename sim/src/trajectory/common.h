// Shared plumbing of the trajectory loaders (private to sim): the load context that counts
// repairs and caps repeated warnings, a line splitter that accepts LF, CRLF and CR CR LF,
// and strict number parsing (the whole field must be a finite number). Each loader fills
// raw objects in file order; finishTrajectory() then applies the common rules in one
// place (order, duplicates, speed outliers, gaps, derived attitude).
#pragma once

#include <array>
#include <charconv>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "sim/trajectory.h"

namespace skylit::sim::traj {

class LoadContext {
public:
    LoadContext(std::string file, const TrajectoryLoadOptions& options, Trajectory& out)
        : file_(std::move(file)), options_(options), out_(out) {
        out_.file = file_;
    }
    const std::string& file() const { return file_; }
    // Errors thrown from here on name this file (the entry inside a zip archive).
    void setFileForMessages(std::string file) { file_ = std::move(file); }
    const TrajectoryLoadOptions& options() const { return options_; }
    Trajectory& out() { return out_; }

    // Counts one repair of kind k; the message is kept until the per-kind cap is reached.
    void repair(RepairKind k, long line, const std::string& message);
    // A warning that is not a repair (an assumption made, a property of the file).
    void warn(long line, const std::string& message);
    [[noreturn]] void fail(long line, long column, const std::string& expected) const {
        throw InputError(file_, line, column, expected);
    }
    // Appends "... and N more" lines for capped kinds. Called once, at the end.
    void flushSuppressed();
    // Counts one more object or sample read from the file. Past limits::
    // kMaxTrajectoryObjects or kMaxTrajectorySamples the load fails at `line`, naming the
    // limit, so that no file makes a loader hold more than that.
    void countObject(long line);
    void countSample(long line);
    // base + seconds for the sample at `line`, or nullopt when the result leaves the range
    // an Instant may hold after arithmetic (1800..2100, Instant::tryPlusSeconds); the
    // sample is then counted as invalid_fix with the reason.
    std::optional<Instant> sampleTime(Instant base, double seconds, long line);

private:
    std::string file_;
    const TrajectoryLoadOptions& options_;
    Trajectory& out_;
    std::array<long, kRepairKinds> shown_{};
    long otherShown_ = 0;
    long otherSuppressed_ = 0;
    std::size_t objects_ = 0;
    std::size_t samples_ = 0;
};

// Iterates the lines of a text, 1-based, without their terminators. Accepts LF, CRLF
// and CR CR LF (all trailing CRs go); a text with CRs and no LF at all is split on CR.
class LineReader {
public:
    explicit LineReader(std::string_view text);
    bool next(std::string_view& line);
    long lineNumber() const { return lineNo_; }

private:
    std::string_view text_;
    std::size_t pos_ = 0;
    long lineNo_ = 0;
    char sep_ = '\n';
};

std::string_view trim(std::string_view s);
std::string_view stripBom(std::string_view s);
bool startsWith(std::string_view s, std::string_view prefix);
bool iequals(std::string_view a, std::string_view b);
std::string lower(std::string_view s);
// Splits on sep without unescaping (CSV cells here never quote separators, except
// OpenSky callsigns, which are handled by splitCsv's optional quote support).
std::vector<std::string_view> split(std::string_view s, char sep);
// Shows a field in a message: quoted, control bytes escaped, cut at 40 characters.
std::string quoted(std::string_view s);

// Strict parses: the whole (trimmed) field must be a finite number.
std::optional<double> parseDouble(std::string_view s);
std::optional<long long> parseInt(std::string_view s);
// Parses exactly n decimal digits at s[pos..pos+n); no sign, no spaces.
std::optional<int> parseDigits(std::string_view s, std::size_t pos, std::size_t n);

// Longitude to [-180, 180); NaN stays NaN.
double normaliseLonDeg(double lonDeg);

// The common rules, applied to each object after its loader: see the file comment of
// finish.cpp. Removes empty objects (with a warning) and throws when nothing is left.
void finishTrajectory(LoadContext& ctx);

// The format loaders. Each appends raw objects (samples in file order) to ctx.out().
void loadAcmiText(std::string_view text, LoadContext& ctx);
void loadAcmiZip(std::string_view bytes, LoadContext& ctx);
void loadIgc(std::string_view text, LoadContext& ctx);
void loadGpx(std::string_view text, LoadContext& ctx);
void loadCsv(std::string_view text, TrajectoryFormat format, LoadContext& ctx);

// A UTC calendar instant that, unlike Instant::fromUtc, also accepts years before 1950
// (real ACMI missions are dated 1944): before 1960 TAI - UTC is 0, so such an instant is
// 1950-01-01 minus whole days, exactly. nullopt when a field is out of range.
std::optional<Instant> utcInstant(int year, int month, int day, int hour, int minute, double second);
// ISO 8601 UTC ('2020-12-26T21:04:15.365Z'); nullopt when it does not parse.
std::optional<Instant> parseIsoInstant(std::string_view s);

// The instant that relative times (JSBSim sim seconds) count from: 2000-01-01T00:00:00Z.
Instant relativeTimeOrigin();

}  // namespace skylit::sim::traj
