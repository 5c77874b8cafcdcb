# One folder per module, mirroring src/. A module's tests are added once its folder exists.
foreach(module IN LISTS BI_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
add_subdirectory(architecture)
add_subdirectory(cli)
# In-simulator scenario tests span several modules (mission, sim, autonomy), so they are not
# one module's folder.
add_subdirectory(scenario)
