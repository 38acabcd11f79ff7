# libFuzzer targets (SPH_FUZZ, clang only): the dictionary parser and the -set overrides.
# They compile their own copy of the dictionary sources with coverage instrumentation and
# ASan + UBSan, so the rest of the toolkit need not be built. Run them with bench/fuzz/run.sh.

# The sources behind parseDictionary, Dictionary and applyOverrides, as libsph lists them.
function(sph_fuzzed_sources out)
  set(SPH_CORE_SOURCES)
  include(${PROJECT_SOURCE_DIR}/libsph/core/sources.cmake)
  include(${PROJECT_SOURCE_DIR}/libsph/dictionary/sources.cmake)
  set(${out} ${SPH_CORE_SOURCES} ${PROJECT_SOURCE_DIR}/libsph/case/overrides.cpp PARENT_SCOPE)
endfunction()

set(SPH_FUZZ_FLAGS -fsanitize=address,undefined,float-cast-overflow
                   -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer -g)

# SPH_FUZZ_COVERAGE: source-based coverage instead, to measure what a corpus reaches
# (bench/fuzz/coverage.sh).
option(SPH_FUZZ_COVERAGE "Instrument the fuzz targets for llvm-cov" OFF)
if(SPH_FUZZ_COVERAGE)
  list(APPEND SPH_FUZZ_FLAGS -fprofile-instr-generate -fcoverage-mapping)
endif()

sph_fuzzed_sources(fuzzedSources)
add_library(sphFuzzed STATIC ${fuzzedSources} exerciseDictionary.cpp fuzzInputs.cpp)
target_include_directories(sphFuzzed PUBLIC ${PROJECT_SOURCE_DIR}/libsph)
target_link_libraries(sphFuzzed PUBLIC Eigen3::Eigen)
target_compile_definitions(sphFuzzed PRIVATE SPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(sphFuzzed PUBLIC ${SPH_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_options(sphFuzzed PUBLIC ${SPH_FUZZ_FLAGS})

foreach(target dictionaryFuzz overridesFuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sphFuzzed)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
