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

# Properties of a test that is a script running the applications: label app, one thread, and in
# a sanitized build the label sanitize and the sanitizer runtime options.
function(sph_script_test_properties name)
  set_tests_properties(${name} PROPERTIES LABELS app ENVIRONMENT "OMP_NUM_THREADS=1")
  if(SPH_SANITIZE)
    sph_sanitizer_environment(env)
    set_tests_properties(${name} PROPERTIES LABELS "app;sanitize" ENVIRONMENT "OMP_NUM_THREADS=1;${env}")
  endif()
endfunction()

foreach(area layers core dictionary case io kernel neighbour parallel setup operators freeSurface solver motion deltaStar riemann energy functionObjects apps utilities faults badInput
             tutorials install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The documentation: every table equals its CSV (bench/results/renderTables.py), every figure under
# docs/ is shown by a page, no page names a missing image, and no file under docs/ exceeds 40 KB.
add_test(NAME "docs: tables match their CSVs, figures referenced, files under 40 KB"
  COMMAND sh -c "'${PROJECT_SOURCE_DIR}/etc/python' bench/results/renderTables.py --check || exit 1; big=$(find docs -type f -size +40000c); if [ -n \"$big\" ]; then echo \"over 40 KB: $big\"; exit 1; fi"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("docs: tables match their CSVs, figures referenced, files under 40 KB" PROPERTIES LABELS unit)
