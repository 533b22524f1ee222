// SPDX-License-Identifier: BSD-3-Clause
// Errors of the tablet layer: every one carries a message that says what is wrong and where.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "sketch/io/parse_error.h"

namespace sketch::tablet {

/// Base of the tablet errors: descriptor, report and device. (A recording is a file: its errors
/// are ParseErrors, see HidRecordingError.)
class TabletError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A report descriptor that cannot be parsed. `offset()` is the byte offset of the bad item.
class HidDescriptorError : public TabletError {
 public:
  HidDescriptorError(std::size_t offset, const std::string& what)
      : TabletError("report descriptor byte " + std::to_string(offset) + ": " + what),
        offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

/// The descriptor parsed, but it declares nothing we can use as a pen (or touch) digitizer.
class NoPenCollectionError : public TabletError {
 public:
  using TabletError::TabletError;
};

/// An input report that does not fit the descriptor (truncated, unknown report ID, empty).
class HidReportError : public TabletError {
 public:
  using TabletError::TabletError;
};

/// A hid-recorder text file that cannot be read: the one ParseError of every reader, whose
/// message is "FILE:LINE: what". (Not a TabletError: it is about a file, not a device.)
using HidRecordingError = ParseError;

/// A device that cannot be opened, read or that went away (unplugged).
class TabletDeviceError : public TabletError {
 public:
  using TabletError::TabletError;
};

}  // namespace sketch::tablet
