// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_VERTEX_PLACEMENT_H
#define CGAL_QUAD_MESH_PROCESSING_VERTEX_PLACEMENT_H

#include <CGAL/Quad_mesh_processing/Quad_quadrics.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>
#include <CGAL/number_utils.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The default vertex placement of the deleting operators, a model of the
 * `VertexPlacement` concept described below: the centroid of the merged
 * group, i.e. the midpoint of two vertices (`CGAL::midpoint()`), the centroid
 * of three (`CGAL::centroid()`), the average of the coordinates in double
 * precision for more.
 *
 * <b>The `VertexPlacement` concept.</b>
 * `collapse_diagonal()`, `collapse_polychord()` and `merge_quad_edge()` merge
 * groups of vertices into one vertex. The position of a merged vertex whose
 * group holds no constrained vertex (no feature and no boundary vertex, see
 * the documentation of each operator) is asked from the placement passed as
 * the named parameter `get_placement`. A model of this concept
 * (`VertexPlacement`) is a copyable functor with
 *
 * \code
 * Point operator()(const std::vector<vertex_descriptor>& group,
 *                  const PolygonMesh& pmesh, const VertexPointMap& vpm) const;
 * \endcode
 *
 * returning, by value, the point of the vertex that replaces the vertices of
 * `group` (2 vertices for `collapse_diagonal()` and for a crossed edge of a
 * simple polychord, 3 for `merge_quad_edge()`, more for the vertices merged by
 * a self-adjacent or self-intersecting polychord). It is called before the
 * mesh is modified, possibly for an operation that is then refused, so it must
 * not change any state. A non-finite result makes the operator refuse with
 * `invalid_input`.
 *
 * A placement that keeps per-vertex data up to date (as `QEM_placement` keeps
 * the quadrics of a `Quad_quadrics`) may in addition provide
 *
 * \code
 * State before_merge(const std::vector<vertex_descriptor>& group, const PolygonMesh& pmesh) const;
 * void  after_merge(const State& s, vertex_descriptor merged, const PolygonMesh& pmesh) const;
 * \endcode
 *
 * The operator calls `before_merge()` for every merged group (constrained
 * groups included) of a committed operation just before it modifies the mesh,
 * and `after_merge()` with the returned state and the surviving vertex just
 * after (not for a group whose vertex is removed in the same operation as a
 * doublet). They are never called for a refused operation.
 *
 * Models: `Centroid_placement` (the default), `QEM_placement`.
 *
 * The two hook shapes of earlier versions are still accepted:
 * `placement(h, pmesh, vpm)` by `collapse_diagonal()` (merging `source(h)`
 * and `target(next(h))`) and `placement(std::array<vertex_descriptor, 3>, pmesh, vpm)`
 * by `merge_quad_edge()`; they are used when the functor cannot be called
 * with a `std::vector` group. `Midpoint_placement` and
 * `Group_centroid_placement` are aliases of `Centroid_placement`.
 *
 *
 * It also accepts the two legacy hook shapes: `(h, pmesh, vpm)` returns the
 * midpoint of `source(h)` and `target(next(h))`, `(std::array<vertex_descriptor, 3>, pmesh, vpm)`
 * the centroid of the three vertices.
 */
struct Centroid_placement
{
  /// returns the centroid of the points of `group` (which must not be empty).
  template <typename PolygonMesh, typename VertexPointMap>
  typename boost::property_traits<VertexPointMap>::value_type
  operator()(const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& group,
             const PolygonMesh&, const VertexPointMap& vpm) const
  {
    typedef typename boost::property_traits<VertexPointMap>::value_type Point;
    // copies, never references into the map (a Surface_mesh may reallocate)
    if(group.size() == 1) return Point(get(vpm, group[0]));
    if(group.size() == 2)
    {
      const Point p = get(vpm, group[0]), q = get(vpm, group[1]);
      return CGAL::midpoint(p, q);
    }
    if(group.size() == 3)
    {
      const Point p0 = get(vpm, group[0]), p1 = get(vpm, group[1]), p2 = get(vpm, group[2]);
      return CGAL::centroid(p0, p1, p2);
    }
    double c[3] = { 0., 0., 0. };
    for(auto v : group)
    {
      const Point q = get(vpm, v);
      for(int k = 0; k < 3; ++k) c[k] += CGAL::to_double(q[k]);
    }
    const double w = double(group.size());
    return Point(c[0] / w, c[1] / w, c[2] / w);
  }

