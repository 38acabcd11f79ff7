# libsph/parallel: the ranks of a run (MPI or one rank), the decomposition, particle exchange.
list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/communicator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/decomposition.cpp
  ${CMAKE_CURRENT_LIST_DIR}/particleExchange.cpp
  ${CMAKE_CURRENT_LIST_DIR}/idOrder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rankErrors.cpp
)
