# verification/cross/: every generated configuration built by other compilers and for other
# targets, checked against the bit-true model word for word (issue 3, "Portability").
# See README.md here. The scripts skip (77) when a tool is missing, and fail under CI=true.
set(MPO_CROSS_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(MPO_CROSS_WORK "${CMAKE_CURRENT_BINARY_DIR}/work")

add_library(mpo_cross_vectors STATIC tool/vector_file.cpp)
target_compile_options(mpo_cross_vectors PRIVATE ${MPO_HOST_WARNINGS})
target_link_libraries(mpo_cross_vectors PUBLIC mpo_model)

add_executable(generated_vectors tool/generated_vectors.cpp)
target_compile_options(generated_vectors PRIVATE ${MPO_HOST_WARNINGS})
target_compile_definitions(generated_vectors PRIVATE MPO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MPO_MATHFN_DATA_DIR="${PROJECT_SOURCE_DIR}/codegen/mathfn/data")
target_link_libraries(generated_vectors PRIVATE mpo_cross_vectors mpo_codegen)

add_executable(compare_vectors tool/compare_vectors.cpp)
target_compile_options(compare_vectors PRIVATE ${MPO_HOST_WARNINGS})
target_link_libraries(compare_vectors PRIVATE mpo_cross_vectors)

# The firmware sources (issue 5): avr-g++ (16-bit int) and arm-none-eabi-g++ (soft float)
# with the strict C++03 flags; the linked object's undefined symbols in an allow-list.
add_test(NAME cross_firmware COMMAND bash "${MPO_CROSS_DIR}/scripts/firmware_cross.sh" "${PROJECT_SOURCE_DIR}"
  "${MPO_CROSS_WORK}/firmware")
# The NMEA parser and the telemetry encoder on a capture, on the host and under simavr
# (16-bit int): the records must match byte for byte.
# The F28335 image's -stack against the measured call chain of every flown configuration (issue 18).
add_test(NAME cross_firmware_stack COMMAND bash "${MPO_CROSS_DIR}/scripts/firmware_stack.sh" "${PROJECT_SOURCE_DIR}"
         "${MPO_CROSS_WORK}/firmware_stack")
add_test(NAME cross_firmware_simavr COMMAND bash "${MPO_CROSS_DIR}/scripts/firmware_simavr.sh" "${PROJECT_SOURCE_DIR}"
  "${MPO_CROSS_WORK}/firmware_simavr")
# Each generated header's step_stack_bytes_cortex_m3 is its step's measured stack (issue 19).
add_test(NAME cross_step_stack_is_current COMMAND bash "${MPO_CROSS_DIR}/scripts/step_stack.sh" "${PROJECT_SOURCE_DIR}"
         "${MPO_CROSS_WORK}/step_stack")
set_tests_properties(cross_firmware cross_firmware_stack cross_firmware_simavr cross_step_stack_is_current PROPERTIES
                     SKIP_RETURN_CODE 77)

# The configurations, by family (one ctest entry per family and compiler or target, so that
# ctest -j2 spreads the compile time, which the large Np = 3 sources dominate).
file(GLOB MPO_CROSS_SOURCES CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/generated/*/*.cpp")
list(FILTER MPO_CROSS_SOURCES EXCLUDE REGEX "/generated/common/")
set(MPO_CROSS_CONFIGS "")
foreach(src IN LISTS MPO_CROSS_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  list(APPEND MPO_CROSS_CONFIGS "${name}")
endforeach()
if(NOT MPO_CROSS_CONFIGS)
  return()
endif()
set(MPO_CROSS_FAMILIES mpo_quat mpo_euler ekf_quat ekf_euler mpo_vector ekf_vector)
foreach(family IN LISTS MPO_CROSS_FAMILIES)
  set(MPO_CROSS_${family} ${MPO_CROSS_CONFIGS})
  list(FILTER MPO_CROSS_${family} INCLUDE REGEX "^${family}_")
endforeach()

set(scripts "${MPO_CROSS_DIR}/scripts")
set(tools "$<TARGET_FILE_DIR:generated_vectors>")
set(vectors "${MPO_CROSS_WORK}/vectors")
set(MPO_CROSS_TESTS "")

# The expected side: 60 s of the ground scenario at each configuration's own rate.
add_test(NAME cross_vectors COMMAND bash "${scripts}/make_vectors.sh" "${PROJECT_SOURCE_DIR}" "${tools}" "${vectors}"
  ground 60s ${MPO_CROSS_CONFIGS})
set_tests_properties(cross_vectors PROPERTIES FIXTURES_SETUP mpo_cross_vectors)
# The tools reject bad arguments and malformed files with a message and a non-zero exit.
add_test(NAME cross_tool_errors COMMAND bash "${scripts}/tool_errors.sh" "${PROJECT_SOURCE_DIR}" "${tools}" "${MPO_CROSS_WORK}/errors")

foreach(family IN LISTS MPO_CROSS_FAMILIES)
  if(NOT MPO_CROSS_${family})
    continue()
  endif()
  # (a) host compilers, strict C++03: bit-identical to the bit-true model on every word.
  # c28x_emulated: the C28x path (codegen/runtime/mpo_c28x.hpp) that TI's cl2000 takes,
  # built against the host emulations of its intrinsics (issue 19).
  set(c28x_emulation "${PROJECT_SOURCE_DIR}/codegen/tests/c28x/c28x_intrinsics_emulated.hpp")
  foreach(build "g++;-O0;gxx_O0" "g++;-O2;gxx_O2" "clang++;-O2;clangxx_O2" "g++;-O2 -include ${c28x_emulation};c28x_emulated")
    list(GET build 0 cxx)
    list(GET build 1 opt)
    list(GET build 2 tag)
    add_test(NAME cross_host_${tag}_${family} COMMAND bash "${scripts}/host_bitexact.sh" "${PROJECT_SOURCE_DIR}" "${tools}"
      "${vectors}" "${MPO_CROSS_WORK}/host_${tag}" ${cxx} ${opt} ${MPO_CROSS_${family}})
    list(APPEND MPO_CROSS_TESTS cross_host_${tag}_${family})
  endforeach()
  # (b) ATmega2560 (16-bit int): warning-free build, and 40 steps under simavr.
  add_test(NAME cross_avr_simavr_${family} COMMAND bash "${scripts}/avr_simavr.sh" "${PROJECT_SOURCE_DIR}" "${tools}"
    "${vectors}" "${MPO_CROSS_WORK}/avr" 40 ${MPO_CROSS_${family}})
  # (c) soft-float Cortex-M3: undefined symbols in the allow-list; sizes printed.
  add_test(NAME cross_arm_symbols_${family} COMMAND bash "${scripts}/arm_symbols.sh" "${PROJECT_SOURCE_DIR}"
    "${MPO_CROSS_WORK}/arm_${family}" ${MPO_CROSS_${family}})
  list(APPEND MPO_CROSS_TESTS cross_avr_simavr_${family} cross_arm_symbols_${family})
endforeach()

# (d) one changed constant in a copy of a generated source must fail the comparison.
if("mpo_quat_uav" IN_LIST MPO_CROSS_CONFIGS)
  add_test(NAME cross_mutation_constant COMMAND bash "${scripts}/mutation.sh" "${PROJECT_SOURCE_DIR}" "${tools}" "${vectors}"
    "${MPO_CROSS_WORK}/mutation" mpo_quat_uav)
  list(APPEND MPO_CROSS_TESTS cross_mutation_constant)
endif()

set_tests_properties(${MPO_CROSS_TESTS} PROPERTIES FIXTURES_REQUIRED mpo_cross_vectors)
set_tests_properties(cross_vectors cross_tool_errors ${MPO_CROSS_TESTS} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# Issue 19: the cost of every configuration on real instruction sets, as a BENCHMARK
# (README.md "Cost"): Cortex-M3 instructions per step under QEMU -icount, ATmega2560 cycles
# per step under simavr, both runs checked word for word. Not a ctest and not built by
# default: `cmake --build build --target cost_benchmark` (table and work/cost/cost.csv).
add_custom_target(cost_benchmark
  COMMAND bash "${scripts}/cost_benchmark.sh" "${PROJECT_SOURCE_DIR}" "${tools}" "${MPO_CROSS_WORK}/cost"
  DEPENDS generated_vectors compare_vectors
  USES_TERMINAL VERBATIM)
# The benchmark's Cortex-M3 harness proven in CI (no count is asserted): mpo_quat_uav on
# 10 steps under QEMU equals the bit-true words, and a changed expected word is caught.
if("mpo_quat_uav" IN_LIST MPO_CROSS_CONFIGS)
  add_test(NAME cross_qemu_m3_bitexact COMMAND bash "${scripts}/qemu_m3_bitexact.sh" "${PROJECT_SOURCE_DIR}" "${tools}"
    "${MPO_CROSS_WORK}/qemu_m3_bitexact" mpo_quat_uav 10)
  set_tests_properties(cross_qemu_m3_bitexact PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
