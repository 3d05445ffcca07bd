// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: the erosion test of the vertex moves of smoothing and of edge rotations. A move
// that slides the vertices of a sharp tip or ridge along the surface (or pulls them inside)
// leaves the input's extremities uncovered, although every vertex stays on the input: the
// distance of the moved vertices and of the quad centroids to the input does not see it.
// The test looks the other way, from the input to the quads: the vertices of the input that
// were within `e` of the old quads must be within `e` of the new ones.
//
// With a bound E (`max_relative_error` of simplify_quad_mesh() and qcoarsen()), the same guard tests every
// change of the mesh both ways, on the triangulation of split_along_02() (quad_triangulation.h,
// the one on which the package measures distances): the input's
// vertices within E of the old quads stay within E of the new ones, and the samples of the new
// quads are within E of the input.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_EROSION_GUARD_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_EROSION_GUARD_H

#include <CGAL/Quad_mesh_processing/Reference_surface.h>
#include <CGAL/Quad_mesh_processing/internal/quad_triangulation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {

// A quad as triangles, in the reference's kernel: the fan of four triangles around its
// centroid (`split == false`), or the two triangles of split_along_02().
template <typename Kernel>
struct Fan_quad
{
  typedef typename Kernel::Point_3 Point_3;
  std::array<typename Kernel::Triangle_3, 4> t;
  std::size_t n = 4; // the triangles t[0 .. n)
  CGAL::Bbox_3 box;

  template <typename Point>
  explicit Fan_quad(const std::array<Point, 4>& q, bool split = false)
  {
    std::array<Point_3, 4> c;
    double m[3] = { 0., 0., 0. };
    for(int i = 0; i < 4; ++i)
    {
      c[i] = Point_3(CGAL::to_double(q[i].x()), CGAL::to_double(q[i].y()), CGAL::to_double(q[i].z()));
      for(int k = 0; k < 3; ++k) m[k] += 0.25 * CGAL::to_double(c[i][k]);
      box += c[i].bbox();
    }
    if(split)
    {
      n = 2;
      if(split_along_02(q))
      {
        t[0] = typename Kernel::Triangle_3(c[0], c[1], c[2]);
        t[1] = typename Kernel::Triangle_3(c[0], c[2], c[3]);
      }
      else
      {
        t[0] = typename Kernel::Triangle_3(c[1], c[2], c[3]);
        t[1] = typename Kernel::Triangle_3(c[1], c[3], c[0]);
      }
      return;
    }
    const Point_3 mc(m[0], m[1], m[2]);
    for(int i = 0; i < 4; ++i) t[i] = typename Kernel::Triangle_3(c[i], c[(i + 1) % 4], mc);
  }
  const typename Kernel::Triangle_3* begin() const { return t.data(); }
  const typename Kernel::Triangle_3* end() const { return t.data() + n; }
};

// The squared distance from x to the nearest of the quads (infinite without quads).
template <typename Kernel>
double squared_distance_to_quads(const typename Kernel::Point_3& x, const std::vector<Fan_quad<Kernel>>& quads)
{
  double best = std::numeric_limits<double>::infinity();
  for(const Fan_quad<Kernel>& f : quads)
    for(const auto& t : f) best = (std::min)(best, CGAL::to_double(CGAL::squared_distance(x, t)));
  return best;
}

// Is x within distance e of the quad f? (its box first, then its triangles)
template <typename Kernel>
bool within_quad(const typename Kernel::Point_3& x, const Fan_quad<Kernel>& f, double e)
{
  const double px = CGAL::to_double(x.x()), py = CGAL::to_double(x.y()), pz = CGAL::to_double(x.z());
  const CGAL::Bbox_3& b = f.box;
  if(px < b.xmin() - e || px > b.xmax() + e || py < b.ymin() - e || py > b.ymax() + e || pz < b.zmin() - e ||
     pz > b.zmax() + e)
    return false;
  const double e2 = e * e;
  for(const auto& t : f)
    if(CGAL::to_double(CGAL::squared_distance(x, t)) <= e2) return true;
  return false;
}

