// Where a run starts: the time folder (latestTime or startTime), its state and the case it
// describes, checked against the set-up in 0/ so that a folder of another case is refused.
#pragma once
#include "case/caseDirectory.hpp"
#include "case/timeFolders.hpp"
#include "core/caseDescription.hpp"
#include "core/particleSet.hpp"
#include "parallel/communicator.hpp"
#include "solver/controlSettings.hpp"

namespace sph {

// The folder to start from: the latest one, or the one at startTime. A time folder is complete
// or absent when sphFoam writes it (io/stagedFolder.hpp), so one without particles.h5 was made
// or damaged by hand: it stops the run rather than being passed over.
[[nodiscard]] TimeFolder startFolder(const CaseDirectory& caseDir, const ControlSettings& control);

// The dimension of the start folder's state, after checking that its case description exists
// and describes the same case as 0/particles.h5 (when the start is a later folder).
[[nodiscard]] int startDimension(const CaseDirectory& caseDir, const TimeFolder& start);

// Refuses, before anything is allocated, a start whose particles (counted in the file's header)
// need more memory than the process may take (setup/initialState.hpp: runBytesPerParticle at
// h/dx `hdx`, availableMemoryBytes): one sph::Error naming the file, the count and the sizes. In a
// parallel run the machine holds its ranks' shares: ranksOnThisNode / size of the particles.
void refuseOversizedStart(const TimeFolder& start, double hdx, const Communicator& comm = Communicator::serial());

template <int D> struct StartState {
    StateInfo info;
    ParticleSet<D> particles;
    CaseDescription description;
};

// The start state; in a parallel run each rank's share of it, its block of the file's rows (rank r
// of P: rows [r N / P, (r + 1) N / P)), checked like a whole file (an id held twice anywhere is
// found). Collective: an error of any rank is raised on every rank.
template <int D>
[[nodiscard]] StartState<D> readStartState(const TimeFolder& start, const Communicator& comm = Communicator::serial());

} // namespace sph
