# target/: the F28335 firmware (issue 5), in the C++03 subset of DESIGN.md section 6:
# <stdint.h> types only, no 8-bit types, no heap, no floats, no exceptions, no STL. Every
# .cpp outside tests/, fuzz/ and f28335/ (the chip-only start-up, linker command file and
# toolchain file) is built here for the host as strict C++03 with -Wconversion, so the same
# driver and loop code runs in CI against the simulated peripherals in verification/.
file(GLOB_RECURSE MPO_FIRMWARE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER MPO_FIRMWARE_SOURCES EXCLUDE REGEX "/target/(tests|fuzz|f28335)/")
if(MPO_FIRMWARE_SOURCES)
  add_library(mpo_firmware STATIC ${MPO_FIRMWARE_SOURCES})
  set_target_properties(mpo_firmware PROPERTIES CXX_STANDARD 98 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_compile_options(mpo_firmware PRIVATE ${MPO_HOST_WARNINGS} -Wno-long-long -Wconversion)
  mpo_include_root(mpo_firmware target)

  file(GLOB MPO_FIRMWARE_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp")
  if(MPO_FIRMWARE_TESTS)
    add_executable(firmware_tests ${MPO_FIRMWARE_TESTS})
    target_compile_options(firmware_tests PRIVATE ${MPO_HOST_WARNINGS})
    target_compile_definitions(firmware_tests PRIVATE MPO_FIRMWARE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/tests/data"
      MPO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MPO_SHARED_SPECS_DIR="${PROJECT_SOURCE_DIR}/../shared/specs")
    target_link_libraries(firmware_tests PRIVATE mpo_firmware GTest::gtest_main)
    gtest_discover_tests(firmware_tests DISCOVERY_TIMEOUT 60)
  endif()
endif()

# The F28335 image's own project (target/f28335/CMakeLists.txt, for TI's compiler) configured
# with the host compiler: every source it names exists and the configuration is generated.
add_test(NAME firmware_image_configures
         COMMAND ${CMAKE_COMMAND} -S "${CMAKE_CURRENT_SOURCE_DIR}/f28335" -B "${CMAKE_CURRENT_BINARY_DIR}/f28335-configure"
                 -DMPO_CONFIG=mpo_quat_uav_tuned)

# A configuration generated for another board does not compile against the firmware
# (issue 18, target/loop/board_check.hpp): mpo_vector_broad_best runs at 285.7 Hz on BROAD's
# sensor scales. The chip's main compiled (syntax only) for it must fail naming the rate and
# the scales; compiled for a 50 Hz ADIS16407 configuration it builds (cross_firmware).
foreach(mismatch sample_rate_is_not_the_loop_rate gyro_lsb_is_not_the_adis16407_drivers)
  add_test(NAME firmware_refuses_another_boards_configuration_${mismatch}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++98 -fsyntax-only -I${PROJECT_SOURCE_DIR} -I${PROJECT_SOURCE_DIR}/generated
                   -DMPO_CONFIG=mpo_vector_broad_best "-DMPO_CONFIG_HEADER=\"mpo_vector_broad_best/mpo_vector_broad_best.hpp\""
                   ${CMAKE_CURRENT_SOURCE_DIR}/f28335/main_f28335.cpp)
  set_tests_properties(firmware_refuses_another_boards_configuration_${mismatch} PROPERTIES
                       PASS_REGULAR_EXPRESSION "mpo_vector_broad_best_${mismatch}")
endforeach()
