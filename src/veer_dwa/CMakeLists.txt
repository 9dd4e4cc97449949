cmake_minimum_required(VERSION 3.16)
project(veer_dwa VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(veer_core REQUIRED)

# The library: pure C++, no DDS.
file(GLOB VEER_DWA_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(veer_dwa SHARED ${VEER_DWA_SOURCES})
target_include_directories(veer_dwa PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(veer_dwa PUBLIC veer_core::veer_core Eigen3::Eigen)
# The fast search must compute every pose as the straightforward one does, rounding for
# rounding: no fused multiply-adds that only one of them might get.
target_compile_options(veer_dwa PRIVATE -ffp-contract=off)

install(DIRECTORY include/ DESTINATION include)
install(TARGETS veer_dwa EXPORT veer_dwaTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
install(EXPORT veer_dwaTargets NAMESPACE veer_dwa:: DESTINATION share/veer_dwa/cmake)
configure_file(cmake/veer_dwaConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/veer_dwaConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veer_dwaConfig.cmake DESTINATION share/veer_dwa/cmake)

# The component: topics, parameters, the in-process local costmap.
find_package(veer_runtime REQUIRED)
find_package(veer_costmap REQUIRED)
add_library(veer_dwa_components SHARED component/dwa_controller.cpp)
target_link_libraries(veer_dwa_components PRIVATE veer_dwa veer_runtime::veer_runtime
  veer_costmap::veer_costmap)
set_target_properties(veer_dwa_components PROPERTIES INSTALL_RPATH "$ORIGIN"
  INSTALL_RPATH_USE_LINK_PATH TRUE)
veer_register_component(veer_dwa_components "veer_dwa::DwaController")
veer_install_component_index()
install(TARGETS veer_dwa_components LIBRARY DESTINATION lib)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_DWA_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_dwa_tests ${VEER_DWA_TESTS})
  # Linking the component library registers veer_dwa::DwaController, as loading it would.
  target_link_libraries(veer_dwa_tests PRIVATE veer_dwa veer_dwa_components
    veer_runtime::veer_runtime veer_costmap::veer_costmap GTest::gtest GTest::gtest_main)
  target_link_options(veer_dwa_tests PRIVATE "LINKER:--no-as-needed")
  gtest_discover_tests(veer_dwa_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()

# The control-cycle benchmark, built when Google Benchmark (libbenchmark-dev) is found.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(veer_dwa_bench bench/dwa_bench.cpp)
  target_link_libraries(veer_dwa_bench PRIVATE veer_dwa benchmark::benchmark)
  set_target_properties(veer_dwa_bench PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
  install(TARGETS veer_dwa_bench RUNTIME DESTINATION bin)
endif()
