cmake_minimum_required(VERSION 3.25)
project(ribfarm VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(RIBFARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RIBFARM_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(RIBFARM_TESTS "Build the test suites" ON)
option(RIBFARM_BENCH "Build the benchmarks" ON)

include(GNUInstallDirs)
include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)

find_package(ZLIB REQUIRED)
# The request tables and the C API are generated from renderer/rib/Requests.ri.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(PkgConfig REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
# OpenImageIO through pkg-config: its CMake package names OpenCV paths that need not exist.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# libtiff for the colour TIFF files most renders write, without OpenImageIO's load.
pkg_check_modules(TIFF REQUIRED IMPORTED_TARGET libtiff-4)
find_package(TBB CONFIG REQUIRED)
# FFmpeg for the video assembly (video/).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
# The farm (proto/, farm/, server/, worker/, client/farmclient, client/ribfarm): messages,
# transport, state, blobs.
find_package(Protobuf REQUIRED)
find_package(cppzmq CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
# The coordinator's state on PostgreSQL (--state postgresql://...) when libpq is there; without
# it the coordinator keeps its state in SQLite only and refuses a database URI.
pkg_check_modules(LIBPQ IMPORTED_TARGET libpq)
option(RIBFARM_POSTGRESQL "the coordinator's state on PostgreSQL (libpq)" ${LIBPQ_FOUND})
if(RIBFARM_POSTGRESQL AND NOT LIBPQ_FOUND)
  message(FATAL_ERROR "RIBFARM_POSTGRESQL needs libpq (Debian: libpq-dev)")
endif()
find_package(zstd CONFIG REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# One include root: a header of ours is included by its path from the repository root
# ("renderer/rib/Request.h"), a generated one by the path under the build root that mirrors
# its source folder ("renderer/rib/RequestIds.h", "proto/ribfarm.pb.h", "client/ri/ri.h").
include_directories(${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# The programs load the image library's module (renderer/imageio) from their run path: the
# build folder that holds it, and once installed the folder beside them and lib/ribfarm.
file(RELATIVE_PATH ribfarm_bin_to_modules ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/ribfarm)
set(CMAKE_BUILD_RPATH ${PROJECT_BINARY_DIR}/renderer/imageio)
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/${ribfarm_bin_to_modules}")

add_subdirectory(renderer)
add_subdirectory(shaders)
add_subdirectory(proto)
add_subdirectory(farm)
# Frames into video: a component of its own (ribfarm encode and the coordinator use it).
add_subdirectory(video)
add_subdirectory(server)
add_subdirectory(worker)
add_subdirectory(client)
# The thesis scene generator (RenderMan C API program).
add_subdirectory(scenes/thesis)

# The benchmarks' plots are matplotlib scripts (bench/plots/), run by the benchmarks and by
# their tests (tests/plots) with Debian's python3, to which deploy/install-deps.sh gives
# python3-matplotlib: a python3 earlier on PATH (pyenv's, a virtualenv's) may lack it.
# Without matplotlib a benchmark prints the command that draws its plot.
find_program(RIBFARM_PLOT_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RIBFARM_PLOT_PYTHON)
  set(RIBFARM_PLOT_PYTHON ${Python3_EXECUTABLE})
endif()

# The tests and benchmarks keep an object a source where the programs are a unity build
# (deploy/build.sh): their sources are not kept free of clashing file-local names.
set(CMAKE_UNITY_BUILD OFF)

# The C++ reference shaders that tests and benchmarks check the shading language against.
if(RIBFARM_TESTS OR RIBFARM_BENCH)
  add_subdirectory(tests/support/reference)
  # A PostgreSQL server of their own, for the state on PostgreSQL.
  if(RIBFARM_POSTGRESQL)
    add_subdirectory(tests/support/postgres)
  endif()
endif()
if(RIBFARM_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RIBFARM_BENCH)
  add_subdirectory(bench)
endif()
