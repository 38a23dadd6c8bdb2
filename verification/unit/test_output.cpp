// Output files: atomic writes, folder checks, CSV and VTK text.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <iterator>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>

#include "fvpm/output.hpp"
#include "fvpm/vtk.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;
using fvpm::test::slurp;
using fvpm::test::TempDir;

namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("output: atomic write creates, replaces, and leaves no .tmp", "[output]") {
  TempDir d("fvpm_test_atomic");
  const fs::path f = d.path / "a.csv";
  fvpm::write_file_atomic(f, "first\n");
  CHECK(slurp(f) == "first\n");
  fvpm::write_file_atomic(f, "second, longer content\n");
  CHECK(slurp(f) == "second, longer content\n");
  fvpm::write_file_atomic(f, "");
  CHECK(slurp(f).empty());
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(d.path)) entries += e.is_regular_file() ? 1 : 0;
  CHECK(entries == 1);
}

TEST_CASE("output: atomic write failure names the path and the OS error", "[output]") {
  TempDir d("fvpm_test_atomic_fail");
  const fs::path missing = d.path / "no_such_folder" / "a.csv";
  CHECK_THROWS_WITH(fvpm::write_file_atomic(missing, "x"),
                    Catch::Contains(missing.string()) && Catch::Contains(std::strerror(ENOENT)));
  // Rename onto a folder fails after the tmp file was written: the tmp must be removed.
  const fs::path folder = d.path / "target";
  fs::create_directories(folder / "child");
  CHECK_THROWS_WITH(fvpm::write_file_atomic(folder, "x"), Catch::Contains(folder.string()));
  // The folder "target" alone: no temporary left beside it.
  CHECK(std::distance(fs::directory_iterator(d.path), fs::directory_iterator()) == 1);
}

TEST_CASE("output: ensure_output_dir refuses a symbolic link", "[output]") {
  TempDir d("fvpm_test_output_link");
  fs::create_directories(d.path / "real");
  fs::create_directory_symlink(d.path / "real", d.path / "link");
  CHECK_THROWS_WITH(fvpm::ensure_output_dir(d.path / "link"), Catch::Contains("symbolic link"));
}

TEST_CASE("output: temporary names differ per call and name the process", "[output]") {
  const fs::path a = fvpm::temporary_name("x.csv"), b = fvpm::temporary_name("x.csv");
  CHECK(a != b);
  CHECK(a.string().find(".tmp." + std::to_string(::getpid()) + ".") != std::string::npos);
}

TEST_CASE("output: ensure_output_dir creates folders and names the bad one", "[output]") {
  TempDir d("fvpm_test_outdir");
  const fs::path nested = d.path / "a" / "b";
  fvpm::ensure_output_dir(nested);
  CHECK(fs::is_directory(nested));
  CHECK(fs::is_empty(nested));  // the write probe is cleaned up
  fvpm::ensure_output_dir(nested);  // existing is fine

  // Root passes permission bits, so make the folder impossible: its parent is a file.
  const fs::path file = d.path / "plain_file";
  std::ofstream(file) << "x";
  const fs::path under_file = file / "out";
  CHECK_THROWS_WITH(fvpm::ensure_output_dir(under_file),
                    Catch::Contains("'" + under_file.string() + "'"));
  CHECK_THROWS_WITH(fvpm::ensure_output_dir(file), Catch::Contains("not a folder"));
}

TEST_CASE("output: CSV table has comments, header, %.17g rows and footers", "[output]") {
  fvpm::CsvTable t;
  t.comment("fvpm_version: 0.1.0").comment("scene_hash: abc");
  t.column("i", fvpm::CsvTable::Kind::integer).column("x").column("flag", fvpm::CsvTable::Kind::integer);
  t.row({0, 0.1, 1});
  t.row({1, 1.0 / 3.0, 0});
  t.row({2, 2e-5, 1});
  t.footer("total: 3");
  CHECK(t.rows() == 3);
  CHECK(t.columns() == 3);
  const std::string s = t.str();
  CHECK(s ==
        "# fvpm_version: 0.1.0\n"
        "# scene_hash: abc\n"
        "i,x,flag\n"
        "0,0.10000000000000001,1\n"
        "1,0.33333333333333331,0\n"
        "2,2.0000000000000002e-05,1\n"
        "# total: 3\n");
  // %.17g reads back bit for bit.
  CHECK(std::stod("0.33333333333333331") == 1.0 / 3.0);
  CHECK_THROWS_AS(t.row({1, 2}), std::invalid_argument);
  CHECK_THROWS_AS(t.row({1.5, 2, 0}), std::invalid_argument);
  CHECK(t.head() == "# fvpm_version: 0.1.0\n# scene_hash: abc\ni,x,flag\n");
  CHECK(t.format_row({7, 0.5, 1}) == "7,0.5,1\n");
  fvpm::CsvTable r({"a", "b"});
  r.row({1, 2});
  CHECK(r.str() == "a,b\n1,2\n");
}

