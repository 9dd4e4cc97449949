cmake_minimum_required(VERSION 3.16)
project(veer_sim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(veer_runtime REQUIRED)

file(GLOB VEER_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(veer_sim SHARED ${VEER_SIM_SOURCES})
target_include_directories(veer_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(veer_sim PUBLIC yaml-cpp Eigen3::Eigen)

# The components: the simulator, and the go-to-goal controller of the runner's own tests.
add_library(veer_sim_components SHARED component/simulator.cpp component/go_to_goal.cpp)
target_include_directories(veer_sim_components PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/component>
  $<INSTALL_INTERFACE:include/veer_sim_components>)
target_link_libraries(veer_sim_components PUBLIC veer_sim veer_runtime::veer_runtime)
set_target_properties(veer_sim_components PROPERTIES INSTALL_RPATH "$ORIGIN"
  INSTALL_RPATH_USE_LINK_PATH TRUE)
veer_register_component(veer_sim_components "veer_sim::Simulator")
veer_register_component(veer_sim_components "veer_sim::GoToGoal")
veer_install_component_index()

install(DIRECTORY include/ DESTINATION include)
install(FILES component/simulator.hpp DESTINATION include/veer_sim_components)
install(TARGETS veer_sim veer_sim_components EXPORT veer_simTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
install(EXPORT veer_simTargets NAMESPACE veer_sim:: DESTINATION share/veer_sim/cmake)
configure_file(cmake/veer_simConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/veer_simConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veer_simConfig.cmake DESTINATION share/veer_sim/cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_sim_tests ${VEER_SIM_TESTS})
  target_link_libraries(veer_sim_tests PRIVATE veer_sim veer_sim_components GTest::gtest
    GTest::gtest_main)
  target_compile_definitions(veer_sim_tests PRIVATE
    VEER_SHARED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data"
    VEER_SIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data")
  gtest_discover_tests(veer_sim_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()

# The laser benchmark, built only when Google Benchmark (libbenchmark-dev) is found.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB VEER_SIM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  add_executable(veer_sim_bench ${VEER_SIM_BENCH_SOURCES})
  target_link_libraries(veer_sim_bench PRIVATE veer_sim benchmark::benchmark)
  target_compile_definitions(veer_sim_bench PRIVATE
    VEER_SHARED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data")
  # The installed binary finds libveer_sim.so beside it, in ../lib.
  set_target_properties(veer_sim_bench PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
  install(TARGETS veer_sim_bench RUNTIME DESTINATION bin)
endif()
