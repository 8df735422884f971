# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
# lammps-palpha: the LAMMPS plugin (palphaplugin.so), for either tier.
#
# Tier 1 (default under pip): the PyPI `lammps` wheel of the Python that
#   builds us. Its LAMMPSConfig.cmake is broken (the import prefix resolves
#   to site-packages/), so headers and library are located from Python.
# Tier 2 / a user's own LAMMPS: -DLAMMPS_SOURCE_DIR=<lammps>/src
#   -DLAMMPS_BUILD_DIR=<dir with liblammps.so and styles/>; MPI from
#   find_package(MPI). The version is read from src/version.h.
#
# Either way the plugin records the LAMMPS version it was compiled for and
# refuses, at load time, to register its styles in another one.

set(PALPHA_PLUGIN_SOURCES
  ${PROJECT_SOURCE_DIR}/src/PALPHA/lammps/pair_sph_tillotson_palpha.cpp
  ${PROJECT_SOURCE_DIR}/src/PALPHA/lammps/fix_sph_palpha.cpp
  ${PROJECT_SOURCE_DIR}/src/PALPHA/lammps/fix_sph_damage.cpp
  ${PROJECT_SOURCE_DIR}/src/PALPHA/lammps/compute_sph_palpha_atom.cpp
  ${PROJECT_SOURCE_DIR}/src/PALPHA/lammps/compute_sph_palpha_solver.cpp
  ${PROJECT_SOURCE_DIR}/src/PALPHA/lammps/compute_sph_fragments.cpp
  ${PROJECT_SOURCE_DIR}/src/PALPHA/plugin/palpha_plugin.cpp)

function(_palpha_month_number name out)
  set(_m Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND _m "${name}" _i)
  if(_i LESS 0)
    message(FATAL_ERROR "lammps-palpha: cannot parse the month '${name}' of the LAMMPS version")
  endif()
  math(EXPR _i "${_i} + 1")
  set(${out} ${_i} PARENT_SCOPE)
endfunction()

add_library(palphaplugin MODULE ${PALPHA_PLUGIN_SOURCES})
set_target_properties(palphaplugin PROPERTIES PREFIX "" SUFFIX ".so")
target_link_libraries(palphaplugin PRIVATE palpha_physics)
# our warnings, less -Wshadow: LAMMPS's own conventions (constructor
# argument `lmp`, pack_*_comm argument `list`) shadow members by design
target_compile_options(palphaplugin PRIVATE -Wall -Wextra -Wconversion -Wno-sign-conversion)
if(PALPHA_WERROR)
  target_compile_options(palphaplugin PRIVATE -Werror)
endif()
target_include_directories(palphaplugin PRIVATE ${PROJECT_SOURCE_DIR}/src/PALPHA/lammps
                                               ${PROJECT_SOURCE_DIR}/src/PALPHA/plugin)
target_compile_definitions(palphaplugin PRIVATE LAMMPS_SMALLBIG PALPHA_VERSION="${PROJECT_VERSION}")

if(LAMMPS_SOURCE_DIR)
  # ---- tier 2: a LAMMPS source tree and its CMake build -----------------
  if(NOT EXISTS "${LAMMPS_SOURCE_DIR}/version.h")
    message(FATAL_ERROR "LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR} has no version.h (give the src/ directory of LAMMPS)")
  endif()
  if(NOT LAMMPS_BUILD_DIR OR NOT EXISTS "${LAMMPS_BUILD_DIR}/liblammps.so")
    message(FATAL_ERROR "LAMMPS_BUILD_DIR must name the LAMMPS build directory holding liblammps.so (got '${LAMMPS_BUILD_DIR}')")
  endif()
  file(STRINGS "${LAMMPS_SOURCE_DIR}/version.h" _v REGEX "define LAMMPS_VERSION ")
  string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _ "${_v}")
  set(_day ${CMAKE_MATCH_1})
  _palpha_month_number(${CMAKE_MATCH_2} _mon)
  set(_year ${CMAKE_MATCH_3})
  math(EXPR PALPHA_LAMMPS_VERSION_NUM "${_year} * 10000 + ${_mon} * 100 + ${_day}")
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_include_directories(palphaplugin SYSTEM PRIVATE ${LAMMPS_SOURCE_DIR} ${LAMMPS_BUILD_DIR}/styles)
  target_link_libraries(palphaplugin PRIVATE MPI::MPI_CXX ${LAMMPS_BUILD_DIR}/liblammps.so)
  set_target_properties(palphaplugin PROPERTIES BUILD_RPATH "${LAMMPS_BUILD_DIR}")
  set(PALPHA_LAMMPS_TIER 2)
