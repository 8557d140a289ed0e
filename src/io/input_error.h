// An error in user input: names the file (or flag) and the field that is wrong.
// The CLI turns it into a message on stderr and exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace wtcheck {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& source, const std::string& field, const std::string& what)
      : std::runtime_error(source + (field.empty() ? "" : ": field '" + field + "'") + ": " + what) {}
};

}  // namespace wtcheck
