# SPDX-License-Identifier: BSD-3-Clause
# Install.Example: configures the project SOURCE (Examples/Installed) in BINARY against the
# install PREFIX, with CMAKE_PREFIX_PATH alone (GENERATOR, CXX_COMPILER, BUILD_TYPE,
# CXX_FLAGS, LINK_FLAGS as the Bezmesh build), checks that find_package(Bezmesh) took
# PREFIX/CMAKEDIR, builds it, runs CellsPipeline and checks what it printed and wrote.
#   cmake -DSOURCE=... -DBINARY=... -DPREFIX=... ... -P CheckInstalledExample.cmake
file(REMOVE_RECURSE "${BINARY}")

function(run what)
  execute_process(COMMAND ${ARGN}
    RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${what} failed (${status}):\n${output}\n${errors}")
  endif()
  set(output "${output}" PARENT_SCOPE)
endfunction()

run("configuring ${SOURCE}" "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${BINARY}" -G "${GENERATOR}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
  "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
  "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}"
  "-DCMAKE_PREFIX_PATH=${PREFIX}")
file(STRINGS "${BINARY}/CMakeCache.txt" found REGEX "^Bezmesh_DIR:")
string(REGEX REPLACE "^[^=]*=" "" found "${found}")
get_filename_component(found "${found}" REALPATH)
get_filename_component(wanted "${PREFIX}/${CMAKEDIR}" REALPATH)
if(NOT found STREQUAL wanted)
  message(FATAL_ERROR "find_package(Bezmesh) took ${found}, not ${wanted}")
endif()

run("building ${SOURCE}" "${CMAKE_COMMAND}" --build "${BINARY}")

set(vtu "${BINARY}/cells.vtu")
run("CellsPipeline" "${BINARY}/CellsPipeline" "${vtu}")
message(STATUS "CellsPipeline: ${output}")
string(REGEX MATCH "cells\\.vtu: ([0-9]+) quadratic triangles, certified min det J ([^ \n]+)"
  line "${output}")
if(NOT line)
  message(FATAL_ERROR "unexpected output of CellsPipeline:\n${output}")
endif()
set(triangles "${CMAKE_MATCH_1}")
set(min_jacobian "${CMAKE_MATCH_2}")
# Six cells of at least a few triangles each, every one certified valid (det J > 0).
if(triangles LESS 60)
  message(FATAL_ERROR "${triangles} triangles for six cells")
endif()
if(NOT min_jacobian MATCHES "^[0-9]" OR min_jacobian MATCHES "^0(\\.0*)?$")
  message(FATAL_ERROR "certified min det J ${min_jacobian}: not every triangle is valid")
endif()
# The file's header (text even when the data is appended binary) names the same grid.
file(READ "${vtu}" header LIMIT 2000)
if(NOT header MATCHES "<VTKFile type=\"UnstructuredGrid\"" OR
   NOT header MATCHES "NumberOfCells=\"${triangles}\"")
  message(FATAL_ERROR "${vtu} is not the unstructured grid of ${triangles} cells:\n${header}")
endif()
