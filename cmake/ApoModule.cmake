# Helpers that give every module, test and benchmark the same shape.

# Warnings for the project's own targets; errors too when APO_WERROR is on (CI).
function(apo_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
  if(APO_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A library's sources compiled in batches of 8 when APO_UNITY_BUILD is on: most of a module's compile time
# is the same headers (Eigen, nlohmann/json, yaml-cpp, CLI11) parsed once per source. Names in a source's
# anonymous namespace must then be unique within its module (a clash is a compile error, not a silent
# change: two helpers of one name and signature are redefinitions).
function(apo_unity target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${APO_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)
endfunction()

# apo_module(NAME SOURCES ... DEPS ...): the library apo_NAME with alias apo::NAME. Headers are
# included as "engine/NAME/file.hpp" from the source root.
function(apo_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(apo_${name} STATIC ${ARG_SOURCES})
  add_library(apo::${name} ALIAS apo_${name})
  target_include_directories(apo_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(apo_${name} PUBLIC ${ARG_DEPS})
  set_target_properties(apo_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  apo_warnings(apo_${name})
  apo_unity(apo_${name})
endfunction()

# apo_test(NAME SOURCES ... DEPS ...): a GoogleTest program registered with ctest, run from the
# source root so that tests can name files relative to it. APO_SOURCE_DIR and APO_REALDATA_DIR
# (../shared/realdata, which may be absent) are given to the code.
function(apo_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})  # for tests/support/*.hpp
  target_compile_definitions(${name} PRIVATE
    APO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    APO_REALDATA_DIR="${PROJECT_SOURCE_DIR}/../shared/realdata"
    APO_BINARY="$<TARGET_FILE:apo>")
  apo_warnings(${name})
  # In the sanitizer build the code under test, the libraries and the apo command, is instrumented; the
  # test programs' own code is not, only linked with the sanitizers' run time: instrumenting it took a
  # third of the build (a test's Eigen and GoogleTest templates compiled with checks) and checked only
  # the tests. tests/support/sanitizer.hpp learns of the run time from APO_LINKED_WITH_SANITIZERS.
  if(APO_BUILD_FUZZERS)
    get_target_property(options ${name} COMPILE_OPTIONS)
    list(REMOVE_ITEM options ${APO_INSTRUMENTATION})
    set_property(TARGET ${name} PROPERTY COMPILE_OPTIONS ${options})
    target_compile_definitions(${name} PRIVATE APO_LINKED_WITH_SANITIZERS=1)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# apo_benchmark(NAME SOURCES ... DEPS ...): a Google Benchmark program (not run by ctest).
function(apo_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE APO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  apo_warnings(${name})
endfunction()
