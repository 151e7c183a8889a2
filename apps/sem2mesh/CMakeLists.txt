add_executable(sem2mesh main.cpp)
target_link_libraries(sem2mesh PRIVATE tbc_image tbc_core CLI11::CLI11)
# sem_synth: synthetic SEM images with ground truth (tests, the default image in data/sem/).
add_executable(sem_synth synth_main.cpp)
target_link_libraries(sem_synth PRIVATE tbc_image tbc_core CLI11::CLI11)
# sem_eval: oxide accuracy on annotated images, parameter grids and their leave-one-out cross-validation.
add_executable(sem_eval eval_main.cpp)
target_link_libraries(sem_eval PRIVATE tbc_image tbc_core CLI11::CLI11)
