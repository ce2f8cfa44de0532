# CMake toolchain file for TI's C2000 compiler (cl2000) and the F28335 (issue 5).
# UNTESTED HERE: cl2000 is not installable on this project's machines (DESIGN.md 6); the CI
# builds the same sources for the host instead. Usage (target/f28335/CMakeLists.txt):
#   cmake -S target/f28335 -B build-f28335 -DCMAKE_TOOLCHAIN_FILE=target/f28335/toolchain-cl2000.cmake \
#         -DTI_CGT_C2000=/opt/ti/ti-cgt-c2000_22.6.1.LTS -DMPO_CONFIG=mpo_quat_uav_tuned
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR c28x)
set(TI_CGT_C2000 "$ENV{TI_CGT_C2000}" CACHE PATH "TI C2000 code generation tools")
set(CMAKE_C_COMPILER "${TI_CGT_C2000}/bin/cl2000")
set(CMAKE_CXX_COMPILER "${TI_CGT_C2000}/bin/cl2000")
# C28x with the FPU32 off (the generated step is integer only), EABI, C++03 (SPRU514:
# the only C++ standard of cl2000), no exceptions or RTTI (off by default), warnings as
# errors; -O2 for speed, as the cycle estimate of `mpo cost` assumes.
set(CMAKE_CXX_FLAGS_INIT "-v28 -ml -mt --abi=eabi -O2 --diag_warning=225 --emit_warnings_as_errors")
# The stack and heap sizes are F28335.cmd's (-stack, -heap): one place. The entry point is
# code_start, so a debugger's load starts where the boot ROM's branch does.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-z --rom_model --entry_point=code_start")
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