  /// legacy shape of `collapse_diagonal()`: the midpoint of `source(h)` and `target(next(h))`.
  template <typename PolygonMesh, typename VertexPointMap>
  typename boost::property_traits<VertexPointMap>::value_type
  operator()(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, const PolygonMesh& pmesh,
             const VertexPointMap& vpm) const
  {
    const auto p = get(vpm, source(h, pmesh));
    const auto q = get(vpm, target(next(h, pmesh), pmesh));
    return CGAL::midpoint(p, q);
  }

  /// legacy shape of `merge_quad_edge()`: the centroid of the three points of `group`.
  template <typename PolygonMesh, typename VertexPointMap>
  typename boost::property_traits<VertexPointMap>::value_type
  operator()(const std::array<typename boost::graph_traits<PolygonMesh>::vertex_descriptor, 3>& group,
             const PolygonMesh&, const VertexPointMap& vpm) const
  {
    const auto p0 = get(vpm, group[0]);
    const auto p1 = get(vpm, group[1]);
    const auto p2 = get(vpm, group[2]);
    return CGAL::centroid(p0, p1, p2);
  }
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 * The former default placement of `collapse_diagonal()`; an alias of `Centroid_placement` (the midpoint of the two merged vertices).
 */
typedef Centroid_placement Midpoint_placement;

/*!
 * \ingroup PkgQuadMeshProcessingRef
 * The former default placement of `merge_quad_edge()`; an alias of `Centroid_placement` (the centroid of a group).
 */
typedef Centroid_placement Group_centroid_placement;

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The quadric error metric placement (seed sections 4.2.2 and 4.2.4.2), a
 * model of the `VertexPlacement` concept: the merged vertex goes to the
 * minimizer of the sum of the quadrics of the group, read from a
 * `Quad_quadrics` object (built on the 4-triangle centroid split of every
 * quad). Fallback to `Centroid_placement` (the midpoint of two vertices) when
 * - the 3x3 system is singular or ill conditioned (`Quadric::minimizer()`
 *   fails: e.g. all planes parallel, as on a flat region, or two plane families,
 *   as along a sharp edge), or
 * - the minimizer is not inside the bounding region of the group: the
 *   axis-aligned bounding box of all corners of the faces incident to the
 *   vertices of the group (a minimizer outside it comes from a nearly singular
 *   system and would fold the one-ring).
 *
 * With `project_when_singular = true`, a singular system is not answered by the
 * centroid `m` itself but by the point of the minimizing set closest to `m`
 * (`m` plus the pseudo-inverse solution in the well-conditioned eigen-directions
 * of `A`, eigenvalues above `1e-8` times the largest): on a flat region it is `m`
 * projected onto the plane, along a sharp edge `m` projected onto the edge line.
 * The bounding-region test applies to it as well; `m` is returned when the
 * quadric is zero.
 *
 * It keeps the quadrics up to date: after a committed merge, the quadric of
 * the surviving vertex is the sum of the quadrics of the merged vertices
 * (`before_merge()` / `after_merge()` of the concept). The `Quad_quadrics`
 * object must outlive the placement; it is modified through the placement only
 * when an operation is committed.
 *
 * \tparam PolygonMesh the mesh type of the `Quad_quadrics`
 */
template <typename PolygonMesh>
class QEM_placement
{
  typedef boost::graph_traits<PolygonMesh> GTr;

public:
  /// vertex descriptor of `PolygonMesh`
  typedef typename GTr::vertex_descriptor vertex_descriptor;

