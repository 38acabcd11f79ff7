# The bad-input table: every application on malformed and hostile input. badInput.table lists
# the rows; each becomes its own CTest test "badInput: <name>" run by badInputCase.
add_executable(badInputCase badInputCase.cpp inputTable.cpp caseBreakers.cpp folderSnapshot.cpp)
target_link_libraries(badInputCase PRIVATE hdf5::hdf5)
set_target_properties(badInputCase PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(badInputCase PRIVATE
  SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPH_BIN_DIR="$<TARGET_FILE_DIR:caseSetup>")
add_dependencies(badInputCase caseSetup sphFoam vorticityField freeSurfaceExtract energyBudget)

set(table ${CMAKE_CURRENT_SOURCE_DIR}/badInput.table)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${table})
file(READ ${table} text)
# Row names only (the first field): the rest of a row may hold ';', which CMake lists split on.
string(REGEX MATCHALL "(^|\n)[A-Za-z][A-Za-z0-9_.-]*[ \t]*\\|" heads "${text}")
set(bases ${CMAKE_CURRENT_BINARY_DIR}/bases)
# In a sanitized build the applications run under the sanitizers too (the environment passes on to
# them); a report is a second stderr line and a wrong exit code, so the row fails.
# VTK's XML writer leaks when a write fails part-way (etc/sanitizers/lsan-vtkFailedWrite.supp):
# the disk-full rows alone get that suppression.
set(labels app)
set(environment OMP_NUM_THREADS=1)
set(failedWriteEnvironment OMP_NUM_THREADS=1)
if(SPH_SANITIZE)
  set(labels "app;sanitize")
  sph_sanitizer_environment(env)
  list(APPEND environment ${env})
  sph_sanitizer_environment(env lsan-vtkFailedWrite.supp)
  list(APPEND failedWriteEnvironment ${env})
endif()
add_test(NAME "badInput: prepare" COMMAND badInputCase ${table} --prepare ${bases})
set_tests_properties("badInput: prepare" PROPERTIES LABELS "${labels}" FIXTURES_SETUP badInputBases
                     ENVIRONMENT "${environment}")
foreach(head IN LISTS heads)
  string(REGEX REPLACE "[\n \t|]" "" name "${head}")
  add_test(NAME "badInput: ${name}" COMMAND badInputCase ${table} ${name} ${bases})
  set(rowEnvironment ${environment})
  if(name MATCHES "diskFull$")
    set(rowEnvironment ${failedWriteEnvironment})
  endif()
  set_tests_properties("badInput: ${name}" PROPERTIES LABELS "${labels}" SKIP_RETURN_CODE 77
                       FIXTURES_REQUIRED badInputBases ENVIRONMENT "${rowEnvironment}")
endforeach()
