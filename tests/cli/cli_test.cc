// Bad input to the command-line programs (issue 7, part 2): symmat_eval and symmat_optimize are
// run as a user runs them, on broken mesh files, bad flags and unwritable outputs. Every case
// must end with a non-zero exit (not a signal), a message naming the file and line, the element
// or the flag at fault, and no output file (complete or partial, or a temporary) left behind.
//
// The binaries' paths come from CMake ($<TARGET_FILE:...>); every case runs in a fresh folder.
#include <dirent.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/scoped_temp_dir.h"

namespace {

const std::string kEval = SYMMAT_EVAL_BIN;
const std::string kOptimize = SYMMAT_OPTIMIZE_BIN;
const std::string kScenes = SYMMAT_SCENES_DIR;

// Flags that make symmat_optimize quick on the 1k cuboid.
const std::string kQuick =
    " --num_forces=4 --num_probe_loads=0 --num_held_out=0 --max_iterations=2 --progress=false";

struct RunResult {
  int exit_code = -1;     // the program's exit status, -1 if it did not exit normally
  bool signaled = false;  // killed by a signal (a crash, an abort)
  std::string output;     // stdout and stderr
};

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

RunResult RunProgram(const std::string& binary, const std::string& args) {
  RunResult result;
  const std::string command = Quote(binary) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "popen failed: " << command;
    return result;
  }
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  // popen runs the command through /bin/sh, which reports a signal as 128 + n.
  result.signaled = WIFSIGNALED(status) || result.exit_code > 128;
  return result;
}

std::set<std::string> ListDirectory(const std::string& dir) {
  std::set<std::string> names;
  if (DIR* d = opendir(dir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string name = e->d_name;
      if (name != "." && name != "..") names.insert(name);
    }
    closedir(d);
  }
  return names;
}

