#include "models/shiftingSettingsReader.hpp"

namespace sph {

ShiftingSettings readShiftingSettings(const Dictionary& schemes)
{
    ShiftingSettings shifting;
    if (schemes.found("shifting")) {
        const Dictionary& d = schemes.subDict("shifting");
        d.checkKnownKeys({"R", "n", "lengthOverH"});
        shifting.R = d.getOrDefault<double>("R", shifting.R);
        shifting.n = d.getOrDefault<double>("n", shifting.n);
        shifting.lengthOverH = d.getOrDefault<double>("lengthOverH", shifting.lengthOverH);
    }
    return shifting;
}

} // namespace sph
