cmake_minimum_required(VERSION 3.16)
project(veer_fuzz_tests CXX)

# libFuzzer harnesses for every parser and message handler of Veer that reads outside input
# (docs/fuzzing.md). Each harness defines LLVMFuzzerTestOneInput.
#
#  - Normal build (gcc, colcon): each harness is linked with harness/driver_main.cpp, which
#    calls it once per file of its seed corpus, corpus/<harness>/; `colcon test` runs that.
#  - -DVEER_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ (by hand, in a build directory of its own):
#    real fuzzers, -fsanitize=fuzzer,address,undefined. The parser sources are compiled into
#    each fuzzer (instrumented, and they take precedence over the same symbols of the gcc-built
#    libraries); the message-handler and fastddsgen harnesses instrument only their own code and
#    call the gcc-built, uninstrumented component libraries.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
option(VEER_FUZZ "Build libFuzzer fuzzers (needs clang++)" OFF)

find_package(veer_interfaces REQUIRED)
find_package(veer_runtime REQUIRED)
find_package(veer_core REQUIRED)
find_package(veer_sim REQUIRED)
find_package(veer_localization REQUIRED)
find_package(veer_planner REQUIRED)
find_package(yaml-cpp REQUIRED)

set(VEER_REPO "${CMAKE_CURRENT_SOURCE_DIR}/../..")
set(RT "${VEER_REPO}/src/veer_runtime/src")
set(IF "${VEER_REPO}/interfaces/src")

