#include "cvtmesh/io/vtk_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

#include "cvtmesh/engine/error.hpp"
#include "text_tokens.hpp"
#include "vtk_binary.hpp"

namespace cvtmesh {

namespace {

// The XML subset VTK writes: tags with quoted attributes, DataArray contents
// as whitespace-separated numbers. Written by hand because only this subset
// is needed and every error must name its line.
class Xml {
 public:
  Xml(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

  struct Tag {
    std::string name;
    bool closing = false, empty = false;
    std::size_t at = 0, end = 0;  // offsets of '<' and after '>'
    std::string attributes;
  };
  bool next(Tag& tag) {
    for (;;) {
      const std::size_t lt = text_.find('<', pos_);
      if (lt == std::string::npos) return false;
      if (text_.compare(lt, 4, "<!--") == 0) {
        const std::size_t e = text_.find("-->", lt);
        if (e == std::string::npos) fail(lt, "the end of a comment");
        pos_ = e + 3;
        continue;
      }
      const std::size_t gt = text_.find('>', lt);
      if (gt == std::string::npos) fail(lt, "'>' closing a tag");
      pos_ = gt + 1;
      if (text_[lt + 1] == '?') continue;
      tag = Tag{};
      tag.at = lt;
      tag.end = gt + 1;
      std::size_t i = lt + 1;
      if (text_[i] == '/') tag.closing = true, ++i;
      const std::size_t name_end = text_.find_first_of(" \t\r\n/>", i);
      tag.name = text_.substr(i, name_end - i);
      tag.empty = text_[gt - 1] == '/';
      tag.attributes = text_.substr(name_end, gt - name_end);
      return true;
    }
  }
  std::string attribute(const Tag& tag, const std::string& name) const {
    const std::string key = " " + name + "=\"";
    std::string a = tag.attributes;
    std::replace_if(a.begin(), a.end(), [](char c) { return c == '\n' || c == '\t' || c == '\r'; }, ' ');
    const std::size_t k = (" " + a).find(key);
    if (k == std::string::npos) return "";
    const std::size_t start = k + key.size() - 1, stop = a.find('"', start);
    return stop == std::string::npos ? "" : a.substr(start, stop - start);
  }
  // The numbers between the end of `tag` and its closing tag.
  std::vector<double> numbers(const Tag& tag) {
    const std::size_t close = text_.find("</DataArray>", tag.end);
    if (close == std::string::npos) fail(tag.at, "</DataArray>");
    std::vector<double> v;
    const char* p = text_.c_str() + tag.end;
    const char* stop = text_.c_str() + close;
    while (p < stop) {
      while (p < stop && std::isspace(static_cast<unsigned char>(*p))) ++p;
      if (p >= stop) break;
      if (*p == '<') {  // a nested element (VTK's InformationKey): skipped
        const std::size_t at = static_cast<std::size_t>(p - text_.c_str());
        const std::size_t name_end = text_.find_first_of(" \t\r\n/>", at + 1);
        const std::string name = text_.substr(at + 1, name_end - at - 1);
        const std::size_t gt = text_.find('>', at);
        std::size_t after = gt == std::string::npos ? std::string::npos : gt + 1;
        if (after != std::string::npos && text_[gt - 1] != '/') {
          const std::size_t e = text_.find("</" + name + ">", gt);
          after = e == std::string::npos ? e : e + name.size() + 3;
        }
        if (after == std::string::npos || after > close) fail(at, "the end of the <" + name + "> element");
        p = text_.c_str() + after;
        continue;
      }
      char* end = nullptr;
      const double x = std::strtod(p, &end);
      if (end == p || end > stop || !std::isfinite(x)) fail(static_cast<std::size_t>(p - text_.c_str()), "a number");
      v.push_back(x);
      p = end;
    }
    pos_ = close + std::strlen("</DataArray>");
    return v;
  }
  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    const long line = 1 + std::count(text_.begin(), text_.begin() + static_cast<long>(std::min(offset, text_.size())), '\n');
    throw InputError(path_ + ":" + std::to_string(line) + ": expected " + what);
  }
  std::size_t offset() const { return pos_; }
  const std::string& text() const { return text_; }
  /// The end of the element opened by `tag` (the offset of its closing tag).
  std::size_t closing(const Tag& tag, const std::string& name) {
    const std::size_t close = text_.find("</" + name + ">", tag.end);
    if (close == std::string::npos) fail(tag.at, "</" + name + ">");
    pos_ = close + name.size() + 3;
    return close;
  }

