sph_test(caseTests SOURCES timeNameTests.cpp timeSelectionTests.cpp commandLineTests.cpp overrideTests.cpp
         LIBS sphNumerics LABELS unit)
