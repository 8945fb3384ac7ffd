# NLopt compiled from source as part of manikin's build, when no installed NLopt was found (or
# CMAKE_DISABLE_FIND_PACKAGE_NLopt=ON hides it). Used by manikin's own build only, never by manikinConfig.cmake.
#
# Source: NLopt 2.11.0 (LGPL-2.1-or-later, some algorithms MIT-style; LICENSES/NLopt-*). By default the release
# archive shipped in third_party/ (checked by its SHA-256, no network); without it, the upstream repository at the
# commit of tag v2.11.0. MANIKIN_NLOPT_ARCHIVE points at another local archive (or set
# FETCHCONTENT_SOURCE_DIR_NLOPT to an unpacked source tree).
#
# It is built as a shared library (as LGPL libraries are bundled in wheels): the Python module installs it beside
# _core with an $ORIGIN run path; an installed C++ package installs it with its own NLoptConfig.cmake.
include(FetchContent)

set(_manikin_nlopt_shipped "${MANIKIN_SOURCE_DIR}/third_party/nlopt-2.11.0.tar.gz")
set(MANIKIN_NLOPT_ARCHIVE "${_manikin_nlopt_shipped}" CACHE FILEPATH
    "Local NLopt source archive compiled when no installed NLopt is found")
if(EXISTS "${MANIKIN_NLOPT_ARCHIVE}")
  if(MANIKIN_NLOPT_ARCHIVE STREQUAL _manikin_nlopt_shipped)
    set(_manikin_nlopt_hash URL_HASH SHA256=dbd686575b8220529bf7d21b34b8b9bb0039a0cacfff2b55c7d77021940100f7)
  endif()
  FetchContent_Declare(nlopt URL "${MANIKIN_NLOPT_ARCHIVE}" ${_manikin_nlopt_hash})
  set(_manikin_nlopt_from "${MANIKIN_NLOPT_ARCHIVE}")
else()
  FetchContent_Declare(nlopt GIT_REPOSITORY https://github.com/stevengj/nlopt.git
                             GIT_TAG 88c424d4f458412787df96fcc95218acbca224fd)  # tag v2.11.0
  set(_manikin_nlopt_from "https://github.com/stevengj/nlopt.git (v2.11.0)")
endif()

function(_manikin_add_nlopt)
  # Normal variables in this function's scope set NLopt's options (its option() calls honour them, CMP0077) and do
  # not leak into manikin's cache: BUILD_SHARED_LIBS here does not make manikin itself shared.
  set(BUILD_SHARED_LIBS ON)
  set(NLOPT_CXX ON)
  foreach(binding PYTHON OCTAVE MATLAB GUILE JAVA SWIG FORTRAN TESTS)
    set(NLOPT_${binding} OFF)
  endforeach()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  FetchContent_MakeAvailable(nlopt)
endfunction()
_manikin_add_nlopt()

if(NOT TARGET NLopt::nlopt)
  add_library(NLopt::nlopt ALIAS nlopt)
endif()
set(MANIKIN_NLOPT_TARGET NLopt::nlopt)
set(MANIKIN_NLOPT_BUNDLED ON)
set(MANIKIN_NLOPT_ORIGIN "NLopt 2.11.0 compiled from ${_manikin_nlopt_from}")
