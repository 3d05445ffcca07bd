// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature curves on constructed input. Completion (seed 3.2.4) of constructed
// polylines: an end that stops at a corner, with the other ends of that corner beside
// it and outside its cone, does not split a polyline beyond the corner; the other ends
// make the corner with it. Without ends converging to it, or when they are farther than
// the polyline, the end splits the polyline as before. Growing (seed 3.2.3) on the edge
// cloud of a circle of radius 2.5 and 3 s_max: one polyline around it with the
// half-length retry, broken into pieces without it. Corner refinement of noisy input: three
// straight curves whose ends bend to a misplaced corner get the corner where they meet.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Polylines.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace FC = CGAL::Quad_mesh_processing::internal::Feature_curves;

static int failures = 0;
static void expect(bool ok, const std::string& what)
{
  if(!ok) { ++failures; std::cerr << "FAILED: " << what << std::endl; }
  else std::cout << "ok: " << what << std::endl;
}

// a straight polyline from `a` with `n` unit steps along `d`
static FC::Feature_polyline line(const FC::Vec3& a, const FC::Vec3& d, int n)
{
  FC::Feature_polyline f;
  for(int k = 0; k <= n; ++k) f.pts.push_back(a + double(k) * d);
  return f;
}

struct Completed
{
  std::vector<FC::Feature_polyline> polys;
  std::vector<FC::Vec3> corners;
  FC::Completion_stats stats;
};

// s_max 1, aperture 60 degrees, range 1.5 s_max, growth angle 30 degrees; no corner
// projection (the corner is the point closest to the tangent lines, or the split vertex)
static Completed complete(std::vector<FC::Feature_polyline> polys)
{
  Completed c;
  c.polys = polys;
  auto no_projection = [](const FC::Vec3&, FC::Vec3&) { return false; };
  c.stats = FC::complete_polylines(c.polys, c.corners, 1., 60., 1.5, 30., no_projection);
  return c;
}

