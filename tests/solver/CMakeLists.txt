# Small physics tests of FluidSolver: conservation, hydrostatics, failure stop, time step.
sph_test(solverTests SOURCES conservationTests.cpp diffusionStabilityTests.cpp stepControlTests.cpp wallGuardTests.cpp wallVelocityTests.cpp LIBS sphNumerics LABELS physics)
