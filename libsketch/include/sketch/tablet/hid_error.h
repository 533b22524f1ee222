// Errors of the tablet layer: every one carries a message that says what is wrong and where.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace sketch::tablet {

/// Base of all tablet errors (descriptor, report, recording, device).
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

/// A hid-recorder text file that cannot be read; the message is "FILE:LINE: what".
class HidRecordingError : public TabletError {
 public:
  HidRecordingError(const std::string& file, std::size_t line, const std::string& what)
      : TabletError(file + ":" + std::to_string(line) + ": " + what), line_(line) {}
  std::size_t line() const { return line_; }

 private:
  std::size_t line_;
};

/// A device that cannot be opened, read or that went away (unplugged).
class TabletDeviceError : public TabletError {
 public:
  using TabletError::TabletError;
};

}  // namespace sketch::tablet
