add_executable(energyBudget energyBudget.cpp energyLog.cpp referenceEnergy.cpp budget.cpp)
target_link_libraries(energyBudget PRIVATE sph)
target_compile_definitions(energyBudget PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS energyBudget RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
