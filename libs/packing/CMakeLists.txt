# tbc_packing: domains, random close packing, CGAL Delaunay bond network, quality figures.
# May depend on tbc_core, tbc_image, CGAL.
add_library(tbc_packing src/domain.cpp src/rcp.cpp src/bond_network.cpp src/quality.cpp src/pack.cpp)
target_include_directories(tbc_packing PUBLIC include)
target_link_libraries(tbc_packing PUBLIC tbc_core tbc_image PRIVATE CGAL::CGAL)
