# The solver tests build packings in memory.
target_link_libraries(test_solver PRIVATE tbc_packing tbc_lattice)
