target_link_libraries(${name} PRIVATE tbc_image)
