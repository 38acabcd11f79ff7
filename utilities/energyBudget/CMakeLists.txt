add_executable(energyBudget energyBudget.cpp energyLog.cpp referenceEnergy.cpp budget.cpp)
target_link_libraries(energyBudget PRIVATE sph)
install(TARGETS energyBudget RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