  /// a placement reading (and updating) `quadrics`.
  explicit QEM_placement(Quad_quadrics<PolygonMesh>& quadrics, bool project_when_singular = false)
    : quadrics_(&quadrics), project_(project_when_singular) {}

  /// the sum of the quadrics of `group`.
  Quadric group_quadric(const std::vector<vertex_descriptor>& group) const
  {
    Quadric q;
    for(vertex_descriptor v : group) q += (*quadrics_)[v];
    return q;
  }

  /// returns the QEM position of the vertex replacing `group` (see the class documentation).
  template <typename VertexPointMap>
  typename boost::property_traits<VertexPointMap>::value_type
  operator()(const std::vector<vertex_descriptor>& group, const PolygonMesh& pmesh, const VertexPointMap& vpm) const
  {
    typedef typename boost::property_traits<VertexPointMap>::value_type Point;
    const Point fallback = Centroid_placement()(group, pmesh, vpm);
    if(group.empty()) return fallback;
    const Quadric Q = group_quadric(group);
    std::array<double, 3> x;
    if(!Q.minimizer(x))
    {
      if(!project_) return fallback;
      // the point of the minimizing set closest to the centroid
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(Q.A());
      const Eigen::Vector3d ev = es.eigenvalues();
      const Eigen::Vector3d m(CGAL::to_double(fallback[0]), CGAL::to_double(fallback[1]), CGAL::to_double(fallback[2]));
      if(!(ev[2] > 0.) || !std::isfinite(ev[2])) return fallback;
      const Eigen::Vector3d r = -Q.b() - Q.A() * m;
      Eigen::Vector3d y = m;
      for(int i = 0; i < 3; ++i)
        if(ev[i] > 1e-8 * ev[2]) y += es.eigenvectors().col(i) * (es.eigenvectors().col(i).dot(r) / ev[i]);
      if(!y.allFinite()) return fallback;
      x = { y[0], y[1], y[2] };
    }
    double lo[3], hi[3];
    bool first = true;
    for(vertex_descriptor v : group)
    {
      for(auto h : CGAL::halfedges_around_target(v, pmesh))
      {
        if(is_border(h, pmesh)) continue;
        for(auto g : CGAL::halfedges_around_face(h, pmesh))
        {
          const Point p = get(vpm, target(g, pmesh));
          for(int k = 0; k < 3; ++k)
          {
            const double c = CGAL::to_double(p[k]);
            if(first || c < lo[k]) lo[k] = c;
            if(first || c > hi[k]) hi[k] = c;
          }
          first = false;
        }
      }
    }
    if(first) return fallback;
    for(int k = 0; k < 3; ++k)
      if(!(x[k] >= lo[k] && x[k] <= hi[k])) return fallback;
    return Point(x[0], x[1], x[2]);
  }

  /// \cond SKIP_IN_MANUAL
  Quadric before_merge(const std::vector<vertex_descriptor>& group, const PolygonMesh&) const { return group_quadric(group); }
  void after_merge(const Quadric& q, vertex_descriptor merged, const PolygonMesh&) const { quadrics_->set(merged, q); }
  /// \endcond

