# The layers of libsph/layers.txt (docs/architecture.md): every include checked against the table,
# and the build's include roots shown to refuse a wrong one.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME "layers: every include follows libsph/layers.txt"
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/checkLayers.py ${PROJECT_SOURCE_DIR})
set_tests_properties("layers: every include follows libsph/layers.txt" PROPERTIES LABELS unit)

# terms/ compiled on its own include roots (as libsph/CMakeLists.txt builds it) does not find io/.
add_test(NAME "layers: the build refuses terms/ including io/"
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_BINARY_DIR}/libsph/layers/terms
          -x c++ ${CMAKE_CURRENT_SOURCE_DIR}/termsIncludingIo.cpp)
set_tests_properties("layers: the build refuses terms/ including io/" PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "io/particleFile.hpp: No such file")

# MPI is seen by libsph/parallel/communicator.cpp alone (docs/architecture.md): the numerics compile
# the same with and without it.
add_test(NAME "layers: only parallel/communicator.cpp includes mpi.h"
  COMMAND sh -c "found=$(grep -rlE '#[[:space:]]*include[[:space:]]*<mpi' libsph solvers utilities | grep -v '^libsph/parallel/communicator.cpp$'); if [ -n \"$found\" ]; then echo \"mpi.h included outside libsph/parallel/communicator.cpp: $found\"; exit 1; fi"
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties("layers: only parallel/communicator.cpp includes mpi.h" PROPERTIES LABELS unit)
