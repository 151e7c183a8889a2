target_link_libraries(test_io PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
# The attribute test writes an array attribute through the HDF5 C API (tbc::h5 writes scalars only).
target_include_directories(test_io SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(test_io PRIVATE ${HDF5_C_LIBRARIES})
