# The OpenFOAM-syntax dictionary: tokenizer, parser, typed lookup, overrides, suggestions.
list(APPEND SPH_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/tokenizer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/format.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dictionary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dictionaryAccess.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dictionaryLookup.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dictionarySet.cpp
  ${CMAKE_CURRENT_LIST_DIR}/editDistance.cpp
)
