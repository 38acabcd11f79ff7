// CellList<2> and CellList<3> compiled once, here: the cell build and the candidate recording then
// have one code layout, whatever the files that use them (their timing no longer moves with the
// layout of the solver's object file: an unrelated change to it once cost the candidate recording
// a doubling of its time on the anchor dam break, with the same instructions).
#include "neighbour/cellList.hpp"

namespace sph {

template class CellList<2>;
template class CellList<3>;

} // namespace sph
