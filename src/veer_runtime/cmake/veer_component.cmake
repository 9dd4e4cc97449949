# veer_register_component(TARGET CLASS_NAME)
#   Records that shared library TARGET holds the component CLASS_NAME (registered in its
#   source with VEER_REGISTER_COMPONENT). veer_install_component_index() then installs
#   share/veer_components/<project> with one "CLASS_NAME lib/<library file>" line a component,
#   so that the container loads components by name without scanning libraries, as
#   rclcpp_components' ament index does.
function(veer_register_component target class_name)
  set_property(GLOBAL APPEND PROPERTY VEER_COMPONENTS_${PROJECT_NAME}
    "${class_name} lib/$<TARGET_FILE_NAME:${target}>")
endfunction()

function(veer_install_component_index)
  get_property(entries GLOBAL PROPERTY VEER_COMPONENTS_${PROJECT_NAME})
  if(NOT entries)
    return()
  endif()
  string(REPLACE ";" "\n" content "${entries}")
  set(index_file "${CMAKE_CURRENT_BINARY_DIR}/veer_components/${PROJECT_NAME}")
  file(GENERATE OUTPUT "${index_file}" CONTENT "${content}\n")
  install(FILES "${index_file}" DESTINATION share/veer_components)
endfunction()