// Is x in the box b? (the first of the two passes of Erosion_guard's searches: the quads whose
// box holds a point are the likeliest to be within the distance of it)
template <typename Point_3>
bool in_box(const Point_3& x, const CGAL::Bbox_3& b)
{
  const double px = CGAL::to_double(x.x()), py = CGAL::to_double(x.y()), pz = CGAL::to_double(x.z());
  return px >= b.xmin() && px <= b.xmax() && py >= b.ymin() && py <= b.ymax() && pz >= b.zmin() && pz <= b.zmax();
}

// The erosion test: every vertex of `ref` within e of the quads `before` is within e of the
// quads `after` (the two ranges cover the same region of the mesh), each quad as the fan of four
// triangles around its centroid. A measurement in double precision (a bound on the error, not a
// validity decision).
//
// With a finite `bound` E as well (the error bound of the simplification algorithms,
// `max_relative_error`), the same holds for the vertices of `ref` within E, with each quad as the
// two triangles of split_along_02() (the triangulation on which the package measures
// its Hausdorff error and builds `ref`), and the quads `after` must be within E of `ref` at their sample points
// (25 points on these triangles, their corners included). Applied to every change of a mesh that starts within E of
// `ref` both ways (the input itself, whose triangles are those of `ref`, or its linear split), it
// keeps the vertices of `ref` within E of the mesh and the samples of the mesh within E of `ref`.
template <typename Kernel>
class Erosion_guard
{
public:
  typedef typename Kernel::Point_3 Point_3;

  // no test without a reference, or with e <= 0 and no bound below the reference's d_B (a larger
  // bound holds for every mesh in the reference's bounding box, and its search radius would
  // gather every vertex of the reference at every test)
  Erosion_guard(const Reference_surface<Kernel>* ref, double e, double bound = std::numeric_limits<double>::infinity())
    : e_(e > 0. ? e : 0.), bound_(ref && bound < ref->bbox_diagonal() ? bound : std::numeric_limits<double>::infinity())
  {
    ref_ = (e_ > 0. || std::isfinite(bound_)) ? ref : nullptr;
  }

  // the guard with e and the bound given relative to the reference's d_B (an infinite or NaN
  // `bound_fraction`: no bound)
  static Erosion_guard relative(const Reference_surface<Kernel>* ref, double e_fraction, double bound_fraction)
  {
    const double d = ref ? ref->bbox_diagonal() : 0.;
    return Erosion_guard(ref, e_fraction * d,
                         std::isfinite(bound_fraction) ? bound_fraction * d : std::numeric_limits<double>::infinity());
  }

  bool active() const { return ref_ != nullptr; }

  // Takes `before`, the quads before the change. The vertices of the reference within e (and
  // within the bound) of them are gathered by the first call of keeps() that needs them.
  template <typename QuadRange>
  void set_before(const QuadRange& before)
  {
    before_.clear();
    gathered_.clear();
    is_gathered_ = false;
    if(!ref_) return;
    for(const auto& q : before) before_.push_back(to_points(q));
  }

