list(APPEND SPH_CORE_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/setupSettings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lattice.cpp
  ${CMAKE_CURRENT_LIST_DIR}/initialFields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/initialState.cpp
  ${CMAKE_CURRENT_LIST_DIR}/caseDescriptionOfSetup.cpp
)
