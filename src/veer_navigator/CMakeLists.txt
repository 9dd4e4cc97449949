cmake_minimum_required(VERSION 3.16)
project(veer_navigator VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(veer_core REQUIRED)

# The state machine, goal checks and progress checker: pure C++, no DDS.
file(GLOB VEER_NAVIGATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(veer_navigator SHARED ${VEER_NAVIGATOR_SOURCES})
target_include_directories(veer_navigator PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(veer_navigator PUBLIC veer_core::veer_core Eigen3::Eigen)

install(DIRECTORY include/ DESTINATION include)
install(TARGETS veer_navigator EXPORT veer_navigatorTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
install(EXPORT veer_navigatorTargets NAMESPACE veer_navigator:: DESTINATION share/veer_navigator/cmake)
configure_file(cmake/veer_navigatorConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/veer_navigatorConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veer_navigatorConfig.cmake
  DESTINATION share/veer_navigator/cmake)

# The component: topics, parameters, the in-process costmaps.
find_package(veer_runtime REQUIRED)
find_package(veer_costmap REQUIRED)
add_library(veer_navigator_components SHARED component/navigator.cpp component/behavior_server.cpp)
target_link_libraries(veer_navigator_components PRIVATE veer_navigator veer_runtime::veer_runtime
  veer_costmap::veer_costmap)
set_target_properties(veer_navigator_components PROPERTIES INSTALL_RPATH "$ORIGIN"
  INSTALL_RPATH_USE_LINK_PATH TRUE)
veer_register_component(veer_navigator_components "veer_navigator::Navigator")
veer_register_component(veer_navigator_components "veer_navigator::BehaviorServer")
veer_install_component_index()
install(TARGETS veer_navigator_components LIBRARY DESTINATION lib)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_NAVIGATOR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_navigator_tests ${VEER_NAVIGATOR_TESTS})
  # Linking the component library registers veer_navigator::Navigator, as loading it would.
  target_link_libraries(veer_navigator_tests PRIVATE veer_navigator veer_navigator_components
    veer_runtime::veer_runtime veer_costmap::veer_costmap GTest::gtest GTest::gtest_main)
  target_link_options(veer_navigator_tests PRIVATE "LINKER:--no-as-needed")
  gtest_discover_tests(veer_navigator_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()