  // true iff every vertex of the reference within e (within the bound) of `before` is within e
  // (within the bound) of `after`, and, with a bound, the samples of `after` are within it
  template <typename QuadRange>
  bool keeps(const QuadRange& after)
  {
    if(!ref_) return true;
    // (the fans only for the erosion level, the split triangles only for the bound)
    fans_.clear();
    splits_.clear();
    boxes_.clear();
    for(const auto& q : after)
    {
      if(e_ > 0.) fans_.emplace_back(q);
      if(bounded())
      {
        splits_.emplace_back(q, true);
        if(!samples_within(splits_.back(), bound_)) return false;
      }
      boxes_.push_back(e_ > 0. ? fans_.back().box : splits_.back().box);
    }
    if(!is_gathered_) gather();
    if(gathered_.empty()) return true;
    for(Gathered& g : gathered_) g.got = 0;
    // the gathered vertices (sorted by x) in the slab of each quad's box, widened by the larger level
    // in two passes: first each quad against the vertices in its box, then against the others
    for(int pass = 0; pass < 2; ++pass)
      for(std::size_t i = 0; i < boxes_.size(); ++i)
      {
        const double margin = pass == 0 ? 0. : level();
        const double lo = boxes_[i].xmin() - margin, hi = boxes_[i].xmax() + margin;
        auto it = std::lower_bound(gathered_.begin(), gathered_.end(), lo,
                                   [](const Gathered& x, double v) { return CGAL::to_double(x.p.x()) < v; });
        for(; it != gathered_.end() && CGAL::to_double(it->p.x()) <= hi; ++it)
        {
          const unsigned char missing = static_cast<unsigned char>(it->need & ~it->got);
          if(!missing || in_box(it->p, boxes_[i]) != (pass == 0)) continue;
          if((missing & 1) && within_quad<Kernel>(it->p, fans_[i], e_)) it->got |= 1;
          if((missing & 2) && within_quad<Kernel>(it->p, splits_[i], bound_)) it->got |= 2;
        }
      }
    for(const Gathered& g : gathered_)
      if(g.need & ~g.got) return false;
    return true;
  }

private:
  bool bounded() const { return std::isfinite(bound_); }
  // the larger of the two distances tested
  double level() const { return (std::max)(e_, bounded() ? bound_ : 0.); }

  // the vertices of the reference within e (and within the bound) of the quads before_, one entry
  // per point with the union of its levels, sorted: one kd-tree query at the larger level around
  // all the quads when they are close together (a ring), else one per quad (a long strip)
  void gather()
  {
    is_gathered_ = true;
    gathered_.clear();
    if(before_.empty()) return;
    before_fans_.clear();
    before_splits_.clear();
    before_boxes_.clear();
    CGAL::Bbox_3 all;
    double largest = 0.;
    for(const std::array<Point_3, 4>& q : before_)
    {
      if(e_ > 0.) before_fans_.emplace_back(q);
      if(bounded()) before_splits_.emplace_back(q, true);
      before_boxes_.push_back(e_ > 0. ? before_fans_.back().box : before_splits_.back().box);
      all += before_boxes_.back();
      largest = (std::max)(largest, diagonal(before_boxes_.back()));
    }
    // the levels of y that the quads [i, j) give it
    const unsigned char all_levels = static_cast<unsigned char>((e_ > 0. ? 1 : 0) | (bounded() ? 2 : 0));
    // (in two passes: first the quads whose box holds y, then the others)
    auto add = [&](const Point_3& y, std::size_t i, std::size_t j) {
      unsigned char need = 0;
      for(int pass = 0; pass < 2; ++pass)
        for(std::size_t k = i; k < j && need != all_levels; ++k)
        {
          if(in_box(y, before_boxes_[k]) != (pass == 0)) continue;
          if(!(need & 1) && e_ > 0. && within_quad<Kernel>(y, before_fans_[k], e_)) need |= 1;
          if(!(need & 2) && bounded() && within_quad<Kernel>(y, before_splits_[k], bound_)) need |= 2;
        }
      if(need) gathered_.push_back(Gathered{ y, need, 0 });
    };
    if(diagonal(all) <= 3. * largest)
    {
      near_.clear();
      near_quad(all);
      for(const Point_3& y : near_) add(y, 0, before_boxes_.size());
    }
    else
      for(std::size_t i = 0; i < before_boxes_.size(); ++i)
      {
        near_.clear();
        near_quad(before_boxes_[i]);
        for(const Point_3& y : near_) add(y, i, i + 1);
      }
    std::sort(gathered_.begin(), gathered_.end(), [](const Gathered& x, const Gathered& y) { return less_xyz(x.p, y.p); });
    std::size_t n = 0;
    for(std::size_t i = 0; i < gathered_.size(); ++i)
    {
      if(n > 0 && !less_xyz(gathered_[n - 1].p, gathered_[i].p)) gathered_[n - 1].need |= gathered_[i].need;
      else gathered_[n++] = gathered_[i];
    }
    gathered_.resize(n);
  }

