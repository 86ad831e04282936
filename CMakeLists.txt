cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK 9.1 configuration (and FindMPI) needs it.
project(evtol VERSION 0.2.0 DESCRIPTION "Virtual flight tests of multirotor eVTOL aircraft"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(EVTOL_BUILD_APPS "Build the evtol command line" ON)
option(EVTOL_BUILD_TESTS "Build the tests" ON)
option(EVTOL_BUILD_BENCH "Build the benchmarks" ON)
option(EVTOL_BUILD_EXAMPLES "Build the example programs of examples/programs" ON)
option(EVTOL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EVTOL_FUZZ "Build the libFuzzer targets of fuzz/ (clang, with the fuzz preset)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(EvtolWarnings)
include(EvtolSanitizers)
include(EvtolLibrary)
include(GNUInstallDirs)

# Library dependencies (see docs/design.md: rigid and control need Eigen only).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt 9 REQUIRED)
find_package(spdlog 1.10 REQUIRED)
find_package(SuiteSparse REQUIRED COMPONENTS config amd cholmod)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# The aircraft libraries' dependencies: VTK for libio (required by the app), gmsh for the grids'
# mesher and the .msh reader (optional for the libraries, required by the app).
if(EVTOL_BUILD_APPS)
  find_package(Gmsh REQUIRED)
  # Debian's VTK 9.1 configuration expects MPI to have been found already.
  find_package(MPI REQUIRED COMPONENTS C)
  find_package(VTK 9.1 REQUIRED COMPONENTS
    CommonCore CommonDataModel ChartsCore ViewsContext2D RenderingContext2D
    RenderingContextOpenGL2 RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation IOImage
    InteractionStyle IOXML IOLegacy FiltersCore)
else()
  find_package(Gmsh QUIET)
  find_package(MPI QUIET COMPONENTS C)
  find_package(VTK 9.1 QUIET COMPONENTS CommonCore CommonDataModel IOXML FiltersCore)
endif()

# The four kernels, then what composes them into an aircraft (docs/design.md, "Libraries").
add_subdirectory(libcommon)
foreach(lib librigid libcontrol libmgfv libsliding libflight)
  add_subdirectory(${lib})
endforeach()
if(VTK_FOUND)
  add_subdirectory(libio)
endif()
add_subdirectory(libgrid)
if(TARGET evtol_io AND Gmsh_FOUND)
  add_subdirectory(libfsi)
endif()

# Umbrella target: everything a downstream code needs.
add_library(evtol INTERFACE)
add_library(evtol::evtol ALIAS evtol)
foreach(lib rigid control mgfv sliding flight io grid fsi)
  if(TARGET evtol_${lib})
    target_link_libraries(evtol INTERFACE evtol_${lib})
  endif()
endforeach()
set_target_properties(evtol PROPERTIES EXPORT_NAME evtol)

if(EVTOL_BUILD_APPS)
  # The app layer: case files, flags, outputs, figures.
  find_package(tomlplusplus 3.3 REQUIRED)
  find_package(CLI11 2.1 REQUIRED)
  # The JSON outputs and the tests' reader of them.
  find_package(nlohmann_json 3.11 REQUIRED)
  # The figures are drawn through an X connection; the app checks that one opens (display_check.hpp).
  find_package(X11 REQUIRED)
  add_subdirectory(apps/evtol)
endif()

if(EVTOL_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 2.13 REQUIRED)
  add_subdirectory(tests)
endif()

if(EVTOL_BUILD_EXAMPLES)
  add_subdirectory(examples/programs)
endif()

if(EVTOL_FUZZ)
  add_subdirectory(fuzz)
endif()

if(EVTOL_BUILD_BENCH AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()

# The API reference from the libraries' headers (`cmake --build build/release --target docs`, into
# build/release/docs/html), when Debian's doxygen is installed.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME "evtol-fsi")
  set(DOXYGEN_PROJECT_BRIEF "Virtual flight tests of multirotor eVTOL aircraft")
  set(DOXYGEN_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/docs)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_WARN_IF_UNDOCUMENTED NO)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_FULL_PATH_NAMES NO)
  doxygen_add_docs(docs ${PROJECT_SOURCE_DIR}/librigid/include ${PROJECT_SOURCE_DIR}/libcontrol/include
                   ${PROJECT_SOURCE_DIR}/libmgfv/include ${PROJECT_SOURCE_DIR}/libsliding/include
                   ${PROJECT_SOURCE_DIR}/libflight/include ${PROJECT_SOURCE_DIR}/libio/include
                   ${PROJECT_SOURCE_DIR}/libgrid/include ${PROJECT_SOURCE_DIR}/libfsi/include
                   ${PROJECT_SOURCE_DIR}/libcommon/include
                   COMMENT "the API reference of the libraries (build/<preset>/docs/html)")
endif()

include(EvtolPackage)
