#include "models/shiftingSettingsReader.hpp"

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
        if (shifting.Uref < 0.0) d.fail(d.entry("Uref").line, "'Uref' must be non-negative");
    }
    return shifting;
}

} // namespace sph