 private:
  std::string path_, text_;
  std::size_t pos_ = 0;
};

std::vector<long> as_long(const std::vector<double>& v, const Xml& xml, std::size_t at, const std::string& what) {
  std::vector<long> out(v.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] != std::floor(v[k]) || std::abs(v[k]) > 9e15) xml.fail(at, what + " to hold integers");
    out[k] = static_cast<long>(v[k]);
  }
  return out;
}

// A DataArray whose values are in the appended data, decoded once that is found.
struct AppendedArray {
  std::string section, name, type, components;
  std::size_t offset = 0, at = 0;
};

VtkGrid read_vtu(const std::string& path, std::string text) {
  Xml xml(path, std::move(text));
  VtkGrid g;
  Xml::Tag tag;
  std::string section;
  long np = -1, nc = -1;
  bool grid = false;
  vtk::Encoding encoding;
  auto store = [&](const std::string& sect, const std::string& name, const std::string& comps,
                   std::vector<double> v, std::size_t at) {
    if (sect == "Points") {
      if (v.size() != 3 * static_cast<std::size_t>(np)) xml.fail(at, std::to_string(3 * np) + " point coordinates");
      for (long i = 0; i < np; ++i) g.points.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    } else if (sect == "Cells") {
      if (name == "connectivity") g.connectivity = as_long(v, xml, at, "connectivity");
      else if (name == "offsets") g.offsets = as_long(v, xml, at, "offsets");
      else if (name == "faces") g.faces = as_long(v, xml, at, "faces");
      else if (name == "faceoffsets") g.face_offsets = as_long(v, xml, at, "faceoffsets");
      else if (name == "types") {
        for (long t : as_long(v, xml, at, "types")) g.types.push_back(static_cast<int>(t));
      }
    } else if (sect == "CellData") {
      if ((comps.empty() || comps == "1") && v.size() == static_cast<std::size_t>(nc)) g.cell_data.emplace_back(name, std::move(v));
    }
  };
  // An array's values from its encoded bytes; the decoder's reason becomes an error at the array's line.
  auto decode = [&](const char* data, std::size_t size, bool base64, const std::string& type, std::size_t at) {
    try {
      const std::string bytes = base64 ? vtk::decode_base64(data, size, encoding) : vtk::decode_raw(data, size, encoding);
      return vtk::to_numbers(bytes, type, encoding);
    } catch (const vtk::DecodeError& e) {
      xml.fail(at, e.what());
    }
  };
  std::vector<AppendedArray> appended;
  while (xml.next(tag)) {
    if (tag.closing) {
      if (tag.name == section) section.clear();
      continue;
    }
    if (tag.name == "VTKFile") {
      if (xml.attribute(tag, "type") != "UnstructuredGrid") xml.fail(tag.at, "VTKFile type=\"UnstructuredGrid\"");
      grid = true;
      const std::string order = xml.attribute(tag, "byte_order"), header = xml.attribute(tag, "header_type"),
                        compressor = xml.attribute(tag, "compressor");
      if (order != "" && order != "LittleEndian" && order != "BigEndian") xml.fail(tag.at, "byte_order LittleEndian or BigEndian");
      if (header != "" && header != "UInt32" && header != "UInt64") xml.fail(tag.at, "header_type UInt32 or UInt64");
      if (compressor != "" && compressor != "vtkZLibDataCompressor")
        xml.fail(tag.at, "no compressor or vtkZLibDataCompressor (found \"" + compressor + "\")");
      encoding.big_endian = order == "BigEndian";
      encoding.header64 = header == "UInt64";
      encoding.compressed = !compressor.empty();
    } else if (tag.name == "Piece") {
      if (np >= 0) xml.fail(tag.at, "a single Piece");
      char* e = nullptr;
      const std::string a = xml.attribute(tag, "NumberOfPoints"), b = xml.attribute(tag, "NumberOfCells");
      // Counts beyond int's range cannot be indexed (and 3 * np would overflow).
      constexpr long most = std::numeric_limits<int>::max();
      np = std::strtol(a.c_str(), &e, 10);
      if (a.empty() || *e || np < 0 || np > most) xml.fail(tag.at, "NumberOfPoints in 0.." + std::to_string(most));
      nc = std::strtol(b.c_str(), &e, 10);
      if (b.empty() || *e || nc < 0 || nc > most) xml.fail(tag.at, "NumberOfCells in 0.." + std::to_string(most));
    } else if (tag.name == "Points" || tag.name == "Cells" || tag.name == "CellData" || tag.name == "PointData") {
      if (!tag.empty) section = tag.name;
    } else if (tag.name == "AppendedData") {
      // Raw bytes follow '_': no more tags can be scanned.
      const std::string enc = xml.attribute(tag, "encoding");
      if (enc != "raw" && enc != "base64") xml.fail(tag.at, "AppendedData encoding raw or base64");
      const std::string& t = xml.text();
      const std::size_t underscore = t.find('_', tag.end);
      if (underscore == std::string::npos) xml.fail(tag.at, "'_' opening the appended data");
      const char* data = t.data() + underscore + 1;
      const std::size_t size = t.size() - underscore - 1;
      for (const AppendedArray& a : appended) {
        if (a.offset >= size) xml.fail(a.at, "an offset inside the appended data");
        store(a.section, a.name, a.components, decode(data + a.offset, size - a.offset, enc == "base64", a.type, a.at),
              a.at);
      }
      appended.clear();
      break;
    } else if (tag.name == "DataArray") {
      const std::string format = xml.attribute(tag, "format"), name = xml.attribute(tag, "Name"),
                        type = xml.attribute(tag, "type"), comps = xml.attribute(tag, "NumberOfComponents");
      const std::size_t at = tag.at;
      if (format == "ascii") {
        store(section, name, comps, xml.numbers(tag), at);
      } else if (format == "binary") {
        const std::size_t close = xml.closing(tag, "DataArray");
        store(section, name, comps, decode(xml.text().data() + tag.end, close - tag.end, true, type, at), at);
      } else if (format == "appended") {
        const std::string off = xml.attribute(tag, "offset");
        char* e = nullptr;
        const unsigned long long offset = std::strtoull(off.c_str(), &e, 10);
        if (off.empty() || *e || off[0] == '-') xml.fail(at, "an offset=\"...\" attribute");
        if (section == "Points" || section == "Cells" || section == "CellData")
          appended.push_back({section, name, type, comps, static_cast<std::size_t>(offset), at});
        if (!tag.empty) xml.closing(tag, "DataArray");
      } else {
        xml.fail(at, "format=\"ascii\", \"binary\" or \"appended\" (found \"" + format + "\")");
      }
    }
  }
  if (!appended.empty()) xml.fail(appended.front().at, "the <AppendedData> element its offset points into");
  if (!grid) throw InputError(path + ": not a VTK XML file (no <VTKFile type=\"UnstructuredGrid\">)");
  if (np < 0) throw InputError(path + ": no <Piece>");
  if (static_cast<long>(g.points.size()) != np) throw InputError(path + ": no Points data array");
  return g;
}

