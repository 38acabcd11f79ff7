list(APPEND SPH_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/diffusionStability.cpp
)
