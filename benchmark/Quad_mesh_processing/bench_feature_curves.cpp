// SPDX-License-Identifier: GPL-3.0-or-later
//
// Evaluation harness of the feature curve extraction (seed chapter 3,
// DESIGN.md section 4 "Feature accuracy"): ground truth from the sharp edges
// of a CAD triangle mesh, N points sampled uniformly at random on its faces
// (fixed seed), uniform (ball of radius l d_B) or Gaussian (sigma d_B per axis)
// noise; then extract_feature_curves() and CGAL's vcm_is_on_feature_edge()
// (flagged points as its output, radii swept over a small grid scaled by the
// spacing, best F1 reported), each in its own forked process so that time
// and peak memory are measured separately, in the same run.
//
// bench_feature_curves [--model FILE] [--points N] [--noise uniform|gaussian]
//                      [--levels 0,0.01,...] [--seed S] [--angle DEG]
//                      [--radius-factors 0,6,...] (0 = default radius) [--no-vcm] [--vcm-threshold T]
//                      [--vcm-offset 5,10] [--vcm-convolution 3,6]   (VCM radii, x spacing)
//                      [--write-points PREFIX] [--diagnose] [--breakdown] [--denoise N]
//                      [--stride K]   (candidate_stride(K); without it the library's automatic choice)
//                      [--fold-gain G] (fold_gain(G); without it the library's default, 0 turns the test off)
//                      [--fold-bend B] (fold_bend(B); 0 turns the bending candidates off)
//                      [--max-rounding M] (max_rounding(M); inf turns the rounding filter off)
//
// --diagnose runs the stages one at a time and
// prints, for every radius factor, per stage the counts and the precision of the intermediate results
// against the ground truth (candidates: share whose noise-free point lies
// within R/2 of the truth, recall of the points within R/4; edge cloud and
// polylines: distance quantiles to the truth in d_B).
// --breakdown prints coverage and precision at 0.01 d_B by the distance to the nearest truth
// corner and by the separation of the truth from another feature (both in units of R), the
// uncovered runs of the truth and the worst extracted places.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/write_points.h>
#include <CGAL/vcm_estimate_edges.h>
#include <CGAL/bounding_box.h>

#include <CGAL/Quad_mesh_processing/extract_feature_curves.h>
#include <CGAL/Quad_mesh_processing/feature_curve_accuracy.h>
#include <CGAL/Quad_mesh_processing/internal/Seeded_default_random.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <limits>
#include <memory>
#include <queue>
#include <algorithm>
#include <random>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace QMP = CGAL::Quad_mesh_processing;
namespace PMP = CGAL::Polygon_mesh_processing;

struct Row
{
  double time = 0, peak_mb = 0, param = 0, param2 = 0, outputs = 0, corners = 0;
  QMP::Feature_accuracy acc;
  double stage[5] = {0, 0, 0, 0, 0};
  double candidates = 0, stride = 1, tau = 0, noise = 0, denoise = 0, border = 0;
};

static double peak_mb()
{
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.;
}

