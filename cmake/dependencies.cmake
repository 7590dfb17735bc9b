# Dependencies that Debian ships without a usable CMake config, wrapped as imported targets.

# SuiteSparse 5.12: no CMake config on Debian 12 (docs/design.md#suitesparse), so find headers and
# libraries by hand.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
foreach(lib cholmod umfpack amd colamd camd ccolamd suitesparseconfig)
  find_library(SUITESPARSE_${lib}_LIBRARY ${lib})
endforeach()
if(SUITESPARSE_INCLUDE_DIR AND SUITESPARSE_cholmod_LIBRARY AND SUITESPARSE_umfpack_LIBRARY)
  add_library(gsph_suitesparse INTERFACE)
  target_include_directories(gsph_suitesparse SYSTEM INTERFACE ${SUITESPARSE_INCLUDE_DIR})
  target_link_libraries(gsph_suitesparse INTERFACE
    ${SUITESPARSE_cholmod_LIBRARY} ${SUITESPARSE_umfpack_LIBRARY} ${SUITESPARSE_amd_LIBRARY}
    ${SUITESPARSE_colamd_LIBRARY} ${SUITESPARSE_camd_LIBRARY} ${SUITESPARSE_ccolamd_LIBRARY}
    ${SUITESPARSE_suitesparseconfig_LIBRARY})
  add_library(SuiteSparse::all ALIAS gsph_suitesparse)
else()
  message(FATAL_ERROR "SuiteSparse (CHOLMOD, UMFPACK) not found: run scripts/deps.sh")
endif()

# nanoflann: header only; Debian's package ships a CMake config, fall back to the header.
find_package(nanoflann QUIET)
if(NOT TARGET nanoflann::nanoflann)
  find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
  add_library(nanoflann_header INTERFACE)
  target_include_directories(nanoflann_header SYSTEM INTERFACE ${NANOFLANN_INCLUDE_DIR})
  add_library(nanoflann::nanoflann ALIAS nanoflann_header)
endif()

find_package(HDF5 REQUIRED COMPONENTS C)

# VTK: Debian's libvtk9-dev conflicts with python3-paraview, so use ParaView's VTK
# (docs/design.md#vtk).
if(NOT VTK_DIR AND EXISTS /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
  set(VTK_DIR /usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk)
endif()
find_package(VTK COMPONENTS CommonCore CommonDataModel IOXML QUIET)
if(NOT VTK_FOUND)
  message(FATAL_ERROR "VTK (CommonCore, CommonDataModel, IOXML) not found: run scripts/deps.sh")
endif()
