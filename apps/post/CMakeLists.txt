add_executable(post main.cpp)
target_link_libraries(post PRIVATE tbc_fem tbc_materials tbc_core CLI11::CLI11)
