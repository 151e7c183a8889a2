# The post tests read the .vtp files back with VTK's readers and build packings and lattices in memory.
target_link_libraries(test_post PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel tbc_packing tbc_lattice tbc_solver ${OpenCV_LIBS})
target_include_directories(test_post SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
