cmake_minimum_required(VERSION 3.16)
project(veer_cli VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Werror=return-type)

find_package(veer_runtime REQUIRED)
find_package(veer_sim REQUIRED)
find_package(veer_localization REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(Threads REQUIRED)

file(GLOB VEER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_executable(veer ${VEER_CLI_SOURCES})
# zstd compresses the chunks of `veer bag` recordings, zlib checks them.
target_link_libraries(veer PRIVATE veer_runtime::veer_runtime veer_sim::veer_sim_components
  veer_localization::veer_localization nlohmann_json::nlohmann_json zstd z Threads::Threads)
# veer bench bridge's WebSocket clients: websocketpp over standalone asio (headers only).
target_compile_definitions(veer PRIVATE ASIO_STANDALONE)
if(TARGET CLI11::CLI11)
  target_link_libraries(veer PRIVATE CLI11::CLI11)
endif()
set_target_properties(veer PROPERTIES INSTALL_RPATH "$ORIGIN/../lib" BUILD_WITH_INSTALL_RPATH OFF
  INSTALL_RPATH_USE_LINK_PATH TRUE)
install(TARGETS veer RUNTIME DESTINATION bin)

# The repository's launch files, parameter sets and report script, for `veer scenario`
# (found as the share folder of "veer").
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../../launch-scripts/ DESTINATION share/veer/launch-scripts)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../../params/ DESTINATION share/veer/params)
install(PROGRAMS scripts/scenario_report.py DESTINATION share/veer/scripts)
