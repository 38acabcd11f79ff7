# Unit tests of the cell-linked list and of the particle reordering.
sph_test(neighbourTests SOURCES neighbourTests.cpp reorderTests.cpp LIBS sphNumerics LABELS unit)
