// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/io/parse_error.h"

#include <utility>

namespace sketch {

ParseError::ParseError(std::string file, std::size_t line, std::optional<std::uint64_t> byte,
                       std::string json_path, std::string message, const std::string& what)
    : std::runtime_error(what),
      file_(std::move(file)),
      line_(line),
      byte_(byte),
      json_path_(std::move(json_path)),
      message_(std::move(message)) {}

ParseError::ParseError(const std::string& file, const std::string& message)
    : ParseError(file, 0, std::nullopt, "", message, file + ": " + message) {}

ParseError ParseError::at_line(std::string file, std::size_t line, std::string message) {
  std::string what = file + ":" + std::to_string(line) + ": " + message;
  return ParseError(std::move(file), line, std::nullopt, "", std::move(message), what);
}

ParseError ParseError::at_byte(std::string file, std::uint64_t offset, std::string message) {
  std::string what = file + ": byte " + std::to_string(offset) + ": " + message;
  return ParseError(std::move(file), 0, offset, "", std::move(message), what);
}

ParseError ParseError::ends_at(std::string file, std::uint64_t size, const std::string& rest) {
  std::string message = "file ends at byte " + std::to_string(size) + " " + rest;
  std::string what = file + ": " + message;
  return ParseError(std::move(file), 0, size, "", std::move(message), what);
}

ParseError ParseError::at_json(std::string file, std::string json_path, std::string message) {
  std::string what = file + ": " + json_path + ": " + message;
  return ParseError(std::move(file), 0, std::nullopt, std::move(json_path), std::move(message),
                    what);
}

}  // namespace sketch