TEST_CASE("vtk: point cloud has NumberOfPoints, the arrays and one vertex per point", "[vtk]") {
  const std::vector<double> x{0.0, 1.0, 2.5}, y{0.0, -1.0, 0.25}, p{1.0, 2.0, 3.0}, ux{0.1, 0.2, 0.3},
      uy{-0.1, -0.2, -0.3};
  const std::string s = fvpm::vtp_points(x, y, {{"pressure", &p}}, {{"velocity", {&ux, &uy}}});
  CHECK(s.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"", 0) == 0);
  CHECK(s.find("NumberOfPoints=\"3\"") != std::string::npos);
  CHECK(s.find("NumberOfVerts=\"3\"") != std::string::npos);
  CHECK(s.find("<DataArray type=\"Float64\" Name=\"pressure\" format=\"ascii\">\n          1 2 3\n") !=
        std::string::npos);
  CHECK(s.find("Name=\"velocity\" NumberOfComponents=\"3\"") != std::string::npos);
  CHECK(s.find("          0.1 -0.1 0\n          0.2 -0.2 0\n") != std::string::npos);
  CHECK(s.find("          2.5 0.25 0\n") != std::string::npos);
  CHECK(s.find("Name=\"connectivity\" format=\"ascii\">\n          0 1 2\n") != std::string::npos);
  CHECK(s.find("Name=\"offsets\" format=\"ascii\">\n          1 2 3\n") != std::string::npos);
  // Balanced elements.
  CHECK(count(s, "<DataArray") == count(s, "</DataArray>"));
  CHECK(count(s, "<DataArray") == 5);
  CHECK(s.find("</VTKFile>\n") == s.size() - 11);

  const std::vector<double> short_p{1.0};
  CHECK_THROWS_AS(fvpm::vtp_points(x, y, {{"p", &short_p}}, {}), std::invalid_argument);
}

TEST_CASE("vtk: base64 encoding matches RFC 4648 and keeps nan", "[vtk]") {
  auto enc = [](const std::string& s) {
    return fvpm::base64_encode(reinterpret_cast<const unsigned char*>(s.data()), s.size());
  };
  CHECK(enc("") == "");
  CHECK(enc("f") == "Zg==");
  CHECK(enc("fo") == "Zm8=");
  CHECK(enc("foo") == "Zm9v");
  CHECK(enc("foobar") == "Zm9vYmFy");
  const std::vector<double> x{0.0}, y{0.0}, p{std::numeric_limits<double>::quiet_NaN()};
  const std::string s = fvpm::vtp_points(x, y, {{"p", &p}}, {}, fvpm::VtkEncoding::base64);
  CHECK(s.find("format=\"binary\"") != std::string::npos);
  CHECK(s.find("nan") == std::string::npos);
  // One double: header 8 (as UInt64) -> "CAAAAAAAAAA=", then the 8 data bytes.
  CHECK(s.find("CAAAAAAAAAA=") != std::string::npos);
}

TEST_CASE("vtk: pvd collection lists the snapshots in time", "[vtk]") {
  const std::string s = fvpm::pvd_collection({{0.0, "snap_0000.vtp"}, {0.125, "snap_0001.vtp"}});
  CHECK(s.find("<VTKFile type=\"Collection\"") != std::string::npos);
  CHECK(s.find("<DataSet timestep=\"0\" group=\"\" part=\"0\" file=\"snap_0000.vtp\"/>") != std::string::npos);
  CHECK(s.find("<DataSet timestep=\"0.125\" group=\"\" part=\"0\" file=\"snap_0001.vtp\"/>") != std::string::npos);
  CHECK(fvpm::pvd_collection({{1.0, "a&b.vtp"}}).find("file=\"a&amp;b.vtp\"") != std::string::npos);
}
