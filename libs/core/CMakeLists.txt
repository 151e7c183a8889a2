# tbc_core: may depend on nlohmann_json only.
configure_file(src/version.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/version.cpp @ONLY)
add_library(tbc_core
  src/errors.cpp
  src/atomic_file.cpp
  src/output_guard.cpp
  src/summary.cpp
  src/log.cpp
  src/packing.cpp
  src/suggest.cpp
  src/archive.cpp
  src/stop_signal.cpp
  src/resources.cpp
  src/format.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
target_include_directories(tbc_core PUBLIC include)
target_link_libraries(tbc_core PUBLIC nlohmann_json::nlohmann_json)
