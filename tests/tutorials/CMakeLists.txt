# Every tutorial's Allrun, unchanged, at a tiny size or a short end time (smokeTest.sh): a broken
# tutorial fails the suite. Each runs on its own copy in the build tree, a few seconds each. The
# knobs are the Allrun's own (N=, DX=, ENDTIME=); a tutorial without a line here stops the
# configure, so none goes untested.
set(knobs_damBreak2D ENDTIME=0.02)
set(knobs_damBreak3D ENDTIME=0.01)
set(knobs_ellipticDrop2D ENDTIME=0.00076)
set(knobs_heaveSloshing2D N=6.25 ENDTIME=0.02)
set(knobs_heaveSloshing3D N=5 ENDTIME=0.005)
set(knobs_hydrostatic2D ENDTIME=0.05)
set(knobs_rotatingPatch2D ENDTIME=0.05)
set(knobs_standingWave2D ENDTIME=0.1)
set(knobs_taylorGreen2D ENDTIME=0.05)

file(GLOB allruns RELATIVE ${PROJECT_SOURCE_DIR}/tutorials ${PROJECT_SOURCE_DIR}/tutorials/*/Allrun)
foreach(allrun ${allruns})
  get_filename_component(tutorial ${allrun} DIRECTORY)
  if(NOT DEFINED knobs_${tutorial})
    message(FATAL_ERROR "tutorials/${tutorial} has no smoke test: give its size in ${CMAKE_CURRENT_LIST_FILE}")
  endif()
  set(name "tutorial: ${tutorial}")
  add_test(NAME ${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smokeTest.sh $<TARGET_FILE_DIR:sphFoam>
            ${PROJECT_SOURCE_DIR}/tutorials/${tutorial} ${CMAKE_CURRENT_BINARY_DIR} ${knobs_${tutorial}})
  sph_script_test_properties(${name})
endforeach()

# The study of tutorials/heaveSloshing2D/Allstudy (the source's Figures 2-4) at a tiny size.
add_test(NAME "tutorial: heaveSloshing2D Allstudy"
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/studyTest.sh $<TARGET_FILE_DIR:sphFoam> ${PROJECT_SOURCE_DIR}/tutorials
          ${CMAKE_CURRENT_BINARY_DIR}/allstudy)
sph_script_test_properties("tutorial: heaveSloshing2D Allstudy")
set_tests_properties("tutorial: heaveSloshing2D Allstudy" PROPERTIES SKIP_RETURN_CODE 77)

# The dam break's Allrun with sphFoam on two MPI ranks (NP=2 ./Allrun, docs/parallel.md); its own
# work folder, so that it does not collide with the serial smoke test.
if(SPH_WITH_MPI)
  add_test(NAME "tutorial: damBreak2D Allrun on 2 MPI ranks (NP=2)"
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/smokeTest.sh $<TARGET_FILE_DIR:sphFoam>
            ${PROJECT_SOURCE_DIR}/tutorials/damBreak2D ${CMAKE_CURRENT_BINARY_DIR}/np2 ENDTIME=0.02 NP=2
            MPIRUN=${MPIEXEC_EXECUTABLE})
  set_tests_properties("tutorial: damBreak2D Allrun on 2 MPI ranks (NP=2)" PROPERTIES LABELS app PROCESSORS 2
    ENVIRONMENT "${SPH_MPI_TEST_ENV}")
endif()
