// SPDX-License-Identifier: GPL-3.0-or-later
#include "common/mesh_loader.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataSet.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkGenericDataObjectReader.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "common/vtk_mesh_adapter.h"
#include "sketch/mesh/obj_file.h"
#include "sketch/mesh/ply_file.h"
#include "sketch/mesh/stl_file.h"

namespace sketch::app {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// Collects VTK error messages instead of printing them, so they reach the user once, with the
/// file name, through our own error path.
struct VtkErrors {
  std::string text;
  vtkNew<vtkCallbackCommand> callback;
  VtkErrors() {
    callback->SetClientData(this);
    callback->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      auto* me = static_cast<VtkErrors*>(self);
      if (me->text.empty() && data) me->text = static_cast<const char*>(data);
    });
  }
  void watch(vtkObject* o) {
    o->AddObserver(vtkCommand::ErrorEvent, callback);
    o->AddObserver(vtkCommand::WarningEvent, callback);
  }
};

vtkSmartPointer<vtkPolyData> run_reader(vtkAlgorithm* reader, const std::string& path,
                                        const CancelToken* cancel) {
  VtkErrors errors;
  errors.watch(reader);
  abort_when_cancelled(reader, cancel);
  reader->Update();
  throw_if_cancelled(cancel);  // an aborted read is not an error in the file
  vtkDataObject* out = reader->GetOutputDataObject(0);
  auto* data = vtkDataSet::SafeDownCast(out);
  if (!data || !errors.text.empty() || reader->GetErrorCode() != 0) {
    std::string why = errors.text.empty() ? "the reader could not parse it" : errors.text;
    // VTK messages start with the source location; keep only the message proper.
    const auto pos = why.find("): ");
    if (pos != std::string::npos) why = why.substr(pos + 3);
    while (!why.empty() && std::isspace(static_cast<unsigned char>(why.back())))
      why.pop_back();
    throw MeshFileError(path, why);
  }
  if (auto* poly = vtkPolyData::SafeDownCast(data)) return poly;
  vtkNew<vtkDataSetSurfaceFilter> surface;  // e.g. an unstructured grid in a legacy .vtk file
  surface->SetInputData(data);
  abort_when_cancelled(surface, cancel);
  surface->Update();
  throw_if_cancelled(cancel);
  return surface->GetOutput();
}

}  // namespace

void abort_when_cancelled(vtkAlgorithm* algorithm, const CancelToken* cancel) {
  if (!cancel) return;
  vtkNew<vtkCallbackCommand> progress;  // the algorithm keeps it alive
  progress->SetClientData(const_cast<CancelToken*>(cancel));
  progress->SetCallback([](vtkObject* caller, unsigned long, void* token, void*) {
    if (static_cast<const CancelToken*>(token)->requested())
      static_cast<vtkAlgorithm*>(caller)->AbortExecuteOn();
  });
  algorithm->AddObserver(vtkCommand::ProgressEvent, progress);
}

const char* supported_mesh_extensions() {
  return ".ply .obj .stl .vtp .vtk .off";
}

LoadedMesh load_mesh(const std::string& path, const CancelToken* cancel) {
  throw_if_cancelled(cancel);
  {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw MeshFileError(path, "is a directory, not a mesh file");
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw MeshFileError(path, "cannot open file");
    if (probe.peek() == std::ifstream::traits_type::eof())
      throw MeshFileError(path, "file is empty");
  }
  const std::string ext = lower_extension(path);
  LoadedMesh loaded;
  // PLY, OBJ, OFF and STL go through libsketch's readers, which keep the file's precision
  // (double coordinates survive) and stop at once when cancelled; VTP and VTK through VTK's.
  if (ext == ".off") {
    loaded.mesh = read_off_file(path, cancel);
  } else if (ext == ".ply") {
    loaded.mesh = read_ply_file(path, cancel);
  } else if (ext == ".obj") {
    loaded.mesh = read_obj_file(path, cancel);
  } else if (ext == ".stl") {
    loaded.mesh = read_stl_file(path, cancel);
  } else {
    vtkSmartPointer<vtkAlgorithm> reader;
    if (ext == ".vtp") {
      auto r = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      r->SetFileName(path.c_str());
      reader = r;
    } else if (ext == ".vtk") {
      auto r = vtkSmartPointer<vtkGenericDataObjectReader>::New();
      r->SetFileName(path.c_str());
      reader = r;
    } else {
      throw MeshFileError(path, "unknown mesh format '" + ext +
                                    "' (supported: " + supported_mesh_extensions() + ")");
    }
    try {
      loaded.mesh = to_triangle_mesh(run_reader(reader, path, cancel));
    } catch (const std::range_error& e) {
      throw MeshFileError(path, e.what());
    }
  }
  throw_if_cancelled(cancel);
  if (loaded.mesh.triangles.empty()) throw MeshFileError(path, "the file holds no triangles");
  try {
    loaded.report = validate_mesh(loaded.mesh, cancel);
  } catch (const std::runtime_error& e) {
    throw MeshFileError(path, e.what());
  }
  return loaded;
}

}  // namespace sketch::app
