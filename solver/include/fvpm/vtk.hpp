#pragma once
// VTK XML writers for ParaView, by hand (libvtk is far too heavy): particles as a PolyData
// point cloud with one vertex cell per point, and a .pvd collection of snapshots in time.
// Both return the file text; write it with write_file_atomic.
#include <string>
#include <utility>
#include <vector>

namespace fvpm {

// ascii: readable, exact (shortest round-trip digits), but VTK's ASCII reader rejects nan/inf.
// base64: VTK "binary" inline data (UInt64 header, little endian), exact and keeps nan/inf.
enum class VtkEncoding { ascii, base64 };

using VtkScalar = std::pair<std::string, const std::vector<double>*>;
using VtkVector = std::pair<std::string, std::pair<const std::vector<double>*, const std::vector<double>*>>;

// Points (x, y, 0) as Verts, with PointData: each scalar a Float64 array, each vector (x and
// y components) a 3-component Float64 array with z = 0. Every array must have x.size()
// entries (std::invalid_argument otherwise).
std::string vtp_points(const std::vector<double>& x, const std::vector<double>& y,
                       const std::vector<VtkScalar>& scalars, const std::vector<VtkVector>& vectors,
                       VtkEncoding encoding = VtkEncoding::ascii);

// A .pvd collection: (time, file) pairs, file paths relative to the .pvd.
std::string pvd_collection(const std::vector<std::pair<double, std::string>>& time_file);

// Standard base64 (RFC 4648) with padding; exposed for tests.
std::string base64_encode(const unsigned char* data, std::size_t n);

}  // namespace fvpm
