target_link_libraries(test_effects PRIVATE tbc_effects_validation tbc_packing tbc_solver tbc_materials Eigen3::Eigen PkgConfig::TOMLPP)