// runs f() in a child process and returns the Row it computed
template <class F>
static bool in_child(F f, Row& row)
{
  int fd[2];
  if(pipe(fd) != 0) return false;
  pid_t pid = fork();
  if(pid < 0) return false;
  if(pid == 0)
  {
    close(fd[0]);
    Row r = f();
    r.peak_mb = peak_mb();
    ssize_t w = write(fd[1], &r, sizeof(Row));
    (void)w;
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  ssize_t got = 0, n;
  char* buf = reinterpret_cast<char*>(&row);
  while(got < ssize_t(sizeof(Row)) && (n = read(fd[0], buf + got, sizeof(Row) - std::size_t(got))) > 0) got += n;
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return got == ssize_t(sizeof(Row)) && WIFEXITED(status);
}

static std::vector<double> parse_list(const std::string& s)
{
  std::vector<double> out;
  std::stringstream ss(s);
  std::string item;
  while(std::getline(ss, item, ',')) out.push_back(std::atof(item.c_str()));
  return out;
}

static void print_row(const char* method, double level, std::size_t n, const Row& r, const char* note)
{
  const QMP::Feature_accuracy& a = r.acc;
  std::printf("%-6s %6.3f %7zu %8.2f %7.0f | %.5f %.5f %.5f | %.3f %.3f %.3f | %.3f %.3f %.3f | %.3f %.3f %.3f | %.2f %.2f | %5.0f | %s\n",
              method, level, n, r.time, r.peak_mb, a.mean, a.rms, a.max, a.coverage[0], a.coverage[1], a.coverage[2],
              a.precision[0], a.precision[1], a.precision[2], a.f1[0], a.f1[1], a.f1[2], a.corner_precision,
              a.corner_recall, r.outputs, note);
  std::fflush(stdout);
}

// distance of points to the truth polylines (dense samples of the truth, nearest sample)
struct Truth_distance
{
  std::vector<Point> samples;
  std::unique_ptr<QMP::internal::Feature_curves::Point_search<K>> search;
  Truth_distance(const std::vector<std::vector<Point>>& truth, double step)
  {
    for(const auto& pl : truth)
      for(std::size_t i = 1; i < pl.size(); ++i)
      {
        double l = std::sqrt(CGAL::squared_distance(pl[i - 1], pl[i]));
        std::size_t m = (std::max)(std::size_t(1), std::size_t(std::ceil(l / step)));
        for(std::size_t k = 0; k < m; ++k) samples.push_back(pl[i - 1] + (pl[i] - pl[i - 1]) * (double(k) / double(m)));
      }
    if(!truth.empty() && !truth.back().empty()) samples.push_back(truth.back().back());
    search.reset(new QMP::internal::Feature_curves::Point_search<K>(samples));
  }
  double operator()(const Point& p) const { return std::sqrt(CGAL::squared_distance(p, samples[search->nearest(p)])); }
};

// one table of a breakdown: per bin, the share of the truth length and its coverage@0.01, the
// share of the extracted samples and their precision@0.01
static void print_bins(const char* title, double R_dB, const char* const* names, int n, const double* len,
                       const double* cov, const double* ne, const double* pre)
{
  double lt = 0, nt = 0;
  for(int b = 0; b < n; ++b) { lt += len[b]; nt += ne[b]; }
  std::printf("# by %s (R = %.4f d_B): bin | truth length share, coverage@0.01 | extracted share, precision@0.01\n", title, R_dB);
  for(int b = 0; b < n; ++b)
    std::printf("#   %-7s | %.3f %.3f | %.3f %.3f\n", names[b], len[b] / lt, len[b] > 0 ? cov[b] / len[b] : 0.,
                ne[b] / nt, ne[b] > 0 ? pre[b] / ne[b] : 0.);
}

// coverage and precision at 0.01 d_B by the distance to the nearest truth corner, in units of R:
// where along the curves the extraction loses (near corners, three surfaces meet in the
// RMLS neighbourhoods)
static void print_corner_breakdown(const std::vector<Point>& samples, const std::vector<std::size_t>& owner,
                                   const QMP::Feature_curves_3<K>& res, const std::vector<std::vector<Point>>& truth,
                                   const std::vector<Point>& corners, double dB, double R)
{
  if(samples.empty() || corners.empty() || !(R > 0)) return;
  const QMP::internal::Feature_curves::Point_search<K> ext(samples), cs(corners);
  const Truth_distance td(truth, 0.0005 * dB);
  const double edges[4] = { 0.5, 1., 2., 1e30 };
  double len[4] = { 0, 0, 0, 0 }, cov[4] = { 0, 0, 0, 0 }, ne[4] = { 0, 0, 0, 0 }, pre[4] = { 0, 0, 0, 0 };
  auto corner_distance = [&](const Point& p) { return std::sqrt(CGAL::squared_distance(p, corners[cs.nearest(p)])); };
  auto bin = [&](double dc) {
    int b = 0;
    while(dc / R >= edges[b]) ++b;
    return b;
  };
  // printed after the table: the runs of uncovered truth (longer than 0.01 d_B: where, how far
  // from a corner and from the extraction) and the worst extracted places
  std::vector<std::string> lines;
  for(const auto& pl : truth)
  {
    double run = 0, run_far = 0, run_corner = 0;
    Point run_start, run_end;
    auto close_run = [&]() {
      if(run > 0.01 * dB)
      {
        char buf[256];
        std::snprintf(buf, sizeof(buf), "#     uncovered %.4f d_B from (%.3f %.3f %.3f) to (%.3f %.3f %.3f), max distance to the extraction %.4f d_B, to a corner %.2f R",
                      run / dB, run_start.x(), run_start.y(), run_start.z(), run_end.x(), run_end.y(), run_end.z(), run_far / dB, run_corner / R);
        lines.push_back(buf);
      }
      run = run_far = 0;
      run_corner = 1e30;
    };
    close_run();
    for(std::size_t i = 1; i < pl.size(); ++i)
    {
      const double l = std::sqrt(CGAL::squared_distance(pl[i - 1], pl[i]));
      const std::size_t m = (std::max)(std::size_t(1), std::size_t(std::ceil(l / (0.001 * dB))));
      for(std::size_t k = 0; k < m; ++k)
      {
        const Point q = pl[i - 1] + (pl[i] - pl[i - 1]) * ((double(k) + 0.5) / double(m));
        const double dc = corner_distance(q);
        const int b = bin(dc);
        len[b] += l / double(m);
        const double de = std::sqrt(CGAL::squared_distance(q, samples[ext.nearest(q)]));
        if(de <= 0.01 * dB) { cov[b] += l / double(m); close_run(); continue; }
        if(run == 0) run_start = q;
        run_end = q;
        run += l / double(m);
        run_far = (std::max)(run_far, de);
        run_corner = (std::min)(run_corner, dc);
      }
    }
    close_run();
  }
  // the extracted samples beyond 0.01 d_B of the truth, worst first (at most 5, 0.02 d_B apart),
  // each with its curve: length, ends and share beyond 0.01 d_B
  struct Off { double d; Point p; std::size_t curve; };
  std::vector<Off> off;
  std::vector<double> curve_samples(res.curves.size(), 0.), curve_off(res.curves.size(), 0.);
  for(std::size_t i = 0; i < samples.size(); ++i)
  {
    const Point& p = samples[i];
    const int b = bin(corner_distance(p));
    ne[b] += 1;
    const double d = td(p);
    curve_samples[owner[i]] += 1;
    if(d <= 0.01 * dB) pre[b] += 1;
    else { off.push_back(Off{d, p, owner[i]}); curve_off[owner[i]] += 1; }
  }
  std::sort(off.begin(), off.end(), [](const Off& x, const Off& y) { return x.d > y.d; });
  std::vector<Off> worst;
  for(const Off& o : off)
  {
    bool apart = true;
    for(const Off& w : worst) if(std::sqrt(CGAL::squared_distance(o.p, w.p)) < 0.02 * dB) apart = false;
    if(apart) worst.push_back(o);
    if(worst.size() == 5) break;
  }
  for(const Off& w : worst)
  {
    const std::size_t c = w.curve;
    const auto& ends = res.curve_corners[c];
    auto end_name = [](int e) { return e >= 0 ? "corner" : "free"; };
    char buf[400];
    std::snprintf(buf, sizeof(buf), "#     off the truth by %.4f d_B at (%.3f %.3f %.3f), %.2f R from a corner; "
                  "curve %zu: %.3f d_B, %s, ends %s / %s, %.0f %% of it beyond 0.01 d_B", w.d / dB,
                  w.p.x(), w.p.y(), w.p.z(), corner_distance(w.p) / R, c, res.curves[c].approximate_length(100) / dB,
                  res.closed[c] ? "closed" : "open", end_name(ends[0]), end_name(ends[1]),
                  100. * curve_off[c] / (std::max)(1., curve_samples[c]));
    lines.push_back(buf);
  }
  // the extracted corners beyond 0.02 d_B of every true corner
  for(std::size_t c = 0; c < res.corners.size(); ++c)
  {
    const double dc = corner_distance(res.corners[c]);
    if(dc <= 0.02 * dB) continue;
    char buf[200];
    std::snprintf(buf, sizeof(buf), "#     corner %zu at (%.3f %.3f %.3f) is %.4f d_B from the nearest true corner", c,
                  res.corners[c].x(), res.corners[c].y(), res.corners[c].z(), dc / dB);
    lines.push_back(buf);
  }
  const char* names[4] = { "< R/2", "R/2..R", "R..2R", ">= 2R" };
  print_bins("distance to the nearest truth corner", R / dB, names, 4, len, cov, ne, pre);
  for(const std::string& line : lines) std::printf("%s\n", line.c_str());
  std::fflush(stdout);
}

// coverage and precision at 0.01 d_B by the separation of the truth: for each truth sample,
// the distance to the nearest truth sample that the truth graph does not connect to it closely
// (along the truth curves, through their shared corners, more than 3 times farther away than in
// space). Features closer than R to another one share the RMLS neighbourhoods with it (the
// fandisk's staircase, the two faces of a thin plate).
static void print_separation_breakdown(const std::vector<Point>& samples, const std::vector<std::vector<Point>>& truth,
                                       double dB, double R)
{
  if(samples.empty() || truth.empty() || !(R > 0)) return;
  // the truth graph: samples every 0.001 d_B, consecutive ones linked, the ends of the
  // polylines merged where they coincide (their shared corners)
  std::vector<Point> node;
  std::vector<std::vector<std::pair<std::size_t, double>>> adj;
  std::vector<double> weight;   // truth length of each node
  std::vector<std::pair<Point, std::size_t>> ends;
  auto end_node = [&](const Point& p) {
    for(const auto& e : ends) if(e.first == p) return e.second;
    node.push_back(p);
    adj.emplace_back();
    weight.push_back(0.);
    ends.emplace_back(p, node.size() - 1);
    return node.size() - 1;
  };
  auto link = [&](std::size_t a, std::size_t b) {
    const double l = std::sqrt(CGAL::squared_distance(node[a], node[b]));
    adj[a].emplace_back(b, l);
    adj[b].emplace_back(a, l);
    weight[a] += 0.5 * l;
    weight[b] += 0.5 * l;
  };
  for(const auto& pl : truth)
  {
    if(pl.size() < 2) continue;
    std::size_t prev = end_node(pl.front());
    for(std::size_t i = 1; i < pl.size(); ++i)
    {
      const double l = std::sqrt(CGAL::squared_distance(pl[i - 1], pl[i]));
      const std::size_t m = (std::max)(std::size_t(1), std::size_t(std::ceil(l / (0.001 * dB))));
      for(std::size_t k = 1; k <= m; ++k)
      {
        std::size_t cur;
        if(i + 1 == pl.size() && k == m) cur = end_node(pl.back());
        else
        {
          node.push_back(pl[i - 1] + (pl[i] - pl[i - 1]) * (double(k) / double(m)));
          adj.emplace_back();
          weight.push_back(0.);
          cur = node.size() - 1;
        }
        link(prev, cur);
        prev = cur;
      }
    }
  }
  const QMP::internal::Feature_curves::Point_search<K> ns(node);
  const double reach = 0.12 * dB;
  const double limit = 3. * reach;
  std::vector<double> sep(node.size(), 1e30), dist(node.size(), 1e30);
  std::vector<std::size_t> touched, nb;
  for(std::size_t i = 0; i < node.size(); ++i)
  {
    // distances along the truth graph from node i, up to 3 times the search radius
    typedef std::pair<double, std::size_t> Item;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    dist[i] = 0.;
    touched.assign(1, i);
    pq.emplace(0., i);
    while(!pq.empty())
    {
      const Item it = pq.top();
      pq.pop();
      if(it.first > dist[it.second]) continue;
      for(const auto& e : adj[it.second])
      {
        const double d = it.first + e.second;
        if(d < limit && d < dist[e.first])
        {
          if(dist[e.first] >= 1e30) touched.push_back(e.first);
          dist[e.first] = d;
          pq.emplace(d, e.first);
        }
      }
    }
    ns.in_ball(node[i], reach, nb);
    for(std::size_t j : nb)
    {
      const double d = std::sqrt(CGAL::squared_distance(node[i], node[j]));
      if(d < sep[i] && dist[j] > 3. * d) sep[i] = d;
    }
    for(std::size_t j : touched) dist[j] = 1e30;
  }
  const double edges[3] = { 1., 2., 1e30 };
  auto bin = [&](double d) { int b = 0; while(d / R >= edges[b]) ++b; return b; };
  double len[3] = { 0, 0, 0 }, cov[3] = { 0, 0, 0 }, ne[3] = { 0, 0, 0 }, pre[3] = { 0, 0, 0 };
  const QMP::internal::Feature_curves::Point_search<K> ext(samples);
  for(std::size_t i = 0; i < node.size(); ++i)
  {
    const int b = bin(sep[i]);
    len[b] += weight[i];
    if(std::sqrt(CGAL::squared_distance(node[i], samples[ext.nearest(node[i])])) <= 0.01 * dB) cov[b] += weight[i];
  }
  for(const Point& p : samples)
  {
    const std::size_t j = ns.nearest(p);
    const int b = bin(sep[j]);
    ne[b] += 1;
    if(std::sqrt(CGAL::squared_distance(p, node[j])) <= 0.01 * dB) pre[b] += 1;
  }
  const char* names[3] = { "< R", "R..2R", ">= 2R" };
  print_bins("separation from another feature", R / dB, names, 3, len, cov, ne, pre);
  std::fflush(stdout);
}

static void print_quantiles(const char* what, std::vector<double> d, double dB)
{
  if(d.empty()) { std::printf("#   %-22s empty\n", what); return; }
  std::sort(d.begin(), d.end());
  auto q = [&](double f) { return d[std::min(d.size() - 1, std::size_t(f * double(d.size())))] / dB; };
  std::size_t w1 = 0, w2 = 0;
  for(double x : d) { if(x <= 0.01 * dB) ++w1; if(x <= 0.02 * dB) ++w2; }
  std::printf("#   %-22s n %7zu  median %.4f  p90 %.4f  p99 %.4f  max %.4f  within 0.01: %.3f  0.02: %.3f\n", what,
              d.size(), q(0.5), q(0.9), q(0.99), d.back() / dB, double(w1) / double(d.size()), double(w2) / double(d.size()));
}

static void diagnose_run(const std::vector<Point>& pts, const std::vector<Point>& clean,
                         const std::vector<std::vector<Point>>& truth, const std::vector<Point>& truth_corners,
                         double dB, double spacing, double factor)
{
  Truth_distance td(truth, 0.0005 * dB);
  std::unique_ptr<QMP::Feature_curve_extractor<K, CGAL::Parallel_if_available_tag>> xp;
  if(factor > 0) xp.reset(new QMP::Feature_curve_extractor<K, CGAL::Parallel_if_available_tag>(pts, QMP::parameters::rmls_radius(factor * spacing)));
  else xp.reset(new QMP::Feature_curve_extractor<K, CGAL::Parallel_if_available_tag>(pts));
  QMP::Feature_curve_extractor<K, CGAL::Parallel_if_available_tag>& x = *xp;
  const double R = x.result().rmls_radius;
  factor = R / spacing;
  auto t0 = std::chrono::steady_clock::now();
  const std::vector<std::size_t>& F = x.select_candidates();
  const auto& res = x.result();
  std::vector<double> dclean(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i) dclean[i] = td(clean[i]);
  std::size_t near = 0, near_f = 0, f_near = 0;
  for(std::size_t i = 0; i < pts.size(); ++i) if(dclean[i] < 0.25 * R) ++near;
  std::vector<unsigned char> isf(pts.size(), 0);
  for(std::size_t i : F) { isf[i] = 1; if(dclean[i] < 0.5 * R) ++f_near; }
  for(std::size_t i = 0; i < pts.size(); ++i) if(isf[i] && dclean[i] < 0.25 * R) ++near_f;
  std::printf("# diagnose: R = %.1f s = %.5f d_B, spacing %.5f d_B, tau %.4g (= %.3f s), estimated noise %.4g d_B\n", factor,
              R / dB, spacing / dB, res.tau, res.tau / spacing, x.result().noise_scale / dB);
  std::printf("#   stage 1 candidates %zu of %zu (%.1f s): precision (within R/2) %.3f, recall (of %zu within R/4) %.3f\n",
              F.size(), pts.size(), res.stage_seconds[0], F.empty() ? 0. : double(f_near) / double(F.size()), near,
              near ? double(near_f) / double(near) : 0.);
  std::vector<Point> E = x.project_candidates();
  std::vector<double> dE, dU;
  for(std::size_t i = 0; i < E.size(); ++i) (i < res.edge_points ? dE : dU).push_back(td(E[i]));
  std::printf("#   stage 2 (%.1f s): %zu projected (%.3f of candidates), %zu upsampled\n", res.stage_seconds[1],
              std::size_t(res.edge_points), F.empty() ? 0. : double(res.edge_points) / double(F.size()),
              std::size_t(res.upsampled));
  print_quantiles("projected to truth", dE, dB);
  print_quantiles("upsampled to truth", dU, dB);
  {
    // what a line fit through the edge cloud would give: every projected point
    // moved onto the principal line of its projected neighbours within R/2
    std::vector<QMP::internal::Feature_curves::Vec3> V;
    for(std::size_t i = 0; i < res.edge_points; ++i) V.emplace_back(E[i].x(), E[i].y(), E[i].z());
    QMP::internal::Feature_curves::Point_search<K> es(std::vector<Point>(E.begin(), E.begin() + std::ptrdiff_t(res.edge_points)));
    std::vector<double> dL;
    std::vector<std::size_t> nb;
    for(std::size_t i = 0; i < V.size(); ++i)
    {
      es.in_ball(E[i], 0.5 * R, nb);
      if(nb.size() < 5) continue;
      QMP::internal::Feature_curves::Pca_3 pca = QMP::internal::Feature_curves::compute_pca(V, nb);
      QMP::internal::Feature_curves::Vec3 d = V[i] - pca.centroid;
      QMP::internal::Feature_curves::Vec3 q = pca.centroid + d.dot(pca.axis[0]) * pca.axis[0];
      dL.push_back(td(Point(q.x(), q.y(), q.z())));
    }
    print_quantiles("projected, line-fit", dL, dB);
  }
  x.grow_polylines();
  std::vector<double> dP;
  for(const auto& pl : x.polylines()) for(const Point& p : pl) dP.push_back(td(p));
  std::printf("#   stage 3 (%.1f s): %zu polylines\n", res.stage_seconds[2], x.polylines().size());
  print_quantiles("polyline vertices", dP, dB);
  x.complete_polylines();
  std::printf("#   stage 4 (%.1f s): gaps %zu corners %zu splits %zu darts %zu\n", res.stage_seconds[3],
              std::size_t(res.gaps_bridged), std::size_t(res.corners_created), std::size_t(res.edges_split),
              std::size_t(res.darts));
  {
    // the completed polylines, sampled every 0.001 d_B (what the spline fit starts from)
    std::vector<double> dC;
    for(const auto& pl : x.polylines())
      for(std::size_t k = 0; k + 1 < pl.size(); ++k)
      {
        const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(pl[k], pl[k + 1])));
        const std::size_t m = (std::max)(std::size_t(1), std::size_t(std::ceil(l / (0.001 * dB))));
        for(std::size_t j = 0; j < m; ++j)
          dC.push_back(td(pl[k] + (pl[k + 1] - pl[k]) * (double(j) / double(m))));
      }
    print_quantiles("completed polylines", dC, dB);
  }
  x.fit_curves();
  std::vector<Point> samples;
  for(const auto& pl : res.sampled_curves(0.001 * dB)) samples.insert(samples.end(), pl.begin(), pl.end());
  std::vector<double> dS;
  for(const Point& p : samples) dS.push_back(td(p));
  print_quantiles("curve samples", dS, dB);
  QMP::Feature_accuracy a = QMP::feature_accuracy<K>(samples, res.corners, truth, truth_corners, dB);
  std::printf("#   stage 5 (%.1f s): %zu curves; total %.1f s; mean %.5f max %.4f cov@0.01 %.3f prec@0.01 %.3f F1@0.01 %.3f F1@0.02 %.3f corners P/R %.2f/%.2f\n",
              res.stage_seconds[4], res.curves.size(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), a.mean, a.max,
              a.coverage[1], a.precision[1], a.f1[1], a.f1[2], a.corner_precision, a.corner_recall);
  std::fflush(stdout);
}

