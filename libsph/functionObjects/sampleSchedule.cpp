// Common keys of function objects and their sampling schedule.
#include "functionObjects/sampleSchedule.hpp"

#include "case/timeMatch.hpp"

namespace sph {

bool SampleSchedule::due(double time)
{
    if (interval_ <= 0.0) return true;
    // Times close to a multiple (round-off of the accumulated time) count as reaching it.
    if (!first_ && !reached(time, next_, interval_)) return false;
    first_ = false;
    next_ = nextMultiple(time, interval_);
    return true;
}

const Dictionary& checkFunctionObjectKeys(const Dictionary& dict, const std::vector<std::string>& ownKeys)
{
    std::vector<std::string> known{"type", "enabled", "writeInterval"};
    known.insert(known.end(), ownKeys.begin(), ownKeys.end());
    dict.checkKnownKeys(known);
    return dict;
}

double readWriteInterval(const Dictionary& dict)
{
    if (!dict.found("writeInterval")) return 0.0;
    const double interval = dict.get<double>("writeInterval");
    if (!(interval > 0.0) || !std::isfinite(interval))
        dict.fail(dict.entry("writeInterval").line,
                  "writeInterval of function object '" + dict.path() + "' must be a positive time [s]");
    return interval;
}

} // namespace sph
