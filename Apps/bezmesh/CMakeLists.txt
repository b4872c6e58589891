# SPDX-License-Identifier: BSD-3-Clause
# bezmesh: a simulation from the shell (see bezmesh.cxx and --help).
find_package(VTK REQUIRED COMPONENTS IOXML IOLegacy)
add_executable(bezmesh bezmesh.cxx Options.cxx Progress.cxx Restart.cxx SavedState.cxx Setup.cxx)
target_link_libraries(bezmesh
  PRIVATE bezmesh_outputs Bezmesh::Filters bezmesh_kernel VTK::IOXML VTK::IOLegacy)
target_compile_options(bezmesh PRIVATE ${bezmesh_warning_flags})

# Installed in <prefix>/bin; its RPATH finds the module's library in <prefix>/<libdir>
# wherever the prefix is moved.
file(RELATIVE_PATH bezmesh_bin_to_lib
  "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(bezmesh PROPERTIES INSTALL_RPATH "$ORIGIN/${bezmesh_bin_to_lib}")
install(TARGETS bezmesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT runtime)

if(BUILD_TESTING)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/Testing")
  set(check "${CMAKE_CURRENT_SOURCE_DIR}/Testing")
  # --help exits 0 and documents every option of the table in Options.cxx with its default.
  add_test(NAME App.bezmesh.Help
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:bezmesh>
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/Options.cxx -P ${check}/CheckHelp.cmake)
  # The restart's reading of a frame: a frame of bezmesh read back, faulty ones refused.
  add_executable(TestSavedState Testing/TestSavedState.cxx SavedState.cxx)
  target_include_directories(TestSavedState PRIVATE
    "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/Testing/Cxx")
  target_link_libraries(TestSavedState
    PRIVATE Bezmesh::Filters bezmesh_kernel VTK::IOXML VTK::TestingCore)
  target_compile_options(TestSavedState PRIVATE ${bezmesh_warning_flags})
  add_test(NAME App.bezmesh.SavedState
    COMMAND TestSavedState "${PROJECT_SOURCE_DIR}/Testing/Fuzz/Restart/frames/circle_step3.vtu"
            "${CMAKE_CURRENT_SOURCE_DIR}/Testing/frames")
  # A short run: the frames, a valid .pvd listing them, the CSV header and rows.
  add_test(NAME App.bezmesh.ShortRun
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:bezmesh> -DOUTPUT=${out}/short
            -P ${check}/CheckShortRun.cmake)
  # Bad input: a message on stderr and a non-zero exit.
  add_test(NAME App.bezmesh.BadInput
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:bezmesh> -DOUTPUT=${out}/bad
            -P ${check}/CheckBadInput.cmake)
  # Input refused at once: one line, the documented exit status, nothing written.
  foreach(case EndBeforeStart SizeOverBudget NonFiniteFlow)
    add_test(NAME App.bezmesh.Refuses${case}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:bezmesh> -DOUTPUT=${out}/refuses${case}
              -DCASE=${case} -P ${check}/CheckRefusal.cmake)
  endforeach()
  # A time series as --dataset: .pvd, pattern and pattern with times alike; refusals.
  add_test(NAME App.bezmesh.DatasetSeries
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:bezmesh> -DOUTPUT=${out}/series
            -DSERIES=${CMAKE_BINARY_DIR}/Testing/FlowSeries -P ${check}/CheckDatasetSeries.cmake)
  set_tests_properties(App.bezmesh.DatasetSeries PROPERTIES FIXTURES_REQUIRED BezmeshFlowSeries)
  # A restart from a middle frame or from the folder ends with the same files, byte for
  # byte; frames that are incomplete, edited or not listed are refused.
  add_test(NAME App.bezmesh.Restart
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:bezmesh> -DOUTPUT=${out}/restart
            -P ${check}/CheckRestart.cmake)
  # Killed (SIGKILL) at 20 random instants of a run with a frame every step and continued
  # with --restart DIR each time: whole, consistent files after every kill, and the
  # uninterrupted run's files at the end (see kill_and_restart.py).
  if(BEZMESH_PYTHON3)
    add_test(NAME App.bezmesh.KillAndRestart
      COMMAND ${BEZMESH_PYTHON3} ${check}/kill_and_restart.py $<TARGET_FILE:bezmesh> ${out}/kill 20)
  endif()
endif()