// Legacy format: two free lines (version, title), then tokens.
VtkGrid read_legacy(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string version, title;
  std::getline(in, version);
  std::getline(in, title);
  if (version.rfind("# vtk DataFile Version", 0) != 0) throw InputError(path + ":1: expected '# vtk DataFile Version'");
  Tokens t(path, false, 2);
  if (t.word("ASCII or BINARY") != "ASCII") t.fail("ASCII (binary legacy files are not supported)");
  if (t.word("DATASET") != "DATASET") t.fail("DATASET");
  if (t.word("UNSTRUCTURED_GRID") != "UNSTRUCTURED_GRID") t.fail("DATASET UNSTRUCTURED_GRID");
  VtkGrid g;
  long nc = -1, values = -1;  // values: the size of the current CELL_DATA or POINT_DATA
  bool cells = false;
  // Version 5.1 follows arrays with METADATA blocks of information keys, not
  // needed here: skipped up to the next section, or the next array of a FIELD
  // ("name components tuples type").
  auto integer = [](const std::string& w) { return !w.empty() && w.find_first_not_of("0123456789") == std::string::npos; };
  auto skip_metadata = [&]() {
    static const char* next[] = {"POINTS", "CELLS", "CELL_TYPES", "CELL_DATA", "POINT_DATA", "SCALARS", "FIELD"};
    while (!t.done() && std::none_of(std::begin(next), std::end(next), [&](const char* k) { return t.peek() == k; })) {
      if (integer(t.peek(1)) && integer(t.peek(2)) && std::isalpha(static_cast<unsigned char>(t.peek(3)[0])) &&
          !integer(t.peek()))
        return;
      t.word("metadata");
    }
  };
  while (!t.done()) {
    const std::string key = t.word("a section keyword");
    if (key == "POINTS") {
      const long n = t.count("the number of points");
      t.word("a data type");
      for (long i = 0; i < n; ++i) {
        Vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = t.real("a point coordinate");
        g.points.push_back(p);
      }
    } else if (key == "CELLS") {
      const long n = t.count("the number of cells"), size = t.count("the size of the cell list");
      if (t.peek() == "OFFSETS") {  // version 5.1: offsets and connectivity arrays
        t.word("OFFSETS");
        t.word("a data type");
        std::vector<long> off(n);
        for (long i = 0; i < n; ++i) off[i] = t.count("an offset", 9000000000000000L);
        if (t.word("CONNECTIVITY") != "CONNECTIVITY") t.fail("CONNECTIVITY");
        t.word("a data type");
        for (long i = 0; i < size; ++i) g.connectivity.push_back(t.count("a point index", 9000000000000000L));
        for (long i = 1; i < n; ++i) g.offsets.push_back(off[i]);
        nc = n - 1;
      } else {
        for (long c = 0; c < n; ++c) {
          const long k = t.count("the number of points of a cell", 1000000);
          for (long j = 0; j < k; ++j) g.connectivity.push_back(t.count("a point index", 9000000000000000L));
          g.offsets.push_back(static_cast<long>(g.connectivity.size()));
        }
        if (static_cast<long>(g.connectivity.size()) + n != size) t.fail("a cell list of " + std::to_string(size) + " numbers");
        nc = n;
      }
    } else if (key == "CELL_TYPES") {
      const long n = t.count("the number of cell types");
      for (long i = 0; i < n; ++i) g.types.push_back(static_cast<int>(t.count("a cell type", 1000)));
    } else if (key == "METADATA") {
      skip_metadata();
    } else if (key == "CELL_DATA" || key == "POINT_DATA") {
      values = t.count("the number of values");
      cells = key == "CELL_DATA";
    } else if (key == "SCALARS" && values >= 0) {
      const std::string name = t.word("a name");
      t.word("a data type");
      long comps = 1;
      if (t.peek() != "LOOKUP_TABLE") comps = t.count("the number of components", 4);
      if (t.word("LOOKUP_TABLE") != "LOOKUP_TABLE") t.fail("LOOKUP_TABLE");
      t.word("a table name");
      std::vector<double> v(values * comps);
      for (double& x : v) x = t.real("a value");
      if (cells && comps == 1) g.cell_data.emplace_back(name, std::move(v));
    } else if (key == "FIELD") {
      t.word("a field name");
      const long arrays = t.count("the number of arrays", 1000);
      for (long a = 0; a < arrays; ++a) {
        const std::string name = t.word("an array name");
        const long comps = t.count("the number of components", 1000), tuples = t.count("the number of tuples");
        t.word("a data type");
        std::vector<double> v(comps * tuples);
        for (double& x : v) x = t.real("a value");
        if (cells && comps == 1 && tuples == nc) g.cell_data.emplace_back(name, std::move(v));
        if (t.peek() == "METADATA") {
          t.word("METADATA");
          skip_metadata();
        }
      }
    } else {
      t.fail("POINTS, CELLS, CELL_TYPES, CELL_DATA, POINT_DATA, SCALARS or FIELD (found '" + key + "')");
    }
  }
  if (nc < 0) throw InputError(path + ": no CELLS section");
  return g;
}

