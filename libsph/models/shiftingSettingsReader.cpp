#include "models/shiftingSettingsReader.hpp"

#include <string>

namespace sph {

ShiftingSettings readShiftingSettings(const Dictionary& schemes)
{
    ShiftingSettings shifting;
    if (schemes.found("shifting")) {
        const Dictionary& d = schemes.subDict("shifting");
        d.checkKnownKeys({"R", "n", "lengthOverH", "Uref"});
        shifting.R = d.getOrDefault<double>("R", shifting.R);
        shifting.n = d.getOrDefault<double>("n", shifting.n);
        shifting.lengthOverH = d.getOrDefault<double>("lengthOverH", shifting.lengthOverH);
        shifting.Uref = d.getOrDefault<double>("Uref", shifting.Uref);
        for (const char* key : {"R", "Uref"})
            if (d.found(key) && d.get<double>(key) < 0.0)
                d.fail(d.entry(key).line, "'" + std::string(key) + "' must be non-negative");
        for (const char* key : {"n", "lengthOverH"})
            if (d.found(key) && !(d.get<double>(key) > 0.0))
                d.fail(d.entry(key).line, "'" + std::string(key) + "' must be positive");
    }
    return shifting;
}

} // namespace sph
