# `cmake --install` into a fresh prefix, then the prefix alone: no installed file names the
# source or build tree, every application runs, and a tutorial copied elsewhere runs end to end
# with only the prefix on PATH (also with the source tree hidden, where a mount namespace is
# allowed). installTest.sh says how.
# Not in a sanitized build: instrumented binaries carry their source file names, and the leak
# suppressions they need are read from the source tree.
if(NOT SPH_SANITIZE)
  set(name "install: prefix works away from the source tree")
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installTest.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  sph_script_test_properties(${name})
else()
  # There, as before: every installed application runs (-help), with the sanitizer options.
  set(name "install: applications in prefix/bin run")
  set(prefix ${PROJECT_BINARY_DIR}/testInstall)
  add_test(NAME ${name}
    COMMAND sh -c "rm -rf '${prefix}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${prefix}' > /dev/null && for app in caseSetup sphFoam vorticityField freeSurfaceExtract energyBudget; do '${prefix}/bin/'$app -help > /dev/null || exit 1; done")
  sph_script_test_properties(${name})
endif()

# etc/installDependencies with a fake dpkg-query and apt-get: the ParaView conflict is one line,
# not a failure inside apt.
set(name "install: installDependencies names the ParaView conflict")
add_test(NAME ${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installDependenciesTest.sh ${PROJECT_SOURCE_DIR}/etc)
sph_script_test_properties(${name})