void validate(const std::string& path, const VtkGrid& g) {
  const std::size_t nc = g.offsets.size();
  if (g.types.size() != nc)
    throw InputError(path + ": " + std::to_string(g.types.size()) + " cell types for " + std::to_string(nc) + " cells");
  long prev = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    if (g.offsets[c] < prev || g.offsets[c] > static_cast<long>(g.connectivity.size()))
      throw InputError(path + ": cell " + std::to_string(c) + " has offset " + std::to_string(g.offsets[c]) + " out of order or range");
    prev = g.offsets[c];
  }
  for (long v : g.connectivity)
    if (v < 0 || v >= static_cast<long>(g.points.size()))
      throw InputError(path + ": point index " + std::to_string(v) + " is out of range");
  if (!g.face_offsets.empty() && g.face_offsets.size() != nc)
    throw InputError(path + ": faceoffsets does not have one entry per cell");
  for (const Vec3& p : g.points)
    if (!p.allFinite()) throw InputError(path + ": a point has a non-finite coordinate");
}

}  // namespace

std::vector<double> VtkGrid::cell_array(const std::vector<std::string>& names) const {
  for (const std::string& n : names)
    for (const auto& [name, v] : cell_data)
      if (name == n) return v;
  return {};
}

VtkGrid read_vtk_grid(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path + ": file is empty");
  VtkGrid g = has_extension(path, ".vtk") ? read_legacy(path) : read_vtu(path, std::move(text));
  validate(path, g);
  return g;
}

