# SPDX-License-Identifier: GPL-2.0-only
# SPDX-FileCopyrightText: 2026 lammps-palpha developers
# lammps-palpha unit tests (GoogleTest) for the physics layer and the host
# material parser. The same reference data in reference/ is reused by the
# Python suite (unittest/python) and, later, by the LAMMPS and Kokkos tests.
find_package(GTest REQUIRED)
include(GoogleTest)
# Eigen: the independent tensor algebra of the strength tests (tools/setup.sh installs it)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(PALPHA_SANITIZE)
  set(_san -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${_san})
  add_link_options(${_san})
endif()

set(PALPHA_REFERENCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/reference)
set(PALPHA_POTENTIALS_DIR ${PROJECT_SOURCE_DIR}/potentials)

foreach(t test_tillotson test_palpha test_alpha_solver test_stiff_extreme test_material_io test_sph_kernel
          test_strength test_artificial_stress test_kernel_correction test_damage test_stiffness_split)
  add_executable(${t} physics/${t}.cpp)
  target_link_libraries(${t} PRIVATE palpha_physics palpha_warnings GTest::gtest GTest::gtest_main)
  if(t MATCHES "test_strength|test_artificial_stress|test_kernel_correction")
    # Eigen's headers are not ours: no -Werror on their warnings
    target_include_directories(${t} SYSTEM PRIVATE $<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>)
  endif()
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/physics)
  target_compile_definitions(${t} PRIVATE PALPHA_REFERENCE_DIR="${PALPHA_REFERENCE_DIR}"
                                          PALPHA_POTENTIALS_DIR="${PALPHA_POTENTIALS_DIR}")
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
endforeach()

# The physics headers must also compile as C++20 (the Kokkos tier builds with it).
add_library(palpha_cxx20_check OBJECT physics/all_headers.cpp)
target_link_libraries(palpha_cxx20_check PRIVATE palpha_physics palpha_warnings)
set_target_properties(palpha_cxx20_check PROPERTIES CXX_STANDARD 20)
add_test(NAME physics_headers_cxx20
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target palpha_cxx20_check)

# ...and under nvcc, in a program that launches a kernel calling every function.
find_program(PALPHA_NVCC nvcc HINTS /usr/local/cuda/bin)
set(_cu ${CMAKE_CURRENT_SOURCE_DIR}/cuda/physics_device_test.cu)
set(_cu_flags -I${PROJECT_SOURCE_DIR}/src/PALPHA -DPALPHA_POTENTIALS_DIR="${PALPHA_POTENTIALS_DIR}"
    -Werror all-warnings -Xcompiler=-Wall,-Wextra)
if(PALPHA_NVCC)
  foreach(std 17 20)
    add_test(NAME physics_nvcc_build_cxx${std}
             COMMAND ${PALPHA_NVCC} -std=c++${std} ${_cu_flags} ${_cu}
                     -o ${CMAKE_CURRENT_BINARY_DIR}/physics_device_test_cxx${std})
  endforeach()
  add_test(NAME physics_nvcc_run COMMAND ${CMAKE_CURRENT_BINARY_DIR}/physics_device_test_cxx17)
  set_tests_properties(physics_nvcc_run PROPERTIES DEPENDS physics_nvcc_build_cxx17 SKIP_RETURN_CODE 77)
else()
  add_test(NAME physics_nvcc_build_cxx17
           COMMAND ${CMAKE_COMMAND} -E echo "nvcc not found on PATH: the device compile test is skipped")
  set_tests_properties(physics_nvcc_build_cxx17 PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
endif()
