# codegen/tests/: tests of the fixed-point runtime codegen/runtime/mpo_fixed.hpp (DESIGN.md 6).
set(MPO_RUNTIME_TEST_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Werror)
set(MPO_RUNTIME_CROSS "${CMAKE_CURRENT_SOURCE_DIR}/runtime_cross")
set(MPO_RUNTIME_CROSS_WORK "${CMAKE_CURRENT_BINARY_DIR}/runtime_cross")

# Exact __int128 references for every primitive.
add_executable(runtime_tests runtime_test.cpp runtime_dot_test.cpp)
target_compile_options(runtime_tests PRIVATE ${MPO_RUNTIME_TEST_WARNINGS})
target_include_directories(runtime_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(runtime_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(runtime_tests DISCOVERY_TIMEOUT 60)

# The word operations' 32-bit forms, which a 64-bit host would not take (MPO_NATIVE_64 in
# mpo_fixed.hpp), against the same exact references.
add_executable(runtime_32bit_paths_tests runtime_dot_test.cpp)
target_compile_options(runtime_32bit_paths_tests PRIVATE ${MPO_RUNTIME_TEST_WARNINGS})
target_compile_definitions(runtime_32bit_paths_tests PRIVATE MPO_FORCE_32BIT_PATHS)
target_include_directories(runtime_32bit_paths_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(runtime_32bit_paths_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(runtime_32bit_paths_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "Force32.")

# The same header with MPO_FIXED_TRAP: overflow calls mpo_fixed_trap() (defined by the test).
add_executable(runtime_trap_tests runtime_trap_test.cpp)
target_compile_options(runtime_trap_tests PRIVATE ${MPO_RUNTIME_TEST_WARNINGS})
target_compile_definitions(runtime_trap_tests PRIVATE MPO_FIXED_TRAP)
target_include_directories(runtime_trap_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(runtime_trap_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(runtime_trap_tests DISCOVERY_TIMEOUT 60)

# Strict C++03 on the host (TI's cl2000 accepts no more), every template instantiated.
add_test(NAME runtime_cxx03_gxx
  COMMAND bash "${MPO_RUNTIME_CROSS}/check_cxx03.sh" g++ "${PROJECT_SOURCE_DIR}"
          "${MPO_RUNTIME_CROSS}/cxx03_instantiate.cpp")
add_test(NAME runtime_cxx03_clangxx
  COMMAND bash "${MPO_RUNTIME_CROSS}/check_cxx03.sh" clang++ "${PROJECT_SOURCE_DIR}"
          "${MPO_RUNTIME_CROSS}/cxx03_instantiate.cpp" --optional)

# Which forced-inline definition mpo_fixed.hpp selects under each compiler's predefined
# macros (issue 19): the header preprocessed with the host's own macros removed (-undef
# drops __GNUC__) and TI's cl2000 macros set as SPRU514 Table 2-30 lists them.
set(MPO_TI_MACROS -D__TI_COMPILER_VERSION__=22006000 -D__TMS320C2000__=1 -D__TMS320C28XX__=1 -D__TI_EABI__=1)
function(mpo_inline_selection_test name expected)
  add_test(NAME runtime_inline_selection_${name}
    COMMAND ${CMAKE_CXX_COMPILER} -E -dM -undef -nostdinc -I${MPO_RUNTIME_CROSS}/stub_include ${ARGN} -x c++
            ${PROJECT_SOURCE_DIR}/codegen/runtime/mpo_fixed.hpp)
  set_tests_properties(runtime_inline_selection_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
endfunction()
mpo_inline_selection_test(ti_gcc_extensions "#define MPO_SMALL_OP inline __attribute__\\(\\(always_inline\\)\\)"
                          ${MPO_TI_MACROS} -D__TI_GNU_ATTRIBUTE_SUPPORT__=1)
mpo_inline_selection_test(ti_strict_ansi "#define MPO_SMALL_OP _Pragma\\(\"FUNC_ALWAYS_INLINE\"\\) inline"
                          ${MPO_TI_MACROS} -D__TI_STRICT_ANSI_MODE__=1)
mpo_inline_selection_test(gcc "#define MPO_SMALL_OP inline __attribute__\\(\\(always_inline\\)\\)" -D__GNUC__=12)
mpo_inline_selection_test(unknown_compiler "#define MPO_SMALL_OP inline\n")
mpo_inline_selection_test(ti_out_of_line "#define MPO_SMALL_OP inline\n"
                          ${MPO_TI_MACROS} -D__TI_GNU_ATTRIBUTE_SUPPORT__=1 -DMPO_STEP_OPS_OUT_OF_LINE)

# Cross-target proxies: 16-bit int under simavr, soft-float Cortex-M symbols. A missing
# tool fails when CI is "true" and skips (77) otherwise.
add_test(NAME runtime_cross_avr_simavr
  COMMAND bash "${MPO_RUNTIME_CROSS}/avr_simavr.sh" "${PROJECT_SOURCE_DIR}" "${MPO_RUNTIME_CROSS_WORK}/avr")
add_test(NAME runtime_cross_arm_symbols
  COMMAND bash "${MPO_RUNTIME_CROSS}/arm_symbols.sh" "${PROJECT_SOURCE_DIR}" "${MPO_RUNTIME_CROSS_WORK}/arm")
# The symbol check must itself be able to fail: a probe that uses double is rejected.
add_test(NAME runtime_cross_arm_rejects_float
  COMMAND bash "${MPO_RUNTIME_CROSS}/arm_symbols.sh" "${PROJECT_SOURCE_DIR}" "${MPO_RUNTIME_CROSS_WORK}/arm_probe"
          "${MPO_RUNTIME_CROSS}/float_probe.cpp" --expect-reject)
set_tests_properties(runtime_cxx03_gxx runtime_cxx03_clangxx runtime_cross_avr_simavr
  runtime_cross_arm_symbols runtime_cross_arm_rejects_float PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
set_tests_properties(runtime_cross_avr_simavr PROPERTIES ENVIRONMENT "HOST_CXX=${CMAKE_CXX_COMPILER}")

# The same exact-reference tests under UBSan (DESIGN.md 6: no undefined behaviour): any
# signed overflow or bad shift in the header aborts the test.
add_executable(runtime_tests_ubsan runtime_test.cpp runtime_dot_test.cpp)
target_compile_options(runtime_tests_ubsan PRIVATE ${MPO_RUNTIME_TEST_WARNINGS}
  -fsanitize=undefined -fno-sanitize-recover=all)
target_link_options(runtime_tests_ubsan PRIVATE -fsanitize=undefined)
target_include_directories(runtime_tests_ubsan PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(runtime_tests_ubsan PRIVATE GTest::gtest_main)
gtest_discover_tests(runtime_tests_ubsan TEST_PREFIX "ubsan." DISCOVERY_TIMEOUT 60)

# The C28x path of the runtime (codegen/runtime/mpo_c28x.hpp, issue 19): TI's intrinsics
# emulated on the host (c28x/c28x_intrinsics_emulated.hpp, included first), the runtime's
# exact-reference tests run through it, and the intrinsic forms' own exhaustive, random and
# edge tests. The generated steps built the same way: verification/cross, cross_host_c28x_*.
set(MPO_C28X_EMULATION "${CMAKE_CURRENT_SOURCE_DIR}/c28x/c28x_intrinsics_emulated.hpp")
add_executable(runtime_c28x_path_tests runtime_test.cpp runtime_dot_test.cpp c28x_path_test.cpp)
target_compile_options(runtime_c28x_path_tests PRIVATE ${MPO_RUNTIME_TEST_WARNINGS} -include ${MPO_C28X_EMULATION})
target_include_directories(runtime_c28x_path_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(runtime_c28x_path_tests PRIVATE GTest::gtest_main)
gtest_discover_tests(runtime_c28x_path_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX "c28x.")
# The same under UBSan: no signed overflow or bad shift on the C28x path either.
add_executable(runtime_c28x_path_tests_ubsan runtime_test.cpp runtime_dot_test.cpp c28x_path_test.cpp)
target_compile_options(runtime_c28x_path_tests_ubsan PRIVATE ${MPO_RUNTIME_TEST_WARNINGS} -include ${MPO_C28X_EMULATION}
  -fsanitize=undefined -fno-sanitize-recover=all)
target_link_options(runtime_c28x_path_tests_ubsan PRIVATE -fsanitize=undefined)
target_include_directories(runtime_c28x_path_tests_ubsan PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(runtime_c28x_path_tests_ubsan PRIVATE GTest::gtest_main)
gtest_discover_tests(runtime_c28x_path_tests_ubsan DISCOVERY_TIMEOUT 60 TEST_PREFIX "c28x.ubsan.")
