cmake_minimum_required(VERSION 3.25)
project(apo VERSION 0.1 LANGUAGES CXX)

# Options, prefixed with the project's name.
option(APO_BUILD_TESTS "Build the GoogleTest suites" ON)
option(APO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(APO_WERROR "Treat warnings as errors (on in CI)" OFF)
option(APO_UNITY_BUILD "Compile each module's sources in batches of 8 (a full build about a third faster)" ON)
option(APO_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang++; a build folder of their own)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
include(GNUInstallDirs)

# Every dependency is a Debian 12 package, installed by scripts/setup.sh.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(NLopt REQUIRED)
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)
find_package(Boost REQUIRED)
find_package(embree 3 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(PNG REQUIRED)
# libompl-dev ships omplConfig.cmake (/usr/share/ompl/cmake): variables, no imported target. Its
# OMPL_LIBRARIES also lists the Boost -dev .so files that libompl.so links by itself (and that libompl-dev
# does not install): only the library itself, the list's first entry, is linked.
find_package(ompl REQUIRED)
list(GET OMPL_LIBRARIES 0 APO_OMPL_LIBRARY)

# Where the shipped knowledge base is found when --kb is not given.
set(APO_SOURCE_KB_DIR "${CMAKE_CURRENT_SOURCE_DIR}/kb")
set(APO_INSTALL_KB_DIR "${CMAKE_INSTALL_FULL_DATADIR}/apo/kb")

include(cmake/ApoModule.cmake)

# Fuzzing instruments every library (coverage for libFuzzer, AddressSanitizer, UndefinedBehaviorSanitizer)
# and the tests built beside the targets (scripts/configure.sh with APO_SANITIZE=1). Undefined behaviour
# aborts, so that a test fails and libFuzzer records a finding.
if(APO_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "APO_BUILD_FUZZERS needs CMAKE_CXX_COMPILER=clang++ (libFuzzer)")
  endif()
  set(APO_INSTRUMENTATION -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_compile_options(${APO_INSTRUMENTATION} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The modules, in dependency order (docs/design.md): each depends only on those before it. core holds
# the failure kinds and the reading of user files, which every module uses.
set(APO_MODULES core frames geometry world recognition demons planning observation pipeline view)
foreach(module IN LISTS APO_MODULES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/engine/${module}/CMakeLists.txt")
    add_subdirectory(engine/${module})
  endif()
endforeach()
add_subdirectory(engine/cli)

install(DIRECTORY kb/ DESTINATION ${CMAKE_INSTALL_DATADIR}/apo/kb)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/apo/models OPTIONAL)

if(APO_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(APO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(LibXml2 REQUIRED)  # the tests parse the SVGs apo writes (tests/support/svg_reader.hpp)
  include(GoogleTest)
  foreach(module IN LISTS APO_MODULES ITEMS cli docs support)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/tests/${module}/CMakeLists.txt")
      add_subdirectory(tests/${module})
    endif()
  endforeach()
endif()

if(APO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  foreach(module IN LISTS APO_MODULES ITEMS cli)
    if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/${module}/CMakeLists.txt")
      add_subdirectory(bench/${module})
    endif()
  endforeach()
endif()
