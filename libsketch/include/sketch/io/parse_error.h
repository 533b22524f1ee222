// SPDX-License-Identifier: BSD-3-Clause
// The one error every reader of libsketch (and of the programs over it) throws for a file it
// cannot read: which file, where in it (a line, a byte offset or a JSON path, when known) and
// what is wrong. Its what() is the message a user sees: "FILE:LINE: what", "FILE: byte N: what",
// "FILE: strokes[2].width: what" (a place in a JSON file) or "FILE: what".
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace sketch {

class ParseError : public std::runtime_error {
 public:
  /// A problem with the file as a whole (empty, cannot be opened, wrong kind).
  ParseError(const std::string& file, const std::string& message);

  static ParseError at_line(std::string file, std::size_t line, std::string message);
  static ParseError at_byte(std::string file, std::uint64_t offset, std::string message);
  /// A binary file cut short: "FILE: file ends at byte SIZE <rest>", with byte_offset() = SIZE.
  static ParseError ends_at(std::string file, std::uint64_t size, const std::string& rest);
  static ParseError at_json(std::string file, std::string json_path, std::string message);

  const std::string& file() const { return file_; }
  /// 1-based line, or 0 when the problem is not on a line (0 is also "before the first line").
  std::size_t line() const { return line_; }
  std::optional<std::uint64_t> byte_offset() const { return byte_; }
  /// A place in a JSON file such as "strokes[2].width", or "" when the file is not JSON.
  const std::string& json_path() const { return json_path_; }
  /// What is wrong, without the place.
  const std::string& message() const { return message_; }

 private:
  ParseError(std::string file, std::size_t line, std::optional<std::uint64_t> byte,
             std::string json_path, std::string message, const std::string& what);

  std::string file_;
  std::size_t line_ = 0;
  std::optional<std::uint64_t> byte_;
  std::string json_path_;
  std::string message_;
};

}  // namespace sketch
