// Comparing two case descriptions (caseDescription.hpp).
#include "core/caseDescription.hpp"

#include "core/error.hpp"

#include <sstream>

namespace sph {

std::string geometryDifference(const CaseDescription& a, const CaseDescription& b)
{
    std::ostringstream os;
    os.precision(12);
    if (a.dimension != b.dimension) {
        os << "dimension " << a.dimension << " against " << b.dimension;
    } else if (a.dx != b.dx) {
        os << "dx " << a.dx << " against " << b.dx;
    } else if (a.domainMin != b.domainMin || a.domainMax != b.domainMax) {
        os << "the domain";
    } else if (a.periodic != b.periodic) {
        os << "the periodic axes";
    } else if (a.wallLayers != b.wallLayers || a.wallFaces != b.wallFaces) {
        os << "the walls (" << a.wallLayers << " against " << b.wallLayers << " layers)";
    }
    return os.str();
}

const CaseDescription& requireCaseDescription(const std::optional<CaseDescription>& description,
                                              const std::string& file)
{
    if (!description)
        throw Error(file + ": no case description (attribute 'caseFormat'): the file was written before time folders "
                           "described their case; run `caseSetup -upgrade` on the case to add it to every time folder "
                           "(with the -set options the set-up had), or rerun caseSetup");
    return *description;
}

} // namespace sph
