# tbc_lattice: the beam lattice (discs with x, y, theta joined by 2D Euler-Bernoulli beams), the bond
# force kernel (small-strain and co-rotational), Zhou's per-particle stress. May depend on tbc_core.
add_library(tbc_lattice src/beam_bond.cpp src/lattice.cpp src/stress.cpp src/stress_recovery.cpp)
target_include_directories(tbc_lattice PUBLIC include)
target_link_libraries(tbc_lattice PUBLIC tbc_core PRIVATE Eigen3::Eigen)
if(OpenMP_CXX_FOUND)
  target_link_libraries(tbc_lattice PRIVATE OpenMP::OpenMP_CXX)
endif()
# The force kernels: no FMA contraction (every SIMD clone and thread count gives the bits of the
# scalar kernel) and no errno from sqrt (lets the bond loop vectorise).
set_source_files_properties(src/lattice.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
