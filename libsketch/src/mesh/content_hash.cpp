// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/content_hash.h"

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace sketch {

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t state) {
  for (unsigned char c : bytes) {
    state ^= c;
    state *= 0x100000001b3ull;
  }
  return state;
}

std::string file_content_hash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read the file to hash it");
  std::uint64_t state = 0xcbf29ce484222325ull;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    state = fnv1a64(std::string_view(buffer.data(), static_cast<std::size_t>(in.gcount())), state);
  }
  if (in.bad()) throw std::runtime_error(path + ": reading failed while hashing");
  char hex[32];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(state));
  return std::string("fnv1a64:") + hex;
}

}  // namespace sketch
