# One library per concern; each lists what it may depend on in its own CMakeLists.txt
# (dependencies go one way: apps -> libs). Every folder here with a CMakeLists.txt is a library.
#   core     errors, units, version, atomic files, summaries, logging
#   io       HDF5 schemas, VTK views
#   image    label masks and their metadata (OpenCV)
#   packing  random close packing + CGAL Delaunay bond network
file(GLOB lib_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${lib_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
