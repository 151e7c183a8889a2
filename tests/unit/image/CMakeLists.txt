# test_image writes TIFF files with vendor tags (pixel-size metadata) through libtiff.
find_package(TIFF REQUIRED)
target_link_libraries(test_image PRIVATE TIFF::TIFF)
