// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_QUAD_QUADRICS_H
#define CGAL_QUAD_MESH_PROCESSING_QUAD_QUADRICS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * A quadric error metric (Garland and Heckbert): the sum of weighted squared
 * distances to a set of planes, `Q(p) = p^T A p + 2 b.p + c`, stored as the
 * symmetric 3x3 matrix `A`, the vector `b` and the scalar `c`.
 */
class Quadric
{
public:
  Quadric() { A_.setZero(); b_.setZero(); }

  /// the quadric of the plane through `p` with unit normal `n`, times `weight`.
  static Quadric plane(const std::array<double, 3>& p, const std::array<double, 3>& n, double weight)
  {
    Quadric q;
    const Eigen::Vector3d N(n[0], n[1], n[2]);
    const double d = -(N[0] * p[0] + N[1] * p[1] + N[2] * p[2]);
    q.A_ = weight * N * N.transpose();
    q.b_ = weight * d * N;
    q.c_ = weight * d * d;
    return q;
  }

  Quadric& operator+=(const Quadric& o) { A_ += o.A_; b_ += o.b_; c_ += o.c_; return *this; }
  friend Quadric operator+(Quadric a, const Quadric& b) { a += b; return a; }

  /// `Q(p)`, the weighted sum of squared distances (never negative up to rounding).
  double error(const std::array<double, 3>& p) const
  {
    const Eigen::Vector3d x(p[0], p[1], p[2]);
    return (std::max)(0., x.dot(A_ * x) + 2. * b_.dot(x) + c_);
  }

  /// the total weight of the planes (the trace of `A`, their normals being unit vectors).
  double weight() const { return A_.trace(); }

  /// `Q(p) / weight()`, the weighted mean squared distance of `p` to the planes (0 without planes).
  double mean_squared_distance(const std::array<double, 3>& p) const
  {
    const double w = weight();
    return w > 0. ? error(p) / w : 0.;
  }

  /// The minimizer of `Q`, if `A` is well conditioned (smallest eigenvalue at
  /// least `1e-8` times the largest); `false` otherwise (a plane or a line of
  /// minimizers: the caller chooses a fallback).
  bool minimizer(std::array<double, 3>& p) const
  {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(A_);
    const Eigen::Vector3d ev = es.eigenvalues();
    if(!(ev[2] > 0.) || !(ev[0] > 1e-8 * ev[2])) return false;
    const Eigen::Vector3d x = es.eigenvectors() * ((es.eigenvectors().transpose() * (-b_)).cwiseQuotient(ev));
    if(!x.allFinite()) return false;
    p = { x[0], x[1], x[2] };
    return true;
  }

  /// The point of the segment `[a, b]` with the least error (exact minimum of the 1D quadratic).
  std::array<double, 3> best_on_segment(const std::array<double, 3>& a, const std::array<double, 3>& b) const
  {
    const Eigen::Vector3d A(a[0], a[1], a[2]), B(b[0], b[1], b[2]), D = B - A;
    const double qa = D.dot(A_ * D), qb = 2. * (D.dot(A_ * A) + b_.dot(D));
    double t = 0.5;
    if(qa > 0.) t = (std::min)(1., (std::max)(0., -qb / (2. * qa)));
    const Eigen::Vector3d x = A + t * D;
    return { x[0], x[1], x[2] };
  }

  const Eigen::Matrix3d& A() const { return A_; }
  const Eigen::Vector3d& b() const { return b_; }
  double c() const { return c_; }

private:
  Eigen::Matrix3d A_;
  Eigen::Vector3d b_;
  double c_ = 0.;
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * Per-vertex quadrics of a quad (or any polygon) mesh, built as in seed
 * section 4.2.4.2: every face is virtually split into triangles joining each
 * edge to the face centroid, so non-planar quads hinge; the area-weighted
 * plane quadric of each such triangle is added to the two mesh vertices of
 * its edge. Border edges and feature edges (`edge_is_constrained_map`) also
 * add, to both of their vertices, the plane through the edge orthogonal to
 * each incident face, with weight `constraint_weight` times the squared edge
 * length, so that placements stay on the boundary and on the feature curves.
 *
 * The quadrics are stored in a dynamic vertex property of the mesh; the
 * algorithms keep them up to date with `set()` when vertices merge (the sum of
 * the merged vertices' quadrics, seed section 4.2.2).
 *
 * \tparam PolygonMesh a model of `FaceGraph`
 */
template <typename PolygonMesh>
class Quad_quadrics
{
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_map<PolygonMesh, CGAL::dynamic_vertex_property_t<Quadric>>::const_type Map;

public:
  /// builds the quadrics of all vertices of `pmesh`.
  /// Named parameters: `vertex_point_map`, `edge_is_constrained_map`.
  template <typename CGAL_NP_TEMPLATE_PARAMETERS>
  explicit Quad_quadrics(const PolygonMesh& pmesh, double constraint_weight = 1.,
                         const CGAL_NP_CLASS& np = parameters::default_values())
    : map_(get(CGAL::dynamic_vertex_property_t<Quadric>(), pmesh))
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, pmesh));
    auto ecm = choose_parameter(get_parameter(np, internal_np::edge_is_constrained),
                                CGAL::Constant_property_map<typename GT::edge_descriptor, bool>(false));
    auto P = [&](vertex_descriptor v) {
      const auto& p = get(vpm, v);
      return std::array<double, 3>{ CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) };
    };
    for(vertex_descriptor v : vertices(pmesh)) put(map_, v, Quadric());
    for(auto f : faces(pmesh))
    {
      std::vector<vertex_descriptor> vs;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh)) vs.push_back(target(h, pmesh));
      std::array<double, 3> c = { 0., 0., 0. };
      for(auto v : vs) { const auto p = P(v); for(int k = 0; k < 3; ++k) c[k] += p[k] / double(vs.size()); }
      for(std::size_t i = 0; i < vs.size(); ++i)
      {
        const auto a = P(vs[i]), b = P(vs[(i + 1) % vs.size()]);
        std::array<double, 3> n;
        const double area = triangle_normal(a, b, c, n);
        if(area <= 0.) continue;
        const Quadric q = Quadric::plane(a, n, area);
        add(vs[i], q, pmesh);
        add(vs[(i + 1) % vs.size()], q, pmesh);
      }
    }
    for(auto h : halfedges(pmesh))
    {
      if(is_border(h, pmesh)) continue;
      const bool border = is_border(opposite(h, pmesh), pmesh);
      if(!border && !get(ecm, edge(h, pmesh))) continue;
      // plane through the edge, orthogonal to face(h)
      const auto a = P(source(h, pmesh)), b = P(target(h, pmesh));
      const auto fn = face_normal(face(h, pmesh), pmesh, P);
      const std::array<double, 3> e = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      std::array<double, 3> n = { e[1] * fn[2] - e[2] * fn[1], e[2] * fn[0] - e[0] * fn[2], e[0] * fn[1] - e[1] * fn[0] };
      const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if(!(l > 0.)) continue;
      for(double& x : n) x /= l;
      const double w = constraint_weight * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      const Quadric q = Quadric::plane(a, n, w);
      add(source(h, pmesh), q, pmesh);
      add(target(h, pmesh), q, pmesh);
    }
  }

  /// the quadric of `v`, as the property map gives it (a reference for the maps of
  /// `Surface_mesh` and `Polyhedron_3`, valid until the next `set()`).
  typename boost::property_traits<Map>::reference operator[](vertex_descriptor v) const { return get(map_, v); }
  /// replaces the quadric of `v` (e.g. by the sum of the quadrics of merged vertices).
  void set(vertex_descriptor v, const Quadric& q) { put(map_, v, q); }

