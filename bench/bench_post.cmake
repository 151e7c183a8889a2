target_link_libraries(${name} PRIVATE tbc_post tbc_io tbc_core)
