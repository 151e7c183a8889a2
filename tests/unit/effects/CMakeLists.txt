target_link_libraries(test_effects PRIVATE tbc_effects_validation tbc_packing tbc_solver tbc_materials Eigen3::Eigen PkgConfig::TOMLPP)
target_link_libraries(test_effects PRIVATE tbc_scene tbc_post)
# An effect's own tests live in its folder (libs/effects/<name>/test_*.cpp): adding an effect
# touches no file here.
file(GLOB effect_folder_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/libs/effects/*/test_*.cpp)
target_sources(test_effects PRIVATE ${effect_folder_tests})
target_include_directories(test_effects PRIVATE ${CMAKE_CURRENT_LIST_DIR})
