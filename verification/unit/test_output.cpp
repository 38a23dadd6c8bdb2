// Output files: atomic writes, folder checks, a fresh run's clean-up of a used folder, CSV and
// VTK text, and the snapshot files of a run (particles, body, walls) listed in run.pvd.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fvpm/output.hpp"
#include "fvpm/scene.hpp"
#include "fvpm/simulation.hpp"
#include "fvpm/vtk.hpp"
#include "test_files.hpp"
#include "test_runs.hpp"

namespace fs = std::filesystem;
using fvpm::test::run_into;
using fvpm::test::slurp;
using fvpm::test::TempDir;

namespace {

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

std::vector<unsigned char> base64_decode(const std::string& text) {
  const std::string tbl = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    const auto k = tbl.find(c);
    if (k == std::string::npos) continue;  // '=' padding
    acc = (acc << 6) | static_cast<std::uint32_t>(k);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((acc >> bits) & 0xff));
    }
  }
  return out;
}

// The Float64 values of the binary (base64) array `name` of a .vtp text: after the 12-character
// base64 run of the UInt64 byte count, the data's own run.
std::vector<double> binary_array(const std::string& vtp, const std::string& name) {
  const auto at = vtp.find("Name=\"" + name + "\"");
  REQUIRE(at != std::string::npos);
  auto begin = vtp.find('>', at) + 1;
  while (vtp[begin] == '\n' || vtp[begin] == ' ') ++begin;
  const std::string run = vtp.substr(begin, vtp.find('\n', begin) - begin);
  const std::vector<unsigned char> bytes = base64_decode(run.substr(12));
  std::vector<double> v(bytes.size() / sizeof(double));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));
  REQUIRE(base64_decode(run.substr(0, 12)).size() == 8);
  return v;
}

std::vector<std::string> folder_names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

bool has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// A small square drop on a wall below a static disc, one .vtp snapshot per step.
fvpm::Scene drop_under_disc(long max_steps) {
  return fvpm::parse_scene(R"(
[run]
t_end = 1.0
max_steps = )" + std::to_string(max_steps) + R"(
[drop]
L_over_dx = 6
on_wall = 0
[[wall]]
normal_y = 1.0
[body]
radius = 0.2
centre_y = 1.6
[output]
snapshots = 1000
progress = false
)",
                           "drop_under_disc.toml");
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
  // Balanced elements: the two arrays, the points, and the vertex and (empty) line cells.
  CHECK(count(s, "<DataArray") == count(s, "</DataArray>"));
  CHECK(count(s, "<DataArray") == 7);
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

TEST_CASE("vtk: polydata has field data, typed arrays, polylines and cell data", "[vtk]") {
  fvpm::VtkPolyData pd;
  pd.points = fvpm::vtk_xy0({0.0, 1.0, 1.0, 0.0}, {0.0, 0.0, 1.0, 1.0});
  pd.add_vertex(0);
  pd.add_line({0, 1, 2, 3, 0});
  pd.point_data.push_back({"id", 1, std::vector<std::int64_t>{0, 1, 2, 3}});
  pd.point_data.push_back({"flag", 1, std::vector<std::int32_t>{0, 1, 1, 0}});
  pd.cell_data.push_back({"kind", 1, std::vector<std::int32_t>{7, 8}});  // the vertex, then the line
  pd.field_data.push_back({"TIME", 1, std::vector<double>{0.25}});
  pd.field_data.push_back({"CYCLE", 1, std::vector<std::int64_t>{12}});
  CHECK(pd.n_points() == 4);
  CHECK(pd.n_cells() == 2);
  const std::string s = fvpm::vtp_polydata(pd);
  CHECK(s.find("NumberOfPoints=\"4\" NumberOfVerts=\"1\" NumberOfLines=\"1\"") != std::string::npos);
  // Field data sits before the piece and states its tuple count.
  CHECK(s.find("<FieldData>") < s.find("<Piece"));
  CHECK(s.find("<DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" format=\"ascii\">\n          0.25\n") !=
        std::string::npos);
  CHECK(s.find("<DataArray type=\"Int64\" Name=\"CYCLE\" NumberOfTuples=\"1\"") != std::string::npos);
  CHECK(s.find("<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n          0 1 2 3\n") != std::string::npos);
  CHECK(s.find("<DataArray type=\"Int32\" Name=\"flag\"") != std::string::npos);
  CHECK(s.find("<CellData>\n        <DataArray type=\"Int32\" Name=\"kind\" format=\"ascii\">\n          7 8\n") !=
        std::string::npos);
  const auto lines = s.find("<Lines>");
  REQUIRE(lines != std::string::npos);
  CHECK(s.find("Name=\"connectivity\" format=\"ascii\">\n          0 1 2 3 0\n", lines) != std::string::npos);
  CHECK(s.find("Name=\"offsets\" format=\"ascii\">\n          5\n", lines) != std::string::npos);
  CHECK(count(s, "<DataArray") == count(s, "</DataArray>"));

  // Every count is checked.
  auto refused = [](fvpm::VtkPolyData bad) { CHECK_THROWS_AS(fvpm::vtp_polydata(bad), std::invalid_argument); };
  fvpm::VtkPolyData bad = pd;
  bad.point_data.push_back({"short", 1, std::vector<double>{1.0}});
  refused(bad);
  bad = pd;
  bad.cell_data.push_back({"one", 1, std::vector<double>{1.0}});  // two cells
  refused(bad);
  bad = pd;
  bad.field_data.push_back({"empty", 1, std::vector<double>{}});
  refused(bad);
  bad = pd;
  bad.add_line({2, 4});  // no point 4
  refused(bad);
  bad = pd;
  bad.points.pop_back();
  refused(bad);
  bad = pd;
  bad.point_data.push_back({"v", 3, std::vector<double>{1.0, 2.0}});  // not whole tuples
  refused(bad);
}

