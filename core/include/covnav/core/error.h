#pragma once

#include <stdexcept>
#include <string>

namespace covnav {

/// The one exception type of covnav: a broken contract or a configuration error.
/// The message says what was wrong, where (file:line for input files) and what to do.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace covnav
