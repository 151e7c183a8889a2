# One library per concern; each lists what it may depend on (dependencies go one way: apps -> libs).
add_subdirectory(core)     # errors, units, version, atomic files, summaries, logging
add_subdirectory(io)       # HDF5 schemas (packing), VTK views
add_subdirectory(image)    # label masks and their metadata (OpenCV)
add_subdirectory(packing)  # random close packing + CGAL Delaunay bond network
