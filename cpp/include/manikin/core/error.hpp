#pragma once
/// @file
/// The one exception hierarchy of manikin. Every exception the library throws derives from manikin::Error.
/// The Python bindings map InvalidArgument to ValueError (manikin.InvalidArgumentError) and Error to
/// manikin.ManikinError (a RuntimeError).

#include <stdexcept>
#include <string>

namespace manikin {

/// Base class of every exception thrown by manikin.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// An argument has a bad value, shape or content; the message names the argument and the value.
class InvalidArgument : public Error {
 public:
  explicit InvalidArgument(const std::string& what) : Error(what) {}
};

/// A file or text could not be parsed; the message names the origin (file) and line.
class ParseError : public InvalidArgument {
 public:
  explicit ParseError(const std::string& what) : InvalidArgument(what) {}
};

}  // namespace manikin
