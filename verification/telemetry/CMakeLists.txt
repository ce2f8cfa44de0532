# verification/telemetry/: the host side of the firmware's telemetry (target/telemetry/FRAME.md):
# the decoder, the CSV both `mpo firmware-run` and `mpo telemetry` write, the live summary and
# the serial port `mpo telemetry` reads. It reuses the firmware's frame type, CRC and fault
# bits (mpo_firmware) and the reference's rotations for the attitude in degrees (mpo_model).
# One library: `mpo` links it through mpo_firmware_run (verification/peripherals/).
add_library(mpo_telemetry_decoder STATIC telemetry_decoder.cpp telemetry_csv.cpp telemetry_fields.cpp
  telemetry_monitor.cpp serial_port.cpp staged_file.cpp)
target_compile_options(mpo_telemetry_decoder PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_telemetry_decoder PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(mpo_telemetry_decoder PUBLIC mpo_firmware mpo_model)

file(GLOB MPO_TELEMETRY_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp")
add_executable(telemetry_tests ${MPO_TELEMETRY_TESTS})
target_compile_options(telemetry_tests PRIVATE ${MPO_HOST_WARNINGS})
target_link_libraries(telemetry_tests PRIVATE mpo_telemetry_decoder GTest::gtest_main)
# `mpo telemetry` fed the firmware's own stream through a pseudo-terminal: this executable
# has the firmware's encoder, which verification_tests does not link. It runs `mpo` with the
# harness's child-process helpers and `mpo firmware-run` for the reference CSV.
target_sources(telemetry_tests PRIVATE "${PROJECT_SOURCE_DIR}/verification/tests/cli_test_support.cpp")
target_include_directories(telemetry_tests PRIVATE "${PROJECT_SOURCE_DIR}/verification/tests")
target_link_libraries(telemetry_tests PRIVATE mpo_test_support)
target_compile_definitions(telemetry_tests PRIVATE MPO_EXE="$<TARGET_FILE:mpo>")
if(TARGET mpo_generated)  # mpo_firmware_run and mpo are defined after this folder
  target_link_libraries(telemetry_tests PRIVATE mpo_firmware_run)
  target_compile_definitions(telemetry_tests PRIVATE MPO_HAVE_GENERATED=1)
endif()
add_dependencies(telemetry_tests mpo)
gtest_discover_tests(telemetry_tests DISCOVERY_TIMEOUT 60)
