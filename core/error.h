#pragma once
// lineseg reports bad input by throwing lineseg::Error with a message a user can act on
// (it names the file, field or value and what was expected). The CLI catches it, prints
// "lineseg <verb>: error: <message>" and exits with status 1.

#include <stdexcept>
#include <string>

namespace lineseg {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace lineseg
