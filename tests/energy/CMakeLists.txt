# The energy budget: the powers of each term against hand sums, the enstrophy of a rigid rotation,
# and the closure of the balance (explicit Q_N against the residual) in short runs of each model.
sph_test(energyTests SOURCES energyPowerTests.cpp LIBS sphNumerics LABELS unit)
sph_test(energyClosureTests SOURCES energyClosureTests.cpp LIBS sphNumerics LABELS physics)
