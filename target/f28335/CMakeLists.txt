# The firmware image for the TMS320F28335 (issue 18), built with TI's compiler:
#   cmake -S target/f28335 -B build-f28335 -DCMAKE_TOOLCHAIN_FILE=target/f28335/toolchain-cl2000.cmake \
#         -DTI_CGT_C2000=/opt/ti/ti-cgt-c2000_22.6.1.LTS -DMPO_CONFIG=mpo_quat_uav_tuned
#   cmake --build build-f28335        # -> build-f28335/mpo_f28335.out, flash it with UniFlash or CCS
# UNTESTED WITH cl2000: TI's tools are not installable on this project's machines. CI only
# configures this project with the host compiler (ctest firmware_image_configures), which
# proves that every source it names exists and the chosen configuration is generated.
cmake_minimum_required(VERSION 3.13)
project(mpo_f28335 CXX ASM)

set(MPO_CONFIG "mpo_quat_uav_tuned" CACHE STRING "the configuration flown: a folder of generated/ at 50 Hz")
get_filename_component(MPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(MPO_CONFIG_SOURCE "${MPO_ROOT}/generated/${MPO_CONFIG}/${MPO_CONFIG}.cpp")
if(NOT EXISTS "${MPO_CONFIG_SOURCE}")
  message(FATAL_ERROR "MPO_CONFIG=${MPO_CONFIG}: ${MPO_CONFIG_SOURCE} does not exist (run `mpo generate --all`)")
endif()

# Every firmware source: the portable drivers, loop, start-up and telemetry, and this
# folder's chip-only main, HAL and code-start branch (the host tests and the fuzzer are not).
file(GLOB_RECURSE MPO_FIRMWARE_SOURCES "${MPO_ROOT}/target/*.cpp")
list(FILTER MPO_FIRMWARE_SOURCES EXCLUDE REGEX "/target/(tests|fuzz)/")
add_executable(mpo_f28335 ${MPO_FIRMWARE_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/code_start.asm" "${MPO_CONFIG_SOURCE}")
set_target_properties(mpo_f28335 PROPERTIES SUFFIX ".out")
target_include_directories(mpo_f28335 PRIVATE "${MPO_ROOT}" "${MPO_ROOT}/generated")
target_compile_definitions(mpo_f28335 PRIVATE MPO_CONFIG=${MPO_CONFIG} "MPO_CONFIG_HEADER=\"${MPO_CONFIG}/${MPO_CONFIG}.hpp\"")
if(CMAKE_CXX_COMPILER_ID STREQUAL "TI")
  # The memory map and sections (F28335.cmd), the run-time library matching the ABI and
  # memory model (--library=libc.a lets the linker choose it [U: SPRU514's rts selection]),
  # and a map file for checking the placement.
  target_link_options(mpo_f28335 PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/F28335.cmd" "--library=libc.a"
    "--map_file=${CMAKE_CURRENT_BINARY_DIR}/mpo_f28335.map")
else()
  message(STATUS "mpo_f28335: ${CMAKE_CXX_COMPILER_ID} is not TI's cl2000: configure only (the sources cannot build here)")
  set_target_properties(mpo_f28335 PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
