// Bad input from a user (DESIGN.md §5, tier 2): a missing file, a malformed row, a value out of
// range. The message names the file, the line or key, and what was expected; app/ catches it,
// prints it on one line and exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace hoverlab {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

  // "FILE:LINE: WHAT" — the form compilers use, so editors can jump to it.
  static InputError At(const std::string& file, long line, const std::string& what) {
    return InputError(file + ":" + std::to_string(line) + ": " + what);
  }
  static InputError In(const std::string& file, const std::string& what) {
    return InputError(file + ": " + what);
  }
};

}  // namespace hoverlab
