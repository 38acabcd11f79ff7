# The CTest suite: Catch2 v2 binaries, one per area, labels unit / physics / app.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(sphTestMain STATIC testMain.cpp)
target_link_libraries(sphTestMain PUBLIC Catch2::Catch2)

# sph_test(name SOURCES ... LIBS ... LABELS ...): one Catch2 binary, each TEST_CASE a CTest test.
function(sph_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(${name} PRIVATE sphTestMain ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SPH_BINARY_DIR="${PROJECT_BINARY_DIR}")
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  # --warn NoTests: a CTest entry whose name Catch cannot match (CMake cuts a name at ';') fails
  # instead of passing with no test run.
  catch_discover_tests(${name}
    TEST_PREFIX "${name}: "
    EXTRA_ARGS --warn NoTests
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "OMP_NUM_THREADS=1")
  if(SPH_SANITIZE)
    sph_sanitized_tests(${name} "${T_LABELS}")
  endif()
endfunction()

# In a sanitized build every test also gets the label `sanitize` and the sanitizer runtime
# options. catch_discover_tests passes PROPERTIES on as a flat list, which cannot carry a
# list-valued LABELS or ENVIRONMENT, so they are set by a file CTest reads after the
# discovered tests (and their list ${name}_TESTS; unset when the binary was not built).
function(sph_sanitized_tests name labels)
  sph_sanitizer_environment(env)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/${name}_sanitize.cmake)
  file(WRITE ${file} "if(${name}_TESTS)\n"
                     "  set_tests_properties(\${${name}_TESTS} PROPERTIES\n"
                     "    LABELS [==[${labels};sanitize]==]\n"
                     "    ENVIRONMENT [==[OMP_NUM_THREADS=1;${env}]==])\n"
                     "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})
endfunction()

foreach(area layers core dictionary case io kernel neighbour setup operators freeSurface solver motion deltaStar riemann energy functionObjects apps utilities faults badInput)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# `cmake --install build --prefix P` puts every application in P/bin, runnable from there.
add_test(NAME "install: applications in prefix/bin run"
  COMMAND sh -c "rm -rf '${CMAKE_BINARY_DIR}/testInstall' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --prefix '${CMAKE_BINARY_DIR}/testInstall' > /dev/null && for app in caseSetup sphFoam vorticityField freeSurfaceExtract energyBudget; do '${CMAKE_BINARY_DIR}/testInstall/bin/'$app -help > /dev/null || exit 1; done")
set_tests_properties("install: applications in prefix/bin run" PROPERTIES LABELS app)
if(SPH_SANITIZE)
  sph_sanitizer_environment(env)
  set_tests_properties("install: applications in prefix/bin run" PROPERTIES LABELS "app;sanitize" ENVIRONMENT "${env}")
endif()
