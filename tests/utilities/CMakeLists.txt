# The post-processing utilities as a user runs them, on small cases the tests write themselves.
sph_test(utilityTests SOURCES vorticityFieldTests.cpp freeSurfaceExtractTests.cpp concurrentUtilitiesTests.cpp utilityCase.cpp
         ${PROJECT_SOURCE_DIR}/tests/apps/runTool.cpp LIBS sph hdf5::hdf5 LABELS app)
target_include_directories(utilityTests PRIVATE ${PROJECT_SOURCE_DIR}/tests/apps)
target_link_libraries(utilityTests PRIVATE hdf5::hdf5 ${VTK_LIBRARIES})
target_compile_definitions(utilityTests PRIVATE SPH_BIN_DIR="$<TARGET_FILE_DIR:caseSetup>")
add_dependencies(utilityTests caseSetup vorticityField freeSurfaceExtract)
