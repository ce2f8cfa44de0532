# verification/: the harness and the `mpo` executable (DESIGN.md section 3).
add_subdirectory(fingerprint)
add_subdirectory(testing)
add_subdirectory(backtoback/edge)
add_subdirectory(plot)
add_subdirectory(telemetry)
add_subdirectory(peripherals)
add_subdirectory(tuning)
file(GLOB_RECURSE MPO_VERIFICATION_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/experiments/*.cpp")
add_library(mpo_verification STATIC ${MPO_VERIFICATION_SOURCES})
target_compile_options(mpo_verification PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_verification PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(mpo_verification PUBLIC mpo_model)

find_package(Threads REQUIRED)
if(TARGET mpo_generated)
  add_subdirectory(backtoback)
endif()

file(GLOB MPO_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(mpo ${MPO_CLI_SOURCES})
target_compile_options(mpo PRIVATE ${MPO_HOST_WARNINGS})
target_link_libraries(mpo PRIVATE mpo_verification mpo_tuning mpo_codegen mpo_firmware mpo_calibration CLI11::CLI11 nlohmann_json::nlohmann_json
  PkgConfig::TOMLPP)
if(TARGET mpo_backtoback)  # `mpo verify` needs the generated code compiled in
  target_link_libraries(mpo PRIVATE mpo_backtoback mpo_report mpo_firmware_run)
  target_compile_definitions(mpo PRIVATE MPO_HAVE_GENERATED=1 MPO_BROAD_DIR="${MPO_BROAD_DIR}")
  # The whole back-to-back suite (issue 4): every committed configuration on its default
  # logs, with a report; the test fails when any check of the thresholds file fails.
  add_test(NAME Verify.EveryConfigurationOnItsDefaultLogs
           COMMAND mpo verify --report "${PROJECT_BINARY_DIR}/reports/verify")
  set_tests_properties(Verify.EveryConfigurationOnItsDefaultLogs PROPERTIES TIMEOUT 3000)
endif()
target_include_directories(mpo PRIVATE "${PROJECT_BINARY_DIR}/codegen")
target_compile_definitions(mpo PRIVATE MPO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(mpo mpo_generator_hash)

file(GLOB MPO_CLI_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp")
if(MPO_CLI_TESTS)
  add_executable(verification_tests ${MPO_CLI_TESTS})
  target_compile_options(verification_tests PRIVATE ${MPO_HOST_WARNINGS})
  target_compile_definitions(verification_tests PRIVATE MPO_EXE="$<TARGET_FILE:mpo>" MPO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MPO_BROAD_DIR="${MPO_BROAD_DIR}")
  target_link_libraries(verification_tests PRIVATE mpo_verification mpo_codegen mpo_calibration mpo_test_support GTest::gtest_main
    PkgConfig::TINYXML2)
  target_compile_definitions(verification_tests PRIVATE MPO_MATHFN_DATA_DIR="${PROJECT_SOURCE_DIR}/codegen/mathfn/data")
  if(TARGET mpo_generated)
    target_link_libraries(verification_tests PRIVATE mpo_backtoback)
    target_include_directories(verification_tests PRIVATE "${PROJECT_BINARY_DIR}/generated")
    target_compile_definitions(verification_tests PRIVATE MPO_HAVE_GENERATED=1)
  endif()
  add_dependencies(verification_tests mpo)
  gtest_discover_tests(verification_tests DISCOVERY_TIMEOUT 60)
endif()

add_executable(reference_bench "${CMAKE_CURRENT_SOURCE_DIR}/bench/reference_bench.cpp")
target_compile_options(reference_bench PRIVATE ${MPO_HOST_WARNINGS})
target_link_libraries(reference_bench PRIVATE mpo_verification benchmark::benchmark_main)
# Instructions per step under callgrind (bench/callgrind_steps.sh), not a test.
if(TARGET mpo_generated)
  add_executable(generated_step_bench "${CMAKE_CURRENT_SOURCE_DIR}/bench/generated_step_bench.cpp")
  target_compile_options(generated_step_bench PRIVATE ${MPO_HOST_WARNINGS})
  target_link_libraries(generated_step_bench PRIVATE mpo_verification mpo_codegen mpo_generated)
  target_include_directories(generated_step_bench PRIVATE "${PROJECT_BINARY_DIR}/generated")
  target_compile_definitions(generated_step_bench PRIVATE MPO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# generated/ built a second time with MPO_FIXED_TRAP (issue 3, trap mode): the same sources,
# standard and flags as mpo_generated, read from that target so the two cannot drift. The
# test is its own executable: the runtime's inline functions differ between the two builds
# and must not meet in one link (nor meet the bit-true model's copy in mpo_codegen).
if(TARGET mpo_generated)
  get_target_property(MPO_GENERATED_TRAP_SOURCES mpo_generated SOURCES)
  get_target_property(MPO_GENERATED_TRAP_OPTIONS mpo_generated COMPILE_OPTIONS)
  add_library(mpo_generated_trap STATIC ${MPO_GENERATED_TRAP_SOURCES})
  foreach(property CXX_STANDARD CXX_STANDARD_REQUIRED CXX_EXTENSIONS)
    get_target_property(value mpo_generated ${property})
    set_target_properties(mpo_generated_trap PROPERTIES ${property} ${value})
  endforeach()
  target_compile_options(mpo_generated_trap PRIVATE ${MPO_GENERATED_TRAP_OPTIONS})
  target_compile_definitions(mpo_generated_trap PUBLIC MPO_FIXED_TRAP)
  target_include_directories(mpo_generated_trap PUBLIC "${PROJECT_SOURCE_DIR}/generated")

  add_executable(verification_trap_tests trap_tests/trap_test.cpp backtoback/generated_steps.cpp tests/test_logs.cpp)
  target_compile_options(verification_trap_tests PRIVATE ${MPO_HOST_WARNINGS})
  target_compile_definitions(verification_trap_tests PRIVATE MPO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MPO_BROAD_DIR="${MPO_BROAD_DIR}"
    MPO_HAVE_GENERATED=1)
  target_include_directories(verification_trap_tests PRIVATE "${PROJECT_BINARY_DIR}/generated" "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(verification_trap_tests PRIVATE mpo_generated_trap mpo_model GTest::gtest_main)
  gtest_discover_tests(verification_trap_tests DISCOVERY_TIMEOUT 60)
endif()
add_subdirectory(cross)
add_subdirectory(report)
