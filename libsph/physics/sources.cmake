list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/fluidProperties.cpp
  ${CMAKE_CURRENT_LIST_DIR}/motionSettings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tankMotion.cpp
  ${CMAKE_CURRENT_LIST_DIR}/motionTable.cpp
  ${CMAKE_CURRENT_LIST_DIR}/springMountedTank.cpp
)
