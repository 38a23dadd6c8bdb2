// VTK XML PolyData and PVD writers.
#include "fvpm/vtk.hpp"

#include <bit>
#include <cstdint>
#include <iterator>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

namespace fvpm {

namespace {

std::string xml_attr(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// VTK reads an uncompressed binary array as a byte-count header then the bytes; like
// vtkXMLWriter, header and data are encoded as two separate base64 runs.
template <class T>
void append_base64(std::string& out, const std::vector<T>& v) {
  static_assert(std::endian::native == std::endian::little, "VTK files are declared LittleEndian");
  const std::uint64_t bytes = v.size() * sizeof(T);
  out += base64_encode(reinterpret_cast<const unsigned char*>(&bytes), sizeof bytes);
  out += base64_encode(reinterpret_cast<const unsigned char*>(v.data()), bytes);
}

template <class T>
constexpr const char* vtk_type() {
  if constexpr (std::is_same_v<T, double>) return "Float64";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "Int32";
  else return "Int64";
}

// One <DataArray>; field data also states its tuple count (VTK reads it from there).
template <class T>
void append_array(std::string& out, const std::string& name, int components, const std::vector<T>& v,
                  VtkEncoding enc, bool field = false) {
  out += fmt::format("        <DataArray type=\"{}\"", vtk_type<T>());
  if (!name.empty()) out += fmt::format(" Name=\"{}\"", xml_attr(name));
  if (components > 1) out += fmt::format(" NumberOfComponents=\"{}\"", components);
  if (field) out += fmt::format(" NumberOfTuples=\"{}\"", v.size() / static_cast<std::size_t>(components));
  out += enc == VtkEncoding::ascii ? " format=\"ascii\">\n" : " format=\"binary\">\n          ";
  if (enc == VtkEncoding::ascii) {
    auto it = std::back_inserter(out);
    const std::size_t per_line = static_cast<std::size_t>(components > 1 ? components : 6);
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (k % per_line == 0) out += "          ";
      fmt::format_to(it, "{}", v[k]);  // shortest round-trip digits
      out += (k + 1) % per_line == 0 || k + 1 == v.size() ? '\n' : ' ';
    }
  } else {
    append_base64(out, v);
    out += '\n';
  }
  out += "        </DataArray>\n";
}

void append_array(std::string& out, const VtkArray& a, VtkEncoding enc, bool field = false) {
  std::visit([&](const auto& v) { append_array(out, a.name, a.components, v, enc, field); }, a.values);
}

// Each array of `arrays` must have `tuples` tuples (field data: at least one).
void check_arrays(const char* where, const std::vector<VtkArray>& arrays, std::size_t tuples, bool field) {
  for (const VtkArray& a : arrays) {
    if (a.components < 1 || a.size() % static_cast<std::size_t>(a.components) != 0)
      throw std::invalid_argument(fmt::format("vtp: {} array '{}' has {} values, not a multiple of {} components",
                                              where, a.name, a.size(), a.components));
    if (field ? a.tuples() == 0 : a.tuples() != tuples)
      throw std::invalid_argument(fmt::format("vtp: {} array '{}' has {} tuples, expected {}", where, a.name,
                                              a.tuples(), field ? std::string("at least 1") : std::to_string(tuples)));
  }
}

void check_cells(const char* what, const std::vector<std::int64_t>& conn, const std::vector<std::int64_t>& offs,
                 std::size_t n_points) {
  std::int64_t prev = 0;
  for (std::int64_t o : offs) {
    if (o < prev) throw std::invalid_argument(fmt::format("vtp: {} offsets decrease", what));
    prev = o;
  }
  if (prev != static_cast<std::int64_t>(conn.size()))
    throw std::invalid_argument(fmt::format("vtp: {} offsets end at {}, connectivity has {}", what, prev, conn.size()));
  for (std::int64_t p : conn)
    if (p < 0 || p >= static_cast<std::int64_t>(n_points))
      throw std::invalid_argument(fmt::format("vtp: {} cell names point {} of {}", what, p, n_points));
}

}  // namespace

std::string base64_encode(const unsigned char* data, std::size_t n) {
  static const char* tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  std::size_t k = 0;
  for (; k + 3 <= n; k += 3) {
    const std::uint32_t w = (std::uint32_t{data[k]} << 16) | (std::uint32_t{data[k + 1]} << 8) | data[k + 2];
    out += tbl[(w >> 18) & 63];
    out += tbl[(w >> 12) & 63];
    out += tbl[(w >> 6) & 63];
    out += tbl[w & 63];
  }
  if (k < n) {
    const bool two = k + 1 < n;
    const std::uint32_t w = (std::uint32_t{data[k]} << 16) | (two ? std::uint32_t{data[k + 1]} << 8 : 0u);
    out += tbl[(w >> 18) & 63];
    out += tbl[(w >> 12) & 63];
    out += two ? tbl[(w >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::size_t VtkArray::size() const {
  return std::visit([](const auto& v) { return v.size(); }, values);
}

std::vector<double> vtk_xy0(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    throw std::invalid_argument(fmt::format("vtk_xy0: {} x values, {} y values", x.size(), y.size()));
  std::vector<double> xyz(3 * x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    xyz[3 * i] = x[i];
    xyz[3 * i + 1] = y[i];
    xyz[3 * i + 2] = 0.0;
  }
  return xyz;
}

void VtkPolyData::add_vertex(std::int64_t point) {
  vert_connectivity.push_back(point);
  vert_offsets.push_back(static_cast<std::int64_t>(vert_connectivity.size()));
}

void VtkPolyData::add_line(const std::vector<std::int64_t>& pts) {
  line_connectivity.insert(line_connectivity.end(), pts.begin(), pts.end());
  line_offsets.push_back(static_cast<std::int64_t>(line_connectivity.size()));
}

std::string vtp_polydata(const VtkPolyData& pd, VtkEncoding enc) {
  if (pd.points.size() % 3 != 0)
    throw std::invalid_argument(fmt::format("vtp: {} point coordinates, not triples", pd.points.size()));
  const std::size_t n = pd.n_points();
  check_arrays("point", pd.point_data, n, false);
  check_arrays("cell", pd.cell_data, pd.n_cells(), false);
  check_arrays("field", pd.field_data, 0, true);
  check_cells("vertex", pd.vert_connectivity, pd.vert_offsets, n);
  check_cells("line", pd.line_connectivity, pd.line_offsets, n);

  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  out += "  <PolyData>\n";
  if (!pd.field_data.empty()) {
    out += "    <FieldData>\n";
    for (const VtkArray& a : pd.field_data) append_array(out, a, enc, true);
    out += "    </FieldData>\n";
  }
  out += fmt::format(
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" "
      "NumberOfPolys=\"0\">\n",
      n, pd.vert_offsets.size(), pd.line_offsets.size());

  out += "      <PointData";
  if (!pd.scalars.empty()) out += fmt::format(" Scalars=\"{}\"", xml_attr(pd.scalars));
  if (!pd.vectors.empty()) out += fmt::format(" Vectors=\"{}\"", xml_attr(pd.vectors));
  out += ">\n";
  for (const VtkArray& a : pd.point_data) append_array(out, a, enc);
  out += "      </PointData>\n";
  out += "      <CellData>\n";
  for (const VtkArray& a : pd.cell_data) append_array(out, a, enc);
  out += "      </CellData>\n";

  out += "      <Points>\n";
  append_array(out, "Points", 3, pd.points, enc);
  out += "      </Points>\n";
  out += "      <Verts>\n";
  append_array(out, "connectivity", 1, pd.vert_connectivity, enc);
  append_array(out, "offsets", 1, pd.vert_offsets, enc);
  out += "      </Verts>\n";
  out += "      <Lines>\n";
  append_array(out, "connectivity", 1, pd.line_connectivity, enc);
  append_array(out, "offsets", 1, pd.line_offsets, enc);
  out += "      </Lines>\n";
  out += "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

std::string vtp_points(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<VtkScalar>& scalars, const std::vector<VtkVector>& vectors,
                       VtkEncoding enc) {
  const std::size_t n = x.size();
  auto check = [n](const std::string& name, const std::vector<double>* v) {
    if (!v || v->size() != n)
      throw std::invalid_argument(fmt::format("vtp_points: array '{}' has {} values, expected {}", name,
                                              v ? v->size() : 0, n));
  };
  check("y", &y);
  for (const auto& [name, v] : scalars) check(name, v);
  for (const auto& [name, v] : vectors) {
    check(name + ".x", v.first);
    check(name + ".y", v.second);
  }
  VtkPolyData pd;
  pd.points = vtk_xy0(x, y);
  // One vertex cell per point, so ParaView shows the points without a Glyph filter.
  for (std::size_t i = 0; i < n; ++i) pd.add_vertex(static_cast<std::int64_t>(i));
  for (const auto& [name, v] : scalars) pd.point_data.push_back({name, 1, *v});
  for (const auto& [name, v] : vectors) pd.point_data.push_back({name, 3, vtk_xy0(*v.first, *v.second)});
  if (!scalars.empty()) pd.scalars = scalars.front().first;
  if (!vectors.empty()) pd.vectors = vectors.front().first;
  return vtp_polydata(pd, enc);
}

std::string pvd_collection(const std::vector<PvdEntry>& entries) {
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    // Shortest round-trip digits: the time reads back as the very double of the file's TIME.
    out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"{}\" file=\"{}\"", e.time, e.part,
                       xml_attr(e.file));
    if (!e.name.empty()) out += fmt::format(" name=\"{}\"", xml_attr(e.name));
    out += "/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

std::string pvd_collection(const std::vector<std::pair<double, std::string>>& time_file) {
  std::vector<PvdEntry> entries;
  for (const auto& [t, file] : time_file) entries.push_back({t, 0, file, ""});
  return pvd_collection(entries);
}

}  // namespace fvpm
