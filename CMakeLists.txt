# sphFoam: weakly-compressible SPH toolkit (libsph + applications)
cmake_minimum_required(VERSION 3.20)
project(sphFoam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SPH_WITH_OPENMP "Parallelise particle loops with OpenMP" ON)
option(SPH_NATIVE "Compile with -march=native (not portable)" OFF)
option(SPH_BUILD_TESTS "Build the Catch2 test suite" ON)
# sphFoam -parallel: MPI ranks (Debian's OpenMPI), each with its OpenMP threads (docs/parallel.md).
option(SPH_WITH_MPI "Build the MPI run (sphFoam -parallel) with OpenMPI" ON)
include(cmake/sanitize.cmake)
# libFuzzer targets for the dictionary parser (tests/fuzz, bench/fuzz/run.sh); clang only.
option(SPH_FUZZ "Build the libFuzzer targets of the dictionary parser (needs clang++)" OFF)
if(SPH_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPH_FUZZ needs libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12's -Wrestrict reports std::string concatenations inside libstdc++ (char_traits.h) as
# overlapping memcpy at -O2/-O3: a known false positive (GCC bug 105329, fixed in GCC 13).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
# std::sqrt and friends need not set errno: lets the compiler use the plain instructions.
add_compile_options(-fno-math-errno)
if(SPH_NATIVE)
  add_compile_options(-march=native)
  # GCC 12.1-12.2 reports its own AVX-512 intrinsics (avx512fintrin.h, _mm512_undefined_*, which
  # Eigen uses) as "may be used uninitialized" on machines with AVX-512: GCC bug 105593.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 12.3)
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(SPH_WITH_MPI)
  # MPI first: the parallel HDF5 library (libhdf5-openmpi-dev) writes one particles.h5 from every
  # rank through MPI-IO, and its hdf5.h includes mpi.h.
  find_package(MPI REQUIRED COMPONENTS C CXX)
  set(HDF5_PREFER_PARALLEL TRUE)
endif()
# A build folder configured before with the other HDF5 (serial h5cc, parallel h5pcc): found afresh.
if((SPH_WITH_MPI AND HDF5_C_COMPILER_EXECUTABLE MATCHES "h5cc$") OR
   (NOT SPH_WITH_MPI AND HDF5_C_COMPILER_EXECUTABLE MATCHES "h5pcc$"))
  get_cmake_property(cachedVariables CACHE_VARIABLES)
  foreach(v IN LISTS cachedVariables)
    if(v MATCHES "^HDF5_C_")
      unset(${v} CACHE)
    endif()
  endforeach()
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
if(SPH_WITH_MPI)
  if(NOT HDF5_IS_PARALLEL)
    message(FATAL_ERROR "SPH_WITH_MPI needs the parallel HDF5 library (Debian: libhdf5-openmpi-dev), "
                        "found a serial one: install it, or configure with -DSPH_WITH_MPI=OFF")
  endif()
  set_property(TARGET hdf5::hdf5 APPEND PROPERTY INTERFACE_LINK_LIBRARIES MPI::MPI_C)
endif()
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersCore IOXML)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(muparser REQUIRED)
if(SPH_WITH_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")   # relocatable: cmake --install --prefix P
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

add_subdirectory(libsph)
add_subdirectory(solvers)
add_subdirectory(utilities)

if(SPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The etc folder (RunFunctions, plot scripts, python, reference data) in P/share/sphFoam/etc and
# sphFoamEtc, which prints it, in P/bin: the applications and tutorials find it from their own
# location, never from the source tree. The scripts that build from a checkout stay out.
install(DIRECTORY etc/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sphFoam/etc USE_SOURCE_PERMISSIONS
        PATTERN build EXCLUDE PATTERN sanitizeTests EXCLUDE PATTERN sanitizers EXCLUDE
        PATTERN installDependencies EXCLUDE PATTERN sphFoamEtc EXCLUDE)
install(PROGRAMS etc/sphFoamEtc DESTINATION ${CMAKE_INSTALL_BINDIR})
# The build tree has the same layout, so one lookup rule serves both: build/bin/sphFoamEtc and
# build/share/sphFoam/etc, a link to etc/ (edits to the scripts apply without a rebuild).
configure_file(etc/sphFoamEtc ${PROJECT_BINARY_DIR}/bin/sphFoamEtc COPYONLY)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/sphFoam)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/etc ${PROJECT_BINARY_DIR}/share/sphFoam/etc SYMBOLIC)
