find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per layer; one test file per source file.
function(boidloop_layer_tests layer)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${layer} ${sources})
  target_link_libraries(test_${layer} PRIVATE ${ARGN} GTest::gtest_main)
  target_include_directories(test_${layer} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${layer} PRIVATE
    BOIDLOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BOIDLOOP_EXE="$<IF:$<TARGET_EXISTS:boidloop>,$<TARGET_FILE:boidloop>,>")
  gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

boidloop_layer_tests(core boidloop_analysis)
boidloop_layer_tests(analysis boidloop_analysis)
if(BOIDLOOP_APPS)
  boidloop_layer_tests(io boidloop_io)
  boidloop_layer_tests(render boidloop_render)
  boidloop_layer_tests(cli boidloop_cli)
endif()
