list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/runDictionaries.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runLog.cpp
  ${CMAKE_CURRENT_LIST_DIR}/runSummary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/solverRun.cpp
  ${CMAKE_CURRENT_LIST_DIR}/solverSetupOfCase.cpp
  ${CMAKE_CURRENT_LIST_DIR}/startState.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stopSignals.cpp
  ${CMAKE_CURRENT_LIST_DIR}/postProcessCase.cpp
)
