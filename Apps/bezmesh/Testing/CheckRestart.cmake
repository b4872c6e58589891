# A run restarted from a middle frame ends with the same last frame, CSV and .pvd as the
# uninterrupted run, byte for byte (the .vtu is binary: points, connectivity and every
# array bit for bit). Twice: from the settings file, and from an earlier frame with
# coarsening steps in between.
file(REMOVE_RECURSE "${OUTPUT}")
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
  foreach(file frame_000025.vtu frame_000020.vtu stats.csv bezmesh.pvd settings.txt)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${OUTPUT}/whole/${file}" "${dir}/${file}"
      RESULT_VARIABLE differ)
    if(differ)
      message(FATAL_ERROR "restart from frame ${from}: ${file} differs from the uninterrupted run's")
    endif()
  endforeach()
  message(STATUS "restart from frame ${from}: identical (${maintained} maintenance operations in the run)")
endforeach()
