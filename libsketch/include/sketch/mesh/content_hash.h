// SPDX-License-Identifier: BSD-3-Clause
// Content hashes of mesh files, recorded in documents to notice a mesh that changed.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace sketch {

/// FNV-1a, 64 bits (offset basis 0xcbf29ce484222325, prime 0x100000001b3) of the bytes.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t state = 0xcbf29ce484222325ull);

/// "fnv1a64:" followed by 16 lower-case hex digits of the file's bytes. Throws
/// std::runtime_error naming the file when it cannot be read.
std::string file_content_hash(const std::string& path);

}  // namespace sketch
