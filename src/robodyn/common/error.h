// Error type thrown for bad user input (docs/design.md#errors): says what, where and what was expected.
#pragma once

#include <stdexcept>
#include <string>

namespace robodyn {

/// Thrown on bad user input: malformed files, wrong sizes, unknown names, NaN values.
/// The message is one line that names what is wrong, where (file:line where there is one)
/// and what was expected.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace robodyn
