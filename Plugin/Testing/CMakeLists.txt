# SPDX-License-Identifier: BSD-3-Clause
# pvbatch tests of the plugin, under Xvfb (pvbatch renders through X here; -noreset keeps
# the server up between clients). A failing check raises: pvbatch 5.11 crashes on sys.exit.
find_program(BEZMESH_PVBATCH pvbatch REQUIRED)
find_program(BEZMESH_XVFB_RUN xvfb-run REQUIRED)
set(bezmesh_xvfb ${BEZMESH_XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset")
set(bezmesh_plugin_file "$<TARGET_FILE:Bezmesh>")
set(bezmesh_plugin_output "${CMAKE_CURRENT_BINARY_DIR}")

add_test(NAME Bezmesh::Plugin-TestBezmeshPlugin
  COMMAND ${bezmesh_xvfb} ${BEZMESH_PVBATCH}
    "${CMAKE_CURRENT_SOURCE_DIR}/TestBezmeshPlugin.py" "${bezmesh_plugin_file}"
    "${PROJECT_SOURCE_DIR}/Testing/Data/Baseline" "${bezmesh_plugin_output}")

find_program(BEZMESH_MPIRUN mpirun)

# Bezmesh::Plugin-<name>: Plugin/Testing/<name>.py on 2 MPI processes (pvbatch with the
# extra arguments, e.g. --symmetric), checked against the reference the same script writes
# on one process (Bezmesh::Plugin-<name>SerialReference, a fixture).
function(bezmesh_add_parallel_plugin_test name)
  set(script "${CMAKE_CURRENT_SOURCE_DIR}/${name}.py")
  set(reference "${bezmesh_plugin_output}/${name}-serial.json")
  add_test(NAME Bezmesh::Plugin-${name}SerialReference
    COMMAND ${bezmesh_xvfb} ${BEZMESH_PVBATCH}
      "${script}" "${bezmesh_plugin_file}" "${reference}" write)
  set_tests_properties(Bezmesh::Plugin-${name}SerialReference PROPERTIES
    FIXTURES_SETUP ${name}Reference TIMEOUT 120)
  if(BEZMESH_MPIRUN)
    add_test(NAME Bezmesh::Plugin-${name}
      COMMAND ${bezmesh_xvfb} ${BEZMESH_MPIRUN} --allow-run-as-root --oversubscribe -np 2
        ${BEZMESH_PVBATCH} ${ARGN} "${script}" "${bezmesh_plugin_file}" "${reference}" check)
    set_tests_properties(Bezmesh::Plugin-${name} PROPERTIES
      FIXTURES_REQUIRED ${name}Reference)
  endif()
endfunction()

# The objects split over the processes by pieces.
bezmesh_add_parallel_plugin_test(TestBezmeshPluginParallel)
# Collisions across processes; symmetric: every process runs the script and checks its own
# filter's messages.
bezmesh_add_parallel_plugin_test(TestBezmeshPluginCollisions --symmetric)
set_tests_properties(Bezmesh::Plugin-TestBezmeshPlugin PROPERTIES TIMEOUT 120)
