list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/setupSettings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/initialFields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/initialState.cpp
  ${CMAKE_CURRENT_LIST_DIR}/caseDescriptionOfSetup.cpp
)
