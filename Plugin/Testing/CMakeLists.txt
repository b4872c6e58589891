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

# The parallel run is checked against a serial run of the same script.
set(bezmesh_parallel_reference "${bezmesh_plugin_output}/TestBezmeshPluginParallel-serial.json")
add_test(NAME Bezmesh::Plugin-TestBezmeshPluginSerialReference
  COMMAND ${bezmesh_xvfb} ${BEZMESH_PVBATCH}
    "${CMAKE_CURRENT_SOURCE_DIR}/TestBezmeshPluginParallel.py" "${bezmesh_plugin_file}"
    "${bezmesh_parallel_reference}" write)
set_tests_properties(Bezmesh::Plugin-TestBezmeshPluginSerialReference PROPERTIES
  FIXTURES_SETUP BezmeshPluginSerialReference)

find_program(BEZMESH_MPIRUN mpirun)
if(BEZMESH_MPIRUN)
  add_test(NAME Bezmesh::Plugin-TestBezmeshPluginParallel
    COMMAND ${bezmesh_xvfb} ${BEZMESH_MPIRUN} --allow-run-as-root --oversubscribe -np 2
      ${BEZMESH_PVBATCH} "${CMAKE_CURRENT_SOURCE_DIR}/TestBezmeshPluginParallel.py"
      "${bezmesh_plugin_file}" "${bezmesh_parallel_reference}" check)
  set_tests_properties(Bezmesh::Plugin-TestBezmeshPluginParallel PROPERTIES
    FIXTURES_REQUIRED BezmeshPluginSerialReference)
endif()
set_tests_properties(Bezmesh::Plugin-TestBezmeshPlugin Bezmesh::Plugin-TestBezmeshPluginSerialReference
  PROPERTIES TIMEOUT 120)
