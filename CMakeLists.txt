cmake_minimum_required(VERSION 3.22)
project(boidloop VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BOIDLOOP_OPENMP "Threads inside a step (OpenMP)" ON)
option(BOIDLOOP_APPS "The boidloop command and its io/render layers" ON)
option(BOIDLOOP_TESTS "Unit and integration tests" ON)
option(BOIDLOOP_BENCH "Google Benchmark targets" ON)
option(BOIDLOOP_WERROR "Warnings are errors" ON)

# Portable bits: no fused multiply-add, no fast-math, anywhere in the project. (-fno-math-errno
# and -fno-trapping-math only let sqrt compile to the instruction and masked loops vectorise;
# every value is still the IEEE result of the source expression.)
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math -fno-math-errno -fno-trapping-math)
# AVX2 without FMA changes no bit (each lane is the same IEEE operation, and contraction is off)
# and doubles the width of the force loops. AUTO uses it where this machine has it.
set(BOIDLOOP_AVX2 AUTO CACHE STRING "Compile for x86-64-v3 (AVX2): ON, OFF or AUTO")
if(BOIDLOOP_AVX2 STREQUAL "AUTO" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  if(EXISTS /proc/cpuinfo)
    file(READ /proc/cpuinfo _cpuinfo)
    if(_cpuinfo MATCHES " avx2 ")
      set(_use_avx2 ON)
    endif()
  endif()
elseif(BOIDLOOP_AVX2)
  set(_use_avx2 ON)
endif()
if(_use_avx2 AND NOT EMSCRIPTEN)
  add_compile_options(-march=x86-64-v3 -mno-fma)
endif()

if(BOIDLOOP_WERROR)
  add_compile_options(-Werror)
endif()

if(BOIDLOOP_OPENMP)
  find_package(OpenMP REQUIRED)
endif()

file(GLOB CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
add_library(boidloop_core STATIC ${CORE_SOURCES})
target_include_directories(boidloop_core PUBLIC src)
target_compile_definitions(boidloop_core PUBLIC BOIDLOOP_VERSION="${PROJECT_VERSION}")
if(BOIDLOOP_OPENMP)
  target_link_libraries(boidloop_core PUBLIC OpenMP::OpenMP_CXX)
endif()

file(GLOB ANALYSIS_SOURCES CONFIGURE_DEPENDS src/analysis/*.cpp)
add_library(boidloop_analysis STATIC ${ANALYSIS_SOURCES})
target_link_libraries(boidloop_analysis PUBLIC boidloop_core)

if(BOIDLOOP_APPS)
  find_package(tomlplusplus REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

  file(GLOB IO_SOURCES CONFIGURE_DEPENDS src/io/*.cpp)
  add_library(boidloop_io STATIC ${IO_SOURCES})
  target_link_libraries(boidloop_io PUBLIC boidloop_analysis tomlplusplus::tomlplusplus
                                           nlohmann_json::nlohmann_json)

  file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS src/render/*.cpp)
  add_library(boidloop_render STATIC ${RENDER_SOURCES})
  target_link_libraries(boidloop_render PUBLIC boidloop_io PkgConfig::CAIRO)

  file(GLOB SWEEP_SOURCES CONFIGURE_DEPENDS src/sweep/*.cpp)
  add_library(boidloop_sweep STATIC ${SWEEP_SOURCES})
  target_link_libraries(boidloop_sweep PUBLIC boidloop_render)
  # Sweeps across ranks under mpirun (Debian's OpenMPI); without MPI a sweep uses one process.
  option(BOIDLOOP_MPI "Share a sweep's runs across MPI ranks (when MPI is found)" ON)
  if(BOIDLOOP_MPI)
    find_package(MPI COMPONENTS CXX)
    if(MPI_CXX_FOUND)
      target_link_libraries(boidloop_sweep PUBLIC MPI::MPI_CXX)
      target_compile_definitions(boidloop_sweep PUBLIC BOIDLOOP_HAVE_MPI=1)
    endif()
  endif()

  file(GLOB CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
  list(FILTER CLI_SOURCES EXCLUDE REGEX "main\\.cpp$")
  add_library(boidloop_cli STATIC ${CLI_SOURCES})
  target_link_libraries(boidloop_cli PUBLIC boidloop_io boidloop_render boidloop_sweep CLI11::CLI11)
  # `boidloop paper` finds its presets (configs/paper/) and plotting scripts (scripts/paper/) here.
  target_compile_definitions(boidloop_cli PRIVATE BOIDLOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(boidloop src/cli/main.cpp)
  target_link_libraries(boidloop PRIVATE boidloop_cli)
  # The man page and the bash completion, written by the binary from its own help text.
  set(BOIDLOOP_MAN ${CMAKE_BINARY_DIR}/share/man/man1/boidloop.1)
  set(BOIDLOOP_COMPLETION ${CMAKE_BINARY_DIR}/share/bash-completion/completions/boidloop)
  add_custom_command(
    OUTPUT ${BOIDLOOP_MAN} ${BOIDLOOP_COMPLETION}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/man/man1
            ${CMAKE_BINARY_DIR}/share/bash-completion/completions
    COMMAND $<TARGET_FILE:boidloop> --man-page > ${BOIDLOOP_MAN}
    COMMAND $<TARGET_FILE:boidloop> --bash-completion > ${BOIDLOOP_COMPLETION}
    DEPENDS boidloop
    COMMENT "boidloop.1 and the bash completion from the help text")
  add_custom_target(boidloop_help_files ALL DEPENDS ${BOIDLOOP_MAN} ${BOIDLOOP_COMPLETION})
  include(GNUInstallDirs)
  install(TARGETS boidloop RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${BOIDLOOP_MAN} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES ${BOIDLOOP_COMPLETION}
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
endif()

# The Python module (python/): ON when Debian's pybind11 is found; it needs the io layer. FindPython
# gets Debian's interpreter (the presets pass it too): the module must match the python3 that has
# numpy, not whichever python3 comes first on PATH.
set(_python_default OFF)
if(BOIDLOOP_APPS AND NOT EMSCRIPTEN)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  set(_python_default ${pybind11_FOUND})
endif()
option(BOIDLOOP_PYTHON_MODULE "The boidloop Python module (pybind11)" ${_python_default})
if(BOIDLOOP_PYTHON_MODULE)
  find_package(pybind11 CONFIG REQUIRED)
  add_subdirectory(python)
endif()

# The browser viewer (web/): core and analysis compiled by emscripten into build/<preset>/web,
# beside the page, which `boidloop view` serves. Off, or without emscripten, the rest still builds.
find_program(BOIDLOOP_EMCMAKE emcmake)
if(BOIDLOOP_EMCMAKE)
  set(_web_default ON)
else()
  set(_web_default OFF)
endif()
option(BOIDLOOP_WEB "The viewer's WebAssembly engine (needs emscripten)" ${_web_default})
set(BOIDLOOP_WEB_DIR ${CMAKE_BINARY_DIR}/web)
if(BOIDLOOP_WEB)
  include(ExternalProject)
  # Debian's emscripten finds its node modules only through NODE_PATH.
  set(_em_env ${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs)
  ExternalProject_Add(boidloop_web
    SOURCE_DIR ${PROJECT_SOURCE_DIR}/web
    BINARY_DIR ${CMAKE_BINARY_DIR}/wasm
    CONFIGURE_COMMAND ${_em_env} ${BOIDLOOP_EMCMAKE} ${CMAKE_COMMAND} -S <SOURCE_DIR> -B <BINARY_DIR>
                      -G Ninja -DCMAKE_BUILD_TYPE=Release -DBOIDLOOP_WEB_OUT=${BOIDLOOP_WEB_DIR}
    BUILD_COMMAND ${_em_env} ${CMAKE_COMMAND} --build <BINARY_DIR>
    INSTALL_COMMAND ""
    BUILD_ALWAYS ON)
endif()
if(BOIDLOOP_APPS)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  target_link_libraries(boidloop_cli PUBLIC PkgConfig::HTTPLIB)
  target_compile_definitions(boidloop_cli PRIVATE BOIDLOOP_WEB_DIR="${BOIDLOOP_WEB_DIR}")
  if(BOIDLOOP_WEB)
    # `cmake --install` copies the page to share/boidloop/web, and `boidloop view` finds it there
    # from the directory of the installed executable, wherever the prefix is.
    include(GNUInstallDirs)
    install(DIRECTORY ${BOIDLOOP_WEB_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/boidloop/web)
    file(RELATIVE_PATH _installed_web ${CMAKE_INSTALL_FULL_BINDIR}
         ${CMAKE_INSTALL_FULL_DATADIR}/boidloop/web)
    target_compile_definitions(boidloop_cli PRIVATE BOIDLOOP_INSTALLED_WEB="${_installed_web}")
  endif()
endif()

if(BOIDLOOP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(BOIDLOOP_BENCH)
  add_subdirectory(bench)
endif()
