# The lattice tests build packings in memory; the thread-count tests set OpenMP's thread count.
target_link_libraries(test_lattice PRIVATE tbc_packing)
if(OpenMP_CXX_FOUND)
  target_link_libraries(test_lattice PRIVATE OpenMP::OpenMP_CXX)
endif()
