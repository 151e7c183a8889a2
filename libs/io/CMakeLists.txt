# tbc_io: file schemas. May depend on tbc_core, HDF5 (C API), VTK (.vtp views).
add_library(tbc_io src/h5.cpp src/packing_io.cpp src/packing_vtp.cpp src/results_io.cpp src/checkpoint_io.cpp)
target_include_directories(tbc_io PUBLIC include)
target_include_directories(tbc_io SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(tbc_io PUBLIC tbc_core PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(tbc_io PRIVATE ${HDF5_DEFINITIONS})
target_link_libraries(tbc_io PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
