# libsph/io: HDF5 particle files, VTK .vtp/.pvd output (the only folder that sees those libraries).
list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/atomicFile.cpp
  ${CMAKE_CURRENT_LIST_DIR}/durable.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stagedFolder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hdf5Access.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mpiFileAccess.cpp
  ${CMAKE_CURRENT_LIST_DIR}/particleChecks.cpp
  ${CMAKE_CURRENT_LIST_DIR}/caseAttributes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/particleFileWrite.cpp
  ${CMAKE_CURRENT_LIST_DIR}/particleFileRead.cpp
  ${CMAKE_CURRENT_LIST_DIR}/extraDataset.cpp
  ${CMAKE_CURRENT_LIST_DIR}/polyDataFile.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtpWriter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surfaceOutput.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pvdWriter.cpp
)
# Time-folder output
list(APPEND SPH_SOURCES ${CMAKE_CURRENT_LIST_DIR}/timeFolderWriter.cpp)
