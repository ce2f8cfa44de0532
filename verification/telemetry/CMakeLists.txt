# verification/telemetry/: the host-side decoder of the firmware's telemetry frames
# (target/telemetry/FRAME.md). It reuses the firmware's frame type and CRC (mpo_firmware).
add_library(mpo_telemetry_decoder STATIC telemetry_decoder.cpp)
target_compile_options(mpo_telemetry_decoder PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_telemetry_decoder PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(mpo_telemetry_decoder PUBLIC mpo_firmware)

file(GLOB MPO_TELEMETRY_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp")
add_executable(telemetry_tests ${MPO_TELEMETRY_TESTS})
target_compile_options(telemetry_tests PRIVATE ${MPO_HOST_WARNINGS})
target_link_libraries(telemetry_tests PRIVATE mpo_telemetry_decoder GTest::gtest_main)
gtest_discover_tests(telemetry_tests DISCOVERY_TIMEOUT 60)
