list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/renormalisation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shiftingVelocity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/freeSurface.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vorticity.cpp
  ${CMAKE_CURRENT_LIST_DIR}/colourFunction.cpp
  ${CMAKE_CURRENT_LIST_DIR}/surfaceMesh.cpp
)
