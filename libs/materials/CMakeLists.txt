# tbc_materials: temperature-dependent material tables per layer (E, nu, alpha, Norton B and n,
# creep onset), read from TOML. May depend on tbc_core and toml++ only.
add_library(tbc_materials
  src/piecewise_linear.cpp
  src/material_table.cpp
  src/material_file.cpp)
target_include_directories(tbc_materials PUBLIC include)
target_link_libraries(tbc_materials PUBLIC tbc_core PRIVATE PkgConfig::TOMLPP)
