# Tests of the delta*-SPH model: unit tests of its terms and pre-passes, physics tests with FluidSolver.
sph_test(deltaStarTests SOURCES deltaStarTermTests.cpp LIBS sphNumerics LABELS unit)
sph_test(deltaStarPhysicsTests SOURCES deltaStarPhysicsTests.cpp LIBS sphNumerics LABELS physics)
