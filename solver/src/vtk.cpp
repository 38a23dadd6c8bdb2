// VTK XML PolyData and PVD writers.
#include "fvpm/vtk.hpp"

#include <bit>
#include <cstdint>
#include <iterator>
#include <stdexcept>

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
void append_array(std::string& out, const char* type, const std::string& name, int components,
                  const std::vector<T>& v, VtkEncoding enc) {
  out += fmt::format("        <DataArray type=\"{}\"", type);
  if (!name.empty()) out += fmt::format(" Name=\"{}\"", xml_attr(name));
  if (components > 1) out += fmt::format(" NumberOfComponents=\"{}\"", components);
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

  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  out += "  <PolyData>\n";
  out += fmt::format(
      "    <Piece NumberOfPoints=\"{0}\" NumberOfVerts=\"{0}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" "
      "NumberOfPolys=\"0\">\n",
      n);

  out += "      <PointData";
  if (!scalars.empty()) out += fmt::format(" Scalars=\"{}\"", xml_attr(scalars.front().first));
  if (!vectors.empty()) out += fmt::format(" Vectors=\"{}\"", xml_attr(vectors.front().first));
  out += ">\n";
  for (const auto& [name, v] : scalars) append_array(out, "Float64", name, 1, *v, enc);
  std::vector<double> xyz(3 * n);
  for (const auto& [name, v] : vectors) {
    for (std::size_t i = 0; i < n; ++i) {
      xyz[3 * i] = (*v.first)[i];
      xyz[3 * i + 1] = (*v.second)[i];
      xyz[3 * i + 2] = 0.0;
    }
    append_array(out, "Float64", name, 3, xyz, enc);
  }
  out += "      </PointData>\n";

  out += "      <Points>\n";
  for (std::size_t i = 0; i < n; ++i) {
    xyz[3 * i] = x[i];
    xyz[3 * i + 1] = y[i];
    xyz[3 * i + 2] = 0.0;
  }
  append_array(out, "Float64", "Points", 3, xyz, enc);
  out += "      </Points>\n";

  // One vertex cell per point, so ParaView shows the points without a Glyph filter.
  std::vector<std::int64_t> conn(n), offs(n);
  for (std::size_t i = 0; i < n; ++i) {
    conn[i] = static_cast<std::int64_t>(i);
    offs[i] = static_cast<std::int64_t>(i + 1);
  }
  out += "      <Verts>\n";
  append_array(out, "Int64", "connectivity", 1, conn, enc);
  append_array(out, "Int64", "offsets", 1, offs, enc);
  out += "      </Verts>\n";
  out += "    </Piece>\n  </PolyData>\n</VTKFile>\n";
  return out;
}

std::string pvd_collection(const std::vector<std::pair<double, std::string>>& time_file) {
  std::string out;
  out += "<?xml version=\"1.0\"?>\n";
  out += "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out += "  <Collection>\n";
  for (const auto& [t, file] : time_file)
    out += fmt::format("    <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, xml_attr(file));
  out += "  </Collection>\n</VTKFile>\n";
  return out;
}

}  // namespace fvpm
