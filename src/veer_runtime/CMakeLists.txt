cmake_minimum_required(VERSION 3.16)
project(veer_runtime VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(veer_interfaces REQUIRED)
find_package(fastrtps REQUIRED)
find_package(fastcdr REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

include(cmake/veer_component.cmake)

file(GLOB VEER_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(veer_runtime SHARED ${VEER_RUNTIME_SOURCES})
target_include_directories(veer_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(veer_runtime PUBLIC veer_interfaces::veer_interfaces fastrtps fastcdr
  yaml-cpp Eigen3::Eigen Threads::Threads ${CMAKE_DL_LIBS})

# Demo components: a talker and a listener (the first main job of the README), and an action
# server (Nav2's wait behaviour in small).
add_library(veer_demo_components SHARED component/talker.cpp component/listener.cpp
  component/waiter.cpp)
target_link_libraries(veer_demo_components PRIVATE veer_runtime)
veer_register_component(veer_demo_components "veer_demo::Talker")
veer_register_component(veer_demo_components "veer_demo::Listener")
veer_register_component(veer_demo_components "veer_demo::Waiter")

# Nav2's lifecycle manager, for any managed nodes (veer_runtime/lifecycle_manager.hpp).
add_library(veer_lifecycle_manager SHARED component/lifecycle_manager.cpp)
target_link_libraries(veer_lifecycle_manager PRIVATE veer_runtime)
veer_register_component(veer_lifecycle_manager "veer_lifecycle::LifecycleManager")

install(DIRECTORY include/ DESTINATION include)
install(FILES cmake/veer_component.cmake DESTINATION share/veer_runtime/cmake)
install(TARGETS veer_runtime veer_demo_components veer_lifecycle_manager EXPORT veer_runtimeTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
install(EXPORT veer_runtimeTargets NAMESPACE veer_runtime:: DESTINATION share/veer_runtime/cmake)
configure_file(cmake/veer_runtimeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/veer_runtimeConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veer_runtimeConfig.cmake DESTINATION share/veer_runtime/cmake)
veer_install_component_index()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_RUNTIME_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_runtime_tests ${VEER_RUNTIME_TESTS})
  target_link_libraries(veer_runtime_tests PRIVATE veer_runtime GTest::gtest GTest::gtest_main)
  target_compile_definitions(veer_runtime_tests PRIVATE
    VEER_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test/data"
    VEER_DEMO_COMPONENTS_LIB="$<TARGET_FILE:veer_demo_components>")
  gtest_discover_tests(veer_runtime_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()
