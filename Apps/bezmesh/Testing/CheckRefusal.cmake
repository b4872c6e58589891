# SPDX-License-Identifier: BSD-3-Clause
# Input bezmesh refuses at once (CASE): one line on stderr that says what and why, the
# documented exit status, and nothing written.
#   EndBeforeStart   --end-time before 0, and before a restart frame's time: status 2
#   SizeOverBudget   a --max-size the triangulation budget cannot meet: status 2
#   NonFiniteFlow    a dataset flow with a NaN or an infinite vector: status 1
file(REMOVE_RECURSE "${OUTPUT}")
file(MAKE_DIRECTORY "${OUTPUT}")

# Runs bezmesh with ARGN; it must exit with `status`, print exactly one line on stderr
# matching "bezmesh: <message>" (a regular expression), and create no folder `unwritten`.
function(expect_refusal name status message unwritten)
  execute_process(COMMAND "${PROGRAM}" ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "${status}")
    message(FATAL_ERROR "${name}: exit status '${rc}', expected ${status}; stderr: ${err}")
  endif()
  if(NOT err MATCHES "^bezmesh: ${message}\n$")
    message(FATAL_ERROR "${name}: stderr '${err}' is not the one line 'bezmesh: ${message}'")
  endif()
  if(EXISTS "${unwritten}")
    message(FATAL_ERROR "${name}: '${unwritten}' was written")
  endif()
  message(STATUS "${name}: exit ${rc}, ${err}")
endfunction()

set(small --shape circle --control-points 12 --max-size 0.4 --dt 0.01)

if(CASE STREQUAL "EndBeforeStart")
  expect_refusal("end time before 0" 2 "--end-time -5 is before the start time 0"
    "${OUTPUT}/negative" ${small} --end-time -5 --output "${OUTPUT}/negative")
  # A run to t = 0.05 restarted from its frame at t = 0.03: an end time before the frame's
  # is refused, and the run's files stay as they were (no truncation of stats.csv).
  execute_process(COMMAND "${PROGRAM}" ${small} --end-time 0.05 --output "${OUTPUT}/run"
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the run to restart exited with ${rc}: ${err}")
  endif()
  file(READ "${OUTPUT}/run/stats.csv" before)
  expect_refusal("end time before the restart frame's" 2
    "--end-time 0\\.01 is before the start time 0\\.03 of the frame '${OUTPUT}/run/frame_000003\\.vtu'"
    "${OUTPUT}/run/frame_000006.vtu"
    --restart "${OUTPUT}/run/frame_000003.vtu" --end-time 0.01)
  file(READ "${OUTPUT}/run/stats.csv" after)
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "the refused restart changed stats.csv")
  endif()
  # The end time may equal the start time: a fresh run writes its first mesh only.
  execute_process(COMMAND "${PROGRAM}" ${small} --end-time 0 --output "${OUTPUT}/zero"
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${OUTPUT}/zero/frame_000000.vtu" OR EXISTS "${OUTPUT}/zero/frame_000001.vtu")
    message(FATAL_ERROR "--end-time 0: exit ${rc} (${err}), expected 0 and frame 0 alone")
  endif()
elseif(CASE STREQUAL "SizeOverBudget")
  expect_refusal("size bound 1e-9 on the default cell" 2
    "--max-size 1e-09 needs at least 3\\.04e\\+19 triangles \\(meshed area 13\\.1495, at most 4\\.33e-19 per triangle\\) and 1\\.52e\\+19 vertex insertions, more than --triangulation-insertions 1000000; raise --max-size or --triangulation-insertions"
    "${OUTPUT}/tiny" --max-size 1e-9 --output "${OUTPUT}/tiny")
  # A unit disc of 12 pieces at h = 0.1 needs at least 709 triangles and 354 insertions
  # (the triangulation makes 1602 and about 840): a budget of 100 is refused, one of 2000
  # meshes.
  set(disc --shape circle --control-points 12 --max-size 0.1 --end-time 0.01 --dt 0.01)
  expect_refusal("budget below the size bound's need" 2
    "--max-size 0\\.1 needs at least 709 triangles \\(meshed area 3\\.06995, at most 0\\.00433 per triangle\\) and 354 vertex insertions, more than --triangulation-insertions 100; raise --max-size or --triangulation-insertions"
    "${OUTPUT}/budget" ${disc} --triangulation-insertions 100 --output "${OUTPUT}/budget")
  execute_process(COMMAND "${PROGRAM}" ${disc} --triangulation-insertions 2000 --output "${OUTPUT}/enough"
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "a budget of 2000 for h = 0.1: exit ${rc}: ${err}")
  endif()
elseif(CASE STREQUAL "NonFiniteFlow")
  # A 3 x 3 image over [-3, 3]^2, the flow (1, 0) but at point 5 (NaN, or an infinite y).
  function(write_flow path vector)
    set(vectors "1 0 0  1 0 0  1 0 0  1 0 0  1 0 0  ${vector}  1 0 0  1 0 0  1 0 0")
    file(WRITE "${path}" "<?xml version=\"1.0\"?>
<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">
  <ImageData WholeExtent=\"0 2 0 2 0 0\" Origin=\"-3 -3 0\" Spacing=\"3 3 1\">
    <Piece Extent=\"0 2 0 2 0 0\">
      <PointData Vectors=\"Flow\">
        <DataArray type=\"Float64\" Name=\"Flow\" NumberOfComponents=\"3\" format=\"ascii\">
          ${vectors}
        </DataArray>
      </PointData>
    </Piece>
  </ImageData>
</VTKFile>
")
  endfunction()
  write_flow("${OUTPUT}/nan.vti" "nan 0 0")
  write_flow("${OUTPUT}/inf.vti" "1 inf 0")
  write_flow("${OUTPUT}/finite.vti" "1 0 0")
  set(flow ${small} --end-time 0.02 --flow dataset --vectors Flow)
  expect_refusal("NaN vector" 1
    "--dataset '${OUTPUT}/nan\\.vti': dataset velocity field: point 5 of array \"Flow\" has the vector \\(nan, 0\\), not finite"
    "${OUTPUT}/nan" ${flow} --dataset "${OUTPUT}/nan.vti" --output "${OUTPUT}/nan")
  expect_refusal("infinite vector" 1
    "--dataset '${OUTPUT}/inf\\.vti': dataset velocity field: point 5 of array \"Flow\" has the vector \\(1, inf\\), not finite"
    "${OUTPUT}/inf" ${flow} --dataset "${OUTPUT}/inf.vti" --output "${OUTPUT}/inf")
  execute_process(COMMAND "${PROGRAM}" ${flow} --dataset "${OUTPUT}/finite.vti" --output "${OUTPUT}/finite"
    RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the same dataset with a finite vector: exit ${rc}: ${err}")
  endif()
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()
