// The `vfsolve` command line end to end: exit status, messages, files
// written only when complete, the SPEC §3 layout as h5py sees it, and the
// same datasets whatever the thread count.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/scratch_dir.h"
#include "io/result_file.h"

namespace fs = std::filesystem;

namespace {

using vfs::testing::CommandResult;

class Cli : public vfs::testing::ScratchDir {};

const char* kTwoSquares = R"(
surfaces:
  - name: lower
    type: rectangle
    origin: [0, 0, 0]
    u: [1, 0, 0]
    v: [0, 1, 0]
    patches: [2, 2]
  - name: upper
    type: rectangle
    origin: [0, 0, 1]
    u: [0, 1, 0]
    v: [1, 0, 0]
    patches: [2, 2]
)";

TEST_F(Cli, RunWritesTheResultAndSummarises) {
  const std::string scene = write("two.yaml", kTwoSquares);
  const CommandResult r = vfsolve("run " + scene + " -o " + path("out.h5"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("patches 8"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("max reciprocity error"), std::string::npos) << r.output;
  const vfs::ViewFactorResult res = vfs::read_result(path("out.h5"));
  // Aligned unit squares at distance 1 (Howell C-11).
  EXPECT_NEAR(res.surface_view_factors(0, 1), 0.19982489569838738, 1e-6);
  EXPECT_EQ(res.enclosure, 0);
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
}

TEST_F(Cli, H5pyFindsEverySpecDataset) {
  if (std::system("/usr/bin/python3 -c 'import h5py, numpy' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-h5py not installed";
  const std::string scene = std::string(VFSOLVE_SOURCE_DIR) + "/examples/seed_sphere_in_cube.yaml";
  // Obstruction off: the layout is the point here, and the sphere's
  // shadows on the cube's pairs cost minutes (docs/obstruction.md).
  ASSERT_EQ(vfsolve("run " + scene + " -o " + path("cube.h5") + " --quiet --obstruction off").status, 0);
  const std::string cmd = std::string("/usr/bin/python3 ") + VFSOLVE_SOURCE_DIR +
                          "/scripts/check_h5_layout.py " + path("cube.h5") + " > /dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

TEST_F(Cli, BadSceneExits2NamingFileSurfaceAndFieldAndWritesNothing) {
  const std::string scene = write("bad.yaml", R"(
surfaces:
  - name: floor
    type: rectangle
    origin: [0, 0, 0]
    u: [1, 0, 0]
    v: [0, 1, 0]
    colour: red
)");
  const CommandResult r = vfsolve("run " + scene + " -o " + path("out.h5"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("bad.yaml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("floor"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("colour"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("out.h5")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 1);
}

TEST_F(Cli, FailedRunLeavesAnExistingResultUntouched) {
  const std::string good = write("two.yaml", kTwoSquares);
  ASSERT_EQ(vfsolve("run " + good + " -o " + path("out.h5") + " -q").status, 0);
  const auto before = fs::last_write_time(path("out.h5"));
  const auto size = fs::file_size(path("out.h5"));
  const std::string bad = write("bad.yaml", "surfaces:\n  - name: x\n    type: sphere\n    center: [0, 0, 0]\n    radius: -1\n");
  EXPECT_EQ(vfsolve("run " + bad + " -o " + path("out.h5")).status, 2);
  EXPECT_EQ(fs::last_write_time(path("out.h5")), before);
  EXPECT_EQ(fs::file_size(path("out.h5")), size);
}

TEST_F(Cli, MissingSceneAndBadOptionsExit2) {
  const CommandResult missing = vfsolve("run " + path("nope.yaml") + " -o " + path("out.h5"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("nope.yaml"), std::string::npos) << missing.output;
  const std::string scene = write("two.yaml", kTwoSquares);
  for (const std::string opt : {"--tol -1", "--tol abc", "--order 0", "--enforce sometimes",
                                "--threads 0", "--obstruction maybe", "--bogus"}) {
    const CommandResult r = vfsolve("run " + scene + " -o " + path("out.h5") + " " + opt);
    EXPECT_EQ(r.status, 2) << opt << ": " << r.output;
    EXPECT_FALSE(fs::exists(path("out.h5"))) << opt;
  }
  EXPECT_EQ(vfsolve("run " + scene + " -o " + path("no/such/dir/out.h5")).status, 2);
}

TEST_F(Cli, CommandLineOverridesTheSolverBlock) {
  const std::string scene = write("s.yaml", std::string("solver:\n  tolerance: 1.0e-3\n  order: 3\n") + kTwoSquares);
  ASSERT_EQ(vfsolve("run " + scene + " -o " + path("a.h5") + " -q").status, 0);
  EXPECT_EQ(vfs::read_result(path("a.h5")).order, 3);
  ASSERT_EQ(vfsolve("run " + scene + " -o " + path("b.h5") + " -q --order 5 --tol 1e-7").status, 0);
  const vfs::ViewFactorResult b = vfs::read_result(path("b.h5"));
  EXPECT_EQ(b.order, 5);
  EXPECT_DOUBLE_EQ(b.tolerance, 1e-7);
}

TEST_F(Cli, CheckReportsAndFailsAboveTheLimit) {
  const std::string scene = std::string(VFSOLVE_SOURCE_DIR) + "/examples/cube_room.yaml";
  ASSERT_EQ(vfsolve("run " + scene + " -o " + path("room.h5") + " -q").status, 0);
  const CommandResult ok = vfsolve("check " + path("room.h5"));
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("max closure error"), std::string::npos);
  // Closure is enforced to round-off, not to zero: a zero limit fails.
  const CommandResult strict = vfsolve("check " + path("room.h5") + " --max-error 0");
  EXPECT_EQ(strict.status, 1) << strict.output;
  const std::string junk = write("junk.h5", "not hdf5");
  EXPECT_EQ(vfsolve("check " + junk).status, 2);
}

// The unit cube, faces facing inwards, one patch each; wall_x1 flipped
// (facing outwards), so its front side sees nothing.
std::string flipped_cube(const char* enclosure) {
  return std::string("solver:\n  enclosure: ") + enclosure + R"(
surfaces:
  - {name: floor, type: rectangle, origin: [0, 0, 0], u: [1, 0, 0], v: [0, 1, 0]}
  - {name: lid, type: rectangle, origin: [0, 0, 1], u: [0, 1, 0], v: [1, 0, 0]}
  - {name: wall_x0, type: rectangle, origin: [0, 0, 0], u: [0, 1, 0], v: [0, 0, 1]}
  - {name: wall_x1, type: rectangle, origin: [1, 0, 0], u: [0, 0, 1], v: [0, 1, 0], flip: true}
  - {name: wall_y0, type: rectangle, origin: [0, 0, 0], u: [0, 0, 1], v: [1, 0, 0]}
  - {name: wall_y1, type: rectangle, origin: [0, 1, 0], u: [1, 0, 0], v: [0, 0, 1]}
)";
}

TEST_F(Cli, DeclaredEnclosureFarFromClosedIsRefusedNamingTheFace) {
  const std::string scene = write("flipped.yaml", flipped_cube("true"));
  const CommandResult r = vfsolve("run " + scene + " -o " + path("out.h5"));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("declared an enclosure"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'wall_x1' (|1 - sum F| up to 1)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("surface 'wall_x1' front side sees nothing: is `flip` needed?"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(path("out.h5")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 1);

  // The command line declares it too; --force-closure accepts it, with a warning.
  const std::string autoscene = write("auto.yaml", flipped_cube("auto"));
  EXPECT_EQ(vfsolve("run " + autoscene + " -o " + path("out.h5") + " --enclosure true").status, 1);
  const CommandResult forced =
      vfsolve("run " + scene + " -o " + path("forced.h5") + " --force-closure");
  EXPECT_EQ(forced.status, 0) << forced.output;
  EXPECT_NE(forced.output.find("--force-closure"), std::string::npos) << forced.output;
  EXPECT_EQ(vfs::read_result(path("forced.h5")).enclosure, 1);
}

TEST_F(Cli, AutoEnclosureCallsAFlippedCubeOpenAndWarns) {
  const std::string scene = write("flipped.yaml", flipped_cube("auto"));
  const CommandResult r = vfsolve("run " + scene + " -o " + path("out.h5"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("enclosure: open"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("open: rows do not sum to 1 at surfaces wall_x1"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("surface 'wall_x1' front side sees nothing"), std::string::npos)
      << r.output;
  // Only the flipped face is suspected of a reversed normal.
  EXPECT_EQ(r.output.find("surface 'floor' front side"), std::string::npos) << r.output;
  const vfs::ViewFactorResult res = vfs::read_result(path("out.h5"));
  EXPECT_EQ(res.surface_ambient_view_factors[3], 1.0);
}

TEST_F(Cli, OpenSceneReportsAmbientAndClosedCubeEnforcement) {
  const std::string open = write("open.yaml", kTwoSquares);
  const CommandResult r = vfsolve("run " + open + " -o " + path("open.h5"));
  ASSERT_EQ(r.status, 0) << r.output;
  const vfs::ViewFactorResult res = vfs::read_result(path("open.h5"));
  // Each square sends all but the other square's share to the surroundings.
  for (double a : res.surface_ambient_view_factors) EXPECT_NEAR(a, 1 - 0.19982489569838738, 1e-6);
  ASSERT_EQ(res.ambient_view_factors.size(), 8u);
  EXPECT_EQ(vfsolve("check " + path("open.h5")).status, 0);

  const std::string room = std::string(VFSOLVE_SOURCE_DIR) + "/examples/cube_room.yaml";
  const CommandResult c = vfsolve("run " + room + " -o " + path("room.h5"));
  ASSERT_EQ(c.status, 0) << c.output;
  EXPECT_NE(c.output.find("after closure enforcement"), std::string::npos) << c.output;
  const vfs::ViewFactorResult rr = vfs::read_result(path("room.h5"));
  EXPECT_GT(rr.closure_iterations, 0);
  EXPECT_GT(rr.raw_max_closure_error, rr.max_closure_error);
  EXPECT_LT(rr.raw_max_closure_error, 1e-5);
  EXPECT_GT(rr.closure_max_relative_change, 0);
}

// A hand-made open scene of four one-patch surfaces (unit areas) with exactly
// three faults: a → d and d → a disagree (reciprocity), c → c is negative,
// and b's row sums to 1.05 (ambient −0.05).
TEST_F(Cli, CheckNamesEachOffender) {
  vfs::ViewFactorResult r;
  r.surface_names = {"a", "b", "c", "d"};
  r.surface_area = {1, 1, 1, 1};
  r.first_patch = {0, 1, 2, 3};
  r.patch_count = {1, 1, 1, 1};
  r.patch_surface = {0, 1, 2, 3};
  r.patch_area = {1, 1, 1, 1};
  r.patch_centroid = vfs::RowMatrix::Zero(4, 3);
  r.patch_normal = vfs::RowMatrix::Zero(4, 3);
  r.view_factors = vfs::RowMatrix(4, 4);
  r.view_factors << 0.0, 0.3, 0.2, 0.1,  //
      0.3, 0.0, 0.1, 0.65,               //
      0.2, 0.1, -0.01, 0.2,              //
      0.15, 0.65, 0.2, 0.0;
  r.surface_view_factors = r.view_factors;
  r.tolerance = 1e-6;
  r.enclosure = 0;
  vfs::write_result(path("bad.h5"), r);
  const CommandResult c = vfsolve("check " + path("bad.h5"));
  EXPECT_EQ(c.status, 1) << c.output;
  EXPECT_NE(c.output.find("VIOLATION 0 <= F <= 1: 1 offender\n    F[c[0] -> c[0]] = -0.01"),
            std::string::npos)
      << c.output;
  EXPECT_NE(c.output.find("VIOLATION reciprocity (limit 1e-06): 1 offender\n"
                          "    |A F - A F| / min A at a[0] / d[0] = 0.05"),
            std::string::npos)
      << c.output;
  EXPECT_NE(c.output.find("VIOLATION ambient >= 0 (limit 1e-06): 1 offender\n"
                          "    1 - sum F[b[0] -> *] = -0.05"),
            std::string::npos)
      << c.output;

  // Declared an enclosure, the same rows are closure violations, named too.
  r.enclosure = 1;
  vfs::write_result(path("bad_closed.h5"), r);
  const CommandResult e = vfsolve("check " + path("bad_closed.h5"));
  EXPECT_EQ(e.status, 1) << e.output;
  EXPECT_NE(e.output.find("VIOLATION closure of an enclosure"), std::string::npos) << e.output;
  EXPECT_NE(e.output.find("sum F[b[0] -> *] = 1.05"), std::string::npos) << e.output;

  // Not in the layout: exit 2.
  const std::string junk = write("junk.h5", "not hdf5");
  EXPECT_EQ(vfsolve("check " + junk).status, 2);
}

TEST_F(Cli, SameDatasetsForAnyThreadCount) {
  const std::string scene = std::string(VFSOLVE_SOURCE_DIR) + "/examples/seed_sphere_in_cube.yaml";
  // Obstruction off: its thread independence is tested on a cheaper scene
  // (test_obstruction.cpp); the sphere's shadows here cost minutes.
  ASSERT_EQ(vfsolve("run " + scene + " -o " + path("t1.h5") + " -q --threads 1 --obstruction off").status, 0);
  ASSERT_EQ(vfsolve("run " + scene + " -o " + path("t2.h5") + " -q --threads 2 --obstruction off").status, 0);
  const vfs::ViewFactorResult a = vfs::read_result(path("t1.h5"));
  const vfs::ViewFactorResult b = vfs::read_result(path("t2.h5"));
  EXPECT_TRUE(a.view_factors == b.view_factors);
  EXPECT_TRUE(a.error_estimates == b.error_estimates);
  EXPECT_TRUE(a.surface_view_factors == b.surface_view_factors);
}

}  // namespace

namespace {

// The report of `vfsolve validate`: a table per case, every check as CSV, an
// SVG plot; exit 0 when every check is within tolerance with an honest
// estimate. (The full --quick suite runs as Shared/ValidationCase tests.)
TEST_F(Cli, ValidateWritesTableCsvAndPlot) {
  const CommandResult r = vfsolve("validate --quick --case hemisphere --case perp_common --order 4 --csv " +
                                  path("v.csv") + " --plot " + path("v.svg"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("validate: 4 passed, 0 failed"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("seed order 4"), std::string::npos) << r.output;
  std::ifstream csv(path("v.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 1 + 2 * 4);  // header, 4 checks in two modes
  std::ifstream svg(path("v.svg"));
  std::stringstream ss;
  ss << svg.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos);
  EXPECT_NE(ss.str().find("tol 1e-06"), std::string::npos);
}

}  // namespace

namespace {

std::string read_file(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_F(Cli, NanAndVacuousNumbersAreRefusedNamingTheOption) {
  const std::string scene = write("two.yaml", kTwoSquares);
  for (const std::string opt : {"--tol nan", "--tol 0", "--tol 2", "--tol 1e-300", "--drop nan", "--drop -1"}) {
    const CommandResult r = vfsolve("run " + scene + " -o " + path("out.h5") + " " + opt);
    EXPECT_EQ(r.status, 2) << opt << ": " << r.output;
    EXPECT_NE(r.output.find("error: " + opt.substr(0, opt.find(' ')) + ":"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.h5"))) << opt;
  }
  // The scene file's tolerance follows the same rule.
  const std::string nan_scene = write("nan.yaml", std::string("solver:\n  tolerance: 2\n") + kTwoSquares);
  const CommandResult r = vfsolve("run " + nan_scene + " -o " + path("out.h5"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("tolerance"), std::string::npos) << r.output;
}

TEST_F(Cli, AnOutputThatIsAnInputIsRefusedBeforeAnyWork) {
  const std::string scene = write("two.yaml", kTwoSquares);
  const std::string before = read_file(scene);
  for (const std::string out : {scene, dir_.string() + "/./two.yaml"}) {
    const CommandResult r = vfsolve("run " + scene + " -o " + out);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("is the input file"), std::string::npos) << r.output;
  }
  EXPECT_EQ(read_file(scene), before);
  // A mesh the scene reads counts as an input too.
  fs::copy_file(std::string(VFSOLVE_SOURCE_DIR) + "/tests/data/facing_squares.stl", path("m.stl"));
  const std::string mesh_before = read_file(path("m.stl"));
  const std::string mesh_scene = write("m.yaml", "surfaces:\n  - name: m\n    type: mesh\n    file: m.stl\n");
  EXPECT_EQ(vfsolve("run " + mesh_scene + " -o " + path("m.stl")).status, 2);
  EXPECT_EQ(read_file(path("m.stl")), mesh_before);
  // An empty path, a folder: refused up front, with the option named.
  for (const std::string out : {std::string("''"), dir_.string()}) {
    const CommandResult r = vfsolve("run " + scene + " -o " + out);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("error: -o"), std::string::npos) << r.output;
  }
  // export: the result file is its input.
  ASSERT_EQ(vfsolve("run " + scene + " -o " + path("r.h5") + " --quiet").status, 0);
  const std::string result_before = read_file(path("r.h5"));
  EXPECT_EQ(vfsolve("export " + path("r.h5") + " --format csv -o " + path("r.h5")).status, 2);
  EXPECT_EQ(read_file(path("r.h5")), result_before);
  EXPECT_FALSE(fs::exists(path("r.patches.h5")));
}

TEST_F(Cli, AResultOfAView3dFileExportsItsEmissivities) {
  // The unit cube of tests/data with emit 0.5 on every face.
  std::string vs3 = read_file(std::string(VFSOLVE_SOURCE_DIR) + "/tests/data/unit_cube.vs3");
  for (size_t at; (at = vs3.find(" 0.9 ")) != std::string::npos;) vs3.replace(at, 5, " 0.5 ");
  const std::string scene = write("cube.vs3", vs3);
  ASSERT_EQ(vfsolve("run " + scene + " -o " + path("c.h5") + " --quiet").status, 0);
  const CommandResult r = vfsolve("export " + path("c.h5") + " --format view3d -o " + path("c.vf"));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  std::ifstream in(path("c.vf"));
  std::string header;
  std::getline(in, header);
  std::vector<double> values;
  for (double x; in >> x;) values.push_back(x);
  const size_t n = 6;
  ASSERT_EQ(values.size(), n + n * n + n);
  for (size_t k = n + n * n; k < values.size(); ++k) EXPECT_EQ(values[k], 0.5);
}

TEST_F(Cli, ForcedClosureThatNoScalingReachesWritesNothing) {
  // Two facing disks of different size see only each other: d1 d2 S12 would
  // have to be both A1 and A2. The scaling diverged and a NaN reached the writer.
  const std::string scene = write("disks.yaml", R"(
surfaces:
  - {name: d1, type: disk, center: [0, 0, 0], normal: [0, 0, 1], radius: 1, patches: [1, 4]}
  - {name: d2, type: disk, center: [0, 0, 0.5], normal: [0, 0, -1], radius: 2, patches: [1, 4]}
)");
  const CommandResult r = vfsolve("run " + scene + " -o " + path("fc.h5") + " --enclosure true --force-closure");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("closure cannot be enforced"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("fc.h5")));
}
