# Unit tests of the free-surface detection pre-pass (numerics.md section 6).
sph_test(freeSurfaceTests SOURCES freeSurfaceTests.cpp LIBS sphNumerics LABELS unit)
