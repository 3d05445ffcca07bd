// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Implementation details shared by the transactional quad-mesh operators:
// named-parameter defaults, local combinatorial queries and the exact
// corner-orientation test.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_OPERATOR_HELPERS_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_OPERATOR_HELPERS_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/internal/mesh_indices.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The default visitor of the transactional operators (named parameter
 * `visitor`): it does nothing. A visitor is copied by the operator; it must
 * provide `on_changed_vertex(v)`, called once after a committed operation for
 * every vertex of the faces around the vertices the operation created or
 * rewired (the changed region), so that an algorithm can update its priorities
 * locally. It is never called for a refused operation.
 */
struct Default_operator_visitor
{
  /// called for each vertex of the changed region after a committed operation
  template <typename VertexDescriptor>
  void on_changed_vertex(VertexDescriptor) const {}
};

namespace internal {
namespace Operators {

// The bound (scaled Jacobian) of the quality guard of the deletions and of the smoothing
// (internal/Operators/quality_guard.h), and of the edge rotations (which delete nothing and are
// applied for the valences only; measured in qCoarsen).
constexpr double default_quality_bound = 0.3;
constexpr double default_rotation_quality_bound = 0.2;

// Calls visitor.on_changed_vertex for every vertex of the faces around `cores` (and the cores),
// once each, in an order that does not depend on addresses (remove_repeated_descriptors()).
template <typename PolygonMesh, typename Visitor>
void notify_changed(const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& cores,
                    const PolygonMesh& pm, Visitor& visitor)
{
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> out;
  for(auto v : cores)
  {
    out.push_back(v);
    for(auto h : CGAL::halfedges_around_target(v, pm))
    {
      if(is_border(h, pm)) continue;
      for(auto g : CGAL::halfedges_around_face(h, pm)) out.push_back(target(g, pm));
    }
  }
  remove_repeated_descriptors(out);
  for(auto v : out) visitor.on_changed_vertex(v);
}

template <typename PolygonMesh>
bool is_border_vertex(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pm)
{
  for(auto h : CGAL::halfedges_around_target(v, pm))
    if(is_border(h, pm) || is_border(opposite(h, pm), pm)) return true;
  return false;
}

template <typename PolygonMesh, typename ECM>
bool is_feature_vertex(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pm,
                       const ECM& ecm)
{
  for(auto h : CGAL::halfedges_around_target(v, pm))
    if(get(ecm, edge(h, pm))) return true;
  return false;
}

// true iff face f has degree 4, without a circulator (it is tested for every candidate of the
// simplifications): a cycle of next() of length 1, 2 or 4 closes after 4 steps
template <typename PolygonMesh>
bool is_quad_face(typename boost::graph_traits<PolygonMesh>::face_descriptor f, const PolygonMesh& pm)
{
  const auto h = halfedge(f, pm), h2 = next(next(h, pm), pm);
  return h2 != h && next(next(h2, pm), pm) == h;
}

template <typename PolygonMesh>
std::size_t valence(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pm)
{
  std::size_t n = 0;
  for(auto h : CGAL::halfedges_around_target(v, pm)) { (void)h; ++n; }
  return n;
}

/// The reference normal of a quad with corners `p0..p3` (in face order):
/// `cross(p2 - p0, p3 - p1)` computed in double precision and scaled to the
/// length of the longer diagonal (so that `p + n` is well separated from `p`
/// at any coordinate magnitude). It is invariant under cyclic shifts of the
/// corners. Returns `false` when the vector is zero or not finite.
template <typename Point>
bool quad_reference_normal(const std::array<Point, 4>& p, std::array<double, 3>& n)
{
  double d1[3], d2[3];
  for(int k = 0; k < 3; ++k)
  {
    d1[k] = CGAL::to_double(p[2][k]) - CGAL::to_double(p[0][k]);
    d2[k] = CGAL::to_double(p[3][k]) - CGAL::to_double(p[1][k]);
  }
  n = { d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0] };
  const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  const double L = std::sqrt((std::max)(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2],
                                        d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2]));
  if(!(l > 0.) || !std::isfinite(l) || !(L > 0.) || !std::isfinite(L)) return false;
  for(double& c : n) c *= L / l;
  return true;
}

/// The exact corner test of the operators: every corner triangle
/// `(q[i], q[i+1], q[i-1])` of the quad `q` is positively oriented with respect
/// to the reference direction `n`, i.e.
/// `orientation(q[i], q[i+1], q[i-1], q[i] + n) == POSITIVE` for `i = 0..3`.
/// The predicate is evaluated exactly (with the kernel's filtered predicate)
/// on the points `q[i]` and the rounded points `q[i] + n`; no tolerance is used.
template <typename GT, typename Point>
bool quad_corners_positive(const std::array<Point, 4>& q, const std::array<double, 3>& n, const GT& gt)
{
  typedef typename GT::Vector_3 Vector_3;
  auto orientation = gt.orientation_3_object();
  auto translate = gt.construct_translated_point_3_object();
  const Vector_3 nv(n[0], n[1], n[2]);
  for(int i = 0; i < 4; ++i)
  {
    const Point& a = q[i];
    const Point& b = q[(i + 1) % 4];
    const Point& c = q[(i + 3) % 4];
    if(orientation(a, b, c, translate(a, nv)) != CGAL::POSITIVE) return false;
  }
  return true;
}

/// The full inversion test of the operators for a new or modified quad `q`
/// replacing a quad of reference normal `n_old`: `q` is positive against
/// `n_old` (it did not flip) and against its own reference normal (its scaled
/// Jacobian, as defined in DESIGN section 4, is positive).
template <typename GT, typename Point>
bool is_valid_new_quad(const std::array<Point, 4>& q, const std::array<double, 3>& n_old, const GT& gt)
{
  std::array<double, 3> n_own;
  if(!quad_reference_normal(q, n_own)) return false;
  return quad_corners_positive(q, n_old, gt) && quad_corners_positive(q, n_own, gt);
}

/// Corners of a face, starting at `source(h)`.
template <typename PolygonMesh>
std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>
face_corners(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, const PolygonMesh& pm)
{
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> r;
  for(auto g : CGAL::halfedges_around_face(h, pm)) r.push_back(source(g, pm));
  return r;
}

template <typename VPM, typename PolygonMesh>
std::array<typename boost::property_traits<VPM>::value_type, 4>
quad_points(typename boost::graph_traits<PolygonMesh>::face_descriptor f, const PolygonMesh& pm, const VPM& vpm)
{
  std::array<typename boost::property_traits<VPM>::value_type, 4> p;
  int i = 0;
  for(auto g : CGAL::halfedges_around_face(halfedge(f, pm), pm))
  {
    if(i < 4) p[i] = get(vpm, source(g, pm));
    ++i;
  }
  return p;
}

template <typename Point>
bool is_finite_point(const Point& p)
{
  for(int k = 0; k < 3; ++k)
    if(!std::isfinite(CGAL::to_double(p[k]))) return false;
  return true;
}

inline Operation_result refuse(Operation_status s, const std::string& m) { return Operation_result(s, m); }

} // namespace Operators
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_OPERATOR_HELPERS_H
