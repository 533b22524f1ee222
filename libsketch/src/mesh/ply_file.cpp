// SPDX-License-Identifier: BSD-3-Clause
#include "sketch/mesh/ply_file.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ply_header.h"
#include "ply_number.h"
#include "sketch/io/number_text.h"

#if __has_include(<sys/mman.h>) && __has_include(<unistd.h>)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#define SKETCH_PLY_MMAP 1
#else
#define SKETCH_PLY_MMAP 0
#endif

namespace sketch {
namespace {

using namespace ply;

/// set_world_positions, its std::range_error (not expected: coordinates are checked as they
/// are read, where the error can say where they are) as a MeshFileError.
void store_world_positions(TriangleMesh& mesh, std::span<const Vec3d> world,
                           const std::string& name) {
  try {
    set_world_positions(mesh, world);
  } catch (const std::range_error& e) {
    throw MeshFileError(name, e.what());
  }
}

/// The origin set_world_positions chooses for vertices whose finite ones have these bounds
/// (lower > upper: there are none). It depends on those bounds alone, so the two corners give
/// the same origin as all the vertices would.
Vec3d origin_for_bounds(const Vec3d& lower, const Vec3d& upper, const std::string& name) {
  TriangleMesh corners;
  const Vec3d both[2] = {lower, upper};
  store_world_positions(
      corners, lower.x <= upper.x ? std::span<const Vec3d>(both) : std::span<const Vec3d>(), name);
  return corners.origin;
}

#if SKETCH_PLY_MMAP
/// Faults the mapped file in ahead of parsing (which then never waits on a page), 8 MiB at a
/// time with a cancel poll between pieces: what MAP_POPULATE did, but cancellable (a whole
/// populate of a large file took ~85 ms with no poll). Without MADV_POPULATE_READ (Linux 5.14)
/// or when it fails, the parser faults the pages in as it reads them.
void prefault(char* map, std::size_t size, const CancelToken* cancel) {
  constexpr std::size_t kPiece = std::size_t{8} << 20;  // a multiple of any page size
  for (std::size_t done = 0; done < size; done += kPiece) {
    throw_if_cancelled(cancel);
#ifdef MADV_POPULATE_READ
    if (::madvise(map + done, std::min(kPiece, size - done), MADV_POPULATE_READ) != 0) return;
#else
    (void)map;
    return;
#endif
  }
}
#endif

// ---- Binary body

template <bool Swap>
class BinaryBody {
 public:
  BinaryBody(std::string_view bytes, const Header& h, const std::string& name,
             const CancelToken* cancel)
      : poll_(cancel),
        begin_(bytes.data()),
        p_(bytes.data() + h.body_offset),
        end_(bytes.data() + bytes.size()),
        h_(h),
        name_(name),
        vertex_count_(h.vertex->count) {}

  void read(TriangleMesh& mesh) {
    std::vector<Vec3d> world;  // for vertices with lists, which go through read_item
    bool direct = false;       // whether mesh.positions were decoded straight from the buffer
    for (const Element& e : h_.elements) {
      if (&e == h_.vertex)
        direct = read_vertices(e, world, mesh);
      else if (&e == h_.face)
        read_faces(e, mesh);
      else
        skip(e);
    }
    if (!direct) store_world_positions(mesh, world, name_);
  }

 private:
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }
  std::size_t offset(const char* q) const { return static_cast<std::size_t>(q - begin_); }

  [[noreturn]] void truncated(const Element& e, std::uint64_t item, const Property& prop,
                              const std::string& detail = "") const {
    throw ParseError::ends_at(
        name_, static_cast<std::uint64_t>(end_ - begin_),
        "inside " + item_name(e, item) + " (property '" + prop.name + "'" + detail + ")");
  }

  /// For an element without lists whose items do not all fit: names the first one cut off.
  [[noreturn]] void truncated_block(const Element& e) const {
    const std::uint64_t item = left() / e.min_bytes;
    std::size_t rest = left() - item * e.min_bytes;
    for (const Property& prop : e.props) {
      const std::size_t n = ply::size_of(prop.type);
      if (rest < n) truncated(e, item, prop);
      rest -= n;
    }
    truncated(e, item, e.props.back());
  }

  double coordinate(Type t, const char* q, const Element& e, std::uint64_t item,
                    const Property& prop) const {
    const double v = ply::load_double<Swap>(t, q);
    if (beyond_max_coordinate(v))
      fail_at_byte(name_, offset(q), too_far(e, item, prop, number_text(v)));
    return v;
  }