void WriteFile(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary);
  out << contents;
  ASSERT_TRUE(out.good()) << path;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A Medit mesh of the box [-1,1] x [-0.25,0.25]^2, nx x 1 x 1 cubes of 6 tets each (Kuhn split
// along the main diagonal): its boundary is symmetric about x = 0, so it is a valid scene with
// the mirror x = 0 and the slab |x| <= 0.3 (nx even puts a layer of nodes on the plane).
std::string BoxMedit(int nx = 4) {
  std::ostringstream s;
  s.precision(17);
  const int px = nx + 1;
  auto id = [px](int i, int j, int k) { return 1 + i + px * (j + 2 * k); };
  s << "MeshVersionFormatted 2\nDimension 3\nVertices\n" << 4 * px << "\n";
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < px; ++i)
        s << -1.0 + 2.0 * i / nx << " " << -0.25 + 0.5 * j << " " << -0.25 + 0.5 * k << " 0\n";
  static const int kPermutations[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                          {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  s << "Tetrahedra\n" << 6 * nx << "\n";
  for (int i = 0; i < nx; ++i)
    for (const auto& perm : kPermutations) {
      int c[3] = {0, 0, 0};
      s << id(i, 0, 0);
      for (int a = 0; a < 3; ++a) {
        c[perm[a]] = 1;
        s << " " << id(i + c[0], c[1], c[2]);
      }
      s << " 0\n";
    }
  s << "End\n";
  return s.str();
}

// Replaces the first occurrence of `from` (which must occur) in `text`.
std::string ReplaceOnce(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_FALSE(dir_.empty()); }

  std::string Path(const std::string& name) const { return dir_ + "/" + name; }
  // The output flags of every failing case: both point into the test's folder.
  std::string Outputs() const {
    return " --output=" + Quote(Path("out.vtu")) + " --report=" + Quote(Path("out.json"));
  }
  std::string BoxScene(const std::string& mesh_file) const {
    return "--mesh=" + Quote(Path(mesh_file)) +
           " --symmetry=reflection:0,0,0:1,0,0 --fix=slab:0,0,0:1,0,0:0.3";
  }
  std::string Cuboid() const { return "--scene=" + Quote(kScenes + "/cuboid_1k.json"); }

  // Runs `binary args` + the output flags, expects a clean failure whose output contains every
  // one of `expected`, and that the folder holds exactly what it held before.
  void ExpectFailure(const std::string& binary, const std::string& args,
                     const std::vector<std::string>& expected) {
    const std::set<std::string> before = ListDirectory(dir_);
    const RunResult r = RunProgram(binary, args + Outputs());
    SCOPED_TRACE(binary.substr(binary.rfind('/') + 1) + " " + args);
    EXPECT_FALSE(r.signaled) << "crashed:\n" << r.output;
    EXPECT_EQ(r.exit_code, 1) << r.output;
    std::string lower = r.output;
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    EXPECT_NE(lower.find("error"), std::string::npos) << r.output;
    for (const std::string& text : expected) {
      EXPECT_NE(r.output.find(text), std::string::npos) << "message lacks '" << text << "':\n"
                                                        << r.output;
    }
    EXPECT_EQ(ListDirectory(dir_), before) << "files were left behind:\n" << r.output;
  }

  const symmat::testing::ScopedTempDir temp_{"cli_test"};
  const std::string dir_ = temp_.path();
};

// --- A control: the good box scene runs and writes both outputs, and nothing else. ----------

TEST_F(CliTest, TheGoodBoxSceneRunsAndLeavesOnlyItsOutputs) {
  WriteFile(Path("box.mesh"), BoxMedit());
  const RunResult r = RunProgram(kEval, BoxScene("box.mesh") + " --load=all" + Outputs());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(ListDirectory(dir_), (std::set<std::string>{"box.mesh", "out.json", "out.vtu"}))
      << r.output;
}

// Every load reports the asymmetric part of its resultant and the l2_rel without it. A downward
// load has no force across the mirror plane (only its moment about the plane's normal can be
// asymmetric); the outward pull on an asymmetric mesh has both.
TEST_F(CliTest, TheEvaluationReportsEachLoadsResultantAsymmetry) {
  const RunResult r =
      RunProgram(kEval, Cuboid() + " --load=down_ends,outward --report=" + Quote(Path("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resultant on the free nodes: asymmetric part"), std::string::npos)
      << r.output;
  const nlohmann::json loads = nlohmann::json::parse(ReadFile(Path("r.json")))["loads"];
  EXPECT_EQ(loads["down_ends"]["resultant_force_asymmetry"].get<double>(), 0.0);
  EXPECT_GT(loads["down_ends"]["resultant_moment_asymmetry"].get<double>(), 0.0);
  EXPECT_GT(loads["outward"]["resultant_force_asymmetry"].get<double>(), 0.0);
  for (const char* name : {"down_ends", "outward"}) {
    EXPECT_LT(loads[name]["resultant_force_asymmetry"].get<double>(), 0.1) << name;
    EXPECT_LT(loads[name]["resultant_moment_asymmetry"].get<double>(), 0.1) << name;
    const double balanced = loads[name]["l2_rel_balanced"].get<double>();
    EXPECT_GT(balanced, 0.0) << name;
    EXPECT_LT(balanced, 1.0) << name;
  }
}

// --- Broken mesh files. ------------------------------------------------------------------------

TEST_F(CliTest, AMalformedMeshIsRejectedNamingTheFileAndLine) {
  // Line 6 is the second vertex.
  WriteFile(Path("bad.mesh"), ReplaceOnce(BoxMedit(), "\n-0.5 -0.25", "\n-0.5 oops"));
  ExpectFailure(kEval, BoxScene("bad.mesh"), {"--mesh", "bad.mesh:6:"});
  ExpectFailure(kOptimize, BoxScene("bad.mesh") + kQuick, {"--mesh", "bad.mesh:6:"});
}

TEST_F(CliTest, ATruncatedMeshIsRejectedNamingTheFileAndLine) {
  const std::string good = BoxMedit();
  WriteFile(Path("cut.mesh"), good.substr(0, good.find("Tetrahedra") + 20));
  ExpectFailure(kEval, BoxScene("cut.mesh"), {"--mesh", "cut.mesh:"});
  const std::string msh = ReadFile(kScenes + "/cuboid_1k.msh");
  WriteFile(Path("cut.msh"), msh.substr(0, msh.size() / 2));
  ExpectFailure(kEval, BoxScene("cut.msh"), {"--mesh", "cut.msh:"});
}

TEST_F(CliTest, BinaryGarbageIsRejectedWithoutACrash) {
  std::mt19937 rng(7);
  for (const char* name : {"garbage.msh", "garbage.mesh", "garbage.vtu", "garbage.node"}) {
    std::string bytes(4096, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    WriteFile(Path(name), bytes);
    if (std::string(name) == "garbage.node") WriteFile(Path("garbage.ele"), bytes);
    ExpectFailure(kEval, BoxScene(name), {"--mesh", name});
  }
  // Gmsh binary header followed by garbage.
  std::string bytes = "$MeshFormat\n4.1 1 8\n";
  const int one = 1;
  bytes.append(reinterpret_cast<const char*>(&one), sizeof(one));
  bytes += "\n$EndMeshFormat\n$Nodes\n";
  for (int i = 0; i < 512; ++i) bytes += static_cast<char>(rng());
  WriteFile(Path("garbage_binary.msh"), bytes);
  ExpectFailure(kEval, BoxScene("garbage_binary.msh"), {"--mesh", "garbage_binary.msh"});
}

TEST_F(CliTest, ANanCoordinateIsRejectedNamingTheFileAndLine) {
  WriteFile(Path("nan.mesh"), ReplaceOnce(BoxMedit(), "\n-0.5 -0.25", "\n-0.5 nan"));
  ExpectFailure(kEval, BoxScene("nan.mesh"), {"--mesh", "nan.mesh:6:"});
}

TEST_F(CliTest, AnIndexOutOfRangeIsRejectedNamingTheFileAndLine) {
  const std::string good = BoxMedit();
  // The first tet (line after "Tetrahedra\n24\n") gets node 999.
  const size_t at = good.find("Tetrahedra\n") + std::string("Tetrahedra\n24\n").size();
  std::string bad = good;
  bad.replace(at, good.find(' ', at) - at, "999");
  WriteFile(Path("range.mesh"), bad);
  int line = 1;
  for (size_t i = 0; i < at; ++i) line += good[i] == '\n';
  ExpectFailure(kEval, BoxScene("range.mesh"),
                {"--mesh", "range.mesh:" + std::to_string(line) + ":", "999"});
}

TEST_F(CliTest, AnEmptyMeshIsRejectedNamingTheFile) {
  const std::string good = BoxMedit();
  WriteFile(Path("empty.mesh"), good.substr(0, good.find("Tetrahedra")) + "Tetrahedra\n0\nEnd\n");
  ExpectFailure(kEval, BoxScene("empty.mesh"), {"--mesh", "empty.mesh"});
  WriteFile(Path("nothing.msh"), "");
  ExpectFailure(kEval, BoxScene("nothing.msh"), {"--mesh", "nothing.msh"});
}

TEST_F(CliTest, AZeroVolumeTetIsRejectedNamingTheElement) {
  // Tet 0 gets four nodes of the face x = -1 (nodes 1, 6, 11, 16 in 1-based numbering).
  const std::string good = BoxMedit();
  const size_t at = good.find("Tetrahedra\n") + std::string("Tetrahedra\n24\n").size();
  std::string bad = good;
  bad.replace(at, good.find('\n', at) - at, "1 6 11 16 0");
  WriteFile(Path("flat.mesh"), bad);
  ExpectFailure(kEval, BoxScene("flat.mesh"), {"--mesh", "flat.mesh", "element 0"});
}

TEST_F(CliTest, AMissingMeshFileIsRejectedNamingIt) {
  ExpectFailure(kEval, BoxScene("missing.msh"), {"--mesh", "missing.msh"});
  ExpectFailure(kEval, BoxScene("mesh.unknown_extension"), {"--mesh", "mesh.unknown_extension"});
}

// --- Bad symmetry, supports and scene files. ----------------------------------------------------

TEST_F(CliTest, AZeroNormalOrAxisAndAnOrderBelowTwoAreRejectedNamingTheFlag) {
  ExpectFailure(kEval, Cuboid() + " --symmetry=reflection:0,0,0:0,0,0",
                {"--symmetry", "reflection:0,0,0:0,0,0"});
  ExpectFailure(kEval, Cuboid() + " --symmetry=cyclic:0,0,0:0,0,0:4",
                {"--symmetry", "cyclic:0,0,0:0,0,0:4"});
  ExpectFailure(kEval, Cuboid() + " --symmetry=cyclic:0,0,0:1,0,0:1",
                {"--symmetry", "cyclic:0,0,0:1,0,0:1"});
  ExpectFailure(kEval, Cuboid() + " --symmetry=mirror:0,0,0:1,0,0", {"--symmetry", "mirror"});
}

TEST_F(CliTest, AFixedRegionThatCatchesNoNodeOrIsNotSymmetricIsRejected) {
  ExpectFailure(kEval, Cuboid() + " --fix=box:10,10,10,11,11,11", {"box:10,10,10,11,11,11"});
  ExpectFailure(kEval, Cuboid() + " --fix=box:0.5,-1,-1,3,1,1", {"not symmetric"});
  ExpectFailure(kEval, Cuboid() + " --fix=slab:0,0,0:0,0,0:0.3", {"--fix", "slab:0,0,0:0,0,0:0.3"});
  ExpectFailure(kEval, Cuboid() + " --fix=sphere:0,0,0:-1", {"--fix", "sphere:0,0,0:-1"});
}

TEST_F(CliTest, FixedNodesThatLeaveARotationFreeAreRejectedAsASingularStiffness) {
  // The box's plane x = 0 holds 4 nodes; this box catches the two with z = 0.25, on one line.
  WriteFile(Path("box.mesh"), BoxMedit());
  ExpectFailure(kEval,
                "--mesh=" + Quote(Path("box.mesh")) +
                    " --symmetry=reflection:0,0,0:1,0,0 --fix=box:-0.01,-0.3,0.2,0.01,0.3,0.3",
                {"singular", "one line"});
}

TEST_F(CliTest, AMeshFarFromSymmetricUnderTheGivenGroupIsRejected) {
  ExpectFailure(kEval,
                Cuboid() + " --symmetry=reflection:0.5,0,0:1,0,0 --fix=slab:0.5,0,0:1,0,0:0.3",
                {"far from symmetric"});
  // The cuboid's cross-section in x, y is 4 x 1: not 4-fold symmetric about z.
  ExpectFailure(
      kOptimize,
      Cuboid() + " --symmetry=cyclic:0,0,0:0,0,1:4 --fix=cylinder:0,0,0:0,0,1:0.3" + kQuick,
      {"far from symmetric"});
}

TEST_F(CliTest, ASceneFileWithATypoKeyIsRejectedNamingTheKeyAndTheFile) {
  WriteFile(Path("typo.json"),
            "{\"mesh\": \"" + kScenes +
                "/cuboid_1k.msh\", \"symetry\": \"reflection:0,0,0:1,0,0\", "
                "\"symmetry\": \"reflection:0,0,0:1,0,0\", \"fix\": \"slab:0,0,0:1,0,0:0.3\"}");
  ExpectFailure(kEval, "--scene=" + Quote(Path("typo.json")), {"--scene", "typo.json", "symetry"});
  WriteFile(Path("broken.json"), "{\"mesh\": \"cuboid_1k.msh\",");
  ExpectFailure(kEval, "--scene=" + Quote(Path("broken.json")), {"--scene", "broken.json"});
}

TEST_F(CliTest, BadMaterialParametersAreRejectedNamingThem) {
  ExpectFailure(kEval, Cuboid() + " --poisson_ratio=0.5", {"poisson_ratio"});
  ExpectFailure(kEval, Cuboid() + " --youngs_modulus=-1", {"youngs_modulus"});
  ExpectFailure(kEval, Cuboid() + " --youngs_modulus=nan", {"youngs_modulus"});
}

// --- Bad flags. ---------------------------------------------------------------------------------

TEST_F(CliTest, AnUnexpectedPositionalArgumentIsRejected) {
  ExpectFailure(kEval, Cuboid() + " stray_argument", {"unexpected argument", "stray_argument"});
  ExpectFailure(kOptimize, Cuboid() + " stray_argument", {"unexpected argument", "stray_argument"});
}

TEST_F(CliTest, UnknownFlagsAndFlagValuesAreRejectedNamingTheFlag) {
  ExpectFailure(kEval, Cuboid() + " --frobnicate=1", {"frobnicate"});
  ExpectFailure(kOptimize, Cuboid() + " --solver=newton" + kQuick, {"--solver", "newton"});
  ExpectFailure(kOptimize, Cuboid() + " --samples=everywhere" + kQuick,
                {"--samples", "everywhere"});
  ExpectFailure(kEval, Cuboid() + " --load=no_such_load", {"--load", "no_such_load"});
  ExpectFailure(kEval, Cuboid() + " --vtu_encoding=zip", {"--vtu_encoding", "zip"});
  ExpectFailure(kOptimize, Cuboid() + " --vtu_encoding=zip" + kQuick, {"--vtu_encoding", "zip"});
  ExpectFailure(kEval, Cuboid() + " --blas_threads=0", {"--blas_threads"});
  ExpectFailure(kOptimize, Cuboid() + " --time_limit=-1" + kQuick, {"--time_limit"});
  ExpectFailure(kOptimize, Cuboid() + " --force_compression=1" + kQuick, {"--force_compression"});
  ExpectFailure(kOptimize, Cuboid() + " --compression_check_ratio=-0.1" + kQuick,
                {"--compression_check_ratio"});
  ExpectFailure(kOptimize, Cuboid() + " --compression_check_interval=0" + kQuick,
                {"--compression_check_interval"});
  ExpectFailure(kOptimize, Cuboid() + " --mass_samples=surface" + kQuick,
                {"--mass_samples", "surface"});
  ExpectFailure(kEval, Cuboid() + " --constraints=glue", {"--constraints", "glue"});
  ExpectFailure(kEval, Cuboid() + " --load_integration=exact", {"--load_integration", "exact"});
  ExpectFailure(kOptimize, Cuboid() + " --probe_integration=exact" + kQuick,
                {"--probe_integration", "exact"});
  ExpectFailure(kOptimize, Cuboid() + " --mass_safeguard_steps=0" + kQuick,
                {"--mass_safeguard_steps"});
  ExpectFailure(kOptimize, Cuboid() + " --guard_weight=-1" + kQuick, {"--guard_weight"});
  ExpectFailure(kOptimize, Cuboid() + " --validation_loads=501" + kQuick, {"--validation_loads"});
  ExpectFailure(kOptimize, Cuboid() + " --known_load_weights=equal" + kQuick,
                {"--known_load_weights", "equal"});
  ExpectFailure(kOptimize, Cuboid() + " --guard_loads=bogus" + kQuick, {"guard loads", "bogus"});
  ExpectFailure(kOptimize, Cuboid() + " --guard_loads=outward --solver=trust_region" + kQuick,
                {"guard loads need the L-BFGS-B solver"});
  ExpectFailure(kOptimize, Cuboid() + " --guard_activation=sometimes" + kQuick,
                {"--guard_activation", "sometimes"});
  for (const std::string bad : {"0", "101", "x", "10,,20", "2.5"}) {
    ExpectFailure(kOptimize, Cuboid() + " --end_pull_guards=" + bad + kQuick,
                  {"--end_pull_guards", "not a percentage in 1..100"});
    ExpectFailure(kOptimize,
                  Cuboid() + " --optimize_mass --mass_validation_end_pulls=" + bad + kQuick,
                  {"--mass_validation_end_pulls", "not a percentage in 1..100"});
  }
}

TEST_F(CliTest, ASymmetryFlagLeavesOutTheSceneLoadsItDoesNotKeepSymmetric) {
  // cross_2k lists spin, which a mirror of the dihedral group reverses.
  const RunResult run = RunProgram(kEval, "--scene=" + Quote(kScenes + "/cross_2k.json") +
                                              " --symmetry=dihedral:0,0,0:0,0,1:4:1,0,0");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("scene load 'spin' left out"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("down_ends"), std::string::npos) << run.output;
  // Named explicitly, a load that is not symmetric is still an error.
  ExpectFailure(kEval,
                "--scene=" + Quote(kScenes + "/cross_2k.json") +
                    " --symmetry=dihedral:0,0,0:0,0,1:4:1,0,0 --load=spin",
                {"--load", "spin"});
}

TEST_F(CliTest, InvalidBoundsAreRejectedNamingTheFlags) {
  ExpectFailure(kOptimize, Cuboid() + " --s_min=0.5 --s_max=0.2" + kQuick, {"--s_min", "--s_max"});
  ExpectFailure(kOptimize, Cuboid() + " --s_min=0" + kQuick, {"--s_min"});
  ExpectFailure(kOptimize, Cuboid() + " --s_min=nan" + kQuick, {"--s_min"});
}

TEST_F(CliTest, NegativeProbeCountsAndSharesAreRejectedNamingTheFlags) {
  for (const std::string flag : {"--num_probe_loads=-1", "--num_smooth_probe_loads=-2",
                                 "--probe_share=0", "--smooth_probe_share=nan"}) {
    // After kQuick, whose --num_probe_loads=0 it overrides.
    ExpectFailure(kOptimize, Cuboid() + kQuick + " " + flag, {flag.substr(0, flag.find('='))});
  }
}

TEST_F(CliTest, AValidationFamilyWithoutSeedsIsRejectedNamingIt) {
  ExpectFailure(kOptimize, Cuboid() + kQuick + " --validation_kinds=random,gravity",
                {"--validation_kinds", "'gravity'"});
  ExpectFailure(kOptimize, Cuboid() + kQuick + " --validation_kinds=", {"--validation_kinds"});
}

TEST_F(CliTest, MoreTrainingForcesThanTheKernelAllowsAreRejected) {
  ExpectFailure(
      kOptimize,
      Cuboid() + " --num_forces=1000000 --num_probe_loads=0 --num_held_out=0 --progress=false",
      {"training forces"});
  ExpectFailure(kOptimize,
                Cuboid() + " --num_forces=0 --num_probe_loads=0 --num_held_out=0 --progress=false",
                {"--num_forces"});
}

// --- Outputs that cannot be written, and materials that do not fit. -----------------------------

TEST_F(CliTest, AnUnwritableOutputOrReportIsRejectedNamingThePath) {
  for (const std::string& binary : {kEval, kOptimize}) {
    const std::string quick = binary == kOptimize ? kQuick : "";
    const std::set<std::string> before = ListDirectory(dir_);
    for (const std::string& flag :
         {"--output=/nonexistent/dir/x.vtu", "--report=/nonexistent/dir/x.json"}) {
      // The other output goes into the test folder: it must not be written either.
      const std::string other = flag[2] == 'o' ? " --report=" + Quote(Path("r.json"))
                                               : " --output=" + Quote(Path("o.vtu"));
      const RunResult r = RunProgram(binary, Cuboid() + quick + " " + flag + other);
      EXPECT_FALSE(r.signaled) << r.output;
      EXPECT_EQ(r.exit_code, 1) << r.output;
      EXPECT_NE(r.output.find(flag.substr(0, flag.find('='))), std::string::npos) << r.output;
      EXPECT_NE(r.output.find("/nonexistent/dir/x."), std::string::npos) << r.output;
      EXPECT_EQ(ListDirectory(dir_), before) << flag << ": files were left behind\n" << r.output;
    }
  }
}

TEST_F(CliTest, AMaterialOfAnotherMeshIsRejectedNamingTheFile) {
  // A valid material of the small box scene, used with the cuboid.
  WriteFile(Path("box.mesh"), BoxMedit());
  const RunResult made =
      RunProgram(kEval, BoxScene("box.mesh") + " --output=" + Quote(Path("box_material.vtu")));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  ExpectFailure(kEval, Cuboid() + " --material=" + Quote(Path("box_material.vtu")),
                {"--material", "box_material.vtu"});
  ExpectFailure(kEval, Cuboid() + " --material=" + Quote(Path("no_such.vtu")),
                {"--material", "no_such.vtu"});
  // The box's own material is accepted.
  const RunResult ok =
      RunProgram(kEval, BoxScene("box.mesh") + " --material=" + Quote(Path("box_material.vtu")));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

// The box mesh with its first two tets rewritten by `edit` (given their lines "a b c d 0").
std::string BoxMeditWithFirstTets(
    const std::function<std::string(const std::string&, const std::string&)>& edit) {
  const std::string mesh = BoxMedit();
  const size_t first = mesh.find('\n', mesh.find("Tetrahedra\n") + 11) + 1;
  const size_t second = mesh.find('\n', first) + 1;
  const size_t third = mesh.find('\n', second) + 1;
  return mesh.substr(0, first) +
         edit(mesh.substr(first, second - first), mesh.substr(second, third - second)) +
         mesh.substr(third);
}

TEST_F(CliTest, AMaterialIsMatchedElementByElementWhateverTheOrderOfTheirNodes) {
  WriteFile(Path("box.mesh"), BoxMedit());
  const RunResult made =
      RunProgram(kEval, BoxScene("box.mesh") + " --output=" + Quote(Path("m.vtu")));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  // The first tet's nodes turned cyclically (a b c -> b c a keeps its orientation): accepted.
  WriteFile(Path("turned.mesh"),
            BoxMeditWithFirstTets([](const std::string& t0, const std::string& t1) {
              std::istringstream in(t0);
              std::string a, b, c, d;
              in >> a >> b >> c >> d;
              return b + " " + c + " " + a + " " + d + " 0\n" + t1;
            }));
  const RunResult turned =
      RunProgram(kEval, BoxScene("turned.mesh") + " --material=" + Quote(Path("m.vtu")));
  EXPECT_EQ(turned.exit_code, 0) << turned.output;
  // The first two tets listed the other way round: rejected, naming the element.
  WriteFile(
      Path("swapped.mesh"),
      BoxMeditWithFirstTets([](const std::string& t0, const std::string& t1) { return t1 + t0; }));
  ExpectFailure(kEval, BoxScene("swapped.mesh") + " --material=" + Quote(Path("m.vtu")),
                {"--material", "m.vtu", "element 0"});
}

TEST_F(CliTest, AMaterialWithANonPositiveScaleIsRejectedNamingTheElement) {
  WriteFile(Path("box.mesh"), BoxMedit());
  const RunResult made = RunProgram(
      kEval, BoxScene("box.mesh") + " --vtu_encoding=ascii --output=" + Quote(Path("m.vtu")));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  std::string vtu = ReadFile(Path("m.vtu"));
  // The stiffness_scale array holds 24 ones; make the third one negative.
  const size_t array = vtu.find("Name=\"stiffness_scale\"");
  ASSERT_NE(array, std::string::npos);
  size_t at = vtu.find('>', array) + 1;
  for (int k = 0; k < 2; ++k) at = vtu.find('1', at) + 1;
  at = vtu.find('1', at);
  vtu.replace(at, 1, "-1");
  WriteFile(Path("m.vtu"), vtu);
  ExpectFailure(kEval, BoxScene("box.mesh") + " --material=" + Quote(Path("m.vtu")),
                {"--material", "m.vtu", "element 2"});
}

TEST_F(CliTest, BandAllNamesTheBandsSymmetricUnderTheGroup) {
  // D5 has mirrors through its axis, so no tangential band (band:2, 5, 8) is symmetric under it.
  const RunResult r = RunProgram(
      kEval, "--scene=" + Quote(kScenes + "/gear5_dihedral_5k.json") + " --load=band:all,random:3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* band :
       {"band:0 ", "band:1 ", "band:3 ", "band:4 ", "band:6 ", "band:7 ", "random:3 "}) {
    EXPECT_NE(r.output.find(band), std::string::npos) << band << "\n" << r.output;
  }
  for (const char* band : {"band:2 ", "band:5 ", "band:8 "}) {
    EXPECT_EQ(r.output.find(band), std::string::npos) << band << "\n" << r.output;
  }
}

TEST_F(CliTest, AllAndSceneStandForTheirLoadsAnywhereInTheListAndEachLoadIsMeasuredOnce) {
  // cuboid_1k's scene loads are down_ends and outward; all adds gravity.
  const RunResult r = RunProgram(kEval, Cuboid() + " --load=random:3,all,outward,scene,random:3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<size_t> at;
  for (const char* name : {"  random:3 ", "  gravity ", "  down_ends ", "  outward "}) {
    at.push_back(r.output.find(name));
    ASSERT_NE(at.back(), std::string::npos) << name << "\n" << r.output;
    EXPECT_EQ(r.output.find(name, at.back() + 1), std::string::npos) << name << "\n" << r.output;
  }
  EXPECT_TRUE(std::is_sorted(at.begin(), at.end())) << "in the order first named\n" << r.output;
}

TEST_F(CliTest, AReferenceMeshIsComparedAnotherPartIsWarnedOfAndABrokenOneRejected) {
  WriteFile(Path("box.mesh"), BoxMedit());
  WriteFile(Path("fine.mesh"), BoxMedit(8));
  const RunResult r = RunProgram(
      kEval, BoxScene("box.mesh") + " --load=all --reference_mesh=" + Quote(Path("fine.mesh")));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("against the reference: relative_error"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  // A shorter box is not a mesh of the same part: the run goes on, with a warning.
  std::string shorter = BoxMedit(8);
  for (size_t at = shorter.find("\n-1 "); at != std::string::npos; at = shorter.find("\n-1 "))
    shorter.replace(at, 4, "\n-0.9 ");
  WriteFile(Path("short.mesh"), shorter);
  const RunResult warned =
      RunProgram(kEval, BoxScene("box.mesh") + " --reference_mesh=" + Quote(Path("short.mesh")));
  EXPECT_EQ(warned.exit_code, 0) << warned.output;
  EXPECT_NE(warned.output.find("outside the reference mesh"), std::string::npos) << warned.output;
  WriteFile(Path("bad.mesh"), ReplaceOnce(BoxMedit(), "\n-0.5 -0.25", "\n-0.5 oops"));
  ExpectFailure(kEval, BoxScene("box.mesh") + " --reference_mesh=" + Quote(Path("bad.mesh")),
                {"--reference_mesh", "bad.mesh:6:"});
  ExpectFailure(kEval, BoxScene("box.mesh") + " --reference_mesh=" + Quote(Path("none.mesh")),
                {"--reference_mesh", "none.mesh"});
}

// s <= 1 only softens (K(s) <= K(1)), so no load can be answered more stiffly: f^T u grows.
TEST_F(CliTest, TheReportGivesEveryLoadsComplianceRatioAndNoneIsBelowOne) {
  const RunResult r = RunProgram(
      kOptimize, Cuboid() +
                     " --num_forces=8 --num_probe_loads=4 --num_held_out=3 --max_iterations=20 "
                     "--progress=false --report=" +
                     Quote(Path("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json report = nlohmann::json::parse(ReadFile(Path("r.json")));
  ASSERT_EQ(report["loads"].size(), 5u);  // down_ends, outward, random:1001..1003
  std::vector<double> ratios;
  for (const auto& [name, load] : report["loads"].items()) {
    const double ratio = load.at("compliance_ratio").get<double>();
    EXPECT_GE(ratio, 1 - 1e-12) << name;
    ratios.push_back(ratio);
    for (const char* key : {"resultant_force_asymmetry", "resultant_moment_asymmetry",
                            "l2_rel_balanced_before", "l2_rel_balanced_after"})
      EXPECT_GE(load.at(key).get<double>(), 0.0) << name << " " << key;
  }
  std::sort(ratios.begin(), ratios.end());
  EXPECT_DOUBLE_EQ(report["summary"].at("median_compliance_ratio").get<double>(), ratios[2]);
  EXPECT_GT(report["summary"].at("median_l2_rel_balanced_reduction").get<double>(), 0.0);
  for (const char* key : {"step", "validation_loads", "validation_worst_ratio", "worse_at_optimum"})
    EXPECT_TRUE(report["safeguard"].contains(key)) << key;
  EXPECT_GT(ratios[2], 1.0);  // the optimizer did soften something
  // The compression and its watch: the directions moved back and what the rest carry.
  const nlohmann::json& training = report["training"];
  EXPECT_GE(training.at("compression_promoted").get<int>(), 0);
  EXPECT_GE(training.at("compression_left_out_ratio").get<double>(), 0.0);
  EXPECT_LE(training.at("compressed_forces").get<int>(), training.at("num_forces").get<int>());
}

// A named load that is also a held-out seed is trained on: it is reported once, not held out.
TEST_F(CliTest, ALoadTrainedOnIsNeverReportedAsHeldOut) {
  const RunResult r = RunProgram(
      kOptimize, Cuboid() +
                     " --load=down_ends,random:1002 --train_on_loads=true --num_forces=8 "
                     "--num_probe_loads=0 --num_held_out=3 --max_iterations=2 --progress=false "
                     "--end_pull_guards=none --report=" +
                     Quote(Path("r.json")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json loads = nlohmann::json::parse(ReadFile(Path("r.json")))["loads"];
  ASSERT_EQ(loads.size(), 4u);  // down_ends, random:1002, random:1001, random:1003
  EXPECT_FALSE(loads["down_ends"]["held_out"].get<bool>());
  EXPECT_FALSE(loads["random:1002"]["held_out"].get<bool>());
  EXPECT_TRUE(loads["random:1001"]["held_out"].get<bool>());
  EXPECT_TRUE(loads["random:1003"]["held_out"].get<bool>());
  size_t lines = 0;
  for (size_t at = r.output.find("\nrandom:1002 "); at != std::string::npos;
       at = r.output.find("\nrandom:1002 ", at + 1))
    ++lines;
  EXPECT_EQ(lines, 1u) << r.output;
}

TEST_F(CliTest, EndPullGuardsAreOnByDefaultAndNoneTurnsThemOff) {
  const std::string quick =
      " --num_forces=8 --num_probe_loads=4 --num_held_out=0 "
      "--max_iterations=3 --progress=false --report=" +
      Quote(Path("r.json"));
  RunResult r = RunProgram(kOptimize, Cuboid() + quick + " --end_pull_guards=none");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(nlohmann::json::parse(ReadFile(Path("r.json")))["guard_loads"].empty());
  r = RunProgram(kOptimize, Cuboid() + quick + " --guard_loads=band:4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  nlohmann::json report = nlohmann::json::parse(ReadFile(Path("r.json")));
  EXPECT_EQ(report["guard_loads"],
            nlohmann::json({"outward:10", "outward:15", "outward:20", "outward:30", "outward:35",
                            "outward:45", "outward:60", "band:4"}));
  EXPECT_TRUE(report["loads"]["outward"]["held_out"].get<bool>());  // 25% is not among them
  EXPECT_EQ(report["guard_activation"], "on_violation");
  // Three unguarded iterations make outward:10 more asymmetric here: three more with the guards.
  EXPECT_TRUE(report["guards_activated"].get<bool>());
  EXPECT_EQ(report["guard_activation_iteration"].get<int>(), 3);
  EXPECT_EQ(report["iterations"].get<int>(), 6);
  EXPECT_NE(r.output.find("guards: switched on after 3 unguarded iterations"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("guard load outward:60: asymmetry A(s) / A(1)"), std::string::npos)
      << r.output;
  r = RunProgram(kOptimize, Cuboid() + quick + " --guard_activation=always");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  report = nlohmann::json::parse(ReadFile(Path("r.json")));
  EXPECT_EQ(report["guard_activation"], "always");
  EXPECT_FALSE(report["guards_activated"].get<bool>());
  EXPECT_EQ(report["iterations"].get<int>(), 3);
}

TEST_F(CliTest, ProbesAreLumpedByDefaultAndBalanceProbesChangesWhatIsTrainedOn) {
  const std::string quick =
      " --num_forces=8 --num_probe_loads=4 --num_held_out=0 --end_pull_guards=none "
      "--validation_loads=0 --max_iterations=3 --progress=false --report=" +
      Quote(Path("r.json"));
  RunResult r = RunProgram(kOptimize, Cuboid() + quick);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json lumped = nlohmann::json::parse(ReadFile(Path("r.json")));
  EXPECT_FALSE(lumped["training"]["balance_probes"].get<bool>());
  EXPECT_EQ(lumped["training"]["probe_integration"], "nodal");
  r = RunProgram(kOptimize, Cuboid() + quick + " --balance_probes");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json balanced = nlohmann::json::parse(ReadFile(Path("r.json")));
  EXPECT_TRUE(balanced["training"]["balance_probes"].get<bool>());
  // Other probes, another objective after the first step (both start at 1).
  ASSERT_GE(balanced["objective_history"].size(), 2u);
  EXPECT_NE(balanced["objective_history"][1], lumped["objective_history"][1]);
}

// --- Determinism of the whole program. ----------------------------------------------------------

TEST_F(CliTest, TheSameInputGivesBitIdenticalOutputTwice) {
  const std::string args =
      Cuboid() +
      " --num_forces=8 --num_probe_loads=4 --num_held_out=2 --max_iterations=5 --progress=false";
  const RunResult a = RunProgram(kOptimize, args + " --output=" + Quote(Path("a.vtu")));
  const RunResult b = RunProgram(kOptimize, args + " --output=" + Quote(Path("b.vtu")));
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const std::string va = ReadFile(Path("a.vtu")), vb = ReadFile(Path("b.vtu"));
  EXPECT_GT(va.size(), 1000u);
  EXPECT_TRUE(va == vb) << "the two runs wrote different .vtu files";
}

}  // namespace
