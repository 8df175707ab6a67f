#pragma once
// The one exception type for bad user input (scenario files, CSV tables, command-line values):
// the message is meant for the user as is, e.g.
//   scenarios/bad.json: $.plant.m0 = -3: must be > 0
// so callers print what() and stop, without a stack of context.

#include <stdexcept>
#include <string>

namespace adrc {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace adrc
