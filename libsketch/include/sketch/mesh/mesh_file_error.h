// SPDX-License-Identifier: BSD-3-Clause
// The error every mesh reader throws: the message names the file, where in it (line or byte
// offset) and what is wrong.
#pragma once

#include "sketch/io/parse_error.h"

namespace sketch {

/// The one ParseError of every reader, under the name the mesh readers have always used.
using MeshFileError = ParseError;

}  // namespace sketch
