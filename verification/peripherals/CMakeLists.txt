# verification/peripherals/: the host side of the firmware's HAL (issue 5): a bus of
# simulated F28335 peripherals and the parts on them (ADIS16407 on SPI-A, GPS on SCI), so
# the unchanged driver and loop code of target/ runs in CI.
#   mpo_host_hal:    the bus and target/hal/hal.hpp's host definitions;
#   mpo_peripherals: the peripheral and part models. Linking it brings the firmware and the
#                    host HAL after it, in the order static libraries need (models, then the
#                    drivers that call the HAL, then the HAL).
add_library(mpo_host_hal STATIC host_bus.cpp host_hal.cpp)
target_compile_options(mpo_host_hal PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_host_hal PUBLIC "${PROJECT_SOURCE_DIR}/verification")
target_link_libraries(mpo_host_hal PUBLIC mpo_firmware)

file(GLOB MPO_PERIPHERAL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER MPO_PERIPHERAL_SOURCES EXCLUDE REGEX "/(host_bus|host_hal|firmware_dispatch)\\.cpp$")
if(MPO_PERIPHERAL_SOURCES)
  add_library(mpo_peripherals STATIC ${MPO_PERIPHERAL_SOURCES})
else()
  add_library(mpo_peripherals INTERFACE)
endif()
if(MPO_PERIPHERAL_SOURCES)
  target_compile_options(mpo_peripherals PRIVATE ${MPO_HOST_WARNINGS})
  target_include_directories(mpo_peripherals PUBLIC "${PROJECT_SOURCE_DIR}/verification")
  target_link_libraries(mpo_peripherals PUBLIC mpo_model mpo_firmware mpo_host_hal)
else()
  target_link_libraries(mpo_peripherals INTERFACE mpo_model mpo_firmware mpo_host_hal)
endif()

file(GLOB MPO_PERIPHERAL_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp")
if(MPO_PERIPHERAL_TESTS)
  add_executable(peripherals_tests ${MPO_PERIPHERAL_TESTS})
  target_compile_options(peripherals_tests PRIVATE ${MPO_HOST_WARNINGS})
  target_link_libraries(peripherals_tests PRIVATE mpo_peripherals mpo_telemetry_decoder GTest::gtest_main)
  gtest_discover_tests(peripherals_tests DISCOVERY_TIMEOUT 60)
endif()

# Firmware in the loop: every committed 50 Hz configuration through the whole firmware on
# the simulated peripherals, against the generated step called directly.
if(TARGET mpo_generated)
  add_executable(firmware_in_the_loop_tests fil/firmware_in_the_loop_test.cpp fil/firmware_faults_test.cpp)
  target_compile_options(firmware_in_the_loop_tests PRIVATE ${MPO_HOST_WARNINGS})
  target_include_directories(firmware_in_the_loop_tests PRIVATE "${PROJECT_BINARY_DIR}/generated")
  target_compile_definitions(firmware_in_the_loop_tests PRIVATE MPO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(firmware_in_the_loop_tests PRIVATE mpo_peripherals mpo_telemetry_decoder mpo_generated GTest::gtest_main)
  gtest_discover_tests(firmware_in_the_loop_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

  # `mpo firmware-run`: the same rig for any compiled-in configuration, by name.
  add_library(mpo_firmware_run STATIC firmware_dispatch.cpp)
  target_compile_options(mpo_firmware_run PRIVATE ${MPO_HOST_WARNINGS})
  target_include_directories(mpo_firmware_run PRIVATE "${PROJECT_BINARY_DIR}/generated")
  target_link_libraries(mpo_firmware_run PUBLIC mpo_peripherals mpo_telemetry_decoder mpo_generated)
endif()
