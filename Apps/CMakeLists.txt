# SPDX-License-Identifier: BSD-3-Clause
# Programs for users (not examples): the bezmesh command line, and the outputs of a run
# folder that it shares with the examples.
add_subdirectory(Outputs)
add_subdirectory(bezmesh)

# scripts/soak.sh (64 cells for 5000 steps under the sanitizers, run by hand) on short runs
# of this build's bezmesh: samples at their steps' frames, its memory check and its exit
# statuses.
if(BUILD_TESTING)
  add_test(NAME Scripts.Soak
    COMMAND ${CMAKE_COMMAND} -DSCRIPT=${PROJECT_SOURCE_DIR}/scripts/soak.sh
            -DPROGRAM=$<TARGET_FILE:bezmesh> -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/Testing/soak
            -P ${PROJECT_SOURCE_DIR}/Testing/Scripts/CheckSoak.cmake)
endif()
