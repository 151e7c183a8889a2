# tbc_image: label masks and their metadata. May depend on tbc_core, OpenCV, nlohmann_json.
add_library(tbc_image src/label_mask.cpp)
target_include_directories(tbc_image PUBLIC include)
target_link_libraries(tbc_image PUBLIC tbc_core ${OpenCV_LIBS})
target_include_directories(tbc_image SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
