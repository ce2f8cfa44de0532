# verification/fingerprint/: SHA-256 of the input logs and data files, for the back-to-back
# engine's LogInfo and the report's provenance (OpenSSL's libcrypto).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(mpo_fingerprint STATIC sha256.cpp)
target_compile_options(mpo_fingerprint PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_fingerprint PUBLIC "${PROJECT_SOURCE_DIR}/verification")
target_link_libraries(mpo_fingerprint PRIVATE OpenSSL::Crypto)
