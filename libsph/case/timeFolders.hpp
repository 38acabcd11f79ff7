// Time folders of a case: listing (numeric folder names, in time order) and selection by
// `-time` ranges ("0.1:0.5,0.7", ":0.2", "1:") and `-latestTime`.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace sph {

struct TimeFolder {
    double time = 0.0;
    std::string name;   // folder name as on disk
    std::filesystem::path path;
};

// Every sub-folder of caseDir whose name is a number, sorted by time. Two folders for one time
// (sameTime: `0.020` and `2e-2`) are an error naming both.
[[nodiscard]] std::vector<TimeFolder> listTimeFolders(const std::filesystem::path& caseDir);

// Throws sph::Error naming the folder, the time it stores and the fix unless `storedTime` (the
// `time` attribute of its particles.h5) is the time its name says.
void checkStoredTime(const TimeFolder& folder, double storedTime);

// A parsed `-time` argument: comma-separated items, each a time or a closed/open range.
class TimeSelection {
public:
    TimeSelection() = default;
    // Throws sph::Error "-time 'x': ..." on malformed input.
    static TimeSelection parse(const std::string& text);

    [[nodiscard]] bool selects(double t) const;
    [[nodiscard]] bool empty() const { return ranges_.empty(); }

private:
    struct Range {
        double lo, hi;
    };
    std::vector<Range> ranges_;
};

// Applies the selection options of an application: `latestTime` keeps the last folder;
// otherwise a non-empty `selection` filters; with neither, every folder is returned.
// Throws sph::Error naming the case when nothing is selected.
[[nodiscard]] std::vector<TimeFolder> selectTimeFolders(const std::filesystem::path& caseDir,
                                                        const TimeSelection& selection, bool latestTime);

} // namespace sph
