// SPDX-License-Identifier: GPL-3.0-or-later
//
// The qmp command-line contract (DESIGN.md section 5): exit codes, one-line
// messages naming the problem, and `qmp stats --json` against an independent
// computation of the measurements from the raw OFF file.

#include "test_util.h"

#include <cstdlib>
#include <unistd.h>

using namespace qmp_test;

std::string g_qmp, g_tmp, g_data;

std::string tmp(const std::string& name) { return g_tmp + "/" + name; }

void write_file(const std::string& path, const std::string& text)
{
  std::ofstream out(path);
  out << text;
}

int qmp(const std::string& args, std::string& out, std::string& err)
{
  return run_command(g_qmp + " " + args, out, err, tmp("run"));
}

void expect_bad_input(const std::string& args, const std::string& needle)
{
  std::string out, err;
  const int rc = qmp(args, out, err);
  QMP_EXPECT_EQ(rc, 1, "qmp " << args << " -> exit 1; stderr: " << err);
  QMP_EXPECT(err.find(needle) != std::string::npos, "qmp " << args << ": message names '" << needle << "': " << err);
  QMP_EXPECT(std::count(err.begin(), err.end(), '\n') == 1, "one-line message: " << err);
}

void expect_usage_error(const std::string& args)
{
  std::string out, err;
  const int rc = qmp(args, out, err);
  QMP_EXPECT_EQ(rc, 2, "qmp " << args << " -> exit 2; stderr: " << err);
}

void check_stats_json(const std::string& file, const std::string& what)
{
  std::string out, err;
  const int rc = qmp("stats " + file + " --json", out, err);
  QMP_EXPECT_EQ(rc, 0, what << ": " << err);
  const Flat_json j(out);
  QMP_EXPECT(j.ok(), what << ": JSON parses");
  Soup s;
  QMP_EXPECT(read_off(file, s), what << ": independent reader");
  const Independent_stats r = independent_stats(s);
  QMP_EXPECT_EQ(j.str("vertices"), std::to_string(r.vertices), what);
  QMP_EXPECT_EQ(j.str("edges"), std::to_string(r.edges), what);
  QMP_EXPECT_EQ(j.str("faces"), std::to_string(r.faces), what);
  QMP_EXPECT_EQ(j.str("quad_only"), std::string(r.quad_only ? "true" : "false"), what);
  QMP_EXPECT_EQ(j.str("boundary_loops"), std::to_string(r.boundary_loops), what);
  QMP_EXPECT_EQ(j.str("euler_characteristic"), std::to_string(r.euler), what);
  QMP_EXPECT_EQ(j.str("manifold"), std::string("true"), what);
  QMP_EXPECT_NEAR(j.num("valence.percent_ideal"), r.percent_ideal, 1e-12, what);
  QMP_EXPECT_EQ(j.str("valence.extraordinary"), std::to_string(r.extraordinary), what);
  QMP_EXPECT_EQ(j.str("valence.worst"), std::to_string(r.worst), what);
  QMP_EXPECT_EQ(j.str("valence.boundary_extraordinary"), std::to_string(r.boundary_extraordinary), what);
  QMP_EXPECT_EQ(j.str("valence.boundary_worst"), std::to_string(r.boundary_worst), what);
  if(r.quad_only)
  {
    QMP_EXPECT_NEAR(j.num("scaled_jacobian.min"), r.sj_min, 1e-12, what);
    QMP_EXPECT_NEAR(j.num("scaled_jacobian.median"), r.sj_median, 1e-12, what);
    QMP_EXPECT_NEAR(j.num("scaled_jacobian.mean"), r.sj_mean, 1e-12, what);
    QMP_EXPECT_NEAR(j.num("scaled_jacobian.inverted_fraction"), r.inverted_fraction, 1e-12, what);
    QMP_EXPECT_EQ(j.str("polychords.count"), std::to_string(r.polychords), what);
    QMP_EXPECT_EQ(j.str("polychords.open"), std::to_string(r.open), what);
    QMP_EXPECT_EQ(j.str("polychords.closed"), std::to_string(r.closed), what);
    QMP_EXPECT_EQ(j.str("polychords.self_intersecting"), std::to_string(r.self_intersecting), what);
  }
  else
    QMP_EXPECT_EQ(j.str("polychords"), std::string("null"), what << ": polychords of a non-quad mesh");
  QMP_EXPECT_NEAR(j.num("angles.mean"), r.angle_mean, 1e-9, what);
  QMP_EXPECT_NEAR(j.num("angles.stddev"), r.angle_stddev, 1e-9, what);
}

