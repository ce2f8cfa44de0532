# verification/backtoback/: the three implementations side by side (issue 4). Needs the
# generated code (mpo_generated), so it exists only when generated/ has configurations.
file(GLOB MPO_BACKTOBACK_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(mpo_backtoback STATIC ${MPO_BACKTOBACK_SOURCES})
target_compile_options(mpo_backtoback PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_backtoback PUBLIC "${PROJECT_SOURCE_DIR}/verification" PRIVATE "${PROJECT_BINARY_DIR}/generated")
target_compile_definitions(mpo_backtoback PRIVATE MPO_HAVE_GENERATED=1)
target_link_libraries(mpo_backtoback PUBLIC mpo_verification mpo_codegen mpo_generated mpo_edge_expectations mpo_fingerprint Threads::Threads)
