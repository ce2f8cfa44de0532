# verification/backtoback/: the three implementations side by side (issue 4). Needs the
# generated code (mpo_generated), so it exists only when generated/ has configurations.
file(GLOB MPO_BACKTOBACK_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(mpo_backtoback STATIC ${MPO_BACKTOBACK_SOURCES})
target_compile_options(mpo_backtoback PRIVATE ${MPO_HOST_WARNINGS})
target_include_directories(mpo_backtoback PUBLIC "${PROJECT_SOURCE_DIR}/verification" PRIVATE "${PROJECT_BINARY_DIR}/generated")
target_compile_definitions(mpo_backtoback PRIVATE MPO_HAVE_GENERATED=1)
target_link_libraries(mpo_backtoback PUBLIC mpo_verification mpo_codegen mpo_generated mpo_edge_expectations mpo_fingerprint Threads::Threads)
target_link_libraries(mpo_backtoback PRIVATE ${CMAKE_DL_LIBS})

# External configurations (issue 17) are compiled at run time with this build's compiler
# and optimisation, as generated/ is compiled here; plugin/ (the object's entry source) is
# outside the glob above since it is built only then.
string(TOUPPER "${CMAKE_BUILD_TYPE}" MPO_BUILD_TYPE_UPPER)
set(MPO_PLUGIN_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${MPO_BUILD_TYPE_UPPER}}")
if(MPO_SANITIZE)
  list(JOIN MPO_SANITIZE_OPTIONS " " MPO_PLUGIN_SANITIZE_FLAGS)
  string(APPEND MPO_PLUGIN_BUILD_FLAGS " ${MPO_PLUGIN_SANITIZE_FLAGS}")
endif()
target_compile_definitions(mpo_backtoback PRIVATE MPO_PLUGIN_CMAKE_CXX="${CMAKE_CXX_COMPILER}"
  MPO_PLUGIN_BUILD_FLAGS="${MPO_PLUGIN_BUILD_FLAGS}" MPO_PLUGIN_BUILD_CACHE="${PROJECT_BINARY_DIR}/plugin_cache")