int main()
{
  const char* bin = std::getenv("QMP_BIN_DIR");
  const char* data = std::getenv("QMP_CGAL_DATA_DIR");
  if(!bin || !data) { std::cerr << "QMP_BIN_DIR and QMP_CGAL_DATA_DIR must be set" << std::endl; return EXIT_FAILURE; }
  g_qmp = std::string(bin) + "/qmp";
  g_data = data;
  const char* tmpdir = std::getenv("TMPDIR");
  std::string templ = std::string(tmpdir && *tmpdir ? tmpdir : P_tmpdir) + "/qmp_cli_XXXXXX";
  std::vector<char> dir(templ.begin(), templ.end());
  dir.push_back('\0');
  if(!mkdtemp(dir.data())) { std::cerr << "mkdtemp failed" << std::endl; return EXIT_FAILURE; }
  g_tmp = dir.data();

  // usage errors
  expect_usage_error("");
  expect_usage_error("no-such-command");
  expect_usage_error("stats");
  expect_usage_error("stats a.off b.off");
  expect_usage_error("stats " + g_data + "/meshes/cube_quad.off --bogus");
  expect_usage_error("split " + g_data + "/meshes/cube_quad.off");
  expect_usage_error("hausdorff " + g_data + "/meshes/cube_quad.off " + g_data + "/meshes/cube_quad.off --samples x");

  // bad input
  expect_bad_input("stats " + tmp("missing.off"), "cannot open");
  write_file(tmp("garbage.off"), "this is not a mesh\n");
  expect_bad_input("stats " + tmp("garbage.off"), "cannot read");
  write_file(tmp("empty.off"), "OFF\n0 0 0\n");
  expect_bad_input("stats " + tmp("empty.off"), "empty");
  write_file(tmp("nan.off"), "OFF\n4 1 0\n0 0 0\n1 0 0\nnan 1 0\n0 1 0\n4 0 1 2 3\n");
  expect_bad_input("stats " + tmp("nan.off"), "non-finite");
  write_file(tmp("inf.off"), "OFF\n4 1 0\n0 0 0\n1 0 0\n1 inf 0\n0 1 0\n4 0 1 2 3\n");
  expect_bad_input("split " + tmp("inf.off") + " " + tmp("out.off"), "non-finite");
  // three triangles on one edge
  write_file(tmp("nm_edge.off"), "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  expect_bad_input("stats " + tmp("nm_edge.off"), "non-manifold");
  // two triangles sharing only a vertex
  write_file(tmp("nm_vertex.off"), "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n");
  expect_bad_input("stats " + tmp("nm_vertex.off"), "non-manifold");
  write_file(tmp("degenerate.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 1 2\n");
  expect_bad_input("stats " + tmp("degenerate.off"), "degenerate");
  write_file(tmp("outofrange.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  {
    std::string out, err;
    const int rc = qmp("stats " + tmp("outofrange.off"), out, err);
    QMP_EXPECT_EQ(rc, 1, "face index out of range: " << err);
  }
  expect_bad_input("hausdorff " + tmp("empty.off") + " " + g_data + "/meshes/cube_quad.off", "empty");

  // stats on a non-quad mesh still reports what applies
  {
    std::string out, err;
    QMP_EXPECT_EQ(qmp("stats " + g_data + "/meshes/fandisk.off --json", out, err), 0, err);
    const Flat_json j(out);
    QMP_EXPECT_EQ(j.str("quad_only"), std::string("false"), "fandisk is triangles");
    QMP_EXPECT_EQ(j.str("faces"), std::string("12946"), "fandisk faces");
  }
  // stats --json against the independent computation
  check_stats_json(g_data + "/meshes/cube_quad.off", "cube_quad.off");
  check_stats_json(g_data + "/meshes/fandisk.off", "fandisk.off");
  {
    std::string out, err;
    const std::string split = tmp("fandisk-quad.off");
    QMP_EXPECT_EQ(qmp("split " + g_data + "/meshes/fandisk.off " + split + " --json", out, err), 0, err);
    const Flat_json j(out);
    QMP_EXPECT(j.ok(), "split JSON parses");
    QMP_EXPECT_EQ(j.str("output.faces"), std::string("38838"), "3 quads per triangle");
    QMP_EXPECT_EQ(j.str("output.quad_only"), std::string("true"), "split is quad-only");
    QMP_EXPECT_EQ(j.str("input.faces"), std::string("12946"), "split input");
    check_stats_json(split, "split fandisk written by qmp split");
    // hausdorff of a mesh and its split is 0 up to rounding: the split is on the surface
    QMP_EXPECT_EQ(qmp("hausdorff " + g_data + "/meshes/fandisk.off " + split + " --json --samples 20000", out, err), 0, err);
    const Flat_json h(out);
    QMP_EXPECT(h.num("hausdorff.relative") < 1e-9, "split lies on the input: " << out);
    QMP_EXPECT(h.num("hausdorff.bbox_diagonal") > 0., "bbox diagonal");
    std::remove(split.c_str());
  }
  {
    // hausdorff between fandisk and a translated copy: relative = |t| / d_B
    Soup s;
    QMP_EXPECT(read_off(g_data + "/meshes/cube_quad.off", s), "cube_quad");
    std::ofstream out(tmp("moved.off"));
    out.precision(17);
    out << "OFF\n" << s.points.size() << " " << s.faces.size() << " 0\n";
    for(const auto& p : s.points) out << p[0] << " " << p[1] << " " << p[2] + 0.05 << "\n";
    for(const auto& f : s.faces) { out << f.size(); for(auto i : f) out << " " << i; out << "\n"; }
    out.close();
    std::string o, e;
    QMP_EXPECT_EQ(qmp("hausdorff " + g_data + "/meshes/cube_quad.off " + tmp("moved.off") + " --json", o, e), 0, e);
    const Flat_json h(o);
    QMP_EXPECT_NEAR(h.num("hausdorff.symmetric"), 0.05, 1e-9, "translated cube: " << o);
    QMP_EXPECT_NEAR(h.num("hausdorff.relative"), 0.05 / std::sqrt(12.), 1e-9, "cube of side 2 has d_B = sqrt(12)");
  }
  {
    // simplify: the twice split cube (96 quads) to about 24 quads with both methods; usage and input errors
    std::string out, err;
    const std::string cube24 = tmp("cube24.off"), cube96 = tmp("cube96.off");
    QMP_EXPECT_EQ(qmp("split " + g_data + "/meshes/cube_quad.off " + cube24, out, err), 0, err);
    QMP_EXPECT_EQ(qmp("split " + cube24 + " " + cube96, out, err), 0, err);
    for(const char* method : { "qms", "qcoarsen" })
    {
      const std::string res = tmp(std::string("cube-") + method + ".off");
      QMP_EXPECT_EQ(qmp("simplify " + cube96 + " " + res + " --faces 24 --features none --json --method " + method, out, err), 0, err);
      const Flat_json j(out);
      QMP_EXPECT(j.ok(), "simplify JSON parses");
      QMP_EXPECT_EQ(j.str("input.faces"), std::string("96"), method);
      QMP_EXPECT(j.num("output.faces") >= 20. && j.num("output.faces") <= 28., method << ": " << j.str("output.faces") << " faces for 24");
      QMP_EXPECT_EQ(j.str("output.quad_only"), std::string("true"), method);
      QMP_EXPECT_EQ(j.str("output.euler_characteristic"), std::string("2"), method);
      QMP_EXPECT(j.num("output.scaled_jacobian.inverted_fraction") == 0., method);
      QMP_EXPECT(j.has("hausdorff.relative") && j.has("time_seconds.simplify"), method);
      QMP_EXPECT(j.has("operations.edge_rotations") && j.num("operations.edge_rotations") >= 0., method << ": rotations reported");
      QMP_EXPECT_EQ(j.str("max_wide_detour_chain_length"), std::string(std::string(method) == "qms" ? "10" : "6"),
                    method << ": the method's default wide detours");
      check_stats_json(res, std::string("simplify --method ") + method);
      std::remove(res.c_str());
    }
    QMP_EXPECT_EQ(qmp("simplify " + cube24 + " " + tmp("x.off") + " --faces 6 --method qms", out, err), 0, "--features auto by default: " + err);
    {
      // --wide L: qCoarsen without wide detours (a last round of rotations), reported in the JSON
      const std::string res = tmp("cube-wide.off");
      QMP_EXPECT_EQ(qmp("simplify " + cube96 + " " + res + " --faces 24 --features none --json --method qcoarsen --wide 0", out, err), 0, err);
      const Flat_json j(out);
      QMP_EXPECT(j.ok() && j.str("max_wide_detour_chain_length") == "0", "simplify --wide 0: " << j.str("max_wide_detour_chain_length"));
      QMP_EXPECT_EQ(j.str("output.quad_only"), std::string("true"), "simplify --wide 0");
      std::remove(res.c_str());
    }
    expect_usage_error("simplify " + cube24 + " " + tmp("x.off") + " --faces 6 --wide -1");
    expect_usage_error("simplify " + cube24 + " " + tmp("x.off"));
    expect_usage_error("simplify " + cube24 + " " + tmp("x.off") + " --faces 6 --method foo");
    expect_usage_error("simplify " + cube24 + " " + tmp("x.off") + " --faces 0");
    expect_usage_error("simplify " + cube24 + " " + tmp("x.off") + " --faces 6 --features auto:200");
    expect_bad_input("simplify " + g_data + "/meshes/fandisk.off " + tmp("x.off") + " --faces 100", "not a valid quad mesh");
    write_file(tmp("feat.txt"), "0 999999\n");
    expect_bad_input("simplify " + cube24 + " " + tmp("x.off") + " --faces 6 --features " + tmp("feat.txt"), "not an edge");
    std::remove(cube24.c_str()); std::remove(cube96.c_str()); std::remove(tmp("x.off").c_str()); std::remove(tmp("feat.txt").c_str());
  }
  {
    // remesh (seed 4.5): the triangulated cube (12 triangles, 12 sharp edges at 90 degrees)
    // to about 96 quads with its features; usage and input errors
    std::string out, err;
    const std::string res = tmp("cube-remesh.off");
    for(const char* simplifier : { "qms", "qcoarsen" })
    {
      const std::string what = std::string("remesh --simplifier ") + simplifier;
      QMP_EXPECT_EQ(qmp("remesh " + g_data + "/meshes/cube.off " + res + " --faces 96 --method subdivide --json --simplifier " +
                        simplifier, out, err), 0, what << ": " << err);
      const Flat_json j(out);
      QMP_EXPECT(j.ok(), what << ": JSON parses");
      QMP_EXPECT_EQ(j.str("input.faces"), std::string("12"), what);
      QMP_EXPECT_EQ(j.str("input.quad_only"), std::string("false"), what);
      QMP_EXPECT_EQ(j.str("output.quad_only"), std::string("true"), what);
      QMP_EXPECT_EQ(j.str("output.euler_characteristic"), std::string("2"), what);
      QMP_EXPECT_EQ(j.str("feature_edges.input"), std::string("12"), what << ": the 12 edges of the cube");
      // every feature edge of the cube is split twice (first split, last split)
      QMP_EXPECT(j.num("feature_edges.output") >= 48., what << ": feature edges kept: " << j.str("feature_edges.output"));
      QMP_EXPECT_EQ(j.str("faces.split"), std::string("36"), what << ": 3 quads per triangle");
      QMP_EXPECT_EQ(j.num("faces.final"), 4. * j.num("faces.simplified"), what << ": the last split makes 4 quads of each");
      QMP_EXPECT_EQ(j.str("output.faces"), j.str("faces.final"), what);
      QMP_EXPECT(j.num("output.scaled_jacobian.inverted_fraction") == 0., what);
      // the vertices are projected onto the cube and feature vertices onto its edges: flat faces, exact result
      QMP_EXPECT(j.num("hausdorff.relative") < 1e-6, what << ": Hausdorff " << j.str("hausdorff.relative"));
      QMP_EXPECT(j.has("time_seconds.simplify") && j.has("time_seconds.smooth") && j.has("operations.diagonal_collapses"), what);
      QMP_EXPECT_EQ(j.num("smoothing.error_weight"), 50., what << ": the default error weight");
      check_stats_json(res, what);
    }
    expect_usage_error("remesh " + g_data + "/meshes/cube.off " + res);
    expect_usage_error("remesh " + g_data + "/meshes/cube.off " + res + " --faces 96 --method qmap");
    expect_usage_error("remesh " + g_data + "/meshes/cube.off " + res + " --faces 96 --method foo");
    expect_usage_error("remesh " + g_data + "/meshes/cube.off " + res + " --faces 2");
    expect_usage_error("remesh " + g_data + "/meshes/cube.off --faces 96");
    expect_usage_error("remesh " + g_data + "/meshes/cube.off " + res + " --faces 96 --simplifier foo");
    expect_usage_error("remesh " + g_data + "/meshes/cube.off " + res + " --faces 96 --error-weight -1");
    expect_usage_error("remesh " + g_data + "/meshes/cube.off " + res + " --faces 96 --error-weight x");
    expect_bad_input("remesh " + tmp("nm_edge.off") + " " + res + " --faces 96", "non-manifold");
    expect_bad_input("remesh " + tmp("empty.off") + " " + res + " --faces 96", "empty");
    std::remove(res.c_str());
  }
  for(const char* f : { "garbage.off", "empty.off", "nan.off", "inf.off", "nm_edge.off", "nm_vertex.off", "degenerate.off",
                        "outofrange.off", "moved.off", "out.off" })
    std::remove(tmp(f).c_str());
  rmdir(g_tmp.c_str());
  return qmp_test::report("test_qmp_cli");
}
