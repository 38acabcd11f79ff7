sph_test(setupTests SOURCES initialStateTests.cpp setupSettingsTests.cpp LIBS sphNumerics LABELS unit)
