// Errors in the collective parts of a parallel run (docs/parallel.md, "Faults"): a step that one
// rank does alone, or that every rank does on its own data, ends with the same outcome on every
// rank, so that no rank waits in a collective for one that has stopped.
#pragma once
#include "parallel/communicator.hpp"

#include <functional>

namespace sph {

// Runs `body` on rank 0 alone (files of the case: the lock, the staging folder, the summary); an
// error there is raised on every rank with rank 0's message.
void onFirstRank(const Communicator& comm, const std::function<void()>& body);

// Runs `body` on every rank (no collective inside it); when it fails on any rank, every rank raises
// the error of the lowest failing rank, with "rank r: " before its message when there are several.
void onEveryRank(const Communicator& comm, const std::function<void()>& body);

} // namespace sph
