list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/datFile.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sampleSchedule.cpp
  ${CMAKE_CURRENT_LIST_DIR}/probes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/conservation.cpp
  ${CMAKE_CURRENT_LIST_DIR}/energy.cpp
  ${CMAKE_CURRENT_LIST_DIR}/energyPowers.cpp
  ${CMAKE_CURRENT_LIST_DIR}/front.cpp
  ${CMAKE_CURRENT_LIST_DIR}/functionObjectFactory.cpp
)