private:
  static double triangle_normal(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                const std::array<double, 3>& c, std::array<double, 3>& n)
  {
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] }, w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    n = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if(!(l > 0.)) return 0.;
    for(double& x : n) x /= l;
    return 0.5 * l;
  }

  template <typename F, typename Pt>
  static std::array<double, 3> face_normal(F f, const PolygonMesh& pm, const Pt& P)
  {
    // Newell's normal of the polygon
    std::array<double, 3> n = { 0., 0., 0. };
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
    {
      const auto a = P(source(h, pm)), b = P(target(h, pm));
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if(l > 0.) for(double& x : n) x /= l;
    return n;
  }

  void add(vertex_descriptor v, const Quadric& q, const PolygonMesh&) { put(map_, v, get(map_, v) + q); }

  Map map_;
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * returns the quadric of `v` computed from its current one-ring only
 * ("memoryless" quadric): the area-weighted planes of the two centroid-split
 * triangles of each incident face that contain `v` (seed section 4.2.4.2),
 * plus, for each incident border edge, the plane through the edge orthogonal
 * to its face with weight `constraint_weight` times the squared edge length.
 * The cost is linear in the size of the one-ring.
 */
template <typename PolygonMesh, typename VertexPointMap>
Quadric local_vertex_quadric(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pm,
                             const VertexPointMap& vpm, double constraint_weight = 1.)
{
  auto P = [&](typename boost::graph_traits<PolygonMesh>::vertex_descriptor x) {
    const auto p = get(vpm, x);
    return std::array<double, 3>{ CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) };
  };
  Quadric q;
  if(halfedge(v, pm) == boost::graph_traits<PolygonMesh>::null_halfedge()) return q;
  for(auto h : CGAL::halfedges_around_target(v, pm))
  {
    if(is_border(h, pm)) continue;
    std::array<double, 3> c = { 0., 0., 0. };
    std::size_t d = 0;
    for(auto g : CGAL::halfedges_around_face(h, pm)) { const auto x = P(target(g, pm)); for(int k = 0; k < 3; ++k) c[k] += x[k]; ++d; }
    for(double& x : c) x /= double(d);
    const auto pv = P(v);
    for(const auto& other : { P(source(h, pm)), P(target(next(h, pm), pm)) })
    {
      const double u[3] = { other[0] - pv[0], other[1] - pv[1], other[2] - pv[2] }, w[3] = { c[0] - pv[0], c[1] - pv[1], c[2] - pv[2] };
      std::array<double, 3> n = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
      const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if(!(l > 0.)) continue;
      for(double& x : n) x /= l;
      q += Quadric::plane(pv, n, 0.5 * l);
    }
  }
  for(auto h : CGAL::halfedges_around_target(v, pm))
  {
    for(auto g : { h, opposite(h, pm) })
    {
      if(!is_border(opposite(g, pm), pm) || is_border(g, pm)) continue;
      // g is the interior side of a border edge incident to v
      const auto a = P(source(g, pm)), b = P(target(g, pm)), x = P(target(next(g, pm), pm));
      const double e[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] }, f[3] = { x[0] - a[0], x[1] - a[1], x[2] - a[2] };
      const double fn[3] = { e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0] };
      std::array<double, 3> n = { e[1] * fn[2] - e[2] * fn[1], e[2] * fn[0] - e[0] * fn[2], e[0] * fn[1] - e[1] * fn[0] };
      const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if(!(l > 0.)) continue;
      for(double& y : n) y /= l;
      q += Quadric::plane(a, n, constraint_weight * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]));
    }
  }
  return q;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_QUAD_QUADRICS_H
