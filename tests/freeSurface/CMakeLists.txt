# Unit tests of the free-surface detection pre-pass (docs/theory.md "Free-surface flags and the order in time").
sph_test(freeSurfaceTests SOURCES freeSurfaceTests.cpp LIBS sphNumerics LABELS unit)
