list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/wallFill.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wallVelocity.cpp
)