TEST_CASE("vtk: pvd collection gives each part of a time its own part and name", "[vtk]") {
  const std::string s = fvpm::pvd_collection(std::vector<fvpm::PvdEntry>{
      {0.5, 0, "snap_00001.vtp", "particles"}, {0.5, 1, "snap_00001_body.vtp", "body"}, {0.5, 2, "w.vtp", ""}});
  CHECK(s.find("<DataSet timestep=\"0.5\" group=\"\" part=\"0\" file=\"snap_00001.vtp\" name=\"particles\"/>") !=
        std::string::npos);
  CHECK(s.find("<DataSet timestep=\"0.5\" group=\"\" part=\"1\" file=\"snap_00001_body.vtp\" name=\"body\"/>") !=
        std::string::npos);
  CHECK(s.find("<DataSet timestep=\"0.5\" group=\"\" part=\"2\" file=\"w.vtp\"/>") != std::string::npos);
  // The timestep reads back as the same double (the files' TIME).
  const double t = 0.1 + 0.2;
  const std::string u = fvpm::pvd_collection(std::vector<fvpm::PvdEntry>{{t, 0, "a.vtp", ""}});
  const auto at = u.find("timestep=\"") + 10;
  CHECK(std::stod(u.substr(at, u.find('"', at) - at)) == t);
}

TEST_CASE("output: the files of a previous run are named exactly", "[output]") {
  for (const char* name : {"snap_00000.vtp", "snap_00042_body.vtp", "snap_00042_walls.vtp", "snap_00007.csv",
                           "snap_123456.vtp", "run.pvd", "unstable.vtp", "checkpoint.bin", "history.csv", "final.csv",
                           "summary.json"})
    CHECK(fvpm::is_previous_run_file(name));
  for (const char* name : {"snap_0001.vtp", "snap_mine.vtp", "snap_00001.vtp.bak", "snap_00001_walls.csv",
                           "snap_00001_other.vtp", "snap_.vtp", "history.csv.old", "scene.toml", ".fvpm.lock", "notes.txt", "run.pvd.tmp.12.0", "checkpoint.bin.old",
                           "Snap_00001.vtp"})
    CHECK_FALSE(fvpm::is_previous_run_file(name));
}

TEST_CASE("output: remove_previous_run_files removes those files and nothing else", "[output]") {
  TempDir d("fvpm_test_previous_run");
  for (const char* name : {"snap_00003.vtp", "snap_00003_body.vtp", "snap_00003_walls.vtp", "snap_00003.csv",
                           "run.pvd", "unstable.vtp", "checkpoint.bin", "notes.txt", "snap_mine.vtp", "history.csv"})
    std::ofstream(d.path / name) << "x";
  fs::create_directory(d.path / "snap_00009.vtp");  // a folder, whatever its name
  std::ofstream(d.path / "elsewhere.vtp") << "keep";
  fs::create_symlink(d.path / "elsewhere.vtp", d.path / "snap_00010.vtp");  // a link, not a file fvpm wrote
  const std::vector<std::string> removed = fvpm::remove_previous_run_files(d.path);
  CHECK(removed == std::vector<std::string>{"checkpoint.bin", "history.csv", "run.pvd", "snap_00003.csv",
                                            "snap_00003.vtp", "snap_00003_body.vtp", "snap_00003_walls.vtp",
                                            "unstable.vtp"});
  CHECK(folder_names(d.path) ==
        std::vector<std::string>{"elsewhere.vtp", "notes.txt", "snap_00009.vtp", "snap_00010.vtp", "snap_mine.vtp"});
  CHECK(fvpm::test::slurp(d.path / "elsewhere.vtp") == "keep");
  CHECK(fvpm::remove_previous_run_files(d.path).empty());
}

