# SPDX-License-Identifier: BSD-3-Clause
# A project of its own that uses an installed Bezmesh: the README's C++ pipeline. Not part
# of the Bezmesh build; configure it against an install prefix P:
#   cmake -S Examples/Installed -B build-example -DCMAKE_PREFIX_PATH=P
#   cmake --build build-example && build-example/CellsPipeline cells.vtu
# (the test Install.Example does this against a fresh install of the build).
# cells_pipeline.py beside it is the same pipeline in Python, which needs no build: run it
# with the install's Python package on PYTHONPATH (Install.Python does).
cmake_minimum_required(VERSION 3.16)
project(BezmeshInstalledExample LANGUAGES CXX)

# Bezmesh's configuration finds the VTK that Bezmesh was built against, so that the
# writer below comes from the same VTK.
find_package(Bezmesh REQUIRED COMPONENTS Filters)
find_package(VTK REQUIRED COMPONENTS IOXML)

add_executable(CellsPipeline CellsPipeline.cxx)
target_link_libraries(CellsPipeline PRIVATE Bezmesh::Filters VTK::IOXML)
vtk_module_autoinit(TARGETS CellsPipeline MODULES Bezmesh::Filters VTK::IOXML)
