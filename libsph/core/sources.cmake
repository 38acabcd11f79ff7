list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/caseDescription.cpp
  ${CMAKE_CURRENT_LIST_DIR}/error.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lattice.cpp
)
