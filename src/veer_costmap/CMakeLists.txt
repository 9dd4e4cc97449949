cmake_minimum_required(VERSION 3.16)
project(veer_costmap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(veer_core REQUIRED)
find_package(veer_runtime REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# Debian's liboctomap-dev: imported targets `octomap` and `octomath`.
find_package(octomap REQUIRED)

# The library: pure C++ (OctoMap, Eigen), no DDS.
file(GLOB VEER_COSTMAP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(veer_costmap SHARED ${VEER_COSTMAP_SOURCES})
target_include_directories(veer_costmap PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(veer_costmap PUBLIC veer_core::veer_core octomap Eigen3::Eigen)

# The component: topics, parameters, timers.
add_library(veer_costmap_component SHARED component/costmap.cpp)
target_link_libraries(veer_costmap_component PRIVATE veer_costmap veer_runtime::veer_runtime)
# Loaded with dlopen: it finds libveer_costmap.so beside it, and its other libraries where
# they were linked from, whatever the environment.
set_target_properties(veer_costmap_component PROPERTIES INSTALL_RPATH "$ORIGIN"
  INSTALL_RPATH_USE_LINK_PATH TRUE)
veer_register_component(veer_costmap_component "veer_costmap::Costmap")

install(DIRECTORY include/ DESTINATION include)
install(TARGETS veer_costmap veer_costmap_component EXPORT veer_costmapTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
install(EXPORT veer_costmapTargets NAMESPACE veer_costmap:: DESTINATION share/veer_costmap/cmake)
configure_file(cmake/veer_costmapConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/veer_costmapConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veer_costmapConfig.cmake
  DESTINATION share/veer_costmap/cmake)
veer_install_component_index()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  find_package(veer_sim REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_COSTMAP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_costmap_tests ${VEER_COSTMAP_TESTS})
  # Linking the component library registers veer_costmap::Costmap, as loading it would.
  target_link_libraries(veer_costmap_tests PRIVATE veer_costmap veer_costmap_component
    veer_runtime::veer_runtime veer_sim::veer_sim GTest::gtest GTest::gtest_main)
  target_link_options(veer_costmap_tests PRIVATE "LINKER:--no-as-needed")
  target_compile_definitions(veer_costmap_tests PRIVATE
    VEER_COSTMAP_DOC="${CMAKE_CURRENT_SOURCE_DIR}/../../docs/costmap.md")
  gtest_discover_tests(veer_costmap_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()

# The benchmark (`veer bench costmap`), built only when Google Benchmark and veer_sim are found.
find_package(benchmark QUIET)
find_package(veer_sim QUIET)
if(benchmark_FOUND AND veer_sim_FOUND)
  file(GLOB VEER_COSTMAP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  add_executable(veer_costmap_bench ${VEER_COSTMAP_BENCH_SOURCES})
  target_link_libraries(veer_costmap_bench PRIVATE veer_costmap veer_sim::veer_sim octomap
    benchmark::benchmark)
  # The installed binary finds libveer_costmap.so beside it, in ../lib.
  set_target_properties(veer_costmap_bench PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
  install(TARGETS veer_costmap_bench RUNTIME DESTINATION bin)
endif()
