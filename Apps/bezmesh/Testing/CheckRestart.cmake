# SPDX-License-Identifier: BSD-3-Clause
# A run restarted from a middle frame ends with the same last frame, CSV and .pvd as the
# uninterrupted run, byte for byte (the .vtu is binary: points, connectivity and every
# array bit for bit). Twice: from the settings file, and from an earlier frame with
# coarsening steps in between; then from the folder past an incomplete last frame, and
# the refusals of frames that are edited, incomplete or not listed.
file(REMOVE_RECURSE "${OUTPUT}")
# The continued run's last frames, table, series and settings are the uninterrupted run's.
function(expect_whole_run what dir)
  foreach(file frame_000025.vtu frame_000020.vtu stats.csv bezmesh.pvd settings.txt)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUTPUT}/whole/${file}" "${dir}/${file}"
      RESULT_VARIABLE differ)
    if(differ)
      message(FATAL_ERROR "${what}: ${file} differs from the uninterrupted run's")
    endif()
  endforeach()
endfunction()
execute_process(COMMAND "${PROGRAM}" --shape circle --control-points 12 --max-size 0.3
    --flow shear --rate 1 --end-time 0.5 --dt 0.02 --every 5 --coarsen-every 5 --output "${OUTPUT}/whole"
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "uninterrupted run exited with ${rc}: ${err}")
endif()
file(STRINGS "${OUTPUT}/whole/stats.csv" rows)
set(maintained 0)
foreach(row IN LISTS rows)
  if(row MATCHES "^[0-9]+,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,([0-9]+),([0-9]+),([0-9]+)")
    math(EXPR maintained "${maintained} + ${CMAKE_MATCH_1} + ${CMAKE_MATCH_2} + ${CMAKE_MATCH_3}")
  endif()
endforeach()
if(maintained LESS 50)
  message(FATAL_ERROR "the run did too little maintenance (${maintained} operations) to test a restart")
endif()
foreach(from 000010 000005)
  set(dir "${OUTPUT}/from${from}")
  file(COPY "${OUTPUT}/whole/" DESTINATION "${dir}")
  # The frames after the restart's must be written again.
  file(GLOB later "${dir}/frame_*.vtu")
  foreach(frame IN LISTS later)
    get_filename_component(name "${frame}" NAME)
    if(name STRGREATER "frame_${from}.vtu")
      file(REMOVE "${frame}")
    endif()
  endforeach()
  execute_process(COMMAND "${PROGRAM}" --restart "${dir}/frame_${from}.vtu"
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "restart from ${from} exited with ${rc}: ${err}")
  endif()
  expect_whole_run("restart from frame ${from}" "${dir}")
  message(STATUS "restart from frame ${from}: identical (${maintained} maintenance operations in the run)")
endforeach()

# The folder form: the last frame cut short (as a frame written in place by a killed run
# would be) is passed over for the one before it, and the run ends as the uninterrupted one.
set(dir "${OUTPUT}/folder")
file(COPY "${OUTPUT}/whole/" DESTINATION "${dir}")
file(READ "${dir}/frame_000025.vtu" text LIMIT 5000)
file(WRITE "${dir}/frame_000025.vtu" "${text}")
execute_process(COMMAND "${PROGRAM}" --restart "${dir}" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "restart from the folder exited with ${rc}: ${err}")
endif()
if(NOT err MATCHES "^bezmesh: frame '${dir}/frame_000025\\.vtu' is incomplete \\([0-9]+ of [0-9]+ bytes\\); trying the frame before it\nbezmesh: continuing from '${dir}/frame_000020\\.vtu' \\(step 20, t = 0\\.4[0-9]*\\)\n")
  message(FATAL_ERROR "restart from the folder: unexpected stderr '${err}'")
endif()
expect_whole_run("restart from the folder" "${dir}")
message(STATUS "restart from the folder past an incomplete last frame: identical")

# Refused, with one line naming the frame: an edited frame (one letter changed), named or
# the folder's last; an incomplete frame named; a file the series does not list.
function(expect_refusal name message)
  execute_process(COMMAND "${PROGRAM}" ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 1 OR NOT err MATCHES "^bezmesh: --restart: ${message}\n$")
    message(FATAL_ERROR "${name}: exit ${rc}, stderr '${err}'; expected status 1 and 'bezmesh: --restart: ${message}'")
  endif()
  message(STATUS "${name}: ${err}")
endfunction()
set(dir "${OUTPUT}/refused")
file(COPY "${OUTPUT}/whole/" DESTINATION "${dir}")
foreach(frame frame_000020.vtu frame_000025.vtu)
  file(READ "${dir}/${frame}" text)
  string(REPLACE "Name=\"Time\"" "Name=\"Tame\"" edited "${text}")
  if(edited STREQUAL text)
    message(FATAL_ERROR "${frame} has no Time array to edit")
  endif()
  file(WRITE "${dir}/${frame}" "${edited}")
endforeach()
set(changed "was changed after it was written \\(its checksum is not the one '${dir}/bezmesh\\.pvd' records\\)")
expect_refusal("edited frame" "frame '${dir}/frame_000020\\.vtu' ${changed}"
  --restart "${dir}/frame_000020.vtu")
expect_refusal("edited last frame of the folder" "frame '${dir}/frame_000025\\.vtu' ${changed}"
  --restart "${dir}")
file(READ "${OUTPUT}/whole/frame_000015.vtu" text LIMIT 1000)
file(WRITE "${dir}/frame_000015.vtu" "${text}")
expect_refusal("incomplete frame" "frame '${dir}/frame_000015\\.vtu' is incomplete \\([0-9]+ of [0-9]+ bytes\\)"
  --restart "${dir}/frame_000015.vtu")
expect_refusal("unlisted file" "'${dir}/stats\\.csv' is not a frame that '${dir}/bezmesh\\.pvd' lists"
  --restart "${dir}/stats.csv")
