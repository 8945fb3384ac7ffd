# manikin: one CMake project for the C++ core library, the Python module, the C++ tests and benchmarks.
cmake_minimum_required(VERSION 3.21...4.5)  # 3.21: PROJECT_IS_TOP_LEVEL
project(manikin VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Occupational biomechanics engine: planar kinetics, posture and reach prediction")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(MANIKIN_BUILD_PYTHON "Build the Python extension module manikin._core" OFF)
option(MANIKIN_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(MANIKIN_BUILD_BENCHMARKS "Build the Google Benchmark programs" OFF)
option(MANIKIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MANIKIN_BUILD_FUZZERS "Build the libFuzzer targets (Clang; use with MANIKIN_SANITIZE)" OFF)
option(MANIKIN_INSTALL "Install the C++ library, headers, data and CMake package" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
set(MANIKIN_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})  # lets the dependencies compile NLopt when none is installed
include(manikinDependencies)  # Threads::Threads, Eigen3::Eigen and MANIKIN_NLOPT_TARGET

if(MANIKIN_SANITIZE)
  message(STATUS "manikin: building with -fsanitize=address,undefined")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- the data the library ships -------------------------------------------------------------------------
# The tables the default model reads (manikin::shipped_data, core/shipped_data.hpp), compiled into the
# library from python/manikin/data/ (the one copy, which the Python package also ships) and installed under
# share/manikin/ for a reader.
set(MANIKIN_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/python/manikin/data)
set(MANIKIN_SHIPPED_DATA
  anthropometry/dempster_winter.csv
  anthropometry/deleva_male.csv
  anthropometry/deleva_female.csv
  anthropometry/dendamrongvit2002.csv
  anthropometry/dendamrongvit2002_foot.csv
  posture/joint_ranges.csv
  strength/anderson2007.csv
  thickness/ansur2.csv
  thickness/ansur2_lengths.csv)
set(MANIKIN_SHIPPED_DATA_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/shipped_data_files.cpp)
list(TRANSFORM MANIKIN_SHIPPED_DATA PREPEND ${MANIKIN_DATA_DIR}/ OUTPUT_VARIABLE MANIKIN_SHIPPED_DATA_PATHS)
add_custom_command(OUTPUT ${MANIKIN_SHIPPED_DATA_CPP}
  COMMAND ${CMAKE_COMMAND} -DDATA_DIR=${MANIKIN_DATA_DIR} "-DFILES=${MANIKIN_SHIPPED_DATA}"
          -DOUT=${MANIKIN_SHIPPED_DATA_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/shipped_data.cmake
  DEPENDS ${MANIKIN_SHIPPED_DATA_PATHS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/shipped_data.cmake
  COMMENT "Compiling the shipped data tables into the library" VERBATIM)

# ---- core library ---------------------------------------------------------------------------------------
add_library(manikin
  cpp/src/core/error.cpp
  cpp/src/core/interrupt.cpp
  cpp/src/core/csv.cpp
  cpp/src/core/shipped_data.cpp
  ${MANIKIN_SHIPPED_DATA_CPP}
  cpp/src/body/ansur2.cpp
  cpp/src/body/segment.cpp
  cpp/src/body/anthropometry.cpp
  cpp/src/kinematics/planar_tree.cpp
  cpp/src/kinematics/forward_kinematics.cpp
  cpp/src/kinematics/jacobian.cpp
  cpp/src/kinematics/trajectory.cpp
  cpp/src/dynamics/newton_euler.cpp
  cpp/src/dynamics/segmentwise.cpp
  cpp/src/dynamics/segment_contribution.cpp
  cpp/src/ergonomics/assessment.cpp
  cpp/src/ergonomics/force_polygon.cpp
  cpp/src/ergonomics/lifting_equation.cpp
  cpp/src/ergonomics/low_back.cpp
  cpp/src/ergonomics/strength.cpp
  cpp/src/signal/filter.cpp
  cpp/src/dynamics/decomposition.cpp
  cpp/src/dynamics/statics_derivatives.cpp
  cpp/src/kinematics/markers.cpp
  cpp/src/worker/worker.cpp
  cpp/src/posture/posture_problem.cpp
  cpp/src/posture/problem_options.cpp
  cpp/src/posture/problem_criteria.cpp
  cpp/src/posture/problem_constraints.cpp
  cpp/src/posture/thesis_defaults.cpp
  cpp/src/posture/heel_raised.cpp
  cpp/src/posture/reduction.cpp
  cpp/src/posture/local_solve.cpp
  cpp/src/posture/diagnosis.cpp
  cpp/src/posture/starts.cpp
  cpp/src/posture/predict_posture.cpp
  cpp/src/posture/measured_ranges.cpp
  cpp/src/posture/body_shape.cpp
  cpp/src/posture/default_model.cpp
  cpp/src/reach/reach_model.cpp
  cpp/src/reach/predict_reach.cpp
)
add_library(manikin::manikin ALIAS manikin)
# manikin/version.hpp from the project's version (the one source)
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/manikin/version.hpp @ONLY)
target_include_directories(manikin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)

target_link_libraries(manikin PUBLIC Eigen3::Eigen ${MANIKIN_NLOPT_TARGET} Threads::Threads)
target_compile_features(manikin PUBLIC cxx_std_17)
target_compile_options(manikin PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic>)
set_target_properties(manikin PROPERTIES EXPORT_NAME manikin VERSION ${PROJECT_VERSION})

# ---- Python module --------------------------------------------------------------------------------------
if(MANIKIN_BUILD_PYTHON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(_core MODULE
    python/bindings/module.cpp
    python/bindings/bind_errors.cpp
    python/bindings/bind_body.cpp
    python/bindings/bind_kinematics.cpp
    python/bindings/bind_dynamics.cpp
    python/bindings/bind_worker.cpp
    python/bindings/bind_posture.cpp
    python/bindings/bind_reach.cpp
    python/bindings/bind_ergonomics.cpp
    python/bindings/bind_signal.cpp)
  target_link_libraries(_core PRIVATE manikin)
  install(TARGETS _core LIBRARY DESTINATION manikin COMPONENT python)
  if(MANIKIN_NLOPT_BUNDLED)
    # The NLopt compiled here goes into the package beside _core, which finds it through its run path.
    if(APPLE)
      set_target_properties(_core PROPERTIES INSTALL_RPATH "@loader_path")
    elseif(UNIX)
      set_target_properties(_core PROPERTIES INSTALL_RPATH "$ORIGIN")
    endif()
    # One file, libnlopt.so.1 (wheels hold no symlinks): no full-version file, no development name link.
    set_property(TARGET nlopt PROPERTY VERSION)
    install(TARGETS nlopt LIBRARY DESTINATION manikin COMPONENT python NAMELINK_SKIP
                          RUNTIME DESTINATION manikin COMPONENT python)
  endif()
endif()

# ---- tests and benchmarks -------------------------------------------------------------------------------
if(MANIKIN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(cpp/tests)
endif()
if(MANIKIN_BUILD_BENCHMARKS)
  add_subdirectory(cpp/bench)
endif()
if(MANIKIN_BUILD_FUZZERS)
  add_subdirectory(cpp/fuzz)
endif()

# ---- install and package config -------------------------------------------------------------------------
if(MANIKIN_INSTALL)
  install(TARGETS manikin EXPORT manikinTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT cpp
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT cpp
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY cpp/include/manikin DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT cpp)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/manikin/version.hpp
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/manikin COMPONENT cpp)
  foreach(rel IN LISTS MANIKIN_SHIPPED_DATA)  # the tables compiled into the library, for a reader
    get_filename_component(dir ${rel} DIRECTORY)
    install(FILES ${MANIKIN_DATA_DIR}/${rel} DESTINATION ${CMAKE_INSTALL_DATADIR}/manikin/${dir} COMPONENT cpp)
  endforeach()
  install(FILES ${MANIKIN_DATA_DIR}/posture/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/manikin/posture
          COMPONENT cpp)
  set(MANIKIN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/manikin)
  install(EXPORT manikinTargets NAMESPACE manikin:: DESTINATION ${MANIKIN_CMAKE_DIR} COMPONENT cpp)
  if(MANIKIN_NLOPT_BUNDLED)
    set(MANIKIN_NLOPT_BUNDLED_BOOL TRUE)
    set(MANIKIN_NLOPT_CMAKEDIR ${NLOPT_INSTALL_CMAKEDIR})  # where NLopt's own install puts its config
  else()
    set(MANIKIN_NLOPT_BUNDLED_BOOL FALSE)
    set(MANIKIN_NLOPT_CMAKEDIR ${MANIKIN_CMAKE_DIR})  # unused
  endif()
  configure_package_config_file(cmake/manikinConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/manikinConfig.cmake INSTALL_DESTINATION ${MANIKIN_CMAKE_DIR}
    PATH_VARS CMAKE_INSTALL_DATADIR MANIKIN_NLOPT_CMAKEDIR)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/manikinConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/manikinConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/manikinConfigVersion.cmake
                cmake/manikinDependencies.cmake
          DESTINATION ${MANIKIN_CMAKE_DIR} COMPONENT cpp)
endif()
