# Dictionary parser, typed lookup, error messages and -set overrides.
sph_test(dictionaryTests
  SOURCES parserTests.cpp lookupTests.cpp errorTests.cpp overrideTests.cpp scaleTests.cpp
  LIBS sphNumerics
  LABELS unit)

# The fuzz targets' code (tests/fuzz) replaying the saved fuzzRegressions/ inputs.
sph_test(dictionaryFuzzRegressionTests
  SOURCES fuzzRegressionTests.cpp ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzzInputs.cpp
          ${PROJECT_SOURCE_DIR}/tests/fuzz/exerciseDictionary.cpp
  LIBS sphNumerics
  LABELS unit)
target_include_directories(dictionaryFuzzRegressionTests PRIVATE ${PROJECT_SOURCE_DIR}/tests/fuzz)
