// The run summary sphFoam writes at the end of every run, finished, stopped or failed:
// postProcessing/solverPerformance/<startTime>/runSummary.json, one JSON object, for scripts
// (the bench studies read it instead of the log's "End:" line). Keys: application, version,
// model, dimension, fluidParticles, wallParticles, threads (per rank), ranks (MPI), status (finished | stopped |
// failed), signal, startTime, startStep, endTime, time, step, steps, wallTime [s], writes and
// writeTime [s] (the time folders written, and the wall time they took, within wallTime),
// stepsPerSecond, particleStepsPerSecond, usPerParticlePerStage, guardCorrections,
// guardEnergy [J], lastTimeFolder.
#pragma once
#include "case/caseDirectory.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace sph {

struct RunSummary {
    std::string model;
    int dimension = 2;
    std::size_t fluidParticles = 0, wallParticles = 0;
    int threads = 1;
    int ranks = 1;
    std::string status = "finished";
    int signal = 0;
    double startTime = 0.0, endTime = 0.0, time = 0.0;
    std::int64_t startStep = 0, step = 0, steps = 0;
    double wallTime = 0.0;
    std::int64_t writes = 0;
    double writeTime = 0.0;
    std::int64_t guardCorrections = 0;
    double guardKinetic = 0.0, guardPotential = 0.0;
    std::string lastTimeFolder;

    // wall time / (4 RK stages x steps x fluid particles), in microseconds.
    [[nodiscard]] double usPerParticleStage() const;
};

// The file of a run that started at `startTime`.
[[nodiscard]] std::filesystem::path runSummaryPath(const CaseDirectory& caseDir, double startTime);

// Written atomically; throws sph::Error naming the file when it cannot be written.
void writeRunSummary(const CaseDirectory& caseDir, const RunSummary& summary);

} // namespace sph