  /// the quadrics read and updated by this placement.
  Quad_quadrics<PolygonMesh>& quadrics() const { return *quadrics_; }

private:
  Quad_quadrics<PolygonMesh>* quadrics_;
  bool project_;
};

namespace internal {
namespace Operators {

// Calls the placement with the group shape when it accepts it, otherwise with
// the legacy shape of collapse_diagonal (h, pm, vpm).
template <typename Placement, typename PolygonMesh, typename VPM>
auto call_group_placement(const Placement& p, const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& g,
                          typename boost::graph_traits<PolygonMesh>::halfedge_descriptor, const PolygonMesh& pm,
                          const VPM& vpm, int) -> decltype(p(g, pm, vpm))
{
  return p(g, pm, vpm);
}
template <typename Placement, typename PolygonMesh, typename VPM>
auto call_group_placement(const Placement& p, const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>&,
                          typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, const PolygonMesh& pm,
                          const VPM& vpm, long) -> decltype(p(h, pm, vpm))
{
  return p(h, pm, vpm);
}

// The position of the vertex replacing source(h) and target(next(h)) (collapse_diagonal).
template <typename Placement, typename PolygonMesh, typename VPM>
typename boost::property_traits<VPM>::value_type
diagonal_placement(const Placement& p, typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                   const PolygonMesh& pm, const VPM& vpm)
{
  const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> g = { source(h, pm), target(next(h, pm), pm) };
  return call_group_placement(p, g, h, pm, vpm, 0);
}

// Group shape, or the legacy std::array<vertex_descriptor, 3> shape of merge_quad_edge.
template <typename Placement, typename PolygonMesh, typename VPM>
auto call_triple_placement(const Placement& p, const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& g,
                           const PolygonMesh& pm, const VPM& vpm, int) -> decltype(p(g, pm, vpm))
{
  return p(g, pm, vpm);
}
template <typename Placement, typename PolygonMesh, typename VPM>
auto call_triple_placement(const Placement& p, const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& g,
                           const PolygonMesh& pm, const VPM& vpm, long)
    -> decltype(p(std::array<typename boost::graph_traits<PolygonMesh>::vertex_descriptor, 3>(), pm, vpm))
{
  const std::array<typename boost::graph_traits<PolygonMesh>::vertex_descriptor, 3> a = { g[0], g[1], g[2] };
  return p(a, pm, vpm);
}
template <typename Placement, typename PolygonMesh, typename VPM>
typename boost::property_traits<VPM>::value_type
triple_placement(const Placement& p, const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& g,
                 const PolygonMesh& pm, const VPM& vpm)
{
  return call_triple_placement(p, g, pm, vpm, 0);
}

// The optional before_merge / after_merge hooks of a placement, collected for
// the groups of one operation and run around its commit.
template <typename Placement, typename PolygonMesh, typename = void>
struct Merge_hooks
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  Merge_hooks(const Placement&, const PolygonMesh&) {}
  static constexpr bool active = false;
  void before(std::size_t, const std::vector<vertex_descriptor>&) {}
  void after(std::size_t, vertex_descriptor) {}
};

template <typename Placement, typename PolygonMesh>
struct Merge_hooks<Placement, PolygonMesh,
                   decltype((void)std::declval<const Placement&>().after_merge(
                       std::declval<const Placement&>().before_merge(
                           std::declval<const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>&>(),
                           std::declval<const PolygonMesh&>()),
                       std::declval<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>(),
                       std::declval<const PolygonMesh&>()))>
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename std::decay<decltype(std::declval<const Placement&>().before_merge(
      std::declval<const std::vector<vertex_descriptor>&>(), std::declval<const PolygonMesh&>()))>::type State;
  static constexpr bool active = true;
  const Placement& p;
  const PolygonMesh& pm;
  std::vector<std::pair<bool, State>> states;
  Merge_hooks(const Placement& pl, const PolygonMesh& m) : p(pl), pm(m) {}
  // state of group number i
  void before(std::size_t i, const std::vector<vertex_descriptor>& g)
  {
    if(states.size() <= i) states.resize(i + 1);
    states[i] = std::make_pair(true, p.before_merge(g, pm));
  }
  void after(std::size_t i, vertex_descriptor v)
  {
    if(i < states.size() && states[i].first) p.after_merge(states[i].second, v, pm);
  }
};

} // namespace Operators
} // namespace internal

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_VERTEX_PLACEMENT_H
