add_executable(simulate main.cpp)
target_link_libraries(simulate PRIVATE tbc_scene tbc_solver tbc_lattice tbc_packing tbc_io tbc_core CLI11::CLI11)
