# Thin command-line tools: parse, call the libraries, report. Built into build/bin/.
foreach(tool sem2mesh pack simulate post)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
