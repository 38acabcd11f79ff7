// Reading and joining the energy function object's .dat files (energyLog.hpp).
#include "energyLog.hpp"

#include "case/timeName.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

namespace sph::budget {

namespace fs = std::filesystem;

const std::vector<double>& EnergyLog::column(const std::string& name) const
{
    const auto it = values.find(name);
    if (it == values.end())
        throw Error((files.empty() ? std::string("energy log") : files.back().string()) + ": no column '" + name +
                    "' (written by the energy function object of this version; re-run sphFoam)");
    return it->second;
}

namespace {

struct Segment {
    double start = 0.0;
    fs::path file;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;   // time first
};

Segment readSegment(const fs::path& file, double start)
{
    std::ifstream in(file);
    if (!in) throw Error(file.string() + ": cannot be read");
    Segment s{start, file, {}, {}};
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.empty()) continue;
        if (line[0] == '#') {
            std::istringstream words(line.substr(1));
            std::vector<std::string> names;
            for (std::string w; words >> w;) names.push_back(w);
            if (!names.empty() && names[0] == "time") s.columns.assign(names.begin() + 1, names.end());
            continue;
        }
        if (s.columns.empty()) throw Error(file.string() + " line " + std::to_string(lineNo) + ": a row before the '# time ...' header");
        std::istringstream words(line);
        std::vector<double> row;
        for (double v; words >> v;) row.push_back(v);
        if (row.size() != s.columns.size() + 1)
            throw Error(file.string() + " line " + std::to_string(lineNo) + ": " + std::to_string(row.size()) +
                        " values, the header names " + std::to_string(s.columns.size() + 1));
        s.rows.push_back(std::move(row));
    }
    if (s.columns.empty()) throw Error(file.string() + ": no '# time ...' header line");
    return s;
}

bool isIntegral(const std::string& c) { return c == "WNF" || (!c.empty() && c[0] == 'Q'); }

} // namespace

EnergyLog readEnergyLog(const fs::path& root, const std::string& name)
{
    const fs::path folder = root / "postProcessing" / name;
    std::vector<Segment> segments;
    if (fs::is_directory(folder)) {
        for (const auto& entry : fs::directory_iterator(folder)) {
            if (!entry.is_directory()) continue;
            const std::optional<double> t = parseTimeName(entry.path().filename().string());
            if (!t) continue;
            const fs::path file = entry.path() / (name + ".dat");
            if (fs::exists(file)) segments.push_back(readSegment(file, *t));
        }
    }
    if (segments.empty())
        throw Error("no energy log " + (folder / "<startTime>" / (name + ".dat")).string() +
                    ": list `" + name + " { type energy; }` in the functions of system/controlDict and run sphFoam");
    std::sort(segments.begin(), segments.end(), [](const Segment& a, const Segment& b) { return a.start < b.start; });

    EnergyLog log;
    // The columns every segment has, in the first one's order: a run continued with another
    // sphFoam version may log more (or fewer) columns; those are left out, and named.
    for (const std::string& c : segments.front().columns) {
        const bool everywhere = std::all_of(segments.begin(), segments.end(), [&](const Segment& s) {
            return std::find(s.columns.begin(), s.columns.end(), c) != s.columns.end();
        });
        if (everywhere) log.columns.push_back(c);
    }
    for (const Segment& s : segments)
        for (const std::string& c : s.columns)
            if (std::find(log.columns.begin(), log.columns.end(), c) == log.columns.end() &&
                std::find(log.leftOut.begin(), log.leftOut.end(), c) == log.leftOut.end())
                log.leftOut.push_back(c);
    for (const std::string& c : log.columns) log.values[c];
    for (const Segment& s : segments) {
        log.files.push_back(s.file);
        std::vector<std::size_t> index;   // log column k is the segment's column index[k]
        for (const std::string& c : log.columns)
            index.push_back(std::size_t(std::find(s.columns.begin(), s.columns.end(), c) - s.columns.begin()));
        // Drop rows of earlier segments after this restart; a row at the restart time joins them.
        const double eps = 1e-9 * std::max(1.0, std::abs(s.start));
        while (!log.time.empty() && log.time.back() > s.start + eps) {
            log.time.pop_back();
            for (auto& [c, v] : log.values) v.pop_back();
        }
        std::vector<double> offset(log.columns.size(), 0.0);
        const bool joinsRow = !log.time.empty() && !s.rows.empty() &&
                              std::abs(log.time.back() - s.rows.front()[0]) <= eps;
        if (!log.time.empty() && &s != &segments.front() && !joinsRow)
            throw Error(s.file.string() + ": the restart at time " + timeName(s.start) +
                        " has no row of the earlier log at that time to continue its integrals from");
        for (std::size_t k = 0; k < log.columns.size(); ++k)
            if (joinsRow && isIntegral(log.columns[k])) offset[k] = log.values[log.columns[k]].back();
        if (joinsRow) {   // the restart row replaces the earlier one
            log.time.pop_back();
            for (auto& [c, v] : log.values) v.pop_back();
        }
        for (const std::vector<double>& row : s.rows) {
            log.time.push_back(row[0]);
            for (std::size_t k = 0; k < log.columns.size(); ++k)
                log.values[log.columns[k]].push_back(row[index[k] + 1] + offset[k]);
        }
    }
    if (log.time.empty()) throw Error(log.files.back().string() + ": no rows yet");
    return log;
}

} // namespace sph::budget
