# tbc_post: what a user looks at after a run: ParaView files (.vtp/.pvd), PNG field maps and plots
# (OpenCV drawing, headless), tables (CSV/JSON), region averages and the mesoscale halo stress.
# May depend on tbc_io (results and packing files), tbc_core, VTK, OpenCV, nlohmann_json.
add_library(tbc_post src/fields.cpp src/vtk_frames.cpp src/draw.cpp src/field_map.cpp src/plots.cpp
                     src/tables.cpp src/halo.cpp src/report.cpp src/pareto.cpp src/fem_table.cpp)
target_include_directories(tbc_post PUBLIC include)
target_link_libraries(tbc_post PUBLIC tbc_io tbc_core nlohmann_json::nlohmann_json
                               PRIVATE VTK::IOXML VTK::CommonCore VTK::CommonDataModel
                                       ${OpenCV_LIBS})
target_include_directories(tbc_post SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
if(OpenMP_CXX_FOUND)
  target_link_libraries(tbc_post PRIVATE OpenMP::OpenMP_CXX)
endif()
