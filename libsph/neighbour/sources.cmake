# libsph/neighbour: the cell list (compiled once for 2D and 3D), the case's cells, reordering.
list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/cellList.cpp
)
