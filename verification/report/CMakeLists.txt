# verification/report/: the report of `mpo verify` (issue 4): checks against the committed
# thresholds, summary.json, figures, index.html, provenance.
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(MPO_REPORT_IPOPT QUIET ipopt)

file(GLOB MPO_REPORT_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(mpo_report STATIC ${MPO_REPORT_SOURCES})
target_compile_options(mpo_report PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_report PUBLIC "${PROJECT_SOURCE_DIR}/verification")
# Ipopt's headers only for its version macro (versions.cpp); not linked.
target_include_directories(mpo_report PRIVATE ${MPO_REPORT_IPOPT_INCLUDE_DIRS})
target_compile_definitions(mpo_report PRIVATE MPO_REPORT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  MPO_REPORT_CMAKE_VERSION="${CMAKE_VERSION}")
target_link_libraries(mpo_report PUBLIC mpo_plot mpo_model nlohmann_json::nlohmann_json
  PRIVATE mpo_fingerprint PkgConfig::TOMLPP Freetype::Freetype PNG::PNG hdf5::hdf5)

file(GLOB MPO_REPORT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp")
if(MPO_REPORT_TESTS)
  add_executable(report_tests ${MPO_REPORT_TESTS})
  target_compile_options(report_tests PRIVATE ${MPO_HOST_WARNINGS})
  target_compile_definitions(report_tests PRIVATE MPO_REPORT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(report_tests PRIVATE mpo_report mpo_test_support GTest::gtest_main PkgConfig::TINYXML2)
  gtest_discover_tests(report_tests DISCOVERY_TIMEOUT 60)
endif()
