# Tank motion laws (heave, table spline, spring-mounted tank) and their coupling to the solver.
sph_test(motionTests SOURCES motionLawTests.cpp LIBS sphNumerics)
sph_test(motionPhysicsTests SOURCES springTankPhysicsTests.cpp LIBS sphNumerics LABELS physics)