TEST_CASE("run: snapshots hold the particles, the body and the walls, listed as parts in run.pvd", "[output][vtk]") {
  TempDir d("fvpm_test_snapshot_parts");
  const fvpm::RunResult r = run_into(drop_under_disc(2), d.path);
  REQUIRE(r.steps == 2);
  const std::vector<std::string> names = folder_names(d.path);
  for (const char* f : {"snap_00000.vtp", "snap_00000_body.vtp", "snap_00000_walls.vtp", "snap_00002.vtp",
                        "snap_00002_body.vtp", "snap_00002_walls.vtp", "run.pvd"})
    CHECK(has(names, f));
  CHECK_FALSE(has(names, "snap_00003.vtp"));
  const std::string pvd = fvpm::test::slurp(d.path / "run.pvd");
  CHECK(count(pvd, "<DataSet") == 9);
  CHECK(pvd.find("timestep=\"0\" group=\"\" part=\"1\" file=\"snap_00000_body.vtp\" name=\"body\"") !=
        std::string::npos);
  CHECK(pvd.find("timestep=\"0\" group=\"\" part=\"2\" file=\"snap_00000_walls.vtp\" name=\"walls\"") !=
        std::string::npos);

  const std::string particles = fvpm::test::slurp(d.path / "snap_00002.vtp");
  for (const char* a : {"Name=\"id\"", "Name=\"support_radius\"", "Name=\"mass\"", "Name=\"volume\"",
                        "Name=\"density\"", "Name=\"pressure\"", "Name=\"free_surface\"", "Name=\"TIME\"",
                        "Name=\"CYCLE\"", "Name=\"TimeValue\""})
    CHECK(particles.find(a) != std::string::npos);
  CHECK(particles.find("Name=\"velocity\" NumberOfComponents=\"3\"") != std::string::npos);
  const std::vector<double> R = binary_array(particles, "support_radius");
  REQUIRE(R.size() == static_cast<std::size_t>(r.state.size()));
  CHECK(R == r.state.R);
  CHECK(binary_array(particles, "TIME") == std::vector<double>{r.t_final});

  // The disc: a closed circle of radius 0.2 about its centre.
  const std::string body = fvpm::test::slurp(d.path / "snap_00002_body.vtp");
  CHECK(body.find("NumberOfLines=\"1\"") != std::string::npos);
  const std::vector<double> bp = binary_array(body, "Points");
  REQUIRE(bp.size() == 3 * 128);
  for (std::size_t k = 0; k < bp.size(); k += 3) CHECK(std::hypot(bp[k], bp[k + 1] - 1.6) == Approx(0.2));

  // The wall y = 0: one segment along it, past the drop's ends (x = -0.5, 0.5) on both sides.
  const std::string walls = fvpm::test::slurp(d.path / "snap_00002_walls.vtp");
  CHECK(walls.find("NumberOfLines=\"1\"") != std::string::npos);
  const std::vector<double> wp = binary_array(walls, "Points");
  REQUIRE(wp.size() == 6);
  CHECK(wp[1] == 0.0);
  CHECK(wp[4] == 0.0);
  CHECK(std::min(wp[0], wp[3]) < -0.6);
  CHECK(std::max(wp[0], wp[3]) > 0.6);
}

TEST_CASE("run: a fresh run removes a previous run's files, a restart keeps them", "[output]") {
  TempDir d("fvpm_test_rerun");
  run_into(drop_under_disc(5), d.path);  // snap_00000 .. snap_00005
  CHECK(has(folder_names(d.path), "snap_00005_walls.vtp"));
  std::ofstream(d.path / "notes.txt") << "mine";
  std::ofstream(d.path / "unstable.vtp") << "x";
  std::ofstream(d.path / "checkpoint.bin") << "x";
  std::ofstream(d.path / "snap_00007.csv") << "x";

  // Fewer steps into the same folder: only this run's snapshots remain, and the user's file.
  run_into(drop_under_disc(2), d.path);
  std::vector<std::string> names = folder_names(d.path);
  CHECK(has(names, "snap_00002.vtp"));
  CHECK(has(names, "notes.txt"));
  for (const char* gone : {"snap_00003.vtp", "snap_00003_body.vtp", "snap_00005_walls.vtp", "unstable.vtp",
                           "checkpoint.bin", "snap_00007.csv"})
    CHECK_FALSE(has(names, gone));
  CHECK(count(fvpm::test::slurp(d.path / "run.pvd"), "<DataSet") == 9);

  // A run stopped at step 3 with a checkpoint, continued into the same folder: nothing is removed,
  // and run.pvd lists the snapshots of both parts.
  run_into(drop_under_disc(5), d.path, 3);
  REQUIRE(fs::exists(d.path / "checkpoint.bin"));
  std::ofstream(d.path / "snap_00009.vtp") << "x";
  const fvpm::RunResult r = run_into(drop_under_disc(5), d.path, -1, d.path / "checkpoint.bin");
  CHECK(r.first_step == 3);
  names = folder_names(d.path);
  for (const char* kept : {"snap_00009.vtp", "checkpoint.bin", "snap_00000.vtp", "snap_00005_body.vtp", "notes.txt"})
    CHECK(has(names, kept));
  CHECK(count(fvpm::test::slurp(d.path / "run.pvd"), "<DataSet") == 18);
}
