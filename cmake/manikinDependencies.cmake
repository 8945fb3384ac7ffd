# Finds manikin's dependencies; used by the build and, installed, by manikinConfig.cmake.
#   Threads::Threads      the threaded batch APIs (std::thread).
#   Eigen3::Eigen         an installed Eigen >= 3.3 (Debian's libeigen3-dev, Homebrew's eigen, conda-forge's
#                         eigen), else the headers and CMake config of the PyPI package cmeel-eigen (a build
#                         requirement of the Python package) found through the Python interpreter's sys.path.
#   MANIKIN_NLOPT_TARGET  an installed NLopt: Debian's NLopt::nlopt_cxx (libnlopt-cxx-dev; it also holds the
#                         C++-only global algorithms), else NLopt::nlopt. When none is found and this file is
#                         included by manikin's own build (MANIKIN_SOURCE_DIR set), NLopt is compiled from
#                         source instead (cmake/manikinBundledNLopt.cmake).
find_package(Threads REQUIRED)

find_package(Eigen3 3.3 CONFIG QUIET)
if(NOT Eigen3_FOUND AND NOT CMAKE_DISABLE_FIND_PACKAGE_Eigen3)
  # cmeel-eigen installs <site-packages>/cmeel.prefix/share/eigen3/cmake/Eigen3Config.cmake; the directory is on
  # the interpreter's sys.path (also inside pip's isolated build environment), not on CMake's search path.
  set(_manikin_python "${Python_EXECUTABLE}")
  if(NOT _manikin_python)
    find_program(_manikin_python NAMES python3 python NO_CACHE)
  endif()
  if(_manikin_python)
    execute_process(
      COMMAND "${_manikin_python}" -c
        "import os, sys; print(';'.join(os.path.join(p, 'cmeel.prefix') for p in sys.path if os.path.isdir(os.path.join(p, 'cmeel.prefix'))))"
      OUTPUT_VARIABLE _manikin_cmeel_prefixes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(_manikin_cmeel_prefixes)
      find_package(Eigen3 3.3 CONFIG QUIET HINTS ${_manikin_cmeel_prefixes})
    endif()
  endif()
endif()
if(NOT Eigen3_FOUND)
  message(FATAL_ERROR
    "manikin: Eigen 3 (>= 3.3) was not found. Install it (Debian: apt-get install libeigen3-dev; macOS: brew "
    "install eigen; conda: conda install -c conda-forge eigen; any platform: pip install cmeel-eigen) or point "
    "CMAKE_PREFIX_PATH at a prefix holding share/eigen3/cmake/Eigen3Config.cmake.")
endif()

if(NOT NLopt_DIR AND NOT CMAKE_DISABLE_FIND_PACKAGE_NLopt)
  # Debian ships two NLopt packages whose configs both match find_package(NLopt): prefer the C++ one.
  find_path(MANIKIN_NLOPT_CXX_CONFIG_DIR NLoptConfig.cmake
            PATH_SUFFIXES lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx lib/cmake/nlopt_cxx
            NO_CACHE)
  if(MANIKIN_NLOPT_CXX_CONFIG_DIR)
    set(NLopt_DIR ${MANIKIN_NLOPT_CXX_CONFIG_DIR})
  endif()
endif()
find_package(NLopt CONFIG QUIET)
if(TARGET NLopt::nlopt_cxx)
  set(MANIKIN_NLOPT_TARGET NLopt::nlopt_cxx)
  set(MANIKIN_NLOPT_ORIGIN "NLopt ${NLOPT_VERSION} from ${NLopt_DIR}")
elseif(TARGET NLopt::nlopt)
  set(MANIKIN_NLOPT_TARGET NLopt::nlopt)
  set(MANIKIN_NLOPT_ORIGIN "NLopt ${NLOPT_VERSION} from ${NLopt_DIR}")
elseif(DEFINED MANIKIN_SOURCE_DIR)
  include(manikinBundledNLopt)  # sets MANIKIN_NLOPT_TARGET, MANIKIN_NLOPT_BUNDLED and MANIKIN_NLOPT_ORIGIN
else()
  message(FATAL_ERROR
    "manikin: NLopt was not found. Install it (Debian: apt-get install libnlopt-cxx-dev; macOS: brew install "
    "nlopt; conda: conda install -c conda-forge nlopt) or point CMAKE_PREFIX_PATH at the prefix manikin was "
    "installed to (a manikin built with its own NLopt installs it there).")
endif()
if(NOT MANIKIN_DEPENDENCIES_REPORTED)
  set(MANIKIN_DEPENDENCIES_REPORTED ON)
  message(STATUS "manikin: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
  message(STATUS "manikin: ${MANIKIN_NLOPT_ORIGIN} as ${MANIKIN_NLOPT_TARGET}")
endif()
