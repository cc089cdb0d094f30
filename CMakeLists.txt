cmake_minimum_required(VERSION 3.20)
project(haze LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HAZE_WERROR "Treat warnings as errors" OFF)
add_compile_options(-Wall -Wextra)
if(HAZE_WERROR)
  add_compile_options(-Werror)
endif()
# e.g. -DHAZE_SANITIZE=address,undefined (make test SANITIZE=...): every target is built
# with those sanitizers; undefined behaviour stops the program.
set(HAZE_SANITIZE "" CACHE STRING "sanitizers to build with (-fsanitize=...)")
if(HAZE_SANITIZE)
  add_compile_options(-fsanitize=${HAZE_SANITIZE} -fno-omit-frame-pointer -g)
  if(HAZE_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  add_link_options(-fsanitize=${HAZE_SANITIZE})
  # GCC's -Wmaybe-uninitialized gives false positives inside <regex> and <functional>
  # once ASan instruments them (GCC documents that sanitizers can cause such warnings).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
# -DHAZE_FUZZ=ON (clang; `make fuzz`): everything instrumented for libFuzzer with ASan and
# UBSan, and only the fuzz targets built.
option(HAZE_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(HAZE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
# Debian's OpenImageIO CMake config references tools from another package; use pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(pugixml REQUIRED)
find_package(fmt REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 QUIET)
# OpenVDB (and the header-only NanoVDB) from Debian: plain library lookup, since its
# FindOpenVDB module brings its own FindTBB.
find_path(OPENVDB_INCLUDE_DIR openvdb/openvdb.h REQUIRED)
find_path(NANOVDB_INCLUDE_DIR nanovdb/NanoVDB.h REQUIRED)
find_library(OPENVDB_LIBRARY openvdb REQUIRED)
pkg_check_modules(IMATH REQUIRED IMPORTED_TARGET Imath)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

file(GLOB_RECURSE HAZE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/core/*.cpp
  ${CMAKE_SOURCE_DIR}/src/geometry/*.cpp
  ${CMAKE_SOURCE_DIR}/src/scene/*.cpp
  ${CMAKE_SOURCE_DIR}/src/io/*.cpp
  ${CMAKE_SOURCE_DIR}/src/photons/*.cpp
  ${CMAKE_SOURCE_DIR}/src/integrators/*.cpp
  ${CMAKE_SOURCE_DIR}/src/app/commands/*.cpp)

add_library(hazelib STATIC ${HAZE_SOURCES})
target_include_directories(hazelib PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(hazelib PUBLIC embree TBB::tbb PkgConfig::OIIO pugixml::pugixml
  fmt::fmt tinyobjloader::tinyobjloader ${OPENVDB_LIBRARY} PkgConfig::IMATH)
target_include_directories(hazelib PRIVATE ${OPENVDB_INCLUDE_DIR} ${NANOVDB_INCLUDE_DIR})

add_executable(haze src/app/main.cpp)
target_link_libraries(haze PRIVATE hazelib)

if(HAZE_FUZZ)
  add_subdirectory(fuzz)
else()
  enable_testing()
  add_subdirectory(tests)
  if(benchmark_FOUND AND NOT HAZE_SANITIZE)  # timings under sanitizers mean nothing
    add_subdirectory(bench)
  endif()
endif()
