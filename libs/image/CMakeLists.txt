# tbc_image: label masks and their metadata; SEM segmentation (multi-level Otsu, interface paths),
# its measurements and outputs; synthetic SEM images; pixel size from image metadata (libtiff for
# TIFF tags, which OpenCV does not expose). May depend on tbc_core, OpenCV, libtiff, nlohmann_json.
find_package(TIFF REQUIRED)
add_library(tbc_image src/image_file.cpp src/label_mask.cpp src/multi_otsu.cpp src/sem_segment.cpp src/sem_report.cpp src/synthetic_sem.cpp
                      src/pixel_size.cpp src/sem_accuracy.cpp src/sem_confidence.cpp)
target_include_directories(tbc_image PUBLIC include)
target_link_libraries(tbc_image PUBLIC tbc_core ${OpenCV_LIBS} PRIVATE TIFF::TIFF)
target_include_directories(tbc_image SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
