# model/: the double-precision reference (DESIGN.md section 3). Depends on Eigen, libhdf5,
# toml++ only. One subfolder per job; every .cpp outside tests/ and bench/ goes in the library.
file(GLOB_RECURSE MPO_MODEL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER MPO_MODEL_SOURCES EXCLUDE REGEX "/model/(tests|bench|calibration)/")

add_library(mpo_model STATIC ${MPO_MODEL_SOURCES})
mpo_include_root(mpo_model model)
target_compile_options(mpo_model PRIVATE ${MPO_HOST_WARNINGS})
target_compile_definitions(mpo_model PRIVATE MPO_PRESET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/presets")
target_link_libraries(mpo_model PUBLIC Eigen3::Eigen PRIVATE PkgConfig::TOMLPP hdf5::hdf5)

# model/calibration/: the magnetometer fits (`mpo calibrate`), a library of its own so that the
# reference itself needs no solver; the ellipsoid fit uses Ipopt.
pkg_check_modules(MPO_CALIBRATION_IPOPT REQUIRED IMPORTED_TARGET ipopt)
file(GLOB MPO_CALIBRATION_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/calibration/*.cpp")
add_library(mpo_calibration STATIC ${MPO_CALIBRATION_SOURCES})
target_compile_options(mpo_calibration PRIVATE ${MPO_HOST_WARNINGS})
target_link_libraries(mpo_calibration PUBLIC mpo_model PRIVATE PkgConfig::MPO_CALIBRATION_IPOPT)

file(GLOB MPO_MODEL_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp")
add_executable(model_tests ${MPO_MODEL_TESTS})
target_compile_options(model_tests PRIVATE ${MPO_HOST_WARNINGS})
target_compile_definitions(model_tests PRIVATE
  MPO_BROAD_DIR="${MPO_BROAD_DIR}"
  MPO_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
target_link_libraries(model_tests PRIVATE mpo_model mpo_calibration GTest::gtest_main)
gtest_discover_tests(model_tests DISCOVERY_TIMEOUT 60)

target_link_libraries(model_tests PRIVATE hdf5::hdf5)
