# The edge scenarios' expectations (issue 4): a library the back-to-back engine links, and
# its tests. Thresholds are committed data (edge_expectations.toml), read at run time.
add_library(mpo_edge_expectations STATIC edge_expectations.cpp)
target_compile_options(mpo_edge_expectations PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_edge_expectations PUBLIC "${PROJECT_SOURCE_DIR}/verification")
target_compile_definitions(mpo_edge_expectations PRIVATE
  MPO_EDGE_EXPECTATIONS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/edge_expectations.toml")
target_link_libraries(mpo_edge_expectations PUBLIC mpo_model PRIVATE PkgConfig::TOMLPP)

add_executable(edge_expectations_tests tests/edge_expectations_test.cpp)
target_compile_options(edge_expectations_tests PRIVATE ${MPO_HOST_WARNINGS})
target_compile_definitions(edge_expectations_tests PRIVATE
  MPO_EDGE_EXPECTATIONS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/edge_expectations.toml")
target_link_libraries(edge_expectations_tests PRIVATE mpo_edge_expectations GTest::gtest_main)
gtest_discover_tests(edge_expectations_tests DISCOVERY_TIMEOUT 60)
