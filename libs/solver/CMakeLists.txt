# tbc_solver: boundary conditions and loads on named sets, the implicit quasi-static solver (global
# sparse stiffness, CHOLMOD supernodal Cholesky when found, Eigen SimplicialLDLT otherwise) and the
# explicit velocity-Verlet solver (critical step, dynamic relaxation). May depend on tbc_lattice,
# tbc_core, Eigen, SuiteSparse/CHOLMOD (optional).
add_library(tbc_solver src/boundary.cpp src/implicit.cpp src/explicit.cpp src/calibration.cpp src/verification.cpp)
target_include_directories(tbc_solver PUBLIC include)
target_link_libraries(tbc_solver PUBLIC tbc_lattice tbc_core PRIVATE Eigen3::Eigen)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
set(tbc_cholmod_deps)
foreach(dep suitesparseconfig amd camd colamd ccolamd)
  find_library(TBC_${dep}_LIBRARY ${dep})
  if(TBC_${dep}_LIBRARY)
    list(APPEND tbc_cholmod_deps ${TBC_${dep}_LIBRARY})
  endif()
endforeach()
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
  message(STATUS "tbc_solver: CHOLMOD found (${CHOLMOD_LIBRARY})")
  target_include_directories(tbc_solver SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(tbc_solver PRIVATE ${CHOLMOD_LIBRARY} ${tbc_cholmod_deps})
  target_compile_definitions(tbc_solver PRIVATE TBC_HAVE_CHOLMOD=1)
else()
  message(STATUS "tbc_solver: CHOLMOD not found, using Eigen SimplicialLDLT")
endif()
