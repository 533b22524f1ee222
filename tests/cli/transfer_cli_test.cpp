// SPDX-License-Identifier: GPL-3.0-or-later
// sketch3d-cli transfer as a user runs it: a document's landmarks moved from one sphere mesh
// onto another version of it; the summary line, flagged points and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../unit/test_meshes.h"
#include "cli_runner.h"
#include "sketch/document/document.h"
#include "sketch/mesh/content_hash.h"

namespace sketch::testing {
namespace {

std::string q(const std::filesystem::path& p) {
  return "'" + p.string() + "'";
}

std::string off_text(const TriangleMesh& m) {
  std::ostringstream out;
  out.precision(9);
  out << "OFF\n" << m.positions.size() << ' ' << m.triangles.size() << " 0\n";
  for (const Vec3f& p : m.positions)
    out << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (const auto& t : m.triangles)
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return out.str();
}

std::string last_line(const std::string& text) {
  std::string s = text;
  while (!s.empty() && s.back() == '\n')
    s.pop_back();
  const auto at = s.rfind('\n');
  return at == std::string::npos ? s : s.substr(at + 1);
}

/// A folder with old.off (a UV sphere), a document with landmarks on it, and `new_mesh`.
struct TransferSetup {
  ScratchDir dir;
  std::string old_mesh, new_mesh, doc;
  TransferSetup(const TriangleMesh& replacement, std::vector<Vec3d> directions = {}) {
    const TriangleMesh old = uv_sphere(16, 32);
    old_mesh = dir.write("old.off", off_text(old));
    new_mesh = dir.write("new.off", off_text(replacement));
    if (directions.empty())
      directions = {{1, 0.2, 0.3}, {-0.4, 1, 0.1}, {0.3, -0.2, -1}, {0.1, 0.7, 0.7}};
    Scene scene;
    scene.add_mesh(std::make_shared<TriangleMesh>(old));
    Document d;
    DocumentMesh m;
    m.path = old_mesh;
    m.hash = file_content_hash(old_mesh);
    d.meshes.push_back(m);
    Markup lm;
    lm.info.id = d.take_id();
    lm.info.label = "skull";
    for (std::size_t i = 0; i < directions.size(); ++i) {
      SurfaceHit h = scene.snap(normalize(directions[i]))->hit;
      h.t = 0;
      lm.points.push_back({"p" + std::to_string(i), h});
    }
    d.markups.push_back(lm);
    doc = dir.file("in.sketch.json").string();
    save_document(d, doc);
  }
  CliResult run(const std::string& extra, const std::string& out = "out.sketch.json") const {
    return run_cli("transfer " + q(doc) + " --from-mesh " + q(old_mesh) + " --to-mesh " +
                   q(new_mesh) + " --out " + q(dir.file(out)) + " " + extra);
  }
};

const std::regex kSummary(
    "transferred ([0-9]+), flagged ([0-9]+), residual median ([-+.e0-9]+) max ([-+.e0-9]+)");

TEST(TransferCli, MovesLandmarksOntoAFinerMeshAndNeverTouchesTheInput) {
  const TransferSetup s(uv_sphere(32, 64));
  const std::string before = read_text(s.doc);
  const CliResult r = s.run("");
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch m;
  const std::string last = last_line(r.out);
  ASSERT_TRUE(std::regex_match(last, m, kSummary)) << last;
  EXPECT_EQ(m[1], "4");
  EXPECT_EQ(m[2], "0");
  EXPECT_LT(std::stod(m[4]), 0.01);
  EXPECT_EQ(read_text(s.doc), before);
  const Document out = load_document(s.dir.file("out.sketch.json"));
  ASSERT_EQ(out.meshes.size(), 1u);
  EXPECT_TRUE(std::filesystem::equivalent(out.meshes[0].path, s.new_mesh));
  EXPECT_EQ(out.meshes[0].hash, file_content_hash(s.new_mesh));
  for (const ControlPoint& p : out.markups[0].points)
    EXPECT_EQ(p.position->surface, 0);
}

TEST(TransferCli, PointsOverAHoleAreFlaggedWithTheirLabel) {
  TriangleMesh holed = uv_sphere(16, 32);
  holed.triangles.erase(holed.triangles.begin(), holed.triangles.begin() + 3 * 32);
  const TransferSetup s(holed, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}});
  const CliResult r = s.run("--max-distance 0.05");
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch m;
  const std::string last = last_line(r.out);
  ASSERT_TRUE(std::regex_match(last, m, kSummary)) << last;
  EXPECT_EQ(m[1], "2");
  EXPECT_EQ(m[2], "1");
  EXPECT_NE(r.err.find("annotation 1 'skull' (landmarks) point 0: farther than"), std::string::npos)
      << r.err;
  const Document out = load_document(s.dir.file("out.sketch.json"));
  EXPECT_EQ(out.markups[0].points[0].position->surface, kViewPlane);
}

