sph_test(appTests SOURCES caseSetupAppTests.cpp sphFoamAppTests.cpp energyBudgetAppTests.cpp caseDescriptionAppTests.cpp
         runTool.cpp LIBS sph hdf5::hdf5 LABELS app)
target_compile_definitions(appTests PRIVATE SPH_BIN_DIR="$<TARGET_FILE_DIR:caseSetup>")
add_dependencies(appTests caseSetup)
add_dependencies(appTests sphFoam)
add_dependencies(appTests energyBudget)
add_dependencies(appTests vorticityField freeSurfaceExtract)

# Data flows one way: system/caseSetupDict is caseSetup's input alone; the solver and the
# utilities read the case from the time folders (core/caseDescription.hpp).
add_test(NAME "house: only caseSetup reads system/caseSetupDict"
  COMMAND sh -c "found=$(grep -rln caseSetupDict libsph solvers utilities | grep -v -e '^libsph/setup/' -e '^utilities/caseSetup/'); if [ -n \"$found\" ]; then echo \"caseSetupDict named outside caseSetup's path: $found\"; exit 1; fi"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("house: only caseSetup reads system/caseSetupDict" PROPERTIES LABELS unit)