  std::uint32_t vertex_index(Type t, const char* q, const Element& e, std::uint64_t item) const {
    const std::int64_t v = ply::load_integer<Swap>(t, q);
    if (v < 0 || static_cast<std::uint64_t>(v) >= vertex_count_)
      fail_at_byte(name_, offset(q), bad_index(e, item, v, vertex_count_));
    return static_cast<std::uint32_t>(v);
  }

  /// Reads one item of e, any layout: x, y, z into xyz, the vertex index list into indices_.
  void read_item(const Element& e, std::uint64_t item, double* xyz) {
    indices_.clear();
    for (const Property& prop : e.props) {
      if (!prop.list) {
        const std::size_t n = ply::size_of(prop.type);
        if (left() < n) truncated(e, item, prop);
        if (is_axis(prop.role)) xyz[axis_of(prop.role)] = coordinate(prop.type, p_, e, item, prop);
        p_ += n;
        continue;
      }
      const std::size_t count_bytes = ply::size_of(prop.count_type);
      if (left() < count_bytes) truncated(e, item, prop);
      const std::int64_t count = ply::load_integer<Swap>(prop.count_type, p_);
      if (count < 0) fail_at_byte(name_, offset(p_), negative_count(e, item, prop, count));
      p_ += count_bytes;
      const std::size_t n = ply::size_of(prop.type);
      if (static_cast<std::uint64_t>(count) > left() / n)
        truncated(e, item, prop, ", a list of " + std::to_string(count) + " items");
      if (prop.role == Role::kIndices)
        for (std::int64_t k = 0; k < count; ++k)
          indices_.push_back(vertex_index(prop.type, p_ + k * n, e, item));
      p_ += static_cast<std::size_t>(count) * n;
    }
  }

  /// Reads the vertex element: into `world` (returns false) or, for fixed-size items, straight
  /// into mesh.positions (returns true).
  bool read_vertices(const Element& e, std::vector<Vec3d>& world, TriangleMesh& mesh) {
    if (e.has_list) {
      world.resize(e.count);
      double xyz[3] = {0, 0, 0};
      for (std::uint64_t i = 0; i < e.count; ++i) {
        poll_.tick();
        read_item(e, i, xyz);
        world[i] = {xyz[0], xyz[1], xyz[2]};
      }
      return false;
    }
    // Fixed-size items: one bounds check for the whole element, then decode at fixed offsets.
    if (e.count > left() / e.min_bytes) truncated_block(e);
    const Property* axis[3] = {};
    std::size_t at[3] = {};
    std::size_t offset_in_item = 0;
    for (const Property& prop : e.props) {
      if (is_axis(prop.role)) {
        axis[axis_of(prop.role)] = &prop;
        at[axis_of(prop.role)] = offset_in_item;
      }
      offset_in_item += ply::size_of(prop.type);
    }
    const Type t = axis[0]->type;
    const bool same = axis[1]->type == t && axis[2]->type == t;
    if (same && t == Type::kFloat32)
      read_fixed_vertices(e, axis, at, mesh,
                          [](const char* q) { return ply::load<float, Swap>(q); });
    else if (same && t == Type::kFloat64)
      read_fixed_vertices(e, axis, at, mesh,
                          [](const char* q) { return ply::load<double, Swap>(q); });
    else
      read_fixed_vertices(e, axis, at, mesh, nullptr);
    p_ += e.count * e.min_bytes;
    return true;
  }

  /// Decodes x, y, z at offsets `at` of each fixed-size item with `load`, or (nullptr) with
  /// each axis's own type, in two passes over the buffer and without an array of doubles: the
  /// bounds of the finite vertices (checking every coordinate), then each vertex relative to
  /// the origin those bounds give, stored as set_world_positions stores it.
  template <typename Load>
  void read_fixed_vertices(const Element& e, const Property* const* axis, const std::size_t* at,
                           TriangleMesh& mesh, Load load) {
    const std::size_t stride = e.min_bytes;
    auto vertex = [&](const char* q) {
      Vec3d v;
      for (int a = 0; a < 3; ++a) {
        if constexpr (std::is_same_v<Load, std::nullptr_t>)
          v[a] = ply::load_double<Swap>(axis[a]->type, q + at[a]);
        else
          v[a] = load(q + at[a]);
      }
      return v;
    };
    constexpr double kInf = std::numeric_limits<double>::infinity();
    Vec3d lower{kInf, kInf, kInf}, upper{-kInf, -kInf, -kInf};
    const char* q = p_;
    for (std::uint64_t i = 0; i < e.count; ++i, q += stride) {
      poll_.tick();
      const Vec3d v = vertex(q);
      if (beyond_max_coordinate(v.x) || beyond_max_coordinate(v.y) || beyond_max_coordinate(v.z))
        for (int a = 0; a < 3; ++a)
          coordinate(axis[a]->type, q + at[a], e, i, *axis[a]);  // throws for the first one
      if (is_finite(v)) {
        lower = min(lower, v);
        upper = max(upper, v);
      }
    }
    mesh.origin = origin_for_bounds(lower, upper, name_);
    mesh.positions.resize(e.count);
    q = p_;
    for (std::uint64_t i = 0; i < e.count; ++i, q += stride) {
      poll_.tick();
      mesh.positions[i] = Vec3f(vertex(q) - mesh.origin);
    }
  }

