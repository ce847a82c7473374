cmake_minimum_required(VERSION 3.25)
project(mps VERSION 0.1.0 DESCRIPTION "Moving Particle Semi-implicit solver" LANGUAGES CXX)

option(MPS_ENABLE_CUDA "Compile the kernel sources with nvcc as well and enable --backend cuda" OFF)
option(MPS_ENABLE_OPENMP "Parallelise host loops with OpenMP" ON)
set(MPS_PRECISION "DOUBLE" CACHE STRING "Floating-point precision of Real: DOUBLE or SINGLE")
set_property(CACHE MPS_PRECISION PROPERTY STRINGS DOUBLE SINGLE)
option(MPS_ENABLE_MPI "Domain decomposition over MPI ranks and the PETSc pressure solve (ppe.solver = petsc)" OFF)
option(MPS_BUILD_TESTS "Build the test suite" ON)
option(MPS_BUILD_BENCH "Build the benchmarks" ON)
option(MPS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# For binaries that run on a machine without this one's libraries
# (scripts/gpu-build): the CUDA runtime linked statically, and the shared
# libraries (fmt, spdlog, toml++, libgomp, libpng, zlib, libstdc++ and
# libgcc_s, which the first three need anyway) looked up first in
# $ORIGIN/../lib, where scripts/gpu-build puts them. DT_RPATH, not RUNPATH:
# it also serves the libraries' own dependencies, and LD_LIBRARY_PATH, which
# the other programs of that machine share (compute-sanitizer), stays as it is.
option(MPS_PORTABLE_BINARIES "Link the CUDA runtime statically; find the other libraries in ../lib" OFF)
# nvcc contracts a * b + c into FMAs by default. OFF builds with
# --fmad=false, whose device arithmetic rounds like the host's, to tell
# rounding from a bug when a host/CUDA cross-check differs.
option(MPS_CUDA_FMAD "Let nvcc contract multiply-adds into FMAs (--fmad=true)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(MPS_ENABLE_CUDA)
  if(NOT DEFINED CMAKE_CUDA_ARCHITECTURES)
    set(CMAKE_CUDA_ARCHITECTURES 90)
  endif()
  if(NOT DEFINED CMAKE_CUDA_HOST_COMPILER)
    set(CMAKE_CUDA_HOST_COMPILER ${CMAKE_CXX_COMPILER})
  endif()
  if(MPS_PORTABLE_BINARIES)
    set(CMAKE_CUDA_RUNTIME_LIBRARY Static)
  endif()
  enable_language(CUDA)
  find_package(CUDAToolkit REQUIRED)
  # CMake 3.25 does not know nvcc's C++20 flag; tell it, so that CUDA_STANDARD 20 works.
  set(CMAKE_CUDA20_STANDARD_COMPILE_OPTION "--std=c++20")
  set(CMAKE_CUDA20_EXTENSION_COMPILE_OPTION "--std=c++20")
  set(CMAKE_CUDA_STANDARD 20)
  set(CMAKE_CUDA_STANDARD_REQUIRED ON)
endif()

if(MPS_ENABLE_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()

if(MPS_ENABLE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  find_package(PkgConfig REQUIRED)
  # Debian's petsc-dev installs PETSc.pc under /usr/lib/petsc.
  set(ENV{PKG_CONFIG_PATH} "$ENV{PKG_CONFIG_PATH}:/usr/lib/petsc/lib/pkgconfig")
  pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
endif()

find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# Settings every mps target shares, host or device.
# No include directory here: each module target exposes its own headers
# (mps_module_headers below).
add_library(mps_options INTERFACE)
# -Wno-psabi: the pair loops' lane vectors (src/mps/kernels/pair_lanes.hpp)
# are wider than the default target's registers, and g++ notes that their
# calling convention differs between targets; they never cross a function
# that another translation unit calls.
target_compile_options(mps_options INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Wno-psabi>
  $<$<COMPILE_LANGUAGE:CUDA>:--extended-lambda --expt-relaxed-constexpr
    -Xcompiler=-Wall,-Wno-psabi>)
# The host instruction set. With "native" g++ may use the build machine's
# SIMD width (AVX-512 on the development VM) in the pair loops and the
# neighbour search (docs/performance.md). -ffp-contract=off keeps g++ from
# fusing a*b + c into an FMA where the instruction set has one, so the
# results stay bit-identical to a build for the baseline x86-64;
# -fno-math-errno lets std::sqrt vectorise (nothing reads errno). Empty:
# the compiler's default target.
set(MPS_HOST_ARCH "native" CACHE STRING "-march of host code (empty: the compiler's default)")
if(MPS_HOST_ARCH)
  target_compile_options(mps_options INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-march=${MPS_HOST_ARCH} -ffp-contract=off -fno-math-errno>
    $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-march=${MPS_HOST_ARCH},-ffp-contract=off,-fno-math-errno>)
else()
  target_compile_options(mps_options INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-fno-math-errno>
    $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-fno-math-errno>)
endif()
if(MPS_PRECISION STREQUAL "SINGLE")
  target_compile_definitions(mps_options INTERFACE MPS_SINGLE_PRECISION)
elseif(NOT MPS_PRECISION STREQUAL "DOUBLE")
  message(FATAL_ERROR "MPS_PRECISION must be DOUBLE or SINGLE, not '${MPS_PRECISION}'")
endif()
if(MPS_ENABLE_OPENMP)
  target_link_libraries(mps_options INTERFACE OpenMP::OpenMP_CXX)
  target_compile_options(mps_options INTERFACE $<$<COMPILE_LANGUAGE:CUDA>:-Xcompiler=-fopenmp>)
endif()
if(MPS_ENABLE_CUDA)
  target_compile_definitions(mps_options INTERFACE MPS_HAVE_CUDA)
  if(MPS_PORTABLE_BINARIES)
    target_link_libraries(mps_options INTERFACE CUDA::cudart_static)
  else()
    target_link_libraries(mps_options INTERFACE CUDA::cudart)
  endif()
  if(NOT MPS_CUDA_FMAD)
    target_compile_options(mps_options INTERFACE $<$<COMPILE_LANGUAGE:CUDA>:--fmad=false>)
  endif()
endif()
if(MPS_PORTABLE_BINARIES)
  set(CMAKE_BUILD_RPATH "\$ORIGIN/../lib")
  target_link_options(mps_options INTERFACE -Wl,--disable-new-dtags)
endif()
if(MPS_SANITIZE)
  target_compile_options(mps_options INTERFACE
    $<$<COMPILE_LANGUAGE:CXX>:-fsanitize=address,undefined -fno-omit-frame-pointer>)
  target_link_options(mps_options INTERFACE -fsanitize=address,undefined)
endif()

# Kernel sources: plain C++ for g++, compiled by nvcc in the CUDA build.
# There is no .cu twin of any physics: this is the one switch.
function(mps_kernel_sources)
  if(MPS_ENABLE_CUDA)
    set_source_files_properties(${ARGN} PROPERTIES LANGUAGE CUDA)
  endif()
endfunction()

# mps_module_headers(<name>): the include root of the module src/mps/<name>,
# target mps_<name>. Headers are included as "mps/<name>/x.hpp". Each module
# gets its own root in the build tree, include/<name>/, that holds one
# symbolic link, mps/<name> -> src/mps/<name>, and its target puts only that
# root on its include path (PUBLIC). A target therefore sees its own headers
# and those of the modules it links, directly or through their PUBLIC links,
# and nothing else: the header of a module it does not link is "No such file"
# at compile time (tests/layering checks this). There is no src/ on any
# include path.
function(mps_module_headers name)
  set(root ${PROJECT_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${root}/mps)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/mps/${name} ${root}/mps/${name} SYMBOLIC)
  get_target_property(type mps_${name} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(mps_${name} INTERFACE ${root})
  else()
    target_include_directories(mps_${name} PUBLIC ${root})
  endif()
endfunction()

add_subdirectory(src/mps)
add_subdirectory(apps)

if(MPS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MPS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
