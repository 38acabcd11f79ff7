# Tests of the Riemann-SPH models (riemannSPH, rhodSPH): unit tests of the star states, limiters and
# Riemann terms, physics tests with FluidSolver.
sph_test(riemannTests SOURCES riemannTermTests.cpp LIBS sphNumerics LABELS unit)
sph_test(riemannPhysicsTests SOURCES riemannPhysicsTests.cpp LIBS sphNumerics LABELS physics)