  void read_faces(const Element& e, TriangleMesh& mesh) {
    mesh.triangles.reserve(triangle_reservation(h_, static_cast<std::size_t>(end_ - begin_)));
    // The common layout: one list (uchar count, int or uint indices) among fixed-size scalars.
    const Property* list = nullptr;
    std::size_t before = 0, after = 0;
    bool common = true;
    for (const Property& prop : e.props) {
      if (prop.list) {
        common = common && !list && prop.role == Role::kIndices;
        list = &prop;
      } else {
        (list ? after : before) += ply::size_of(prop.type);
      }
    }
    common = common && list && list->count_type == Type::kUint8 &&
             (list->type == Type::kInt32 || list->type == Type::kUint32);
    if (common) {
      read_common_faces(e, before, after, list->type == Type::kInt32, mesh);
      return;
    }
    double xyz[3];
    for (std::uint64_t f = 0; f < e.count; ++f) {
      poll_.tick();
      read_item(e, f, xyz);
      mesh.add_polygon(indices_.data(), indices_.size());
    }
  }

  /// Faces in the common layout: `before` bytes, a uchar count, 32-bit indices, `after` bytes.
  /// A face that is cut off or has a bad index goes through read_item, which says what is wrong.
  void read_common_faces(const Element& e, std::size_t before, std::size_t after, bool is_signed,
                         TriangleMesh& mesh) {
    // Indices as uint32: a negative int32 is then >= 2^31, so one comparison catches both.
    const std::uint64_t limit =
        is_signed ? std::min<std::uint64_t>(vertex_count_, std::uint64_t{1} << 31) : vertex_count_;
    double xyz[3];
    for (std::uint64_t f = 0; f < e.count; ++f) {
      poll_.tick();
      if (left() > before) {
        const char* q = p_ + before;
        const std::size_t n = static_cast<unsigned char>(*q++);
        const std::size_t bytes = before + 1 + 4 * n + after;
        if (bytes <= left()) {
          if (n == 3) {
            const std::uint32_t a = ply::load<std::uint32_t, Swap>(q);
            const std::uint32_t b = ply::load<std::uint32_t, Swap>(q + 4);
            const std::uint32_t c = ply::load<std::uint32_t, Swap>(q + 8);
            if (a < limit && b < limit && c < limit) {
              mesh.triangles.push_back({a, b, c});
              p_ += bytes;
              continue;
            }
          } else {
            indices_.clear();
            bool ok = true;
            for (std::size_t k = 0; k < n; ++k) {
              const std::uint32_t v = ply::load<std::uint32_t, Swap>(q + 4 * k);
              ok = ok && v < limit;
              indices_.push_back(v);
            }
            if (ok) {
              mesh.add_polygon(indices_.data(), n);
              p_ += bytes;
              continue;
            }
          }
        }
      }
      read_item(e, f, xyz);
      mesh.add_polygon(indices_.data(), indices_.size());
    }
  }

  void skip(const Element& e) {
    if (!e.has_list) {
      if (e.min_bytes == 0) return;
      if (e.count > left() / e.min_bytes) truncated_block(e);
      p_ += e.count * e.min_bytes;
      return;
    }
    double xyz[3];
    for (std::uint64_t i = 0; i < e.count; ++i) {
      poll_.tick();
      read_item(e, i, xyz);
    }
  }

