// sphFoam: the weakly-compressible SPH solver. Reads the case, picks dimension and model once,
// steps with RK4 and writes time folders, function-object output and the .pvd.
// `mpirun -np N sphFoam -parallel` runs it on N ranks (docs/parallel.md).
#include "application/solverRun.hpp"
#include "case/applicationMain.hpp"
#include "functionObjects/datFile.hpp"
#include "parallel/communicator.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <thread>

int main(int argc, char** argv)
{
    std::optional<sph::MpiSession> mpi;
    return sph::guardedMain("sphFoam", [&] {
        sph::CommandLine cl("sphFoam",
                            "Weakly-compressible SPH solver (standardSPH, deltaSPH, ...): runs the case from its\n"
                            "latest time folder (or startTime) to endTime, writing every writeInterval.",
                            {.timeSelection = false, .noVTK = true, .parallel = true});
        if (!cl.parse(argc, argv)) return 0;
        if (!cl.parallel()) return sph::runSolver(cl);
        mpi.emplace(argc, argv);
        const sph::Communicator comm = sph::Communicator::world();
        if (comm.rank() != 0) {
            // Rank 0 speaks for the run and writes the case; the others stay quiet.
            if (!std::freopen("/dev/null", "w", stdout)) std::cerr << "sphFoam: rank " << comm.rank() << ": cannot silence stdout\n";
            sph::DatFile::setQuietProcess(true);
        }
        try {
            return sph::runSolver(cl, comm);
        } catch (const std::exception& e) {
            // An error every rank raises is printed once, by rank 0, which ends the job; an error
            // of one rank alone is printed by it with its rank. Either way every rank stops.
            if (comm.rank() != 0) std::this_thread::sleep_for(std::chrono::seconds(2));
            std::cerr << "sphFoam: error" << (comm.rank() != 0 ? " on rank " + std::to_string(comm.rank()) : "")
                      << ": " << e.what() << std::endl;
            comm.abort(1);
        }
    });
}
