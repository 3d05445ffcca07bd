// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_IMPROVE_QUAD_SHAPES_H
#define CGAL_QUAD_MESH_PROCESSING_IMPROVE_QUAD_SHAPES_H

#include <CGAL/Quad_mesh_processing/Reference_surface.h>
#include <CGAL/Quad_mesh_processing/simplification_parameters.h>
#include <CGAL/Quad_mesh_processing/smooth_quad_mesh.h>
#include <CGAL/Quad_mesh_processing/statistics.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

namespace internal_np {
using namespace CGAL::internal_np;
enum quality_threshold_t { quality_threshold };
} // namespace internal_np

namespace parameters {
using namespace CGAL::parameters;
/// the scaled Jacobian below which `improve_quad_shapes()` moves the vertices of a quad (`double`).
CGAL_QMP_NAMED_PARAMETER(quality_threshold)
} // namespace parameters

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * raises the worst scaled Jacobians of the quad mesh `pmesh` by moving single
 * vertices (no combinatorial change). Each sweep visits every interior vertex
 * that is neither constrained nor on a constrained edge and whose incident
 * quads have a smallest scaled Jacobian (the measure of `scaled_jacobian()`)
 * below `quality_threshold`. It maximizes that smallest value over the
 * incident quads by a pattern search in the tangent plane (eight directions,
 * a step of a quarter of the mean incident edge length halved when no
 * direction improves, at most 32 evaluations), every candidate projected
 * onto `reference` when it is given. The best position is committed only when
 * it strictly improves the smallest scaled Jacobian of the incident quads and
 * passes the exact corner test of the operators against the reference
 * normals of these quads (as in `smooth_quad_mesh()`); otherwise the vertex
 * stays. Hence no quad ever gets worse than the worst quad of its vertex
 * before, and a valid mesh stays valid.
 *
 * Complements `smooth_quad_mesh()`: the centroidal smoothing gives good
 * shapes on average, but next to irregular vertices a centroid can leave a
 * corner close to 180 degrees; this pass removes most of these.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph` (tested with `Surface_mesh` and `Polyhedron_3`)
 * \tparam Kernel the kernel of the reference surface
 * \param reference the surface the vertices stay on (may be `nullptr`: the moves stay in the tangent plane)
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{quality_threshold} \cgalParamDescription{quads with a smaller scaled Jacobian are improved} \cgalParamDefault{0.5} \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations} \cgalParamDescription{number of sweeps} \cgalParamDefault{3} \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map} \cgalParamDescription{the ends of constrained edges never move} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_is_constrained_map} \cgalParamDescription{constrained vertices never move} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`} \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns the number of vertex moves.
 */
