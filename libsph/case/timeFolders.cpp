// Listing and selecting time folders (case-format.md, "Layout" and "Command line").
#include "case/timeFolders.hpp"

#include "case/timeMatch.hpp"
#include "case/timeName.hpp"
#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

namespace fs = std::filesystem;

std::vector<TimeFolder> listTimeFolders(const fs::path& caseDir)
{
    std::vector<TimeFolder> folders;
    std::error_code ec;
    for (const auto& item : fs::directory_iterator(caseDir, ec)) {
        if (!item.is_directory()) continue;
        const std::string name = item.path().filename().string();
        if (auto t = parseTimeName(name)) folders.push_back({*t, name, item.path()});
    }
    if (ec) throw Error("cannot read case directory '" + caseDir.string() + "': " + ec.message());
    std::sort(folders.begin(), folders.end(),
              [](const TimeFolder& a, const TimeFolder& b) { return a.time < b.time || (a.time == b.time && a.name < b.name); });
    for (std::size_t k = 1; k < folders.size(); ++k)
        if (sameTime(folders[k - 1].time, folders[k].time))
            throw Error("time folders '" + folders[k - 1].name + "' and '" + folders[k].name + "' of case '" +
                        caseDir.string() + "' stand for one time (" + timeName(folders[k].time) +
                        "); remove one of them");
    return folders;
}

void checkStoredTime(const TimeFolder& folder, double storedTime)
{
    if (sameTime(folder.time, storedTime)) return;
    const std::string stored = timeName(storedTime);
    throw Error("time folder '" + folder.path.string() + "' stores the state at time " + stored +
                ", not the time its name says; rename it to '" + stored + "' (or remove it)");
}

namespace {

double parseBound(const std::string& text, const std::string& item, const std::string& whole, double open)
{
    if (text.empty()) return open;
    auto t = parseTimeName(text);
    if (!t) throw Error("-time '" + whole + "': '" + item + "' is not a time or a range a:b");
    return *t;
}

} // namespace

TimeSelection TimeSelection::parse(const std::string& text)
{
    TimeSelection selection;
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::size_t start = 0;
    while (start <= text.size()) {
        std::size_t comma = text.find(',', start);
        if (comma == std::string::npos) comma = text.size();
        std::string item = text.substr(start, comma - start);
        item.erase(0, item.find_first_not_of(' '));
        item.erase(item.find_last_not_of(' ') + 1);
        if (item.empty()) throw Error("-time '" + text + "': empty item (expected a time or a range a:b)");
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos) {
            double t = parseBound(item, item, text, 0.0);
            selection.ranges_.push_back({t, t});
        } else {
            double lo = parseBound(item.substr(0, colon), item, text, -inf);
            double hi = parseBound(item.substr(colon + 1), item, text, inf);
            if (lo > hi) throw Error("-time '" + text + "': range '" + item + "' is empty (start after end)");
            selection.ranges_.push_back({lo, hi});
        }
        start = comma + 1;
    }
    return selection;
}

bool TimeSelection::selects(double t) const
{
    return std::any_of(ranges_.begin(), ranges_.end(), [t](const Range& r) {
        return (t >= r.lo && t <= r.hi) || sameTime(t, r.lo) || sameTime(t, r.hi);
    });
}

std::vector<TimeFolder> selectTimeFolders(const fs::path& caseDir, const TimeSelection& selection,
                                          bool latestTime)
{
    std::vector<TimeFolder> all = listTimeFolders(caseDir);
    if (all.empty()) throw Error("no time folders in case '" + caseDir.string() + "'");
    if (latestTime) return {all.back()};
    if (selection.empty()) return all;
    std::vector<TimeFolder> chosen;
    std::copy_if(all.begin(), all.end(), std::back_inserter(chosen),
                 [&](const TimeFolder& f) { return selection.selects(f.time); });
    if (chosen.empty()) throw Error("-time selects none of the time folders of case '" + caseDir.string() + "'");
    return chosen;
}

} // namespace sph
