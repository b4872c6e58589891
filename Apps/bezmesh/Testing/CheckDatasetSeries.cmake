# SPDX-License-Identifier: BSD-3-Clause
# --dataset with a time series (the reversed vortex of period 1 in 17 steps over [0, 1], as
# quadratic triangles, which TestBezmeshFlowSeries writes into SERIES): the same run from
# the .pvd, from the file pattern with each file's TimeValue, and from the pattern with
# --dataset-times gives the same files byte for byte; a run past the series' last time,
# and a pattern without times, are refused at once (one line, status 1, nothing written).
# How closely the series follows the formula flow is TestBezmeshFlowSeries's measure.
file(REMOVE_RECURSE "${OUTPUT}")
file(MAKE_DIRECTORY "${OUTPUT}")
set(run --shape circle --circle-radius 0.15 --shape-centre 0.5,0.75 --control-points 12
  --max-size 0.1 --boundary-tolerance 0 --flow dataset --vectors Velocity --dt 0.03125 --every 8)

foreach(source pvd pattern times)
  if(source STREQUAL "pvd")
    set(dataset --dataset "${SERIES}/vortex16.pvd")
  elseif(source STREQUAL "pattern")
    set(dataset --dataset "${SERIES}/vortex16_%02d.vtu")
  else()
    set(dataset --dataset "${SERIES}/vortex16_%02d.vtu" --dataset-times 0,0.0625)
  endif()
  execute_process(COMMAND "${PROGRAM}" ${run} ${dataset} --end-time 1 --output "${OUTPUT}/${source}"
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "--dataset from the ${source}: exit ${rc}: ${err}")
  endif()
endforeach()
file(GLOB frames RELATIVE "${OUTPUT}/pvd" "${OUTPUT}/pvd/frame_*.vtu")
list(LENGTH frames count)
if(count LESS 5)
  message(FATAL_ERROR "the run from the .pvd wrote ${count} frames: ${frames}")
endif()
foreach(file stats.csv ${frames})
  foreach(source pattern times)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files
      "${OUTPUT}/pvd/${file}" "${OUTPUT}/${source}/${file}" RESULT_VARIABLE different)
    if(different)
      message(FATAL_ERROR "${file} differs between the runs from the .pvd and from the ${source}")
    endif()
  endforeach()
endforeach()
file(STRINGS "${OUTPUT}/pvd/stats.csv" last REGEX "^32,1,")
if(NOT last)
  message(FATAL_ERROR "the run does not reach step 32 at t = 1")
endif()

function(expect_refusal name message unwritten)
  execute_process(COMMAND "${PROGRAM}" ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "1" OR NOT err MATCHES "^bezmesh: ${message}\n$" OR EXISTS "${unwritten}")
    message(FATAL_ERROR "${name}: exit '${rc}', stderr '${err}', expected status 1, the one line "
      "'bezmesh: ${message}' and no '${unwritten}'")
  endif()
  message(STATUS "${name}: exit ${rc}, ${err}")
endfunction()
expect_refusal("a run past the series" "--dataset '${SERIES}/vortex16\\.pvd': the flow is needed over \\[0, 1\\.5\\], outside the time steps \\[0, 1\\] of its time series \\(a series is not extrapolated\\)"
  "${OUTPUT}/past" ${run} --dataset "${SERIES}/vortex16.pvd" --end-time 1.5 --output "${OUTPUT}/past")
expect_refusal("a pattern without times" "--dataset '${SERIES}/plain_%02d\\.vtu': '${SERIES}/plain_00\\.vtu' has no finite TimeValue field data: give the pattern's times as t0,dt"
  "${OUTPUT}/untimed" ${run} --dataset "${SERIES}/plain_%02d.vtu" --end-time 0.5 --output "${OUTPUT}/untimed")
