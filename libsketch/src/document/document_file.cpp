// SPDX-License-Identifier: BSD-3-Clause
// Documents on disk: reading with limits, atomic writing, and checking the mesh files.
#include <fstream>
#include <sstream>

#include "atomic_file.h"
#include "sketch/document/document.h"
#include "sketch/mesh/content_hash.h"

namespace sketch {

using detail::folder_of;

Document load_document(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw DocumentError(name, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw DocumentError(name, "is a directory");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxDocumentBytes)
    throw DocumentError(name, std::to_string(size) + " bytes is larger than the limit of " +
                                  std::to_string(kMaxDocumentBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DocumentError(name, "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw DocumentError(name, "reading failed");
  if (text.str().empty()) throw DocumentError(name, "the file is empty");
  return document_from_json(text.str(), name, folder_of(path));
}

void save_document(const Document& document, const std::filesystem::path& path) {
  const std::string text = document_to_json(document, folder_of(path));
  try {
    detail::write_file_atomically(path, text);
  } catch (const std::runtime_error& e) {
    // write_file_atomically says "<path>: <what failed>: <reason>"; keep the file apart.
    const std::string name = path.string(), what = e.what();
    const bool named = what.rfind(name + ": ", 0) == 0;
    throw DocumentError(name, named ? what.substr(name.size() + 2) : what);
  }
}

std::vector<std::string> check_mesh_files(const Document& document) {
  std::vector<std::string> warnings;
  for (std::size_t i = 0; i < document.meshes.size(); ++i) {
    const DocumentMesh& m = document.meshes[i];
    const std::string which = "mesh " + std::to_string(i) + " (" + m.path.string() + ")";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(m.path, ec)) {
      warnings.push_back(which + ": file not found");
      continue;
    }
    if (m.hash.empty()) continue;
    std::string now;
    try {
      now = file_content_hash(m.path.string());
    } catch (const std::exception& e) {
      warnings.push_back(which + ": " + e.what());
      continue;
    }
    if (now != m.hash) {
      std::string warning = which;
      warning += ": the file changed since the document was saved (content hash ";
      warning += now;
      warning += ", recorded ";
      warning += m.hash;
      warning += "); points attached to it may no longer lie on it";
      warnings.push_back(std::move(warning));
    }
  }
  return warnings;
}

Scene make_scene(const Document& document,
                 const std::vector<std::shared_ptr<const TriangleMesh>>& meshes) {
  if (meshes.size() != document.meshes.size())
    throw std::invalid_argument("make_scene: " + std::to_string(meshes.size()) +
                                " meshes given for a document with " +
                                std::to_string(document.meshes.size()));
  Scene scene;
  for (std::size_t i = 0; i < meshes.size(); ++i)
    scene.add_mesh(meshes[i], document.meshes[i].transform);
  for (const DocumentPlane& p : document.planes)
    scene.add_plane(p.plane);
  return scene;
}

}  // namespace sketch
