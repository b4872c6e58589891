# SPDX-License-Identifier: BSD-3-Clause
# scripts/soak.sh on short runs of PROGRAM (a bezmesh): a memory sample at each sampled
# step's frame (the table's triangles are that step's row of stats.csv), bezmesh's outputs
# as it writes them (stats.csv of every step's row), and a memory limit exceeded, a
# failing program or a bad command line give the documented exit status.
file(REMOVE_RECURSE "${OUTPUT}")

execute_process(COMMAND bash "${SCRIPT}" --program "${PROGRAM}" --copies 4 --rows 2 --steps 60
    --sample-every 20 --output "${OUTPUT}/pass"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "soak: passed")
  message(FATAL_ERROR "soak exited with ${rc}:\n${out}\n${err}")
endif()
string(REGEX MATCHALL "\n\\| [0-9]+ \\| [0-9]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9]+ \\|" table "${out}")
list(LENGTH table count)
if(NOT count EQUAL 3)
  message(FATAL_ERROR "${count} table rows, expected 3:\n${out}")
endif()
# Steps 0..60 and the 20 that keep the program running at the last sample.
file(STRINGS "${OUTPUT}/pass/stats.csv" rows)
list(LENGTH rows count)
if(NOT count EQUAL 82)
  message(FATAL_ERROR "stats.csv has ${count} lines, expected a header and 81 rows")
endif()
foreach(i RANGE 2)
  math(EXPR step "20 * (${i} + 1)")
  math(EXPR line_index "${step} + 1")
  list(GET table ${i} line)
  list(GET rows ${line_index} row)
  string(REGEX REPLACE "^[^,]*,[^,]*,([0-9]+),.*" "\\1" triangles "${row}")
  if(NOT line MATCHES "^\n\\| ${step} \\| ${triangles} \\|")
    message(FATAL_ERROR "table row '${line}', stats.csv row ${step}: ${row}")
  endif()
endforeach()

execute_process(COMMAND bash "${SCRIPT}" --program "${PROGRAM}" --copies 4 --rows 2 --steps 20
    --sample-every 10 --max-ratio 0.5 --output "${OUTPUT}/grew"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "FAILED: resident memory grew by more than 0.5 times")
  message(FATAL_ERROR "--max-ratio 0.5: exit ${rc}, expected 1:\n${out}\n${err}")
endif()

execute_process(COMMAND bash "${SCRIPT}" --program /bin/false --output "${OUTPUT}/false"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT err MATCHES "FAILED: bezmesh failed")
  message(FATAL_ERROR "a failing program: exit ${rc}, expected 1:\n${out}\n${err}")
endif()

execute_process(COMMAND bash "${SCRIPT}" --program "${PROGRAM}" --steps 50 --sample-every 20
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES
    "^soak: --steps 50 is not a multiple of --sample-every 20 \\(try --help\\)\n$")
  message(FATAL_ERROR "--steps 50 --sample-every 20: exit ${rc}, expected 2:\n${out}\n${err}")
endif()

execute_process(COMMAND bash "${SCRIPT}" --program "${PROGRAM}" --copies 5 --rows 2
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "^soak: --rows 2 does not divide --copies 5 \\(try --help\\)\n$")
  message(FATAL_ERROR "--copies 5 --rows 2: exit ${rc}, expected 2:\n${out}\n${err}")
endif()
