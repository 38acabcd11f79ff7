# Unit tests of the Wendland C2 kernel.
sph_test(kernelTests SOURCES kernelTests.cpp LIBS sphNumerics LABELS unit)
