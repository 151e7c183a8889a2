add_executable(pack main.cpp)
target_link_libraries(pack PRIVATE tbc_packing tbc_io tbc_image tbc_core CLI11::CLI11)
