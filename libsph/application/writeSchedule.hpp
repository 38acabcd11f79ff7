// When sphFoam writes a time folder: at every multiple of writeInterval and at endTime, by the
// one time-matching rule (case/timeMatch.hpp). The solver lands on each target exactly.
#pragma once
#include "case/timeMatch.hpp"

#include <algorithm>

namespace sph {

class WriteSchedule {
public:
    WriteSchedule(double writeInterval, double endTime) : interval_(writeInterval), endTime_(endTime) {}

    // The next write time after t.
    [[nodiscard]] double next(double t) const { return std::min(endTime_, nextMultiple(t, interval_)); }
    // t has reached endTime.
    [[nodiscard]] bool finished(double t) const { return reached(t, endTime_, endTime_); }

private:
    double interval_, endTime_;
};

} // namespace sph