int main(int argc, char** argv)
{
  std::string model = std::string(QMP_CGAL_DATA_DIR) + "/meshes/fandisk.off";
  std::size_t npoints = 100000;
  std::string noise_kind = "uniform";
  std::vector<double> levels = {0., 0.01, 0.02, 0.04};
  std::vector<double> radius_factors = {0.};  // 0: the library default (from spacing and estimated noise)
  unsigned seed = 1;
  double angle = 30., vcm_threshold = 0.16;
  bool vcm = true, diagnose = false, breakdown = false;
  int stride = 0;    // --stride K: candidate_stride(K); without it the library's automatic choice
  double fold_gain = -1.;   // --fold-gain G: fold_gain(G); negative: the library's default
  double fold_bend = -1.;   // --fold-bend B: fold_bend(B); negative: the library's default
  double max_rounding = QMP::Feature_curve_extractor<K>::default_max_rounding;   // --max-rounding M
  int denoise = -1;   // --denoise N: denoising_iterations(N); without it the library's automatic choice
  std::string write_points;
  std::vector<double> vcm_offset = {5., 10.}, vcm_convolution = {3., 6.};
  for(int i = 1; i < argc; ++i)
  {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if(i + 1 >= argc) { std::cerr << a << " needs a value\n"; std::exit(2); }
      return argv[++i];
    };
    if(a == "--model") model = next();
    else if(a == "--points") npoints = std::size_t(std::atol(next().c_str()));
    else if(a == "--noise") noise_kind = next();
    else if(a == "--levels") levels = parse_list(next());
    else if(a == "--seed") seed = unsigned(std::atol(next().c_str()));
    else if(a == "--angle") angle = std::atof(next().c_str());
    else if(a == "--radius-factors") radius_factors = parse_list(next());
    else if(a == "--no-vcm") vcm = false;
    else if(a == "--denoise") denoise = int(std::atol(next().c_str()));
    else if(a == "--stride") stride = int(std::atol(next().c_str()));
    else if(a == "--fold-gain") fold_gain = std::atof(next().c_str());
    else if(a == "--fold-bend") fold_bend = std::atof(next().c_str());
    else if(a == "--max-rounding") max_rounding = std::atof(next().c_str());   // strtod reads "inf"
    else if(a == "--diagnose") diagnose = true;
    else if(a == "--breakdown") breakdown = true;
    else if(a == "--vcm-threshold") vcm_threshold = std::atof(next().c_str());
    else if(a == "--write-points") write_points = next();
    else if(a == "--vcm-offset") vcm_offset = parse_list(next());
    else if(a == "--vcm-convolution") vcm_convolution = parse_list(next());
    else { std::cerr << "unknown option " << a << "\n"; return 2; }
  }
  if(noise_kind != "uniform" && noise_kind != "gaussian") { std::cerr << "--noise uniform|gaussian\n"; return 2; }
  if(stride < 0) { std::cerr << "--stride K: K >= 1 (0: automatic)\n"; return 2; }

  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(model, mesh) || mesh.is_empty()) { std::cerr << "cannot read " << model << "\n"; return 1; }
  PMP::triangulate_faces(mesh);
  std::vector<Point> vertices(mesh.points().begin(), mesh.points().end());
  K::Iso_cuboid_3 box = CGAL::bounding_box(vertices.begin(), vertices.end());
  const double dB = std::sqrt(CGAL::squared_distance(box.min(), box.max()));
  std::vector<Point> truth_corners;
  std::vector<std::vector<Point>> truth = QMP::sharp_edge_polylines(mesh, angle, truth_corners);
  double truth_length = 0;
  for(const auto& pl : truth)
    for(std::size_t i = 1; i < pl.size(); ++i) truth_length += std::sqrt(CGAL::squared_distance(pl[i - 1], pl[i]));

  std::vector<Point> clean;
  {
    // CGAL 5.5 draws the points inside the faces from the time-seeded default generator:
    // seeded too, two runs sample the same points
    const QMP::internal::Seeded_default_random seeded(seed);
    PMP::sample_triangle_mesh(mesh, std::back_inserter(clean),
                              CGAL::parameters::number_of_points_on_faces(npoints).do_sample_vertices(false)
                                .do_sample_edges(false).random_seed(seed));
  }
  const double spacing = QMP::Feature_curve_extractor<K>::estimate_average_spacing(clean);

  std::printf("# model %s: %zu vertices, d_B %.6g; truth: %zu polylines (length %.4g d_B), %zu corners (angle %.0f deg)\n",
              model.c_str(), std::size_t(mesh.number_of_vertices()), dB, truth.size(), truth_length / dB,
              truth_corners.size(), angle);
  std::printf("# %zu points sampled on faces (seed %u), average spacing %.4g = %.5f d_B, %s noise\n", clean.size(), seed,
              spacing, spacing / dB, noise_kind.c_str());
  std::printf("# radii of both methods are multiples of the average spacing of the noise-free sample\n");
  std::printf("# distances in d_B; cov/prec/F1 at delta = 0.005 0.01 0.02; corners matched within 0.02 d_B; "
              "time s, peak RSS MB of the method's own process\n");
  std::printf("%-6s %6s %7s %8s %7s | %-23s | %-17s | %-17s | %-17s | %-9s | %5s | %s\n", "method", "noise", "points",
              "time", "peakMB", "mean rms max", "coverage", "precision", "F1", "cornerP/R", "out", "parameters");

  for(double level : levels)
  {
    std::mt19937 gen(seed * 7919u + unsigned(level * 1e6));
    std::uniform_real_distribution<double> U(-1., 1.);
    std::normal_distribution<double> N(0., 1.);
    std::vector<Point> pts;
    pts.reserve(clean.size());
    for(const Point& p : clean)
    {
      double x = 0, y = 0, z = 0;
      if(level > 0)
      {
        if(noise_kind == "uniform")
          do { x = U(gen); y = U(gen); z = U(gen); } while(x * x + y * y + z * z > 1.);
        else { x = N(gen); y = N(gen); z = N(gen); }
      }
      pts.push_back(Point(p.x() + level * dB * x, p.y() + level * dB * y, p.z() + level * dB * z));
    }
    if(!write_points.empty())
    {
      std::string f = write_points + "_" + std::to_string(level) + ".xyz";
      CGAL::IO::write_points(f, pts, CGAL::parameters::stream_precision(17));
      std::printf("# wrote %s\n", f.c_str());
    }

    if(diagnose)
    {
      for(double factor : radius_factors) diagnose_run(pts, clean, truth, truth_corners, dB, spacing, factor);
      continue;
    }

    // ---- ours (RMLS radius swept like VCM's radii, best F1 reported)
    Row best_ours;
    bool have_ours = false;
    for(double factor : radius_factors)
    {
      Row r;
      bool ok = in_child([&]() {
        Row row;
        auto t0 = std::chrono::steady_clock::now();
        auto extract = [&](const auto& np) {
          return factor > 0 ?
            QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts, QMP::parameters::rmls_radius(factor * spacing, np)) :
            QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts, np);
        };
        // 0 for denoising_iterations and candidate_stride: the library's automatic choice
        const unsigned int automatic_passes = (std::numeric_limits<unsigned int>::max)();
        QMP::Feature_curves_3<K> res = extract(QMP::parameters::denoising_iterations(
            denoise < 0 ? automatic_passes : unsigned(denoise), QMP::parameters::candidate_stride(unsigned(stride),
            QMP::parameters::fold_gain(fold_gain >= 0. ? fold_gain : QMP::Feature_curve_extractor<K>::default_fold_gain,
              QMP::parameters::fold_bend(fold_bend >= 0. ? fold_bend : QMP::Feature_curve_extractor<K>::default_fold_bend,
              QMP::parameters::max_rounding(max_rounding))))));
        row.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::vector<Point> samples;
        std::vector<std::size_t> owner;
        const std::vector<std::vector<Point>> sampled = res.sampled_curves(0.001 * dB);
        for(std::size_t c = 0; c < sampled.size(); ++c)
        {
          samples.insert(samples.end(), sampled[c].begin(), sampled[c].end());
          owner.insert(owner.end(), sampled[c].size(), c);
        }
        row.acc = QMP::feature_accuracy<K>(samples, res.corners, truth, truth_corners, dB);
        if(breakdown) print_corner_breakdown(samples, owner, res, truth, truth_corners, dB, res.rmls_radius);
        if(breakdown) print_separation_breakdown(samples, truth, dB, res.rmls_radius);
        row.outputs = double(res.curves.size());
        row.corners = double(res.corners.size());
        for(int s = 0; s < 5; ++s) row.stage[s] = res.stage_seconds[std::size_t(s)];
        row.denoise = res.denoising_seconds;
        row.border = double(res.border_points);
        row.candidates = double(res.candidates);
        row.stride = double(res.candidate_stride);
        row.tau = res.tau;
        row.param = res.rmls_radius / spacing;
        row.noise = res.noise_scale / dB;
        return row;
      }, r);
      if(!ok) { std::printf("ours   %6.3f failed\n", level); continue; }
      char note[320];
      std::snprintf(note, sizeof(note), "R=%.1f*spacing%s curves (noise %.4f d_B, tau %.3g, |F| %.0f, stride %.0f, denoising %.1f s (%.0f border points), stages %.1f/%.1f/%.1f/%.1f/%.1f s)",
                    r.param, factor > 0 ? "" : " (auto)", r.noise, r.tau, r.candidates, r.stride, r.denoise, r.border, r.stage[0], r.stage[1], r.stage[2], r.stage[3], r.stage[4]);
      print_row(radius_factors.size() > 1 ? "  ours" : "ours", level, pts.size(), r, note);
      if(!have_ours || r.acc.f1[1] > best_ours.acc.f1[1]) { best_ours = r; have_ours = true; }
    }
    if(have_ours && radius_factors.size() > 1)
    {
      char note[128];
      std::snprintf(note, sizeof(note), "best ours by F1@0.01: R=%.1f*spacing", best_ours.param);
      print_row("ours", level, pts.size(), best_ours, note);
    }

    // ---- CGAL VCM: flagged points, radius grid, best F1 at delta 0.01
    if(vcm)
    {
      Row best;
      bool have = false;
      for(double Rk : vcm_offset)
        for(double rk : vcm_convolution)
        {
          Row r;
          bool ok = in_child([&]() {
            Row row;
            auto t0 = std::chrono::steady_clock::now();
            std::vector<std::array<double, 6>> cov;
            CGAL::compute_vcm(pts, cov, Rk * spacing, rk * spacing, CGAL::parameters::geom_traits(K()));
            std::vector<Point> flagged;
            for(std::size_t i = 0; i < pts.size(); ++i)
              if(CGAL::vcm_is_on_feature_edge(cov[i], vcm_threshold)) flagged.push_back(pts[i]);
            row.time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            row.acc = QMP::feature_accuracy<K>(flagged, std::vector<Point>(), truth, truth_corners, dB);
            row.outputs = double(flagged.size());
            row.param = Rk;
            row.param2 = rk;
            return row;
          }, r);
          if(!ok) continue;
          char note[128];
          std::snprintf(note, sizeof(note), "VCM R=%.0f r=%.0f (x spacing) threshold %.2f, flagged points", Rk, rk, vcm_threshold);
          print_row("  vcm", level, pts.size(), r, note);
          if(!have || r.acc.f1[1] > best.acc.f1[1]) { best = r; have = true; }
        }
      if(have)
      {
        char note[128];
        std::snprintf(note, sizeof(note), "best VCM by F1@0.01: R=%.0f r=%.0f (x spacing)", best.param, best.param2);
        print_row("vcm", level, pts.size(), best, note);
      }
    }
  }
  return EXIT_SUCCESS;
}