TEST(TransferCli, ATransformRegistersAMovedCopy) {
  const AffineTransform t =
      AffineTransform::translation({5, 1, -2}) * AffineTransform::rotation({0, 0, 1}, 90);
  TriangleMesh moved = uv_sphere(16, 32);
  for (Vec3f& p : moved.positions)
    p = Vec3f(t.apply_point(Vec3d(p)));
  const TransferSetup s(moved);
  // Without it, the points are nowhere near the moved copy.
  const CliResult lost = s.run("");
  ASSERT_EQ(lost.status, 0) << lost.err;
  EXPECT_NE(last_line(lost.out).find("transferred 0, flagged 4"), std::string::npos);
  const CliResult r = s.run("--transform '0 -1 0 5  1 0 0 1  0 0 1 -2  0 0 0 1'");
  ASSERT_EQ(r.status, 0) << r.err;
  std::smatch m;
  const std::string last = last_line(r.out);
  ASSERT_TRUE(std::regex_match(last, m, kSummary)) << last;
  EXPECT_EQ(m[1], "4");
  EXPECT_EQ(m[2], "0");
  EXPECT_LT(std::stod(m[4]), 1e-5);
}

TEST(TransferCli, BadInputIsStatus2NamingIt) {
  const TransferSetup s(uv_sphere(32, 64));
  const std::string before = read_text(s.doc);
  const auto expect_2 = [&](const CliResult& r, const std::string& says) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  };
  expect_2(run_cli("transfer " + q(s.doc) + " --from-mesh " + q(s.old_mesh) + " --to-mesh " +
                   q(s.dir.file("missing.off")) + " --out " + q(s.dir.file("o.sketch.json"))),
           "missing.off");
  expect_2(
      run_cli("transfer " + q(s.dir.file("nodoc.sketch.json")) + " --from-mesh " + q(s.old_mesh) +
              " --to-mesh " + q(s.new_mesh) + " --out " + q(s.dir.file("o.sketch.json"))),
      "nodoc.sketch.json");
  expect_2(s.run("--transform '1 0 0 0 0 1 0 0 0 0 1 0 0 0 0'"), "16 numbers");
  expect_2(s.run("--transform '1 0 0 0 0 0 0 0 0 0 1 0 0 0 0 1'"), "singular");
  expect_2(s.run("--transform '1 0 0 0 0 1 0 0 0 0 1 0 0 0 x 1'"), "not a number");
  // A document that does not use mesh A: the new mesh given as the old.
  expect_2(run_cli("transfer " + q(s.doc) + " --from-mesh " + q(s.new_mesh) + " --to-mesh " +
                   q(s.new_mesh) + " --out " + q(s.dir.file("o.sketch.json"))),
           "does not use mesh");
  expect_2(s.run("", "in.sketch.json"), "input document");
  expect_2(s.run("--max-distance -1"), "--max-distance");
  EXPECT_EQ(read_text(s.doc), before);
  EXPECT_FALSE(std::filesystem::exists(s.dir.file("o.sketch.json")));
}

}  // namespace
}  // namespace sketch::testing
