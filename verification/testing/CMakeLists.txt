# verification/testing/: support code shared by the harness's test executables.
add_library(mpo_test_support STATIC temp_dir.cpp scoped_environment.cpp)
target_compile_options(mpo_test_support PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_test_support PUBLIC "${PROJECT_SOURCE_DIR}/verification")
