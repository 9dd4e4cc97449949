cmake_minimum_required(VERSION 3.16)
project(veer_slam VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(veer_localization REQUIRED)
find_package(CLI11 REQUIRED)
# The pose graph's optimiser (Debian libceres-dev: sparse Cholesky through SuiteSparse).
find_package(Ceres REQUIRED)

# The library: pure C++ (Eigen, Ceres), no DDS. Map files, CARMEN logs and trajectory error come
# from veer_localization.
file(GLOB VEER_SLAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(veer_slam SHARED ${VEER_SLAM_SOURCES})
target_include_directories(veer_slam PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(veer_slam PUBLIC Eigen3::Eigen veer_localization::veer_localization
  PRIVATE Ceres::ceres)
set_target_properties(veer_slam PROPERTIES INSTALL_RPATH_USE_LINK_PATH TRUE)

install(DIRECTORY include/ DESTINATION include)
install(TARGETS veer_slam EXPORT veer_slamTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
install(EXPORT veer_slamTargets NAMESPACE veer_slam:: DESTINATION share/veer_slam/cmake)
configure_file(cmake/veer_slamConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/veer_slamConfig.cmake
  @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veer_slamConfig.cmake DESTINATION share/veer_slam/cmake)

# The replay program (`veer slam replay` runs it), in lib/veer_slam/.
add_executable(veer_slam_replay tools/slam_replay_main.cpp)
find_package(ZLIB REQUIRED)
target_link_libraries(veer_slam_replay PRIVATE veer_slam CLI11::CLI11 ZLIB::ZLIB)
# It finds libveer_slam.so in ../, and veer_localization where it was linked from.
set_target_properties(veer_slam_replay PROPERTIES INSTALL_RPATH "$ORIGIN/.."
  INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS veer_slam_replay RUNTIME DESTINATION lib/veer_slam)

# The benchmark (`veer bench slam`), built only when Google Benchmark is found.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(veer_slam_bench bench/slam_bench.cpp)
  target_link_libraries(veer_slam_bench PRIVATE veer_slam benchmark::benchmark)
  target_compile_definitions(veer_slam_bench PRIVATE
    VEER_SHARED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data")
  set_target_properties(veer_slam_bench PROPERTIES INSTALL_RPATH "$ORIGIN/../lib"
    INSTALL_RPATH_USE_LINK_PATH TRUE)
  install(TARGETS veer_slam_bench RUNTIME DESTINATION bin)
endif()

# The component: topics, parameters, tf.
find_package(veer_runtime REQUIRED)
find_package(veer_interfaces REQUIRED)
add_library(veer_slam_components SHARED component/slam.cpp)
target_link_libraries(veer_slam_components PRIVATE veer_slam veer_runtime::veer_runtime)
# Loaded with dlopen: it finds libveer_slam.so beside it, and its other libraries where they
# were linked from, whatever the environment.
set_target_properties(veer_slam_components PROPERTIES INSTALL_RPATH "$ORIGIN"
  INSTALL_RPATH_USE_LINK_PATH TRUE)
veer_register_component(veer_slam_components "veer_slam::Slam")
install(TARGETS veer_slam_components LIBRARY DESTINATION lib)
veer_install_component_index()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_SLAM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_slam_tests ${VEER_SLAM_TESTS})
  # Linking the component library registers veer_slam::Slam, as loading it would.
  target_link_libraries(veer_slam_tests PRIVATE veer_slam veer_slam_components
    veer_runtime::veer_runtime GTest::gtest GTest::gtest_main)
  target_link_options(veer_slam_tests PRIVATE "LINKER:--no-as-needed")
  target_compile_definitions(veer_slam_tests PRIVATE
    VEER_SHARED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data")
  gtest_discover_tests(veer_slam_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()