else()
  # ---- tier 1: the lammps wheel of this Python --------------------------
  find_package(Python 3.9 COMPONENTS Interpreter REQUIRED)
  execute_process(
    COMMAND "${Python_EXECUTABLE}" -c [=[
import os, sys
import importlib.metadata as md
import lammps
d = os.path.dirname(lammps.__file__)
inc = None
try:
    for f in md.files("mpich") or []:
        if str(f).endswith("include/mpi.h"):
            inc = os.path.dirname(str(f.locate()))
except md.PackageNotFoundError:
    pass
if inc is None:
    inc = os.path.join(sys.prefix, "include")
print(d + ";" + inc + ";" + str(lammps.__version__), end="")
]=]
    RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "lammps-palpha: the tier-1 plugin needs the PyPI wheel: pip install \"lammps[mpi]==2025.7.22.4.0\" (or configure tier 2 with -DLAMMPS_SOURCE_DIR=...).\n${_err}")
  endif()
  list(GET _out 0 LAMMPS_WHEEL_DIR)
  list(GET _out 1 _mpi_inc)
  list(GET _out 2 PALPHA_LAMMPS_VERSION_NUM)
  if(NOT EXISTS "${LAMMPS_WHEEL_DIR}/include/lammps/pair.h")
    message(FATAL_ERROR "lammps-palpha: ${LAMMPS_WHEEL_DIR} has no include/lammps/pair.h")
  endif()
  if(NOT EXISTS "${_mpi_inc}/mpi.h")
    message(FATAL_ERROR "lammps-palpha: no mpi.h in ${_mpi_inc}: pip install \"lammps[mpi]\" brings it (PyPI mpich)")
  endif()
  # version.h is not in the wheel: generate the string from the number
  math(EXPR _year "${PALPHA_LAMMPS_VERSION_NUM} / 10000")
  math(EXPR _mon "(${PALPHA_LAMMPS_VERSION_NUM} / 100) % 100")
  math(EXPR _day "${PALPHA_LAMMPS_VERSION_NUM} % 100")
  set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  math(EXPR _mi "${_mon} - 1")
  list(GET _months ${_mi} _mname)
  set(PALPHA_LAMMPS_VERSION_STRING "${_day} ${_mname} ${_year}")
  set(_gen ${CMAKE_CURRENT_BINARY_DIR}/palpha_tier1)
  configure_file(${PROJECT_SOURCE_DIR}/src/PALPHA/plugin/version_tier1.h.in ${_gen}/version.h @ONLY)
  target_include_directories(palphaplugin SYSTEM PRIVATE ${LAMMPS_WHEEL_DIR}/include/lammps ${_mpi_inc} ${_gen})
  target_compile_definitions(palphaplugin PRIVATE PALPHA_OWN_PLUGIN_ABI)
  target_link_libraries(palphaplugin PRIVATE ${LAMMPS_WHEEL_DIR}/liblammps.so)
  # installed as site-packages/lammps_palpha/plugin/palphaplugin.so, next to site-packages/lammps/
  set_target_properties(palphaplugin PROPERTIES BUILD_RPATH "${LAMMPS_WHEEL_DIR}"
                                               INSTALL_RPATH "$ORIGIN/../../lammps")
  set(PALPHA_LAMMPS_TIER 1)
endif()
# tests only: build a plugin that claims another LAMMPS version (load-time refusal test)
set(PALPHA_PRETEND_LAMMPS_VERSION "" CACHE STRING "testing only: record this LAMMPS version number instead")
if(PALPHA_PRETEND_LAMMPS_VERSION)
  set(PALPHA_LAMMPS_VERSION_NUM ${PALPHA_PRETEND_LAMMPS_VERSION})
endif()
target_compile_definitions(palphaplugin PRIVATE PALPHA_LAMMPS_VERSION_NUM=${PALPHA_LAMMPS_VERSION_NUM})
message(STATUS "lammps-palpha: plugin for LAMMPS ${PALPHA_LAMMPS_VERSION_NUM} (tier ${PALPHA_LAMMPS_TIER})")
