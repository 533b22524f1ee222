// SPDX-License-Identifier: BSD-3-Clause
// MeshLab PickPoints (.pp): an XML file of named points picked on one mesh,
//   <!DOCTYPE PickedPoints>
//   <PickedPoints>
//    <DocumentData><DataFileName name="scan.ply"/><templateName name=""/></DocumentData>
//    <point x="1" y="2" z="3" active="1" name="nasion"/>
//   </PickedPoints>
// in the coordinates of the mesh file DataFileName names. Read by a small XML reader of our own
// (elements, attributes, comments, the prolog and DOCTYPE; text content is ignored).
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "export_support.h"
#include "import_stage.h"
#include "interop_support.h"
#include "sketch/document/interop.h"
#include "sketch/io/number_text.h"

namespace sketch {
namespace {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<XmlElement> children;
  std::size_t line = 0;

  const std::string* attribute(const std::string& key) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return &v;
    return nullptr;
  }
};

/// A strict reader of the XML subset PickPoints files use; errors name the file and line.
class XmlReader {
 public:
  XmlReader(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  XmlElement document() {
    if (s_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3;
    skip_misc();
    if (i_ >= s_.size()) fail("the file holds no XML element");
    XmlElement root = element(0);
    skip_misc();
    if (i_ < s_.size()) fail("text after the end of the root element <" + root.name + ">");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError::at_line(file_, line_, what);
  }
  bool starts(const char* t) const {
    return s_.compare(i_, std::char_traits<char>::length(t), t) == 0;
  }
  void advance(std::size_t n) {
    for (std::size_t k = 0; k < n && i_ < s_.size(); ++k)
      if (s_[i_++] == '\n') ++line_;
  }
  void skip_space() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\r' || s_[i_] == '\n'))
      advance(1);
  }
  void skip_past(const char* end, const char* what) {
    const std::size_t at = s_.find(end, i_);
    if (at == std::string::npos) fail(std::string("unterminated ") + what);
    advance(at + std::char_traits<char>::length(end) - i_);
  }
  /// Whitespace, comments, processing instructions and DOCTYPE between elements.
  void skip_misc() {
    for (;;) {
      skip_space();
      if (starts("<!--")) {
        skip_past("-->", "comment");
      } else if (starts("<?")) {
        skip_past("?>", "processing instruction");
      } else if (starts("<!DOCTYPE")) {
        const std::size_t bracket = s_.find('[', i_), close = s_.find('>', i_);
        if (bracket != std::string::npos && bracket < close) skip_past("]", "DOCTYPE");
        skip_past(">", "DOCTYPE");
      } else {
        return;
      }
    }
  }
  static bool name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' ||
           c == ':' || static_cast<unsigned char>(c) >= 0x80;
  }
  std::string name() {
    const std::size_t start = i_;
    while (i_ < s_.size() && name_char(s_[i_]))
      ++i_;
    if (i_ == start) fail("expected a name");
    return s_.substr(start, i_ - start);
  }
  std::string decoded(const std::string& raw) const {
    std::string out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '<') fail("'<' inside an attribute value");
      if (raw[k] != '&') {
        out += raw[k];
        continue;
      }
      const std::size_t semi = raw.find(';', k);
      if (semi == std::string::npos || semi - k > 10) fail("unterminated character reference");
      const std::string ref = raw.substr(k + 1, semi - k - 1);
      k = semi;
      if (ref == "amp")
        out += '&';
      else if (ref == "lt")
        out += '<';
      else if (ref == "gt")
        out += '>';
      else if (ref == "quot")
        out += '"';
      else if (ref == "apos")
        out += '\'';
      else if (ref.size() > 1 && ref[0] == '#') {
        const bool hex = ref[1] == 'x';
        const std::string digits = ref.substr(hex ? 2 : 1);
        if (digits.empty() || digits.find_first_not_of(hex ? "0123456789abcdefABCDEF"
                                                           : "0123456789") != std::string::npos)
          fail("bad character reference &" + ref + ";");
        const unsigned long c = std::stoul(digits, nullptr, hex ? 16 : 10);
        if (c == 0 || c > 0x10FFFF) fail("bad character reference &" + ref + ";");
        // UTF-8.
        if (c < 0x80) {
          out += static_cast<char>(c);
        } else if (c < 0x800) {
          out += static_cast<char>(0xC0 | (c >> 6));
          out += static_cast<char>(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
          out += static_cast<char>(0xE0 | (c >> 12));
          out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
          out += static_cast<char>(0x80 | (c & 0x3F));
        } else {
          out += static_cast<char>(0xF0 | (c >> 18));
          out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
          out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
          out += static_cast<char>(0x80 | (c & 0x3F));
        }
      } else {
        fail("unknown entity &" + ref + ";");
      }
    }
    return out;
  }
  XmlElement element(int depth) {
    if (depth > 64) fail("elements nested deeper than 64 levels");
    if (!starts("<")) fail("expected an element");
    XmlElement e;
    e.line = line_;
    advance(1);
    e.name = name();
    for (;;) {
      skip_space();
      if (i_ >= s_.size()) fail("the file ends inside <" + e.name + ">");
      if (starts("/>")) {
        advance(2);
        return e;
      }
      if (starts(">")) {
        advance(1);
        break;
      }
      std::string key = name();
      skip_space();
      if (!starts("=")) fail("expected '=' after attribute " + key);
      advance(1);
      skip_space();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\''))
        fail("expected a quoted value for attribute " + key);
      const char quote = s_[i_];
      const std::size_t end = s_.find(quote, i_ + 1);
      if (end == std::string::npos) fail("unterminated value of attribute " + key);
      const std::string raw = s_.substr(i_ + 1, end - i_ - 1);
      advance(end + 1 - i_);
      if (e.attribute(key)) fail("attribute " + key + " given twice");
      e.attributes.emplace_back(std::move(key), decoded(raw));
    }
    for (;;) {  // content: text (ignored), comments, CDATA, children, then the end tag
      while (i_ < s_.size() && s_[i_] != '<')
        advance(1);
      if (i_ >= s_.size()) fail("the file ends before </" + e.name + ">");
      if (starts("<!--")) {
        skip_past("-->", "comment");
      } else if (starts("<![CDATA[")) {
        skip_past("]]>", "CDATA section");
      } else if (starts("<?")) {
        skip_past("?>", "processing instruction");
      } else if (starts("</")) {
        advance(2);
        const std::string closing = name();
        if (closing != e.name) fail("</" + closing + "> closes <" + e.name + ">");
        skip_space();
        if (!starts(">")) fail("expected '>' after </" + closing);
        advance(1);
        return e;
      } else {
        if (e.children.size() >= kMaxDocumentItems) fail("too many elements");
        e.children.push_back(element(depth + 1));
      }
    }
  }

  const std::string& s_;
  const std::string& file_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
};

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

