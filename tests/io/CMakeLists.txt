# Tests of the io part of libsph: HDF5 particle files, .vtp and .pvd output.
sph_test(ioTests
  SOURCES particleFileTests.cpp particleFileErrorTests.cpp extraDatasetTests.cpp vtkOutputTests.cpp stagedFolderTests.cpp
  LIBS sph
  LABELS unit)
# The tests read files back through HDF5 and VTK directly, not only through libsph.
target_link_libraries(ioTests PRIVATE hdf5::hdf5 ${VTK_LIBRARIES})
