cmake_minimum_required(VERSION 3.18)
project(mpo_ahrs VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the reference is run over long logs.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Doubles must not depend on the machine: no fused multiply-add contraction, no -march=native.
add_compile_options(-ffp-contract=off)
set(MPO_HOST_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)

# The sanitizer build (issue 4): the back-to-back suite on shortened logs under ASan and
# UBSan, every finding fatal. Built in its own folder by .ci/sanitize.sh.
option(MPO_SANITIZE "Build with -fsanitize=undefined,address" OFF)
if(MPO_SANITIZE)
  # -O1 after the build type's flags: it wins, and compiles the large generated steps under
  # ASan far faster than -O2 -g while still running the logs at a usable speed.
  # (external configurations' objects are compiled with them too: verification/backtoback/)
  set(MPO_SANITIZE_OPTIONS -fsanitize=undefined,address -fno-sanitize-recover=all -fno-omit-frame-pointer -O1)
  add_compile_options(${MPO_SANITIZE_OPTIONS})
  add_link_options(-fsanitize=undefined,address)
endif()

option(MPO_WERROR "Treat warnings as errors" ON)
if(MPO_WERROR)
  list(APPEND MPO_HOST_WARNINGS -Werror)
endif()

# Each top-level folder is a library whose public include root is a folder holding only
# a link to it, so that "#include \"model/...\"" works and nothing else leaks across the
# dependency lines of DESIGN.md section 3.
function(mpo_include_root target folder)
  set(root "${PROJECT_BINARY_DIR}/include_roots/${folder}")
  file(MAKE_DIRECTORY "${root}")
  if(NOT EXISTS "${root}/${folder}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}" "${root}/${folder}" SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC "${root}")
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
# Tests only: a real XML parser reads `mpo verify --junit` back.
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

set(MPO_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared folder beside the project")
set(MPO_BROAD_DIR "${MPO_SHARED_DIR}/datasets/broad" CACHE PATH "BROAD HDF5 trials")

enable_testing()
include(GoogleTest)

add_subdirectory(model)
add_subdirectory(codegen)
add_subdirectory(generated)
add_subdirectory(target)
add_subdirectory(verification)