/// The document mesh a PickPoints file's DataFileName names (by file name), or -1.
int named_mesh(const Document& document, const std::string& file_name) {
  if (file_name.empty()) return -1;
  const std::string base = std::filesystem::path(file_name).filename().string();
  for (std::size_t m = 0; m < document.meshes.size(); ++m)
    if (document.meshes[m].path.filename().string() == base) return static_cast<int>(m);
  return -1;
}

}  // namespace

ImportReport import_pickpoints_text(Document& document, const Scene& scene, const std::string& text,
                                    const std::string& name, const ImportOptions& options) {
  const XmlElement root = XmlReader(text, name).document();
  if (root.name != "PickedPoints")
    throw ParseError::at_line(
        name, root.line, "expected <PickedPoints>, got <" + root.name + ">: not a PickPoints file");
  interop::FileContents contents;
  interop::FileAnnotation a;
  a.kind = MarkupKind::landmarks;
  std::string data_file, template_name;
  for (const XmlElement& e : root.children) {
    if (e.name != "DocumentData") continue;
    for (const XmlElement& d : e.children) {
      const std::string* v = d.attribute("name");
      if (d.name == "DataFileName" && v) data_file = *v;
      if (d.name == "templateName" && v) template_name = *v;
    }
  }
  // The points are in the coordinates of the mesh file DataFileName names: its transform
  // places them in the world.
  const int mesh = named_mesh(document, data_file);
  const AffineTransform* place =
      mesh >= 0 && !document.meshes[static_cast<std::size_t>(mesh)].transform.is_identity()
          ? &document.meshes[static_cast<std::size_t>(mesh)].transform
          : nullptr;
  if (!data_file.empty() && mesh < 0)
    contents.notes.push_back("the points were picked on \"" + data_file +
                             "\", not a mesh of the document: taken as world coordinates");
  for (const XmlElement& e : root.children) {
    if (e.name != "point") continue;
    interop::FilePoint p;
    p.index = a.points.size();
    const std::string where = "point " + std::to_string(p.index);
    if (const std::string* n = e.attribute("name")) p.name = *n;
    bool active = true;
    if (const std::string* act = e.attribute("active")) {
      if (*act != "0" && *act != "1")
        throw ParseError::at_line(name, e.line,
                                  where + ": active must be 0 or 1, not \"" + *act + "\"");
      active = *act == "1";
    }
    Vec3d xyz;
    double* out[3] = {&xyz.x, &xyz.y, &xyz.z};
    const char* keys[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      const std::string* v = e.attribute(keys[k]);
      if (!v) throw ParseError::at_line(name, e.line, where + ": missing attribute " + keys[k]);
      std::string_view t(*v);
      while (!t.empty() && (t.front() == ' ' || t.front() == '\t'))
        t.remove_prefix(1);
      while (!t.empty() && (t.back() == ' ' || t.back() == '\t'))
        t.remove_suffix(1);
      if (read_number(t, *out[k]) != NumberText::ok || !std::isfinite(*out[k]))
        throw ParseError::at_line(
            name, e.line,
            where + ": attribute " + keys[k] + ": expected a number, got \"" + *v + "\"");
    }
    if (active) p.position = place ? place->apply_point(xyz) : xyz;
    if (a.points.size() >= kMaxDocumentItems)
      throw ParseError::at_line(name, e.line, "more than the limit of 1000000 points");
    a.points.push_back(std::move(p));
  }
  a.info.label =
      !template_name.empty() ? template_name : std::filesystem::path(name).stem().string();
  contents.annotations.push_back(std::move(a));
  return interop::apply_import(document, scene, options, name, std::move(contents));
}

