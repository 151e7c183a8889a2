# libFuzzer targets for the readers of user files (clang only: configure with CC=clang CXX=clang++
# -DTBC_FUZZ=ON; scripts/run-tests.sh --fuzz does it). Each target becomes a ctest test that fuzzes
# for TBC_FUZZ_SECONDS from its seed corpus in tests/fuzz/corpus/<name>/ (copied to a scratch folder,
# so that the repository is not written to). Crashes found are fixed and their inputs added to the
# seed corpus as regression inputs.
set(TBC_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzz target runs in the test")
# packing_reader is built but not run as a test: within a minute libFuzzer finds a heap-use-after-free
# inside Debian 12's HDF5 1.10.8 (H5O__attr_open_by_name on a crafted attribute message; input in
# corpus/hdf5_known/), which this project cannot fix. Run it by hand with -detect_leaks=0.
# results_reader likewise (2026-12-21: two 60 s runs from corpus/results_reader/, one clean, one
# with the same class of use-after-free in H5Aexists_by_name from ResultsFile's root-attribute
# check within 3 s: corpus/hdf5_known/results-uaf-*). What it found in the reader is fixed
# (tbc::h5::File: lengths bounded by the stored bytes, 1-8-byte numeric types, no compact layout).
# Run it by hand (60 s) with
#   ASAN_OPTIONS=allocator_may_return_null=1 LSAN_OPTIONS=suppressions=tests/fuzz/hdf5.supp \
#     bash tests/fuzz/run_fuzz.sh build-fuzz/bin/fuzz_results_reader tests/fuzz/corpus/results_reader 60
# (HDF5's metadata cache mallocs the sizes a crafted header claims, which glibc refuses and ASan
# aborts on unless allocator_may_return_null=1, malloc only: operator new of a size too big still
# aborts; hdf5.supp suppresses leaks allocated inside libhdf5 on its error paths.)
set(fuzz_targets
  scene:tbc_scene:test
  label_mask:tbc_image:test
  mask_metadata:tbc_image:test
  packing_reader:tbc_io:build
  results_reader:tbc_io:build
  packing_content:tbc_io:test
  results_content:tbc_io:test)
foreach(entry ${fuzz_targets})
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 lib)
  list(GET parts 2 mode)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${lib})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  if(NOT mode STREQUAL "test")
    continue()
  endif()
  add_test(NAME fuzz.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:fuzz_${name}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${TBC_FUZZ_SECONDS})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 900)
  if(name MATCHES "_content$")
    # Well-formed HDF5 files of wrong content, made from a valid file of the seed corpus of the
    # byte-level twin (h5_mutate.hpp); the library's own error paths leak (hdf5.supp).
    string(REPLACE "_content" "" kind ${name})
    target_include_directories(fuzz_${name} SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
    target_link_libraries(fuzz_${name} PRIVATE ${HDF5_C_LIBRARIES})
    # Templates: corpus/<kind>_reader/*template.h5 (results: a format 1 and a format 2 file).
    file(GLOB templates ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${kind}_reader/*template.h5)
    list(JOIN templates ":" template_list)
    set_tests_properties(fuzz.${name} PROPERTIES ENVIRONMENT
      "TBC_FUZZ_TEMPLATE=${template_list};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/hdf5.supp")
  endif()
endforeach()
