add_executable(vorticityField vorticityField.cpp)
target_link_libraries(vorticityField PRIVATE sph)
install(TARGETS vorticityField RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
