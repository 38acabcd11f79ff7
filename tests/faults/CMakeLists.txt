# sphFoam killed (SIGKILL) or stopped (SIGINT, SIGTERM) at chosen moments, run as a child process.
sph_test(faultTests SOURCES killRestartTests.cpp stopSignalTests.cpp caseLockTests.cpp fullDiskTests.cpp toolProcess.cpp caseState.cpp
         faultCase.cpp
         ${PROJECT_SOURCE_DIR}/tests/apps/runTool.cpp LIBS sph LABELS app)
target_include_directories(faultTests PRIVATE ${PROJECT_SOURCE_DIR}/tests/apps)
target_compile_definitions(faultTests PRIVATE SPH_BIN_DIR="$<TARGET_FILE_DIR:sphFoam>")
add_dependencies(faultTests caseSetup sphFoam)
