# SPH_SANITIZE: AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer on every
# target (libsph, the applications, the tests). UBSan halts on the first report, so a finding
# fails the test that triggered it. float-cast-overflow is added explicitly: GCC's
# -fsanitize=undefined leaves it out, and converting an out-of-range double to an integer is UB.
# The sanitized build's tests carry the CTest label `sanitize`; tests/CMakeLists.txt gives them
# the runtime options below (sph_sanitizer_environment).
option(SPH_SANITIZE "Build everything with -fsanitize=address,undefined (see etc/sanitizeTests)" OFF)

if(SPH_SANITIZE)
  set(SPH_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=undefined,float-cast-overflow
                         -fno-omit-frame-pointer)
  add_compile_options(${SPH_SANITIZE_FLAGS})
  add_link_options(${SPH_SANITIZE_FLAGS})
  # The instrumentation makes GCC's -Wmaybe-uninitialized report false positives (its manual,
  # -fsanitize=address: "sanitizers tend to increase the rate of false positive warnings, most
  # notably those around -Wmaybe-uninitialized"); here in libstdc++'s <regex> inside Catch2's
  # main. The unsanitized builds keep the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  message(STATUS "sphFoam: sanitized build (${SPH_SANITIZE_FLAGS})")
endif()

# The runtime options of a sanitized test (a CMake list for the ENVIRONMENT test property):
# stop at the first error with a stack, check static initialisation order and stack use after
# return, report leaks, and read the leak suppressions kept (and justified) in etc/sanitizers/lsan.supp,
# or in the file of etc/sanitizers named by the optional second argument.
function(sph_sanitizer_environment out)
  set(suppressions lsan.supp)
  if(ARGC GREATER 1)
    set(suppressions ${ARGV1})
  endif()
  set(${out}
    "ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/etc/sanitizers/${suppressions}:print_suppressions=0"
    PARENT_SCOPE)
endfunction()
