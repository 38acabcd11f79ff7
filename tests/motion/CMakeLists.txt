# Tank motion laws (heave, table spline, spring-mounted tank) and their coupling to the solver.
sph_test(motionTests SOURCES motionLawTests.cpp LIBS sphCore)
sph_test(motionPhysicsTests SOURCES springTankPhysicsTests.cpp LIBS sphCore LABELS physics)
