cmake_minimum_required(VERSION 3.16)
project(veer_fuzz_tests CXX)

# libFuzzer harnesses for every parser and message handler of Veer that reads outside input
# (docs/fuzzing.md). Each harness defines LLVMFuzzerTestOneInput.
#
#  - Normal build (gcc, colcon): each harness is linked with harness/driver_main.cpp, which
#    calls it once per file of its seed corpus, corpus/<harness>/; `colcon test` runs that.
#  - -DVEER_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++ (by hand, in a build directory of its own):
#    real fuzzers, -fsanitize=fuzzer,address,undefined. The sources under test are compiled
#    into each fuzzer with coverage and the sanitizers (they take precedence over the same
#    symbols of the gcc-built libraries): the parsers, and for the message-handler harnesses the
#    components, their libraries and veer_runtime's message path (executor, intra-process
#    delivery, tf, timers). Only the fastddsgen type support, Fast DDS/CDR and yaml-cpp stay
#    uninstrumented.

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
find_package(veer_bridge REQUIRED)
find_package(yaml-cpp REQUIRED)
if(VEER_FUZZ)
  find_package(Eigen3 REQUIRED NO_MODULE)
  find_package(octomap REQUIRED)
  find_package(nlohmann_json REQUIRED)
endif()

set(VEER_REPO "${CMAKE_CURRENT_SOURCE_DIR}/../..")
set(RT "${VEER_REPO}/src/veer_runtime/src")
set(IF "${VEER_REPO}/interfaces/src")

if(VEER_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VEER_FUZZ=ON needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(VEER_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
  # The code under test that is not the harness: coverage instrumentation without libFuzzer's
  # main (it is linked into the fuzzers, which bring it).
  set(VEER_FUZZ_LIB_FLAGS -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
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
set(BRIDGE "${VEER_REPO}/src/veer_bridge/src")
veer_fuzz_harness(fuzz_bridge harness/fuzz_bridge.cpp
  SOURCES ${BRIDGE}/protocol.cpp ${BRIDGE}/bridge_core.cpp ${BRIDGE}/parameter_json.cpp
  INCLUDES ${VEER_REPO}/src/veer_bridge/include LIBS veer_bridge::veer_bridge)
# Normal build: the component libraries are loaded as the container loads them in a stack, by
# package and class from the installed component index (AMENT_PREFIX_PATH / CMAKE_PREFIX_PATH).
# Under VEER_FUZZ their sources (component, its library, veer_runtime's message path) are
# compiled into the fuzzer, instrumented; a component compiled in registers itself at start-up,
# and the harness asks the container for the registered class without a package, so that no
# installed library is opened.
set(HANDLER_LIBS_costmap "")
set(HANDLER_LIBS_dwa "")
set(HANDLER_LIBS_amcl "")
set(HANDLER_LIBS_navigator "")
if(VEER_FUZZ)
  set(SRC "${VEER_REPO}/src")
  # veer_instrumented(NAME SOURCES... [INCLUDES ...] [LIBS ...]): an object library of sources
  # under test, built once and linked into every handler fuzzer that needs it.
  function(veer_instrumented name)
    cmake_parse_arguments(I "" "" "SOURCES;INCLUDES;LIBS" ${ARGN})
    add_library(${name} OBJECT ${I_SOURCES})
    target_compile_options(${name} PRIVATE ${VEER_FUZZ_LIB_FLAGS})
    # The sources' own headers first (the installed ones come after, from the targets).
    target_include_directories(${name} PRIVATE ${I_INCLUDES} ${SRC}/veer_runtime/include
      ${SRC}/veer_core/include)
    target_link_libraries(${name} PUBLIC ${I_LIBS})
  endfunction()
  veer_instrumented(fz_runtime
    SOURCES ${RT}/executor.cpp ${RT}/intra_process.cpp ${RT}/subscription.cpp
      ${RT}/publisher.cpp ${RT}/timer.cpp ${RT}/clock.cpp ${RT}/callback_fault.cpp
      ${RT}/tf.cpp ${RT}/tf_buffer.cpp ${RT}/tf_buffer_time_cache.cpp
    INCLUDES ${RT} LIBS veer_runtime::veer_runtime)
  file(GLOB COSTMAP_SOURCES ${SRC}/veer_costmap/src/*.cpp)
  veer_instrumented(fz_costmap
    SOURCES ${COSTMAP_SOURCES} ${SRC}/veer_costmap/component/costmap.cpp
    INCLUDES ${SRC}/veer_costmap/include ${SRC}/veer_costmap/component
    LIBS veer_runtime::veer_runtime veer_core::veer_core octomap Eigen3::Eigen)
  file(GLOB DWA_SOURCES ${SRC}/veer_dwa/src/*.cpp)
  veer_instrumented(fz_dwa
    SOURCES ${DWA_SOURCES} ${SRC}/veer_dwa/component/dwa_controller.cpp
    INCLUDES ${SRC}/veer_dwa/include ${SRC}/veer_costmap/include
    LIBS veer_runtime::veer_runtime veer_core::veer_core octomap Eigen3::Eigen)
  file(GLOB LOCALIZATION_SOURCES ${SRC}/veer_localization/src/*.cpp)
  veer_instrumented(fz_localization
    SOURCES ${LOCALIZATION_SOURCES} ${SRC}/veer_localization/component/amcl.cpp
    INCLUDES ${SRC}/veer_localization/include ${SRC}/veer_localization/component/include
    LIBS veer_runtime::veer_runtime Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp z)
  file(GLOB NAVIGATOR_SOURCES ${SRC}/veer_navigator/src/*.cpp)
  veer_instrumented(fz_navigator
    SOURCES ${NAVIGATOR_SOURCES} ${SRC}/veer_navigator/component/navigator.cpp
    INCLUDES ${SRC}/veer_navigator/include ${SRC}/veer_costmap/include
    LIBS veer_runtime::veer_runtime veer_core::veer_core Eigen3::Eigen)
  set(HANDLER_LIBS_costmap fz_costmap)
  set(HANDLER_LIBS_dwa fz_costmap fz_dwa)
  set(HANDLER_LIBS_amcl fz_localization)
  set(HANDLER_LIBS_navigator fz_costmap fz_navigator)
endif()
foreach(set costmap dwa amcl navigator)
  set(libs ${HANDLER_LIBS_${set}})
  set(defs VEER_FUZZ_HANDLER_SET="${set}")
  if(VEER_FUZZ)
    list(APPEND libs fz_runtime)
    list(APPEND defs VEER_FUZZ_COMPONENTS_COMPILED_IN)
  endif()
  veer_fuzz_harness(fuzz_${set}_handlers harness/fuzz_handlers.cpp
    INCLUDES ${RT} LIBS ${libs} veer_runtime::veer_runtime DEFS ${defs})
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
