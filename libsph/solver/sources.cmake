list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/controlSettings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fluidSolver.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rankDistribution.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stagePreparation.cpp
)