template <typename PolygonMesh, typename Kernel, typename CGAL_NP_TEMPLATE_PARAMETERS>
std::size_t improve_quad_shapes(PolygonMesh& pmesh, const Reference_surface<Kernel>* reference,
                                const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GetGeomTraits<PolygonMesh, CGAL_NP_CLASS>::type Traits;
  typedef typename Traits::Point_3 Point;
  typedef std::array<double, 3> V3;

  const Traits gt = choose_parameter<Traits>(get_parameter(np, internal_np::geom_traits));
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(CGAL::vertex_point, pmesh));
  auto ecm = choose_parameter(get_parameter(np, internal_np::edge_is_constrained),
                              CGAL::Constant_property_map<typename GT::edge_descriptor, bool>(false));
  auto vcm = choose_parameter(get_parameter(np, internal_np::vertex_is_constrained),
                              CGAL::Constant_property_map<vertex_descriptor, bool>(false));
  const double threshold = choose_parameter(get_parameter(np, internal_np::quality_threshold), 0.5);
  const unsigned int sweeps = choose_parameter(get_parameter(np, internal_np::number_of_iterations), 3u);

  auto to_a = [](const Point& p) { return V3{ CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) }; };
  auto to_p = [](const V3& a) { return Point(a[0], a[1], a[2]); };
  auto dot = [](const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };

  std::vector<face_descriptor> ring;
  std::vector<V3> ring_normals;
  // smallest scaled Jacobian of the ring quads with v at q
  auto ring_quality = [&](vertex_descriptor v, const Point& q) {
    const Point old = get(vpm, v);
    put(vpm, v, q);
    double s = 1.;
    for(face_descriptor f : ring) s = (std::min)(s, scaled_jacobian(internal::Operators::quad_points(f, pmesh, vpm)));
    put(vpm, v, old);
    return s;
  };

  std::size_t moves = 0;
  const std::vector<vertex_descriptor> vs(vertices(pmesh).begin(), vertices(pmesh).end());
  for(unsigned int sweep = 0; sweep < sweeps; ++sweep)
  {
    std::size_t moved = 0;
    for(vertex_descriptor v : vs)
    {
      if(halfedge(v, pmesh) == GT::null_halfedge() || get(vcm, v)) continue;
      // combinatorial tests and the current quality first: most vertices stop here
      ring.clear();
      bool free = true;
      double q0 = 1.;
      for(auto h : CGAL::halfedges_around_target(v, pmesh))
      {
        if(is_border(h, pmesh) || is_border(opposite(h, pmesh), pmesh) || get(ecm, edge(h, pmesh))) { free = false; break; }
        if(!internal::Operators::is_quad_face(face(h, pmesh), pmesh)) { free = false; break; }
        ring.push_back(face(h, pmesh));
        q0 = (std::min)(q0, scaled_jacobian(internal::Operators::quad_points(face(h, pmesh), pmesh, vpm)));
      }
      if(!free || ring.size() < 3 || !(q0 < threshold)) continue;
      ring_normals.clear();
      double mean_edge = 0.;
      for(auto h : CGAL::halfedges_around_target(v, pmesh))
      {
        V3 n;
        if(!internal::Operators::quad_reference_normal(internal::Operators::quad_points(face(h, pmesh), pmesh, vpm), n))
        { free = false; break; }
        ring_normals.push_back(n);
        const V3 a = to_a(get(vpm, source(h, pmesh))), b = to_a(get(vpm, v));
        mean_edge += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      }
      if(!free) continue;
      const Point p0 = get(vpm, v);
      mean_edge /= double(ring.size());
      // tangent frame from the (unit) reference normals of the ring
      V3 n{ { 0., 0., 0. } };
      for(const V3& rn : ring_normals)
      {
        const double l = std::sqrt(dot(rn, rn));
        for(int k = 0; k < 3; ++k) n[k] += rn[k] / l;
      }
      const double nl = std::sqrt(dot(n, n));
      if(!(nl > 0.)) continue;
      for(double& c : n) c /= nl;
      V3 t1 = std::abs(n[0]) < 0.9 ? V3{ { 0., -n[2], n[1] } } : V3{ { -n[2], 0., n[0] } };
      const double l1 = std::sqrt(dot(t1, t1));
      for(double& c : t1) c /= l1;
      const V3 t2{ { n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0] } };

      V3 best = to_a(p0);
      double best_q = q0, step = 0.25 * mean_edge;
      for(int evals = 0; evals < 32 && step > 1e-3 * mean_edge;)
      {
        V3 cand_best = best;
        double cand_q = best_q;
        for(int k = 0; k < 8; ++k, ++evals)
        {
          const double c = std::cos(0.25 * 3.14159265358979323846 * k), s = std::sin(0.25 * 3.14159265358979323846 * k);
          V3 x;
          for(int i = 0; i < 3; ++i) x[i] = best[i] + step * (c * t1[i] + s * t2[i]);
          const Point xp = reference ? reference->project(to_p(x)) : to_p(x);
          const double qx = ring_quality(v, xp);
          if(qx > cand_q) { cand_q = qx; cand_best = to_a(xp); }
        }
        if(cand_q > best_q) { best_q = cand_q; best = cand_best; }
        else step *= 0.5;
      }
      if(!(best_q > q0)) continue;
      const Point bp = to_p(best);
      if(!internal::ring_valid_at(v, bp, ring, ring_normals, pmesh, vpm, gt, internal::no_quality_test)) continue;
      put(vpm, v, bp);
      ++moved;
    }
    moves += moved;
    if(moved == 0) break;
  }
  return moves;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_IMPROVE_QUAD_SHAPES_H