  CancelPoll poll_;
  const char* const begin_;
  const char* p_;
  const char* const end_;
  const Header& h_;
  const std::string& name_;
  const std::uint64_t vertex_count_;
  std::vector<std::uint32_t> indices_;
};

// ---- ASCII body: one item per line (as VTK reads it; blank lines are skipped), values
// separated by spaces or tabs, each read with read_number (sketch/io/number_text.h).

class AsciiBody {
 public:
  AsciiBody(std::string_view bytes, const Header& h, const std::string& name,
            const CancelToken* cancel)
      : poll_(cancel),
        p_(bytes.data() + h.body_offset),
        end_(bytes.data() + bytes.size()),
        line_end_(p_),
        line_(h.body_line),
        h_(h),
        name_(name),
        file_size_(bytes.size()),
        vertex_count_(h.vertex->count) {}

  void read(TriangleMesh& mesh) {
    std::vector<Vec3d> world;
    double xyz[3] = {0, 0, 0};
    for (const Element& e : h_.elements) {
      if (e.props.empty()) continue;
      if (&e == h_.vertex) {
        world.resize(e.count);
        for (std::uint64_t i = 0; i < e.count; ++i) {
          poll_.tick();
          read_item(e, i, xyz);
          world[i] = {xyz[0], xyz[1], xyz[2]};
        }
      } else if (&e == h_.face) {
        mesh.triangles.reserve(triangle_reservation(h_, file_size_));
        for (std::uint64_t f = 0; f < e.count; ++f) {
          poll_.tick();
          read_item(e, f, xyz);
          mesh.add_polygon(indices_.data(), indices_.size());
        }
      } else {
        for (std::uint64_t i = 0; i < e.count; ++i) {
          poll_.tick();
          read_item(e, i, xyz);
        }
      }
    }
    store_world_positions(mesh, world, name_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { fail_at_line(name_, line_, what); }

  void skip_blanks() {
    while (p_ < line_end_ && is_space(*p_))
      ++p_;
  }
  void next_line() {
    p_ = line_end_ < end_ ? line_end_ + 1 : end_;
    ++line_;
  }

  /// Moves to the next line with a value on it, where item `item` starts.
  void start_item(const Element& e, std::uint64_t item) {
    while (true) {
      if (p_ >= end_) fail("file ends before " + item_name(e, item));
      const void* newline = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
      line_end_ = newline ? static_cast<const char*>(newline) : end_;
      skip_blanks();
      if (p_ < line_end_) return;
      next_line();
    }
  }

  /// Nothing may follow the item's last value on its line.
  void finish_item(const Element& e, std::uint64_t item) {
    skip_blanks();
    if (p_ < line_end_) {
      const char* start = p_;
      while (p_ < line_end_ && !is_space(*p_))
        ++p_;
      fail(item_name(e, item) + ": unexpected '" +
           printable(std::string_view(start, static_cast<std::size_t>(p_ - start))) +
           "' after its last property");
    }
    next_line();
  }

  /// The next value on the item's line, or an error naming the property it is missing for.
  std::string_view token(const Element& e, std::uint64_t item, const Property& prop) {
    skip_blanks();
    if (p_ == line_end_) {
      if (line_end_ == end_)
        fail("file ends inside " + item_name(e, item) + " (property '" + prop.name + "')");
      fail(item_name(e, item) + ": the line ends before property '" + prop.name + "'");
    }
    const char* start = p_;
    while (p_ < line_end_ && !is_space(*p_))
      ++p_;
    return {start, static_cast<std::size_t>(p_ - start)};
  }

  void read_item(const Element& e, std::uint64_t item, double* xyz) {
    start_item(e, item);
    indices_.clear();
    for (const Property& prop : e.props) {
      if (!prop.list) {
        const std::string_view t = token(e, item, prop);
        double v = 0;
        const NumberText read = read_number(t, v);
        if (is_axis(prop.role)) {
          if (read == NumberText::too_large || (read == NumberText::ok && beyond_max_coordinate(v)))
            fail(too_far(e, item, prop, printable(t)));
          xyz[axis_of(prop.role)] = v;
        }
        if (read == NumberText::not_a_number) not_a_number(e, item, prop, t);
        continue;
      }
      const std::string_view t = token(e, item, prop);
      std::int64_t count = 0;
      if (read_number(t, count) != NumberText::ok)
        fail(item_name(e, item) + ": list count '" + printable(t) + "' of '" + prop.name +
             "' is not an integer");
      if (count < 0) fail(negative_count(e, item, prop, count));
      // Each item needs a separator and a character: this bounds the loop by the line's length.
      if (static_cast<std::uint64_t>(count) > static_cast<std::uint64_t>(line_end_ - p_) / 2) {
        if (line_end_ == end_)
          fail("file ends inside " + item_name(e, item) + " (property '" + prop.name +
               "', a list of " + std::to_string(count) + " items)");
        fail(item_name(e, item) + ": list count " + std::to_string(count) + " of '" + prop.name +
             "' is more than the rest of the line holds");
      }
      for (std::int64_t k = 0; k < count; ++k) {
        const std::string_view it = token(e, item, prop);
        if (prop.role == Role::kIndices) {
          std::int64_t index = 0;
          if (read_number(it, index) != NumberText::ok)
            fail(item_name(e, item) + ": vertex index '" + printable(it) + "' is not an integer");
          if (index < 0 || static_cast<std::uint64_t>(index) >= vertex_count_)
            fail(bad_index(e, item, index, vertex_count_));
          indices_.push_back(static_cast<std::uint32_t>(index));
        } else {
          double v = 0;
          if (read_number(it, v) == NumberText::not_a_number) not_a_number(e, item, prop, it);
        }
      }
    }
    finish_item(e, item);
  }

  [[noreturn]] void not_a_number(const Element& e, std::uint64_t item, const Property& prop,
                                 std::string_view t) const {
    fail(item_name(e, item) + ": '" + printable(t) + "' is not a number (property '" + prop.name +
         "')");
  }

  CancelPoll poll_;
  const char* p_;
  const char* const end_;
  const char* line_end_;  ///< the end of the current line ('\n' or the end of the file)
  std::size_t line_;
  const Header& h_;
  const std::string& name_;
  const std::size_t file_size_;
  const std::uint64_t vertex_count_;
  std::vector<std::uint32_t> indices_;
};

}  // namespace

TriangleMesh read_ply_buffer(std::string_view bytes, const std::string& name,
                             const CancelToken* cancel) {
  throw_if_cancelled(cancel);
  const Header h = parse_header(bytes, name);
  TriangleMesh mesh;
  constexpr bool kLittle = std::endian::native == std::endian::little;
  static_assert(kLittle || std::endian::native == std::endian::big, "mixed-endian machine");
  switch (h.format) {
    case Format::kAscii:
      AsciiBody(bytes, h, name, cancel).read(mesh);
      break;
    case Format::kBinaryLittleEndian:
      BinaryBody<!kLittle>(bytes, h, name, cancel).read(mesh);
      break;
    case Format::kBinaryBigEndian:
      BinaryBody<kLittle>(bytes, h, name, cancel).read(mesh);
      break;
  }
  return mesh;
}

TriangleMesh read_ply(std::istream& in, const std::string& name, const CancelToken* cancel) {
  std::string bytes;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    throw_if_cancelled(cancel);
    bytes.append(chunk, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw MeshFileError(name, "read error");
  return read_ply_buffer(bytes, name, cancel);
}

TriangleMesh read_ply_file(const std::string& path, const CancelToken* cancel) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw MeshFileError(path, "is a directory, not a mesh file");
#if SKETCH_PLY_MMAP
  // A regular file is mapped (read-only): no copy, and its pages come from the page cache as
  // they are. (A file truncated by someone else while we read it would fault.)
  if (const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC); fd >= 0) {
    struct stat st {};
    void* map = MAP_FAILED;
    std::size_t size = 0;
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      size = static_cast<std::size_t>(st.st_size);
      map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    }
    ::close(fd);
    if (map != MAP_FAILED) {
      struct Unmap {
        void* p;
        std::size_t n;
        ~Unmap() { ::munmap(p, n); }
      } unmap{map, size};
      prefault(static_cast<char*>(map), size, cancel);
      return read_ply_buffer(std::string_view(static_cast<const char*>(map), size), path, cancel);
    }
  }
#endif
  if (!std::filesystem::is_regular_file(path, ec)) {  // a pipe, say: no size to ask for
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MeshFileError(path, "cannot open file");
    return read_ply(in, path, cancel);
  }
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw MeshFileError(path, "cannot open file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw MeshFileError(path, "cannot tell the file's size");
  // One buffer for the whole file, left uninitialised (the read fills it).
  std::unique_ptr<char[]> buffer(new char[static_cast<std::size_t>(size) + 1]);
  in.seekg(0);
  constexpr std::streamoff kPiece = std::streamoff{8} << 20;  // a cancel poll between pieces
  for (std::streamoff done = 0; done < size; done += kPiece) {
    throw_if_cancelled(cancel);
    if (!in.read(buffer.get() + done, std::min(kPiece, size - done)))
      throw MeshFileError(path, "read error");
  }
  return read_ply_buffer(std::string_view(buffer.get(), static_cast<std::size_t>(size)), path,
                         cancel);
}

}  // namespace sketch
