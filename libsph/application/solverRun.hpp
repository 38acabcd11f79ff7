// The run of sphFoam on a case (OpenFOAM-dev foamRun style: main builds this and runs it):
// read the dictionaries and the start time folder, pick dimension and model once, step,
// write time folders and function-object output, report progress, fail loudly.
#pragma once
#include "case/commandLine.hpp"
#include "parallel/communicator.hpp"

namespace sph {

// Returns the exit code: 0 done, 1 failed (the message is printed, the last good state written).
// In a parallel run every rank calls it with the job's communicator.
int runSolver(const CommandLine& commandLine, const Communicator& comm = Communicator::serial());

} // namespace sph
