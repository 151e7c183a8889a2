add_executable(post main.cpp results_commands.cpp)
target_link_libraries(post PRIVATE tbc_fem tbc_materials tbc_post tbc_io tbc_core CLI11::CLI11)
