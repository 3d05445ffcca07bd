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
#include <limits>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 * What `improve_quad_shapes()` maximizes at a vertex.
 */
enum class Shape_objective
{
  worst_quad, ///< the smallest scaled Jacobian of the vertex's quads (raises the worst quads)
  mean_quad   ///< the mean scaled Jacobian of the vertex's quads, the worst one kept above a floor (raises the median)
};

namespace internal_np {
using namespace CGAL::internal_np;
enum quality_threshold_t { quality_threshold };
enum shape_objective_t { shape_objective };
} // namespace internal_np

namespace parameters {
using namespace CGAL::parameters;
/// the scaled Jacobian below which `improve_quad_shapes()` moves the vertices of a quad (`double`).
CGAL_QMP_NAMED_PARAMETER(quality_threshold)
/// what `improve_quad_shapes()` maximizes at a vertex (`Shape_objective`).
CGAL_QMP_NAMED_PARAMETER(shape_objective)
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
 * With `shape_objective(Shape_objective::mean_quad)` (not in the seed) the
 * pass raises the typical quad instead: it visits the vertices whose incident
 * quads have a mean scaled Jacobian below `quality_threshold` (default 0.99
 * in this mode) and maximizes that mean by the same pattern search, in the
 * tangent plane; only the best position is projected onto `reference`. The
 * projected position is committed when it strictly raises the mean, keeps the
 * smallest scaled Jacobian of the incident quads at least `min(0.5, its value
 * before)`, and passes the exact corner test. Centroidal smoothing balances
 * the edge lengths around a vertex but not the angles, and on a mesh coarsened
 * from a linear split the angles are what the median scaled Jacobian lacks:
 * elephant at 1/4 of its split, after qCoarsen's smoothing, median 0.931, then
 * 0.955 after two sweeps of this mode, with the same Hausdorff error.
 *
 * With a reference and a finite `max_relative_error` E (as passed by `simplify_quad_mesh()` and
 * `qcoarsen()`), a move is also refused when it would break the error bound of `smooth_quad_mesh()`.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph` (tested with `Surface_mesh` and `Polyhedron_3`)
 * \tparam Kernel the kernel of the reference surface
 * \param reference the surface the vertices stay on (may be `nullptr`: the moves stay in the tangent plane)
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{shape_objective} \cgalParamDescription{what is maximized at a vertex} \cgalParamDefault{`Shape_objective::worst_quad`} \cgalParamNEnd
 *   \cgalParamNBegin{quality_threshold} \cgalParamDescription{vertices whose quads have a smaller scaled Jacobian (the smallest; the mean with `mean_quad`) are moved} \cgalParamDefault{0.5; 0.99 with `mean_quad`} \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations} \cgalParamDescription{number of sweeps} \cgalParamDefault{3} \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map} \cgalParamDescription{the ends of constrained edges never move} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_is_constrained_map} \cgalParamDescription{constrained vertices never move} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`} \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
 *   \cgalParamNBegin{max_relative_error} \cgalParamDescription{`Quad_mesh_processing::parameters::max_relative_error()`, the error bound, relative to the reference's `d_B`} \cgalParamDefault{infinite (no bound)} \cgalParamNEnd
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
  const Shape_objective objective =
      choose_parameter(get_parameter(np, internal_np::shape_objective), Shape_objective::worst_quad);
  const bool mean_mode = objective == Shape_objective::mean_quad;
  const double threshold = choose_parameter(get_parameter(np, internal_np::quality_threshold), mean_mode ? 0.99 : 0.5);
  // the smallest scaled Jacobian of the quads of a vertex moved by the mean objective stays at
  // least min(mean_floor, its value before)
  const double mean_floor = 0.5;
  const unsigned int sweeps = choose_parameter(get_parameter(np, internal_np::number_of_iterations), 3u);

  auto to_a = [](const Point& p) { return V3{ CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) }; };
  auto to_p = [](const V3& a) { return Point(a[0], a[1], a[2]); };
  auto dot = [](const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };

  std::vector<face_descriptor> ring;
  std::vector<V3> ring_normals;
  // the corners of the ring quads, read once per vertex, and the corners that are the moved
  // vertex (a bit per corner): the search below evaluates up to 32 positions
  std::vector<std::array<Point, 4>> ring_points;
  std::vector<unsigned char> ring_slots;
  // the objective at v moved to q: the smallest scaled Jacobian of the ring quads (worst_quad),
  // or their mean, -1 when their smallest falls below ring_floor (mean_quad)
  double ring_floor = 0.;
  auto ring_quality = [&](const Point& q) {
    double s = 1., sum = 0.;
    for(std::size_t i = 0; i < ring_points.size(); ++i)
    {
      std::array<Point, 4> p = ring_points[i];
      for(int k = 0; k < 4; ++k)
        if(ring_slots[i] & (1u << k)) p[std::size_t(k)] = q;
      const double x = scaled_jacobian(p);
      s = (std::min)(s, x);
      sum += x;
    }
    if(!mean_mode) return s;
    return s < ring_floor ? -1. : sum / double(ring_points.size());
  };

  // the eight directions of the pattern search
  double dir_cos[8], dir_sin[8];
  for(int k = 0; k < 8; ++k)
  {
    dir_cos[k] = std::cos(0.25 * 3.14159265358979323846 * k);
    dir_sin[k] = std::sin(0.25 * 3.14159265358979323846 * k);
  }

  // the error bound (max_relative_error E, see smooth_quad_mesh())
  const double error_fraction =
      choose_parameter(get_parameter(np, internal_np::max_relative_error), std::numeric_limits<double>::infinity());
  auto error_bound = internal::Erosion_guard<Kernel>::relative(reference, 0., error_fraction);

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
      ring_points.clear();
      ring_slots.clear();
      bool free = true;
      double q0 = 1., sum0 = 0.;
      for(auto h : CGAL::halfedges_around_target(v, pmesh))
      {
        if(is_border(h, pmesh) || is_border(opposite(h, pmesh), pmesh) || get(ecm, edge(h, pmesh))) { free = false; break; }
        if(!internal::Operators::is_quad_face(face(h, pmesh), pmesh)) { free = false; break; }
        ring.push_back(face(h, pmesh));
        // the corners in the order of quad_points() (from halfedge(f)), and which of them are v
        std::array<Point, 4> corners;
        unsigned char slots = 0;
        int k = 0;
        for(auto g : CGAL::halfedges_around_face(halfedge(face(h, pmesh), pmesh), pmesh))
        {
          if(k < 4)
          {
            corners[std::size_t(k)] = get(vpm, source(g, pmesh));
            if(source(g, pmesh) == v) slots = static_cast<unsigned char>(slots | (1u << k));
          }
          ++k;
        }
        ring_points.push_back(corners);
        ring_slots.push_back(slots);
        const double x = scaled_jacobian(ring_points.back());
        q0 = (std::min)(q0, x);
        sum0 += x;
      }
      if(!free || ring.size() < 3) continue;
      if(mean_mode)
      {
        ring_floor = (std::min)(mean_floor, q0);
        q0 = sum0 / double(ring.size());
      }
      if(!(q0 < threshold)) continue;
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
          const double c = dir_cos[k], s = dir_sin[k];
          V3 x;
          for(int i = 0; i < 3; ++i) x[i] = best[i] + step * (c * t1[i] + s * t2[i]);
          // the mean objective searches the tangent plane and projects the best position only
          const Point xp = reference && !mean_mode ? reference->project(to_p(x)) : to_p(x);
          const double qx = ring_quality(xp);
          if(qx > cand_q) { cand_q = qx; cand_best = to_a(xp); }
        }
        if(cand_q > best_q) { best_q = cand_q; best = cand_best; }
        else step *= 0.5;
      }
      if(!(best_q > q0)) continue;
      if(mean_mode && reference)
      {
        best = to_a(reference->project(to_p(best)));
        if(!(ring_quality(to_p(best)) > q0)) continue;
      }
      const Point bp = to_p(best);
      if(!internal::ring_valid_at(v, bp, ring, ring_normals, pmesh, vpm, gt, internal::no_quality_test)) continue;
      if(error_bound.active())
      {
        error_bound.set_before(ring_points);
        for(std::size_t i = 0; i < ring_points.size(); ++i)
          for(int k = 0; k < 4; ++k)
            if(ring_slots[i] & (1u << k)) ring_points[i][std::size_t(k)] = bp;
        if(!error_bound.keeps(ring_points)) continue;
      }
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
