// SPDX-License-Identifier: GPL-3.0-or-later
//
// `qmp features` (DESIGN.md section 5): outputs, JSON report, exit codes.

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

static int failures = 0;
static void expect(bool ok, const std::string& what)
{
  if(!ok) { ++failures; std::cerr << "FAILED: " << what << std::endl; }
  else std::cout << "ok: " << what << std::endl;
}

static std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

static std::string g_dir;   // scratch files go to the build tree, never the sources

static int run(const std::string& cmd, std::string& out)
{
  const std::string file = g_dir + "/test_feature_qmp_cli.stdout.tmp";
  int status = std::system((cmd + " > " + file + " 2> " + file + ".err").c_str());
  out = slurp(file);
  std::remove(file.c_str());
  std::remove((file + ".err").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

int main()
{
  const char* bin = std::getenv("QMP_BIN_DIR");
  if(!bin) { std::cerr << "QMP_BIN_DIR must be set" << std::endl; return EXIT_FAILURE; }
  const std::string qmp = std::string(bin) + "/qmp";
  g_dir = bin;
  // a cube, as an XYZ file in the build tree
  const std::string xyz = g_dir + "/test_feature_qmp_cli_cube.xyz", prefix = g_dir + "/test_feature_qmp_cli_out";
  const std::string few_xyz = g_dir + "/test_feature_qmp_cli_few.xyz";
  {
    std::mt19937 gen(2);
    std::uniform_real_distribution<double> U(0, 1);
    std::ofstream out(xyz);
    out.precision(17);
    for(int i = 0; i < 12000; ++i)
    {
      int f = int(U(gen) * 6) % 6;
      double c[3];
      c[f / 2] = f % 2;
      c[(f / 2 + 1) % 3] = U(gen);
      c[(f / 2 + 2) % 3] = U(gen);
      out << c[0] << " " << c[1] << " " << c[2] << "\n";
    }
  }
  std::string out;
  int rc = run(qmp + " features " + xyz + " " + prefix + " --json", out);
  expect(rc == 0, "qmp features on a cube exits 0, got " + std::to_string(rc));
  expect(out.find("\"curves\": 12") != std::string::npos, "JSON report: 12 curves");
  expect(out.find("\"corners\": 8") != std::string::npos, "JSON report: 8 corners");
  expect(out.find("\"regions\": 6") != std::string::npos, "JSON report: 6 regions");
  expect(out.find("\"projection\"") != std::string::npos, "JSON report: stage times");
  // polylines: 12 lines "n x y z ..."
  std::ifstream pl(prefix + ".polylines.txt");
  std::string line;
  int lines = 0;
  bool well_formed = true;
  while(std::getline(pl, line))
  {
    std::istringstream ls(line);
    std::size_t n = 0;
    ls >> n;
    double v;
    std::size_t count = 0;
    while(ls >> v) ++count;
    well_formed = well_formed && n >= 2 && count == 3 * n;
    ++lines;
  }
  expect(lines == 12 && well_formed, "polylines file: 12 well-formed lines, got " + std::to_string(lines));
  const std::string curves = slurp(prefix + ".curves.json");
  expect(curves.find("\"knots\"") != std::string::npos && curves.find("\"control_points\"") != std::string::npos,
         "curves.json holds knots and control points");
  const std::string ply = slurp(prefix + ".segments.ply");
  expect(ply.find("element vertex 12000") != std::string::npos && ply.find("property int region") != std::string::npos,
         "segments.ply holds 12000 points with a region id");

  // --denoise: a noise-free cloud is not denoised (the filter runs on noisy input only)
  rc = run(qmp + " features " + xyz + " " + prefix + " --denoise 1 --json", out);
  expect(rc == 0, "qmp features --denoise 1 on a clean cube exits 0, got " + std::to_string(rc));
  expect(out.find("\"curves\": 12") != std::string::npos, "--denoise 1, clean cube: 12 curves");
  expect(out.find("\"denoising_radius\": 0,") != std::string::npos, "--denoise 1, clean cube: not denoised (radius 0)");
  expect(out.find("\"denoising\": ") != std::string::npos, "JSON report: denoising time");
  // --stride: a noise-free cloud keeps stride 1 (the stride applies to noisy input only)
  rc = run(qmp + " features " + xyz + " " + prefix + " --stride 3 --json", out);
  expect(rc == 0, "qmp features --stride 3 on a clean cube exits 0, got " + std::to_string(rc));
  expect(out.find("\"curves\": 12") != std::string::npos, "--stride 3, clean cube: 12 curves");
  expect(out.find("\"candidate_stride\": 1,") != std::string::npos, "--stride 3, clean cube: JSON candidate_stride 1");

  // exit codes
  rc = run(qmp + " features " + xyz + " " + prefix + " --denoise -1", out);
  expect(rc == 2, "--denoise -1 -> exit 2, got " + std::to_string(rc));
  rc = run(qmp + " features " + xyz + " " + prefix + " --stride 0", out);
  expect(rc == 2, "--stride 0 -> exit 2, got " + std::to_string(rc));
  rc = run(qmp + " features " + xyz + " " + prefix + " --fold-gain 1", out);
  expect(rc == 2, "--fold-gain 1 -> exit 2, got " + std::to_string(rc));
  // --fold-gain: the fold test applies to noisy input only, a clean cube gives its 12 curves
  rc = run(qmp + " features " + xyz + " " + prefix + " --fold-gain 0 --json", out);
  expect(rc == 0 && out.find("\"curves\": 12") != std::string::npos, "--fold-gain 0, clean cube: exit 0, 12 curves");
  rc = run(qmp + " features " + xyz + " " + prefix + " --fold-bend -1", out);
  expect(rc == 2, "--fold-bend -1 -> exit 2, got " + std::to_string(rc));
  rc = run(qmp + " features " + xyz + " " + prefix + " --max-rounding nan", out);
  expect(rc == 2, "--max-rounding nan -> exit 2, got " + std::to_string(rc));
  // bending candidates and the rounding filter apply to noisy input only: on the clean cube
  // none, and its 12 curves whatever the options
  rc = run(qmp + " features " + xyz + " " + prefix + " --fold-bend 0.2 --max-rounding inf --json", out);
  expect(rc == 0 && out.find("\"curves\": 12") != std::string::npos && out.find("\"bend_candidates\": 0") != std::string::npos &&
           out.find("\"rounded_polylines\": 0") != std::string::npos,
         "--fold-bend 0.2 --max-rounding inf, clean cube: exit 0, 12 curves, no bending candidate, none rounded");
  rc = run(qmp + " features " + g_dir + "/does_not_exist.xyz " + prefix, out);
  expect(rc == 1, "missing input -> exit 1, got " + std::to_string(rc));
  {
    std::ofstream few(few_xyz);
    few << "0 0 0\n1 0 0\n0 1 0\n";
  }
  rc = run(qmp + " features " + few_xyz + " " + prefix, out);
  expect(rc == 1, "3 points -> exit 1, got " + std::to_string(rc));
  rc = run(qmp + " features " + xyz, out);
  expect(rc == 2, "missing OUT_PREFIX -> exit 2, got " + std::to_string(rc));
  rc = run(qmp + " features " + xyz + " " + prefix + " --smax -1", out);
  expect(rc == 2, "--smax -1 -> exit 2, got " + std::to_string(rc));
  rc = run(qmp + " features " + xyz + " " + prefix + " --tau nonsense", out);
  expect(rc == 2, "--tau nonsense -> exit 2, got " + std::to_string(rc));

  for(const char* f : {".polylines.txt", ".curves.json", ".segments.ply"}) std::remove((prefix + f).c_str());
  std::remove(xyz.c_str());
  std::remove(few_xyz.c_str());
  if(failures) { std::cerr << failures << " check(s) failed" << std::endl; return EXIT_FAILURE; }
  std::cout << "all checks passed" << std::endl;
  return EXIT_SUCCESS;
}
