list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/diffusionStability.cpp
)
