// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli project --bench N: it runs N times and says so, or says why it cannot.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "cli_runner.h"

namespace sketch::testing {
namespace {

// A 1 x 1 square at z = 0.5 under a camera 5 above the origin, and a stroke across it.
struct BenchInputs {
  ScratchDir dir;
  std::string mesh =
      dir.write("square.off",
                "OFF\n4 1 0\n-0.5 -0.5 0.5\n0.5 -0.5 0.5\n0.5 0.5 0.5\n-0.5 0.5 0.5\n4 0 1 2 3\n");
  std::string camera = dir.write("camera.json", R"({"position": [0, 0, 5], "focal_point": [0, 0, 0],
    "view_up": [0, 1, 0], "view_angle": 30.0, "parallel_projection": false,
    "parallel_scale": 1.0, "viewport": [400, 300]})");
  std::string stroke = dir.write("stroke.csv", [] {
    std::ostringstream s;
    s << "x,y,pressure,time\n";
    for (int i = 0; i < 200; ++i)
      s << 20 + 1.8 * i << "," << 150 + 30 * std::sin(i * 0.05) << ",0.5," << 0.001 * i << "\n";
    return s.str();
  }());
  std::string out = dir.file("hits.csv").string();

  CliResult project(const std::string& bench) const {
    return run_cli("project --mesh '" + mesh + "' --plane '0 0 0 0 0 1' --camera '" + camera +
                   "' --stroke '" + stroke + "' --out '" + out + "' --bench " + bench);
  }
};

TEST(CliProjectBench, RunsTheGivenNumberOfTimes) {
  const BenchInputs in;
  for (const char* n : {"1", "7"}) {
    std::filesystem::remove(in.out);
    const CliResult r = in.project(n);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find(std::string("project: bench ") + n + " runs, 200 samples: median "),
              std::string::npos)
        << r.err;
    EXPECT_TRUE(std::filesystem::exists(in.out)) << "the bench still writes --out";
  }
}

// Not a whole number of runs from 1 up: exit 2 with a message, never a crash, a silent exit or
// a count quietly rounded down.
TEST(CliProjectBench, ABadCountIsRefusedWithAMessage) {
  const BenchInputs in;
  for (const char* n : {"0.5", "2.5", "0", "-3", "1e10", "3000000000", "many", "'7 runs'"}) {
    const CliResult r = in.project(n);
    EXPECT_EQ(r.status, 2) << "--bench " << n << "\n" << r.err;
    EXPECT_NE(r.err.find("--bench must be a whole number of runs from 1 to 1000000, not '"),
              std::string::npos)
        << "--bench " << n << "\n"
        << r.err;
  }
}

}  // namespace
}  // namespace sketch::testing
