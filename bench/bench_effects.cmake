target_link_libraries(${name} PRIVATE tbc_effects tbc_packing)
