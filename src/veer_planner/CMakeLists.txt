cmake_minimum_required(VERSION 3.16)
project(veer_planner VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(veer_core REQUIRED)
# Debian's OMPL 1.5 config defines variables (OMPL_INCLUDE_DIRS, OMPL_LIBRARIES), no target.
# OMPL stays private: the public headers do not include it.
find_package(ompl REQUIRED)

file(GLOB VEER_PLANNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(veer_planner SHARED ${VEER_PLANNER_SOURCES})
target_include_directories(veer_planner PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(veer_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(veer_planner PUBLIC veer_core::veer_core Eigen3::Eigen
  PRIVATE ${OMPL_LIBRARIES})

install(DIRECTORY include/ DESTINATION include)
install(TARGETS veer_planner EXPORT veer_plannerTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
install(EXPORT veer_plannerTargets NAMESPACE veer_planner:: DESTINATION share/veer_planner/cmake)
configure_file(cmake/veer_plannerConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/veer_plannerConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veer_plannerConfig.cmake
  DESTINATION share/veer_planner/cmake)

# The MovingAI benchmark program (`veer bench planner` runs it): a measurement program, not a
# Google Benchmark, so it needs only CLI11 and nlohmann_json.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(veer_planner_bench bench/planner_bench.cpp)
target_link_libraries(veer_planner_bench PRIVATE veer_planner CLI11::CLI11
  nlohmann_json::nlohmann_json)
# The installed binary finds libveer_planner.so beside it, in ../lib.
set_target_properties(veer_planner_bench PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS veer_planner_bench RUNTIME DESTINATION bin)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_PLANNER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_planner_tests ${VEER_PLANNER_TESTS})
  target_link_libraries(veer_planner_tests PRIVATE veer_planner GTest::gtest GTest::gtest_main)
  target_compile_definitions(veer_planner_tests PRIVATE
    VEER_SHARED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data")
  gtest_discover_tests(veer_planner_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()

# The component: topics, parameters, the in-process global costmap.
find_package(veer_runtime REQUIRED)
find_package(veer_costmap REQUIRED)
add_library(veer_planner_components SHARED component/planner.cpp)
target_link_libraries(veer_planner_components PRIVATE veer_planner veer_runtime::veer_runtime
  veer_costmap::veer_costmap)
set_target_properties(veer_planner_components PROPERTIES INSTALL_RPATH "$ORIGIN"
  INSTALL_RPATH_USE_LINK_PATH TRUE)
veer_register_component(veer_planner_components "veer_planner::Planner")
veer_install_component_index()
install(TARGETS veer_planner_components LIBRARY DESTINATION lib)

if(BUILD_TESTING)
  # The component in one process; linking its library registers veer_planner::Planner.
  add_executable(veer_planner_component_tests test/component/planner_component_test.cpp)
  target_link_libraries(veer_planner_component_tests PRIVATE veer_planner veer_planner_components
    veer_runtime::veer_runtime veer_costmap::veer_costmap GTest::gtest GTest::gtest_main)
  target_link_options(veer_planner_component_tests PRIVATE "LINKER:--no-as-needed")
  gtest_discover_tests(veer_planner_component_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()
