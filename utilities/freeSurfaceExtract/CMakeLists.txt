add_executable(freeSurfaceExtract freeSurfaceExtract.cpp)
target_link_libraries(freeSurfaceExtract PRIVATE sph)
install(TARGETS freeSurfaceExtract RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
