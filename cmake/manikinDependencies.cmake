# Finds manikin's system dependencies; used by the build and by the installed manikinConfig.cmake.
#   Eigen3::Eigen         from Debian's libeigen3-dev (Eigen 3.4)
#   MANIKIN_NLOPT_TARGET  NLopt::nlopt_cxx from Debian's libnlopt-cxx-dev (preferred: it also holds the
#                         C++-only global algorithms), else NLopt::nlopt from libnlopt-dev.
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(Threads REQUIRED)  # the threaded batch APIs (std::thread)

if(NOT NLopt_DIR)
  # Debian ships two NLopt packages whose configs both match find_package(NLopt): prefer the C++ one.
  find_path(MANIKIN_NLOPT_CXX_CONFIG_DIR NLoptConfig.cmake
            PATH_SUFFIXES lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx lib/cmake/nlopt_cxx
            NO_CACHE)
  if(MANIKIN_NLOPT_CXX_CONFIG_DIR)
    set(NLopt_DIR ${MANIKIN_NLOPT_CXX_CONFIG_DIR})
  endif()
endif()
find_package(NLopt CONFIG REQUIRED)
if(TARGET NLopt::nlopt_cxx)
  set(MANIKIN_NLOPT_TARGET NLopt::nlopt_cxx)
elseif(TARGET NLopt::nlopt)
  set(MANIKIN_NLOPT_TARGET NLopt::nlopt)
else()
  message(FATAL_ERROR "manikin: NLopt was found in ${NLopt_DIR} but defines neither NLopt::nlopt_cxx nor "
                      "NLopt::nlopt. Install Debian's libnlopt-cxx-dev (scripts/install-system-deps.sh).")
endif()
if(NOT MANIKIN_DEPENDENCIES_REPORTED)
  set(MANIKIN_DEPENDENCIES_REPORTED ON)
  message(STATUS "manikin: Eigen ${Eigen3_VERSION} from ${Eigen3_DIR}")
  message(STATUS "manikin: NLopt ${NLOPT_VERSION} as ${MANIKIN_NLOPT_TARGET} from ${NLopt_DIR}")
endif()
