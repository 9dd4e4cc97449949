cmake_minimum_required(VERSION 3.16)
project(veer_localization VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# The library: pure C++ (Eigen, yaml-cpp, zlib), no DDS. Map files, CARMEN logs, trajectory
# error, the likelihood field, the motion model and AMCL.
file(GLOB VEER_LOCALIZATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(veer_localization SHARED ${VEER_LOCALIZATION_SOURCES})
target_include_directories(veer_localization PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(veer_localization PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp ZLIB::ZLIB)

install(DIRECTORY include/ DESTINATION include)
install(TARGETS veer_localization EXPORT veer_localizationTargets
  LIBRARY DESTINATION lib ARCHIVE DESTINATION lib RUNTIME DESTINATION bin)
install(EXPORT veer_localizationTargets NAMESPACE veer_localization::
  DESTINATION share/veer_localization/cmake)
configure_file(cmake/veer_localizationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/veer_localizationConfig.cmake @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/veer_localizationConfig.cmake
  DESTINATION share/veer_localization/cmake)

# The components: topics, parameters, tf. ros_conversions.hpp (messages <-> library types)
# is installed for veer_slam's component too.
find_package(veer_runtime REQUIRED)
find_package(veer_interfaces REQUIRED)
add_library(veer_localization_components SHARED component/map_server.cpp component/amcl.cpp)
target_include_directories(veer_localization_components PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/component/include>)
target_link_libraries(veer_localization_components PRIVATE veer_localization
  veer_runtime::veer_runtime)
# Loaded with dlopen: it finds libveer_localization.so beside it, and its other libraries where
# they were linked from, whatever the environment.
set_target_properties(veer_localization_components PROPERTIES INSTALL_RPATH "$ORIGIN"
  INSTALL_RPATH_USE_LINK_PATH TRUE)
veer_register_component(veer_localization_components "veer_localization::MapServer")
veer_register_component(veer_localization_components "veer_localization::Amcl")
install(TARGETS veer_localization_components LIBRARY DESTINATION lib)
install(DIRECTORY component/include/ DESTINATION include)
veer_install_component_index()

# The replay program (`veer localization replay` runs it), in lib/veer_localization/.
add_executable(veer_localization_replay tools/localization_replay_main.cpp)
target_link_libraries(veer_localization_replay PRIVATE veer_localization CLI11::CLI11)
set_target_properties(veer_localization_replay PROPERTIES INSTALL_RPATH "$ORIGIN/.."
  INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS veer_localization_replay RUNTIME DESTINATION lib/veer_localization)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB VEER_LOCALIZATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/*_test.cpp)
  add_executable(veer_localization_tests ${VEER_LOCALIZATION_TESTS})
  # Linking the component library registers the components, as loading it would.
  target_link_libraries(veer_localization_tests PRIVATE veer_localization
    veer_localization_components veer_runtime::veer_runtime GTest::gtest GTest::gtest_main)
  target_include_directories(veer_localization_tests PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}/component/include)
  target_link_options(veer_localization_tests PRIVATE "LINKER:--no-as-needed")
  target_compile_definitions(veer_localization_tests PRIVATE
    VEER_SHARED_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../../shared/data")
  gtest_discover_tests(veer_localization_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()
