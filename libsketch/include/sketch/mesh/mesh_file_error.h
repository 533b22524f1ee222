// The error every mesh reader throws: the message names the file, where in it (line or byte
// offset) and what is wrong.
#pragma once

#include <stdexcept>

namespace sketch {

class MeshFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sketch
