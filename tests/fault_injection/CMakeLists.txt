cmake_minimum_required(VERSION 3.16)
project(veer_fault_injection VERSION 0.1.0 LANGUAGES CXX)

# Fault injection for the fault tests (docs/faults.md), usable against a real robot too: the
# FaultInjector component relays scan, odometry and tf and drops or corrupts them on a
# schedule; the StatusRecorder writes the stack's stop reasons and navigation states.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(veer_runtime REQUIRED)
find_package(nlohmann_json REQUIRED)

# The schedule: pure C++, no DDS.
add_library(veer_fault_schedule STATIC src/fault_schedule.cpp)
target_include_directories(veer_fault_schedule PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(veer_fault_injection_components SHARED component/fault_injector.cpp
  component/status_recorder.cpp)
target_link_libraries(veer_fault_injection_components PRIVATE veer_fault_schedule
  veer_runtime::veer_runtime nlohmann_json::nlohmann_json)
set_target_properties(veer_fault_injection_components PROPERTIES INSTALL_RPATH "$ORIGIN"
  INSTALL_RPATH_USE_LINK_PATH TRUE)
veer_register_component(veer_fault_injection_components "veer_fault_injection::FaultInjector")
veer_register_component(veer_fault_injection_components "veer_fault_injection::StatusRecorder")
veer_install_component_index()
install(TARGETS veer_fault_injection_components LIBRARY DESTINATION lib)
install(FILES package.xml DESTINATION share/veer_fault_injection)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_FAULT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_fault_injection_tests ${VEER_FAULT_TESTS})
  # Linking the component library registers the components, as loading it would.
  target_link_libraries(veer_fault_injection_tests PRIVATE veer_fault_schedule
    veer_fault_injection_components veer_runtime::veer_runtime GTest::gtest GTest::gtest_main)
  target_link_options(veer_fault_injection_tests PRIVATE "LINKER:--no-as-needed")
  gtest_discover_tests(veer_fault_injection_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()