int main()
{
  const FC::Vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1), O(0, 0, 0);
  // A ends at the corner O (tangent +y); D runs along z at y = 1.2, within the cone of A
  const FC::Feature_polyline A = line(FC::Vec3(0, -5, 0), Y, 5);
  const FC::Feature_polyline D = line(FC::Vec3(0, 1.2, -5), Z, 10);

  {
    // the other two edges of the corner stop 0.9 before it, beside A's end
    const FC::Feature_polyline B = line(FC::Vec3(-5.9, 0, 0), X, 5);
    const FC::Feature_polyline C = line(FC::Vec3(0, 0, -5.9), Z, 5);
    const Completed r = complete({A, B, C, D});
    expect(r.stats.splits == 0, "three ends at a corner: no split of the polyline beyond it");
    expect(r.corners.size() == 1, "three ends at a corner: one corner (got " + std::to_string(r.corners.size()) + ")");
    expect(r.corners.size() == 1 && (r.corners[0] - O).norm() < 1e-9, "three ends at a corner: the corner is where the edges meet");
    expect(r.polys.size() == 4, "three ends at a corner: four polylines (got " + std::to_string(r.polys.size()) + ")");
    int at_corner = 0;
    for(const auto& f : r.polys) at_corner += (f.node[0] == 0 ? 1 : 0) + (f.node[1] == 0 ? 1 : 0);
    expect(at_corner == 3, "three ends at a corner: three ends use it (got " + std::to_string(at_corner) + ")");
    bool d_intact = false;
    for(const auto& f : r.polys)
      if(f.pts.size() == D.pts.size() && (f.pts.front() - D.pts.front()).norm() == 0. && f.node[0] < 0 && f.node[1] < 0)
        d_intact = true;
    expect(d_intact, "three ends at a corner: the polyline beyond it is unchanged");
  }
  {
    // A alone: it splits D at its vertex (0, 1.2, 0)
    const Completed r = complete({A, D});
    expect(r.stats.splits == 1, "an end alone splits the polyline in its cone");
    expect(r.corners.size() == 1 && (r.corners[0] - FC::Vec3(0, 1.2, 0)).norm() < 1e-12,
           "an end alone: the corner is the split vertex");
    expect(r.polys.size() == 3, "an end alone: the split polyline is two");
  }
  {
    // a converging end farther (1.4) than the polyline (1.2) does not hold the split back
    const FC::Feature_polyline B = line(FC::Vec3(-6.4, 0, 0), X, 5);
    const Completed r = complete({A, B, D});
    bool split = false;
    for(const FC::Vec3& c : r.corners) split = split || (c - FC::Vec3(0, 1.2, 0)).norm() < 1e-12;
    // (B's end then splits A at its former end, now an interior vertex)
    expect(split, "a converging end beyond the split distance: the split is made");
  }
  {
    // an end nearer than the polyline whose cone does not hold A's end (tangent +z)
    const FC::Feature_polyline B = line(FC::Vec3(-0.9, 0, -5), Z, 5);
    const Completed r = complete({A, B, D});
    expect(r.stats.splits == 1, "an end not converging to it: the split is made");
  }
  // corner refinement (noisy input): three straight curves along the axes meet at O, but their
  // ends bend over the last s_max to a corner made 0.46 s_max away from O; refine_corners() with
  // the extractor's window (1.5 to 5.5 s_max from the corner) and range (3 s_max) moves it to O
  {
    const FC::Vec3 c0(0.3, -0.2, 0.25);
    auto bent = [&](const FC::Vec3& d, const FC::Vec3& corner) {
      FC::Feature_polyline f;
      for(int k = 32; k >= 4; --k) f.pts.push_back((0.25 * double(k)) * d); // 8 s_max down to 1 s_max from O
      f.pts.push_back(0.5 * d + 0.5 * corner);
      f.pts.push_back(corner);
      f.node[1] = 0;
      return f;
    };
    std::vector<FC::Feature_polyline> polys = { bent(X, c0), bent(Y, c0), bent(Z, c0) };
    std::vector<FC::Vec3> corners = { c0 };
    const std::size_t moved = FC::refine_corners(polys, corners, 1.5, 4., 3.);
    expect(moved == 1 && corners[0].norm() < 1e-9,
           "refine_corners: the corner moves to where the three curves meet (" + std::to_string(corners[0].norm()) + " from it)");
    bool ends = true;
    for(const auto& f : polys) ends = ends && (f.pts.back() - corners[0]).norm() == 0.;
    expect(ends, "refine_corners: the ends of the three curves follow the corner");
    // with a range of 0.4 s_max, shorter than the move (0.46), the corner and the ends stay
    std::vector<FC::Feature_polyline> polys_near = { bent(X, c0), bent(Y, c0), bent(Z, c0) };
    std::vector<FC::Vec3> corners_near = { c0 };
    expect(FC::refine_corners(polys_near, corners_near, 1.5, 4., 0.4) == 0 && corners_near[0] == c0 &&
               polys_near[0].pts.back() == c0,
           "refine_corners: a corner farther from the meeting point than the range is not moved");
    // a corner with a single curve has no second line: it stays
    std::vector<FC::Feature_polyline> one = { bent(X, c0) };
    std::vector<FC::Vec3> corner_one = { c0 };
    expect(FC::refine_corners(one, corner_one, 1.5, 4., 3.) == 0 && corner_one[0] == c0,
           "refine_corners: a corner of one curve is not moved");
  }
  // growing around circles (s_max 1, an edge point every 0.05)
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  const double pi = 3.14159265358979323846;
  for(double radius : { 2.5, 3., 5. })
  {
    std::vector<FC::Vec3> E;
    const int n = int(2. * pi * radius / 0.05);
    for(int k = 0; k < n; ++k)
      E.emplace_back(radius * std::cos(2. * pi * k / n), radius * std::sin(2. * pi * k / n), 0.);
    const std::string name = "circle of radius " + std::to_string(radius) + " s_max";
    auto length = [](const std::vector<FC::Vec3>& p) {
      double l = 0.;
      for(std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
      return l;
    };
    const auto with = FC::grow_polylines<CGAL::Sequential_tag, K>(E, 1., 30., 3, 0.5);
    expect(with.size() == 1 && length(with[0]) > 0.95 * 2. * pi * radius,
           name + ", half-length retry: one polyline around it (got " + std::to_string(with.size()) + ")");
    const auto without = FC::grow_polylines<CGAL::Sequential_tag, K>(E, 1., 30., 3, 0.);
    if(radius < 4.)
      expect(without.size() > 1, name + ", no retry: broken into " + std::to_string(without.size()) + " polylines");
    else
      expect(without.size() == 1, name + ", no retry: one polyline (a step turns by less than the growth angle)");
  }
  if(failures) std::cerr << failures << " check(s) failed" << std::endl;
  return failures ? 1 : 0;
}