Domain read_vtk(const std::string& path) {
  const VtkGrid g = read_vtk_grid(path);
  std::vector<std::array<int, 4>> tets;
  for (std::size_t c = 0; c < g.types.size(); ++c) {
    const long begin = c ? g.offsets[c - 1] : 0;
    const int type = g.types[c];
    if (type == 1 || type == 2 || type == 3 || type == 4 || (type >= 5 && type <= 9)) continue;  // points, lines, polygons
    if (type != 10 || g.offsets[c] - begin != 4)
      throw InputError(path + ": cell " + std::to_string(c) + " has VTK type " + std::to_string(g.types[c]) +
                       "; a volume of interest must be made of tetrahedra (type 10)");
    tets.push_back({static_cast<int>(g.connectivity[begin]), static_cast<int>(g.connectivity[begin + 1]),
                    static_cast<int>(g.connectivity[begin + 2]), static_cast<int>(g.connectivity[begin + 3])});
  }
  const std::vector<double> r = g.cell_array({"region", "MaterialIds", "gmsh:physical"});
  std::vector<int> region;
  if (!r.empty())
    for (std::size_t c = 0; c < g.types.size(); ++c)
      if (g.types[c] == 10) region.push_back(static_cast<int>(r[c]));
  std::vector<Vec3> pts = g.points;
  // VTK orders a tetrahedron's corners either way round in practice; orient them positively.
  for (auto& t : tets)
    if (tet_volume(pts[t[0]], pts[t[1]], pts[t[2]], pts[t[3]]) < 0) std::swap(t[2], t[3]);
  return Domain(path, std::move(pts), std::move(tets), std::move(region));
}

}  // namespace cvtmesh
