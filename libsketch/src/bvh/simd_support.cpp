// SPDX-License-Identifier: BSD-3-Clause
#include "simd_support.h"

#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sketch::detail {
namespace {

struct Level {
  const char* name;      // the -march level
  const char* summary;   // what it adds, for the message
  const char* fallback;  // what to rebuild with instead
};

#if defined(SKETCH_SIMD_LEVEL_AVX2)
constexpr Level kLevel{"x86-64-v3", "AVX2, FMA", "rebuild with -DSKETCH_SIMD=sse4"};
#define SKETCH_SIMD_CHECKED 1
#elif defined(SKETCH_SIMD_LEVEL_SSE4)
constexpr Level kLevel{"x86-64-v2", "SSE4.2, POPCNT",
                       "this CPU predates x86-64-v2, which libsketch requires"};
#define SKETCH_SIMD_CHECKED 1
#endif

/// Whether the test hook names `feature` as missing.
bool hook_says_lacks(const char* feature) {
  const char* env = std::getenv("SKETCH_TEST_CPU_LACKS");
  if (env == nullptr) return false;
  std::string_view list(env);
  while (!list.empty()) {
    const std::size_t comma = list.find(',');
    if (list.substr(0, comma) == feature) return true;
    if (comma == std::string_view::npos) break;
    list.remove_prefix(comma + 1);
  }
  return false;
}

#if defined(SKETCH_SIMD_CHECKED)
// __builtin_cpu_supports needs literal names: one line a feature.
#define SKETCH_REQUIRE(feature)                                                             \
  if (hook_says_lacks(feature) || !__builtin_cpu_supports(feature))                         \
    throw std::runtime_error(std::string("libsketch was built for ") + kLevel.name + " (" + \
                             kLevel.summary + ") but this CPU lacks " + (feature) + "; " +  \
                             kLevel.fallback);
#endif

}  // namespace

void require_simd_support() {
#if defined(SKETCH_SIMD_CHECKED)
  __builtin_cpu_init();
  // x86-64-v2
  SKETCH_REQUIRE("sse3")
  SKETCH_REQUIRE("ssse3")
  SKETCH_REQUIRE("sse4.1")
  SKETCH_REQUIRE("sse4.2")
  SKETCH_REQUIRE("popcnt")
#if defined(SKETCH_SIMD_LEVEL_AVX2)
  // x86-64-v3
  SKETCH_REQUIRE("avx")
  SKETCH_REQUIRE("avx2")
  SKETCH_REQUIRE("fma")
  SKETCH_REQUIRE("bmi")
  SKETCH_REQUIRE("bmi2")
  SKETCH_REQUIRE("f16c")
  SKETCH_REQUIRE("movbe")
#endif
#endif
}

}  // namespace sketch::detail
