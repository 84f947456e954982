# The viewer's engine: src/core and src/analysis as they are, with the embind bindings, compiled
# by emscripten into one boidloop.js (the WebAssembly inside it, so that the page also works opened
# from disk, where a browser fetches no .wasm). The main build runs this through emcmake when
# emscripten is found (BOIDLOOP_WEB) and copies the page beside it.
cmake_minimum_required(VERSION 3.22)
project(boidloop_web LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(BOIDLOOP_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
set(BOIDLOOP_WEB_OUT ${CMAKE_CURRENT_BINARY_DIR}/site CACHE PATH "Where the page and engine go")

# The portable bits of the native build (top of ../CMakeLists.txt); no OpenMP. Exceptions are
# WebAssembly's own, so that a step that turns non-finite reports its message.
add_compile_options(-O2 -Wall -Wextra -Werror -ffp-contract=off -fno-fast-math -fno-math-errno
                    -fno-trapping-math -fwasm-exceptions)

file(GLOB sources CONFIGURE_DEPENDS ${BOIDLOOP_ROOT}/src/core/*.cpp ${BOIDLOOP_ROOT}/src/analysis/*.cpp)
# The profile keys' arithmetic, which does no I/O: the page evaluates them as the command line does.
list(APPEND sources ${BOIDLOOP_ROOT}/src/io/expression.cpp ${BOIDLOOP_ROOT}/src/io/loop_profile.cpp)
# WebAssembly SIMD (-msimd128), which every current browser runs: core's vectors and the loops the
# compiler vectorises become 128-bit instructions that do, lane by lane, the IEEE operations of the
# scalar code (WebAssembly has no fused multiply-add outside relaxed SIMD, not enabled), so the
# bits are those of the native build; the browser tests check the golden hashes.
set(BOIDLOOP_WASM_SIMD ON CACHE BOOL "Compile the engine for WebAssembly SIMD (-msimd128)")
set(simd)
if(BOIDLOOP_WASM_SIMD)
  set(simd -msimd128)
endif()
add_executable(boidloop_wasm ${sources} src/bindings.cpp)
target_compile_options(boidloop_wasm PRIVATE ${simd})
target_include_directories(boidloop_wasm PRIVATE ${BOIDLOOP_ROOT}/src)
target_compile_definitions(boidloop_wasm PRIVATE BOIDLOOP_VERSION="web")
set_target_properties(boidloop_wasm PROPERTIES OUTPUT_NAME boidloop SUFFIX .js
                      RUNTIME_OUTPUT_DIRECTORY ${BOIDLOOP_WEB_OUT})
target_link_options(boidloop_wasm PRIVATE -O2 -fwasm-exceptions ${simd} --bind -sMODULARIZE=1
                    -sEXPORT_NAME=createBoidloop -sSINGLE_FILE=1 -sALLOW_MEMORY_GROWTH=1
                    -sENVIRONMENT=web,worker,node)

# The page: copied beside the engine whenever a file of it changes.
file(GLOB page CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/page/*)
set(copied)
foreach(f ${page})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${BOIDLOOP_WEB_OUT}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${BOIDLOOP_WEB_OUT}/${name}
                     DEPENDS ${f})
  list(APPEND copied ${BOIDLOOP_WEB_OUT}/${name})
endforeach()
add_custom_target(boidloop_page ALL DEPENDS ${copied})
