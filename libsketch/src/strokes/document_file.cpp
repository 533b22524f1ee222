// Documents on disk: reading with limits, atomic writing, and checking the mesh files.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sketch/content_hash.h"
#include "sketch/document.h"

namespace sketch {
namespace {

std::filesystem::path folder_of(const std::filesystem::path& path) {
  const auto parent = path.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

}  // namespace

Document load_document(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw DocumentError(name + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw DocumentError(name + ": is a directory");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxDocumentBytes)
    throw DocumentError(name + ": " + std::to_string(size) + " bytes is larger than the limit of " +
                        std::to_string(kMaxDocumentBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DocumentError(name + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw DocumentError(name + ": reading failed");
  if (text.str().empty()) throw DocumentError(name + ": the file is empty");
  return document_from_json(text.str(), name, folder_of(path));
}

void save_document(const Document& document, const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string text = document_to_json(document, folder_of(path));
  // A temporary file in the same folder, so that the rename is atomic (same file system).
  std::string temp_name(".");
  temp_name.append(path.filename().string()).append(".XXXXXX");
  std::string temp = (folder_of(path) / temp_name).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0)
    throw DocumentError(name +
                        ": cannot create a temporary file next to it: " + std::strerror(errno));
  auto give_up = [&](const std::string& what) {
    const int err = errno;
    ::close(fd);
    ::unlink(temp.c_str());
    throw DocumentError(name + ": " + what + ": " + std::strerror(err));
  };
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      give_up("writing failed");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) give_up("flushing failed");
  // mkstemp makes 0600: keep the mode of the file being replaced, or make an ordinary 0644.
  struct stat old {};
  ::fchmod(fd, ::stat(path.c_str(), &old) == 0 ? (old.st_mode & 07777) : 0644);
  if (::close(fd) != 0) {
    ::unlink(temp.c_str());
    throw DocumentError(name + ": closing failed: " + std::strerror(errno));
  }
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp.c_str());
    throw DocumentError(name + ": cannot replace the file: " + std::strerror(err));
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
    if (now != m.hash)
      warnings.push_back(which + ": the file changed since the document was saved (content hash " +
                         now + ", recorded " + m.hash +
                         "); points attached to it may no longer lie on it");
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
