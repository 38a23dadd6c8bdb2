// CSV particle clouds: good files and one-line errors with the line number.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "fvpm/cloud_io.hpp"

namespace {

fvpm::Cloud read(const std::string& text) {
  std::istringstream in(text);
  return fvpm::read_cloud_csv(in, "cloud.csv");
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const fvpm::CloudError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("cloud_io: a good file, columns in any order, comments and extras ignored", "[cloud_io]") {
  const auto c = read("# made by hand\nR, x ,y,extra\n0.5,1,2,9\n\n  0.25 , -1.5e-3, +3 ,x\r\n# end\n");
  REQUIRE(c.size() == 2);
  CHECK(c.x == std::vector<double>{1.0, -1.5e-3});
  CHECK(c.y == std::vector<double>{2.0, 3.0});
  CHECK(c.R == std::vector<double>{0.5, 0.25});
  // %.17g values read back exactly.
  CHECK(read("x,y,R\n0.10000000000000001,0.33333333333333331,1\n").y[0] == 1.0 / 3.0);
}

TEST_CASE("cloud_io: bad content gives one line naming file and line", "[cloud_io]") {
  CHECK(error_of("x,y\n1,2\n") == "cloud.csv:1: missing column 'R' (header: x,y)");
  CHECK(error_of("x,y,R\n1,2,0.5\n1,abc,0.5\n") == "cloud.csv:3: column 'y' = 'abc': not a number");
  CHECK(error_of("x,y,R\n1,2,\n") == "cloud.csv:2: column 'R' = '': not a number");
  CHECK(error_of("x,y,R\n1,2,0\n") == "cloud.csv:2: column 'R' = 0: must be > 0");
  CHECK(error_of("x,y,R\n1,2,-0.5\n") == "cloud.csv:2: column 'R' = -0.5: must be > 0");
  CHECK(error_of("x,y,R\nnan,2,0.5\n") == "cloud.csv:2: column 'x' = nan: must be finite and within +-1e100");
  CHECK(error_of("x,y,R\n1,inf,0.5\n") == "cloud.csv:2: column 'y' = inf: must be finite and within +-1e100");
  CHECK(error_of("x,y,R\n1,2\n") == "cloud.csv:2: 2 fields, the header has 3");
  CHECK(error_of("x,y,R,x\n1,2,3,4\n") == "cloud.csv:1: column 'x' appears twice in the header");
  CHECK(error_of("# only comments\n") == "cloud.csv: no header line (expected columns x,y,R)");
  CHECK(error_of("x,y,R\n") == "cloud.csv: no particles after the header");
}

TEST_CASE("cloud_io: an unreadable file is an I/O error, not a content error", "[cloud_io]") {
  try {
    fvpm::load_cloud_csv("/nonexistent/cloud.csv");
    FAIL("no error");
  } catch (const fvpm::CloudError&) {
    FAIL("content error for a missing file");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("/nonexistent/cloud.csv") != std::string::npos);
  }
}