  template <typename Point>
  static std::array<Point_3, 4> to_points(const std::array<Point, 4>& q)
  {
    std::array<Point_3, 4> c;
    for(std::size_t i = 0; i < 4; ++i)
      c[i] = Point_3(CGAL::to_double(q[i].x()), CGAL::to_double(q[i].y()), CGAL::to_double(q[i].z()));
    return c;
  }

  // Are the samples of the quad `split` (its two triangles of split_along_02(), the diagonal
  // t[0][0] t[0][2] = t[1][0] t[1][1]) within r of the reference? The samples are the points at
  // the barycentric coordinates (i/4, j/4, k/4) of both triangles, the diagonal's once (the corners
  // included): 25 points.
  bool samples_within(const Fan_quad<Kernel>& split, double r)
  {
    for(std::size_t t = 0; t < 2; ++t)
    {
      const Point_3 a = split.t[t][0], b = split.t[t][1], c = split.t[t][2];
      for(int i = 0; i <= 4; ++i)
        for(int j = 0; i + j <= 4; ++j)
        {
          const int k = 4 - i - j;
          if(t == 1 && k == 0) continue; // on the diagonal, done in the first triangle
          const double wa = 0.25 * i, wb = 0.25 * j, wc = 0.25 * k;
          const Point_3 x(wa * a.x() + wb * b.x() + wc * c.x(), wa * a.y() + wb * b.y() + wc * c.y(),
                          wa * a.z() + wb * b.z() + wc * c.z());
          if(!ref_->is_within(x, r, hint_)) return false;
        }
    }
    return true;
  }

  // a vertex of the reference gathered by set_before(): the levels it must keep (1: e, 2: the
  // bound) and those keeps() found
  struct Gathered
  {
    Point_3 p;
    unsigned char need, got;
  };
  static double diagonal(const CGAL::Bbox_3& b)
  {
    return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) + CGAL::square(b.zmax() - b.zmin()));
  }
  static bool less_xyz(const Point_3& a, const Point_3& b)
  {
    const double ax = CGAL::to_double(a.x()), bx = CGAL::to_double(b.x());
    if(ax != bx) return ax < bx;
    const double ay = CGAL::to_double(a.y()), by = CGAL::to_double(b.y());
    if(ay != by) return ay < by;
    return CGAL::to_double(a.z()) < CGAL::to_double(b.z());
  }
  // appends to near_ the vertices of the reference that may be within the larger level of a quad
  // with the box b
  void near_quad(const CGAL::Bbox_3& b)
  {
    const Point_3 c(0.5 * (b.xmin() + b.xmax()), 0.5 * (b.ymin() + b.ymax()), 0.5 * (b.zmin() + b.zmax()));
    ref_->vertices_within(c, 0.5 * diagonal(b) + level(), near_);
  }

  const Reference_surface<Kernel>* ref_;
  double e_, bound_;
  std::vector<Fan_quad<Kernel>> fans_, splits_; // the quads `after` of the last keeps()
  std::vector<CGAL::Bbox_3> boxes_;              // their boxes
  std::vector<std::array<Point_3, 4>> before_;  // the corners of `before`
  std::vector<Fan_quad<Kernel>> before_fans_, before_splits_; // gather()'s quads
  std::vector<CGAL::Bbox_3> before_boxes_;                   // their boxes
  std::optional<typename Kernel::Triangle_3> hint_; // the triangle of the reference found last by samples_within()
  bool is_gathered_ = false;                    // gathered_ holds the vertices near before_
  std::vector<Point_3> near_;
  std::vector<Gathered> gathered_;
};

} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_EROSION_GUARD_H
