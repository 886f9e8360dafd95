// StorageTable: OpenSim storage files round-trip bit-exactly; malformed files are rejected
// with file and line.
#include "emusim/foundation/Error.h"
#include "emusim/foundation/StorageTable.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

using emusim::StorageTable;

TEST_CASE("storage file: write then read returns the same numbers to the last bit") {
  StorageTable t;
  t.name = "Inverse Dynamics";
  t.labels = {"time", "a_moment", "b_force"};
  t.rows = {{0.0, 1.0 / 3.0, -2.5e-17}, {0.01, M_PI, 6.02214076e23}};
  t.description = {"a free description line"};
  const std::string path = "humanmodel_test_roundtrip.sto";
  t.writeFile(path);
  const StorageTable r = StorageTable::readFile(path);
  CHECK(r.name == "Inverse Dynamics");
  CHECK(r.labels == t.labels);
  CHECK(r.rows == t.rows);  // %.17g round-trips doubles exactly
  CHECK(r.inDegreesGiven);
  CHECK_FALSE(r.inDegrees);
  CHECK(r.description == t.description);
  std::remove(path.c_str());
}

TEST_CASE("storage file errors name the file and line") {
  CHECK_THROWS_WITH(StorageTable::parse("x\nversion=1\ntime\ta\n0\t1\n", "s.sto"),
                    Catch::Contains("s.sto") && Catch::Contains("endheader"));
  CHECK_THROWS_WITH(StorageTable::parse("x\nendheader\ntime\ta\n0\t1\n0.1\n", "s.sto"),
                    Catch::Contains("s.sto:5") && Catch::Contains("1 values"));
  CHECK_THROWS_WITH(StorageTable::parse("x\nendheader\ntime\ta\n0\tnan\n", "s.sto"),
                    Catch::Contains("s.sto:4") && Catch::Contains("'a'"));
  CHECK_THROWS_WITH(StorageTable::parse("x\nnRows=3\nendheader\ntime\ta\n0\t1\n", "s.sto"),
                    Catch::Contains("nRows=3"));
  CHECK_THROWS_WITH(StorageTable::parse("x\nendheader\nt\ta\n0\t1\n", "s.sto"),
                    Catch::Contains("starting with 'time'"));
  CHECK_THROWS_WITH(StorageTable().writeFile("/nonexistent-dir/x.sto"),
                    Catch::Contains("/nonexistent-dir/x.sto"));
}
