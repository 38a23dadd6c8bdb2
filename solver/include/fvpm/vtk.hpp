#pragma once
// VTK XML writers for ParaView, by hand (libvtk is far too heavy): PolyData (points, vertex and
// polyline cells, point, cell and field data) and a .pvd collection of datasets in time. Both
// return the file text; write it with write_file_atomic. What fvpm puts in them: docs/paraview.md.
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace fvpm {

// ascii: readable, exact (shortest round-trip digits), but VTK's ASCII reader rejects nan/inf.
// base64: VTK "binary" inline data (UInt64 header, little endian), exact and keeps nan/inf.
enum class VtkEncoding { ascii, base64 };

// A named data array: `components` values per tuple, tuple-major, written as Float64, Int32 or
// Int64 after the type held.
struct VtkArray {
  std::string name;
  int components = 1;
  std::variant<std::vector<double>, std::vector<std::int32_t>, std::vector<std::int64_t>> values;

  std::size_t size() const;  // number of values (tuples x components)
  std::size_t tuples() const { return components > 0 ? size() / static_cast<std::size_t>(components) : 0; }
};

// The 3-component (x, y, 0) array of two component vectors of equal size.
std::vector<double> vtk_xy0(const std::vector<double>& x, const std::vector<double>& y);

// PolyData: points (x, y, z triples) and cells, vertices first then polylines (VTK numbers a
// PolyData's cells in that order, and cell_data follows it).
struct VtkPolyData {
  std::vector<double> points;
  std::vector<std::int64_t> vert_connectivity, vert_offsets;  // offsets: end of each cell
  std::vector<std::int64_t> line_connectivity, line_offsets;
  std::vector<VtkArray> point_data, cell_data, field_data;
  std::string scalars, vectors;  // the point_data arrays ParaView takes as the default scalars, vectors

  std::size_t n_points() const { return points.size() / 3; }
  std::size_t n_cells() const { return vert_offsets.size() + line_offsets.size(); }
  void add_vertex(std::int64_t point);
  void add_line(const std::vector<std::int64_t>& points);  // a polyline through these points
};

// The .vtp text. Throws std::invalid_argument when an array's tuple count does not match (points
// for point_data, cells for cell_data, at least one for field data), a cell names a point that
// does not exist, or points is not made of triples.
std::string vtp_polydata(const VtkPolyData& pd, VtkEncoding encoding = VtkEncoding::ascii);

using VtkScalar = std::pair<std::string, const std::vector<double>*>;
using VtkVector = std::pair<std::string, std::pair<const std::vector<double>*, const std::vector<double>*>>;

// A point cloud: points (x, y, 0) as vertices, with PointData: each scalar a Float64 array, each
// vector (x and y components) a 3-component Float64 array with z = 0. Every array must have
// x.size() entries (std::invalid_argument otherwise).
std::string vtp_points(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<VtkScalar>& scalars, const std::vector<VtkVector>& vectors,
                       VtkEncoding encoding = VtkEncoding::ascii);

// One dataset of a .pvd collection: its time, its part (the datasets of one time with distinct
// parts are shown together, as blocks of one dataset), its file relative to the .pvd, and the
// block's name (none when empty).
struct PvdEntry {
  double time = 0;
  int part = 0;
  std::string file, name;
};

std::string pvd_collection(const std::vector<PvdEntry>& entries);
// (time, file) pairs, each part 0 and unnamed.
std::string pvd_collection(const std::vector<std::pair<double, std::string>>& time_file);

// Standard base64 (RFC 4648) with padding; exposed for tests.
std::string base64_encode(const unsigned char* data, std::size_t n);

}  // namespace fvpm
