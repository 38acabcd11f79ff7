# Unit tests of the function objects (probes, conservation, energy, front), their .dat files and factory.
sph_test(functionObjectTests
  SOURCES datFileTests.cpp probesTests.cpp balanceTests.cpp factoryTests.cpp
  LIBS sphNumerics
  LABELS unit)