if(VEER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VEER_FUZZ=ON needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(VEER_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
endif()

# veer_fuzz_harness(NAME SOURCE [SOURCES parser sources compiled in under VEER_FUZZ]
#                   [LIBS ...] [INCLUDES ...] [DEFS ...])
function(veer_fuzz_harness name source)
  cmake_parse_arguments(H "" "" "SOURCES;LIBS;INCLUDES;DEFS" ${ARGN})
  if(VEER_FUZZ)
    add_executable(${name} ${source} ${H_SOURCES})
    target_compile_options(${name} PRIVATE ${VEER_FUZZ_FLAGS})
    target_link_options(${name} PRIVATE ${VEER_FUZZ_FLAGS})
  else()
    add_executable(${name} ${source} harness/driver_main.cpp)
  endif()
  target_include_directories(${name} PRIVATE harness ${H_INCLUDES})
  target_compile_definitions(${name} PRIVATE ${H_DEFS})
  target_link_libraries(${name} PRIVATE ${H_LIBS})
  set_target_properties(${name} PROPERTIES BUILD_RPATH_USE_ORIGIN OFF)
  set(VEER_FUZZ_TARGETS ${VEER_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

set(PARAM_SOURCES ${RT}/parameter_file.cpp ${RT}/parameter_file_overrides.cpp)
set(LAUNCH_SOURCES ${RT}/launch_description.cpp ${RT}/launch_description_reader.cpp
  ${RT}/launch_description_reader_processes.cpp ${RT}/launch_description_substitutions.cpp
  ${PARAM_SOURCES})
set(CODEC_SOURCES ${IF}/cdr_reader.cpp ${IF}/cdr_writer.cpp ${IF}/dynamic_message.cpp
  ${IF}/message_decoder.cpp ${IF}/message_encoder.cpp ${IF}/python_value.cpp
  ${IF}/pyyaml_emitter.cpp ${IF}/scalar_reader.cpp ${IF}/scalar_text.cpp ${IF}/type_sizes.cpp
  ${IF}/yaml_scalar_style.cpp)

veer_fuzz_harness(fuzz_cdr harness/fuzz_cdr.cpp SOURCES ${CODEC_SOURCES}
  INCLUDES ${IF} LIBS veer_interfaces::veer_interfaces yaml-cpp)
veer_fuzz_harness(fuzz_cdr_typed harness/fuzz_cdr_typed.cpp LIBS veer_runtime::veer_runtime)
veer_fuzz_harness(fuzz_world harness/fuzz_world.cpp
  SOURCES ${VEER_REPO}/src/veer_sim/src/world_loader.cpp LIBS veer_sim::veer_sim)
veer_fuzz_harness(fuzz_params harness/fuzz_params.cpp SOURCES ${PARAM_SOURCES}
  INCLUDES ${RT} LIBS veer_runtime::veer_runtime)
veer_fuzz_harness(fuzz_launch harness/fuzz_launch.cpp SOURCES ${LAUNCH_SOURCES}
  INCLUDES ${RT} LIBS veer_runtime::veer_runtime)
veer_fuzz_harness(fuzz_carmen harness/fuzz_carmen.cpp
  SOURCES ${VEER_REPO}/src/veer_localization/src/carmen_log.cpp
  LIBS veer_localization::veer_localization z)
veer_fuzz_harness(fuzz_map harness/fuzz_map.cpp
  SOURCES ${VEER_REPO}/src/veer_localization/src/map_io.cpp
  LIBS veer_localization::veer_localization yaml-cpp)
veer_fuzz_harness(fuzz_movingai harness/fuzz_movingai.cpp
  SOURCES ${VEER_REPO}/src/veer_planner/src/movingai.cpp LIBS veer_planner::veer_planner)
# The component libraries are loaded as the container loads them in a stack: by package and
# class, from the installed component index (AMENT_PREFIX_PATH / CMAKE_PREFIX_PATH).
foreach(set costmap dwa amcl navigator)
  veer_fuzz_harness(fuzz_${set}_handlers harness/fuzz_handlers.cpp
    LIBS veer_runtime::veer_runtime DEFS VEER_FUZZ_HANDLER_SET="${set}")
endforeach()

add_executable(veer_fuzz_seedgen tools/seedgen.cpp)
target_include_directories(veer_fuzz_seedgen PRIVATE harness)
target_link_libraries(veer_fuzz_seedgen PRIVATE veer_interfaces::veer_interfaces yaml-cpp)

include(CTest)
if(BUILD_TESTING)
  set(CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus")
  set(FUZZ_ARGS "")
  if(VEER_FUZZ)
    set(FUZZ_ARGS -runs=0)  # libFuzzer: run the corpus once, do not mutate
  endif()
  set(CORPUS_OF_fuzz_costmap_handlers costmap)
  set(CORPUS_OF_fuzz_dwa_handlers dwa)
  set(CORPUS_OF_fuzz_amcl_handlers amcl)
  set(CORPUS_OF_fuzz_navigator_handlers navigator)
  foreach(t ${VEER_FUZZ_TARGETS})
    if(DEFINED CORPUS_OF_${t})
      set(dir ${CORPUS_OF_${t}})
    else()
      string(REGEX REPLACE "^fuzz_" "" dir ${t})
    endif()
    add_test(NAME ${t} COMMAND ${t} ${FUZZ_ARGS} ${CORPUS}/${dir})
    # A handler that throws is caught by the executor and only logged; VEER_ON_EXCEPTION=exit
    # makes it end the process with a failure status instead, so the test fails.
    set_tests_properties(${t} PROPERTIES TIMEOUT 120
      ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR};VEER_ON_EXCEPTION=exit")
  endforeach()
  # The seeds of every type as veer_interfaces has them now (the committed ones may predate a
  # new type): generated, then run through the generic codec.
  add_test(NAME fuzz_seedgen COMMAND veer_fuzz_seedgen ${CMAKE_CURRENT_BINARY_DIR}/seeds)
  set_tests_properties(fuzz_seedgen PROPERTIES FIXTURES_SETUP fuzz_seeds)
  add_test(NAME fuzz_cdr_generated_seeds COMMAND fuzz_cdr ${FUZZ_ARGS} ${CMAKE_CURRENT_BINARY_DIR}/seeds/cdr)
  set_tests_properties(fuzz_cdr_generated_seeds PROPERTIES FIXTURES_REQUIRED fuzz_seeds TIMEOUT 120)
endif()

install(FILES package.xml DESTINATION share/veer_fuzz_tests)
