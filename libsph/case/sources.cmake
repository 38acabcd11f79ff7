list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/timeName.cpp
  ${CMAKE_CURRENT_LIST_DIR}/timeFolders.cpp
  ${CMAKE_CURRENT_LIST_DIR}/commandLine.cpp
  ${CMAKE_CURRENT_LIST_DIR}/overrides.cpp
  ${CMAKE_CURRENT_LIST_DIR}/caseDirectory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/caseLock.cpp
  ${CMAKE_CURRENT_LIST_DIR}/timeFolderLock.cpp
  ${CMAKE_CURRENT_LIST_DIR}/applicationMain.cpp
)
