# The decomposition and particle exchange (libsph/parallel): one binary, run on one rank without
# MPI and under mpiexec on 2 and 4 ranks (oversubscribed on a 2-core machine).
# The same binaries on one rank without MPI.
if(NOT SPH_WITH_MPI)
  sph_test(parallelTests SOURCES exchangeTests.cpp idOrderTests.cpp LIBS sphNumerics LABELS unit)
  sph_test(parallelIoTests SOURCES collectiveFileTests.cpp LIBS sphIo LABELS unit)
  return()
endif()
add_executable(parallelTests mpiTestMain.cpp exchangeTests.cpp idOrderTests.cpp)
target_link_libraries(parallelTests PRIVATE sphNumerics Catch2::Catch2 MPI::MPI_CXX)
set_target_properties(parallelTests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# One particles.h5 from every rank (libsph/io with parallel HDF5).
add_executable(parallelIoTests mpiTestMain.cpp collectiveFileTests.cpp)
target_link_libraries(parallelIoTests PRIVATE sphIo Catch2::Catch2 MPI::MPI_CXX)
set_target_properties(parallelIoTests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# OpenMPI refuses root (containers, CI) without these, and its shared-memory single copy needs
# ptrace rights a container may not grant (then every large message fails): copy in, copy out.
# One thread per rank.
set(SPH_MPI_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_btl_vader_single_copy_mechanism=none"
    CACHE INTERNAL "environment of the tests run under mpiexec")
foreach(np 1 2 4)
  add_test(NAME "parallel: decomposition and exchange on ${np} ranks"
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:parallelTests>)
  set_tests_properties("parallel: decomposition and exchange on ${np} ranks" PROPERTIES LABELS unit
    ENVIRONMENT "${SPH_MPI_TEST_ENV}" PROCESSORS ${np} TIMEOUT 120)
  add_test(NAME "parallel: one particles.h5 from ${np} ranks"
    COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} $<TARGET_FILE:parallelIoTests>)
  set_tests_properties("parallel: one particles.h5 from ${np} ranks" PROPERTIES LABELS unit
    ENVIRONMENT "${SPH_MPI_TEST_ENV}" PROCESSORS ${np} TIMEOUT 120)
endforeach()

# sphFoam -parallel against the serial run, restart across rank counts, faults.
foreach(check damBreak heave periodic conservation springTank damBreak3D restart faults)
  add_test(NAME "parallel: sphFoam ${check} on several ranks"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/parallelRun.sh $<TARGET_FILE_DIR:sphFoam> ${PROJECT_SOURCE_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/runs ${check})
  set_tests_properties("parallel: sphFoam ${check} on several ranks" PROPERTIES LABELS app
    ENVIRONMENT "${SPH_MPI_TEST_ENV};MPIEXEC=${MPIEXEC_EXECUTABLE}" PROCESSORS 2 TIMEOUT 600)
endforeach()
