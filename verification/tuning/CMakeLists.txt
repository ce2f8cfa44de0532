# verification/tuning/: `mpo tune` (issue 6), Ipopt over a configuration's continuous
# parameters against a metric of the double reference (or the generated step) on logs with truth.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
file(GLOB MPO_TUNING_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(mpo_tuning STATIC ${MPO_TUNING_SOURCES})
target_compile_options(mpo_tuning PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_tuning PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
find_package(Threads REQUIRED)
target_link_libraries(mpo_tuning PUBLIC mpo_model mpo_codegen PRIVATE PkgConfig::IPOPT PkgConfig::TOMLPP Threads::Threads)

file(GLOB MPO_TUNING_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp")
if(MPO_TUNING_TESTS)
  add_executable(tuning_tests ${MPO_TUNING_TESTS})
  target_compile_options(tuning_tests PRIVATE ${MPO_HOST_WARNINGS})
  target_compile_definitions(tuning_tests PRIVATE MPO_BROAD_DIR="${MPO_BROAD_DIR}"
    MPO_MATHFN_DATA_DIR="${PROJECT_SOURCE_DIR}/codegen/mathfn/data"
    MPO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(tuning_tests PRIVATE mpo_tuning mpo_model GTest::gtest_main)
  gtest_discover_tests(tuning_tests DISCOVERY_TIMEOUT 60)
endif()
