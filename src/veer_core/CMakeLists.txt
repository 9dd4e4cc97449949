cmake_minimum_required(VERSION 3.16)
project(veer_core VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(Eigen3 REQUIRED NO_MODULE)

# Headers only: the interfaces between algorithm packages.
add_library(veer_core INTERFACE)
target_include_directories(veer_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(veer_core INTERFACE Eigen3::Eigen)
target_compile_features(veer_core INTERFACE cxx_std_17)

install(DIRECTORY include/ DESTINATION include)
install(TARGETS veer_core EXPORT veer_coreTargets)
install(EXPORT veer_coreTargets NAMESPACE veer_core:: DESTINATION share/veer_core/cmake)
configure_file(cmake/veer_coreConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/veer_coreConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veer_coreConfig.cmake DESTINATION share/veer_core/cmake)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_core_tests ${VEER_CORE_TESTS})
  target_link_libraries(veer_core_tests PRIVATE veer_core GTest::gtest GTest::gtest_main)
  gtest_discover_tests(veer_core_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()
