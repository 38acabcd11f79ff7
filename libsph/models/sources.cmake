list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/schemeSettings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/modelRegistry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lesSettings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/riemannSettings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/riemannModels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/deltaModels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shiftingSettingsReader.cpp
)
