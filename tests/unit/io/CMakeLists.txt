target_link_libraries(test_io PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel)
