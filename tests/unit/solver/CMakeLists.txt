# The solver tests build packings in memory.
target_link_libraries(test_solver PRIVATE tbc_packing tbc_lattice)
if(OpenMP_CXX_FOUND)
  target_link_libraries(test_solver PRIVATE OpenMP::OpenMP_CXX)  # thread-count tests
endif()
