// SPDX-License-Identifier: GPL-3.0-or-later
// Cancelling load_mesh on the formats VTK reads (VTP, legacy VTK, STL): the progress observer
// sets AbortExecute, readers that check it stop early, and every cancelled load throws
// Cancelled (never an error about the file, never a mesh).
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <atomic>
#include <cstdio>
#include <string>

#include "../unit/grid_mesh_files.h"
#include "common/mesh_loader.h"
#include "common/vtk_mesh_adapter.h"
#include "sketch/mesh/ply_file.h"

namespace sketch {
namespace {

/// Counts the polls; says "stop" from poll number `stop_at` on (never when 0).
class CountingToken : public CancelToken {
 public:
  explicit CountingToken(long stop_at = 0) : stop_at_(stop_at) {}
  bool requested() const override {
    const long n = polls_.fetch_add(1) + 1;
    return stop_at_ > 0 && n >= stop_at_;
  }
  long polls() const { return polls_.load(); }

 private:
  long stop_at_;
  mutable std::atomic<long> polls_{0};
};

class VtkCancel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const TriangleMesh mesh =
        read_ply_buffer(testing::grid_mesh_text(700, testing::GridFormat::kBinaryPly), "grid");
    vtkSmartPointer<vtkPolyData> poly = app::to_poly_data(mesh);
    vtkNew<vtkXMLPolyDataWriter> vtp;
    vtp->SetInputData(poly);
    vtp->SetFileName(path("grid.vtp").c_str());
    ASSERT_EQ(vtp->Write(), 1);
    vtkNew<vtkPolyDataWriter> legacy;
    legacy->SetInputData(poly);
    legacy->SetFileTypeToBinary();
    legacy->SetFileName(path("grid.vtk").c_str());
    ASSERT_EQ(legacy->Write(), 1);
    vtkNew<vtkSTLWriter> stl;
    stl->SetInputData(poly);
    stl->SetFileTypeToBinary();
    stl->SetFileName(path("grid.stl").c_str());
    ASSERT_EQ(stl->Write(), 1);
  }
  static void TearDownTestSuite() {
    for (const char* name : {"grid.vtp", "grid.vtk", "grid.stl"})
      std::remove(path(name).c_str());
  }
  /// ctest runs each test of this suite as its own process, two at a time: each process writes
  /// its own files, or one would read what the other is rewriting.
  static std::string path(const std::string& name) {
    return ::testing::TempDir() + "sketch_vtk_cancel_" + std::to_string(::getpid()) + "_" + name;
  }
  /// The polls of a whole load, and of one told to stop at its second poll (the first progress
  /// event: the first poll is load_mesh's own, before the reader starts).
  static std::pair<long, long> polls_whole_and_cancelled(const std::string& file) {
    CountingToken whole;
    EXPECT_EQ(app::load_mesh(path(file), &whole).mesh.triangle_count(), 2u * 700 * 700) << file;
    CountingToken early(2);
    EXPECT_THROW(app::load_mesh(path(file), &early), Cancelled) << file;
    return {whole.polls(), early.polls()};
  }
};

// The XML reader checks AbortExecute as it parses: it makes no more progress after the abort.
TEST_F(VtkCancel, VtpReaderStopsAtItsFirstProgressEvent) {
  const auto [whole, cancelled] = polls_whole_and_cancelled("grid.vtp");
  ASSERT_GE(whole, 8);
  EXPECT_LE(cancelled, 4) << "of " << whole;
}

// The legacy reader checks it between its sections (points, then cells): fewer polls.
TEST_F(VtkCancel, LegacyVtkReaderStopsBeforeItsEnd) {
  const auto [whole, cancelled] = polls_whole_and_cancelled("grid.vtk");
  ASSERT_GE(whole, 4);
  EXPECT_LT(cancelled, whole);
}

// VTK 9.1's STL reader never checks AbortExecute: it reads to its end, then the load throws
// Cancelled instead of returning the mesh.
TEST_F(VtkCancel, StlLoadsEndCancelled) {
  polls_whole_and_cancelled("grid.stl");
  CancelToken cancelled;
  cancelled.cancel();
  EXPECT_THROW(app::load_mesh(path("grid.stl"), &cancelled), Cancelled);
}

}  // namespace
}  // namespace sketch