ImportReport import_pickpoints(Document& document, const Scene& scene, const std::string& path,
                               const ImportOptions& options) {
  return import_pickpoints_text(document, scene, interop::read_import_file(path), path, options);
}

void write_pickpoints(const Document& document, std::ostream& out, const ExportOptions& options) {
  std::vector<const Markup*> landmarks;
  int mesh = -1;
  for (const interop::Item& item : interop::export_items(document, options)) {
    if (!item.markup || item.markup->kind != MarkupKind::landmarks) continue;
    landmarks.push_back(item.markup);
    if (mesh < 0) mesh = interop::first_mesh(document, item);
  }
  if (mesh < 0 && !document.meshes.empty()) mesh = 0;
  // Written in the coordinates of the mesh file DataFileName names (MeshLab picks there).
  AffineTransform to_file;
  if (mesh >= 0) to_file = document.meshes[static_cast<std::size_t>(mesh)].transform.inverse();
  out << "<!DOCTYPE PickedPoints>\n<PickedPoints>\n <DocumentData>\n";
  out << "  <DataFileName name=\"" << escaped(interop::mesh_file_name(document, mesh)) << "\"/>\n";
  out << "  <templateName name=\""
      << (landmarks.size() == 1 ? escaped(landmarks[0]->info.label) : "")
      << "\"/>\n </DocumentData>\n";
  for (const Markup* m : landmarks)
    for (const ControlPoint& p : m->points) {
      Vec3d xyz{};
      if (p.position)
        xyz = to_file.is_identity() ? p.position->point : to_file.apply_point(p.position->point);
      const std::string label = landmarks.size() > 1 ? m->info.label + ":" + p.name : p.name;
      out << " <point x=\"" << number_text(xyz.x) << "\" y=\"" << number_text(xyz.y) << "\" z=\""
          << number_text(xyz.z) << "\" active=\"" << (p.position ? 1 : 0) << "\" name=\""
          << escaped(label) << "\"/>\n";
    }
  out << "</PickedPoints>\n";
}

}  // namespace sketch
