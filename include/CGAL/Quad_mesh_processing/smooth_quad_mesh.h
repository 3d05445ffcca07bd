// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_SMOOTH_QUAD_MESH_H
#define CGAL_QUAD_MESH_PROCESSING_SMOOTH_QUAD_MESH_H

#include <CGAL/Quad_mesh_processing/Reference_surface.h>
#include <CGAL/Quad_mesh_processing/simplification_parameters.h>
#include <CGAL/Quad_mesh_processing/statistics.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>
#include <CGAL/Quad_mesh_processing/internal/erosion_guard.h>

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

namespace internal_np {
using namespace CGAL::internal_np;
enum face_weight_map_t { face_weight_map };
enum max_relative_erosion_t { max_relative_erosion };
} // namespace internal_np

namespace parameters {
using namespace CGAL::parameters;
/// \ingroup PkgQuadMeshProcessingRef
/// a readable property map from faces to `double`: the importance weights
/// `a_i` of the centroidal smoothing (seed 4.3.3.1). Default: 1 for every face.
template <typename FaceWeightMap, typename NP = CGAL::parameters::Default_named_parameters>
CGAL::Named_function_parameters<FaceWeightMap, internal_np::face_weight_map_t, NP>
face_weight_map(const FaceWeightMap& m, const NP& np = CGAL::parameters::default_values())
{
  return CGAL::Named_function_parameters<FaceWeightMap, internal_np::face_weight_map_t, NP>(m, np);
}
/// \ingroup PkgQuadMeshProcessingRef
/// the erosion bound of `smooth_quad_mesh()` (`double`), relative to the bounding-box diagonal
/// of its reference surface: a move is refused when a vertex of the reference within this
/// distance of the quads around the moved vertex would be farther from them after the move.
/// Default of `smooth_quad_mesh()`: 0 (no test); `simplify_quad_mesh()` passes
/// `Quad_mesh_processing::default_max_relative_erosion` (0.005) to its smoothing passes by default.
template <typename NP = CGAL::parameters::Default_named_parameters>
CGAL::Named_function_parameters<double, internal_np::max_relative_erosion_t, NP>
max_relative_erosion(double e, const NP& np = CGAL::parameters::default_values())
{
  return CGAL::Named_function_parameters<double, internal_np::max_relative_erosion_t, NP>(e, np);
}
} // namespace parameters

/// \ingroup PkgQuadMeshProcessingRef
/// the default of the named parameter `max_relative_erosion` of `simplify_quad_mesh()`.
constexpr double default_max_relative_erosion = 0.005;

namespace internal {

template <typename Mesh, typename ECM>
std::size_t feature_degree(typename boost::graph_traits<Mesh>::vertex_descriptor v, const Mesh& m, const ECM& ecm,
                           typename boost::graph_traits<Mesh>::vertex_descriptor* nb = nullptr)
{
  std::size_t d = 0;
  for(auto h : CGAL::halfedges_around_target(v, m))
  {
    const bool f = get(ecm, edge(h, m)) || is_border(h, m) || is_border(opposite(h, m), m);
    if(!f) continue;
    if(nb && d < 2) nb[d] = source(h, m);
    ++d;
  }
  return d;
}

// `min_quality` of ring_valid_at() that turns its scaled Jacobian test off (below the range [-1, 1])
constexpr double no_quality_test = -2.;

// true when every quad of `ring` passes the exact corner test of the operators against its
// reference normal (`normals`, taken before the move) with v moved to q, and its worst scaled
// Jacobian is at least `min_quality` (the caller's min(bound, value before the move), or
// no_quality_test); v is put back
template <typename Mesh, typename VPM, typename GT>
bool ring_valid_at(typename boost::graph_traits<Mesh>::vertex_descriptor v, const typename boost::property_traits<VPM>::value_type& q,
                   const std::vector<typename boost::graph_traits<Mesh>::face_descriptor>& ring,
                   const std::vector<std::array<double, 3>>& normals, const Mesh& m, VPM vpm, const GT& gt,
                   double min_quality)
{
  const auto old = get(vpm, v);
  put(vpm, v, q);
  bool ok = true;
  for(std::size_t i = 0; i < ring.size() && ok; ++i)
  {
    const auto p = Operators::quad_points(ring[i], m, vpm);
    ok = Operators::is_valid_new_quad(p, normals[i], gt) && (min_quality == no_quality_test || scaled_jacobian(p) >= min_quality);
  }
  put(vpm, v, old);
  return ok;
}

} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * smooths the vertex positions of the quad mesh `pmesh` without changing its
 * connectivity, in the way of seed sections 4.2.4.3 and 4.3.3.1:
 * - an interior vertex moves to the weighted average of the centroids of its
 *   faces, `sum a_i c_i / sum a_i` (weights from `face_weight_map`, 1 by
 *   default), projected onto its tangent plane (normal: the sum of the face
 *   normals), then onto `reference` when one is given;
 * - a vertex on exactly two feature or border edges (a curve vertex) moves
 *   to the midpoint of its two curve neighbours, then onto the reference's
 *   feature curves (or, without them, onto the surface);
 * - other feature and border vertices (corners), border vertices with a single
 *   incident face (the corners of a grid) and the vertices marked in
 *   `vertex_is_constrained_map` do not move.
 *
 * A move is accepted only if every incident quad stays positive in the exact
 * corner test of the operators (each corner triangle positively oriented
 * against the quad's reference normal before the move and against its own
 * normal after it) and the worst scaled Jacobian of the incident quads does not
 * fall below `min(0.3, its value before the move)` (not in the seed: near
 * feature curves, the centroidal moves alone flattened corners to almost 180
 * degrees; fandisk remeshed to 5,000 quads had 11 quads below 0.1, from a base
 * mesh with none); otherwise half the move is tried, then a quarter, then the
 * vertex stays. Hence smoothing never creates an inverted quad.
 *
 * Erosion test (not in the seed; with a reference and a positive
 * `max_relative_erosion` e): a move is also refused when a vertex of the reference
 * within `e d_B` of the quads around the moved vertex (each as the fan of four
 * triangles around its centroid) would be farther than that from them after the
 * move. The relaxation slides the vertices of a thin spine or horn down its sides,
 * every one of them on the input, and the tip is lost: libhedra's dragon simplified
 * by QMS to 17,000 quads had one spine 0.0024 `d_B` from the mesh before the
 * smoothing and 0.033 after it. The test bounds the distance from the reference's
 * vertices to the mesh, which the projection onto the reference does not see.
 *
 * Error bound (with a reference and a finite `max_relative_error` E, as passed by
 * `simplify_quad_mesh()` and `qcoarsen()`): a move is also refused when a vertex of the reference within
 * `E d_B` of the quads around the moved vertex would be farther than that after the move, or
 * when one of 25 sample points of one of these quads (on the two triangles of
 * `hausdorff_error()`, at the barycentric coordinates (i/4, j/4, k/4)) would be farther
 * than `E d_B` from the reference. A bound of `d_B` or more is not tested.
 * Vertices are visited in the order of `vertices(pmesh)` (Gauss-Seidel), so
 * the result is deterministic.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph` whose faces are quads
 * \param reference the surface to stay on, or `nullptr`
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{number_of_iterations} \cgalParamDefault{5} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`} \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map} \cgalParamDescription{feature edges} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_is_constrained_map} \cgalParamDescription{vertices that must not move} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{face_weight_map} \cgalParamDescription{`Quad_mesh_processing::parameters::face_weight_map()`} \cgalParamDefault{1} \cgalParamNEnd
 *   \cgalParamNBegin{max_relative_erosion} \cgalParamDescription{`Quad_mesh_processing::parameters::max_relative_erosion()`, relative to the reference's `d_B`} \cgalParamDefault{0 (no erosion test)} \cgalParamNEnd
 *   \cgalParamNBegin{max_relative_error} \cgalParamDescription{`Quad_mesh_processing::parameters::max_relative_error()`, the error bound, relative to the reference's `d_B`} \cgalParamDefault{infinite (no bound)} \cgalParamNEnd
 * \cgalNamedParamsEnd
 * \returns the number of accepted vertex moves over all iterations.
 */
template <typename PolygonMesh, typename Kernel, typename CGAL_NP_TEMPLATE_PARAMETERS>
std::size_t smooth_quad_mesh(PolygonMesh& pmesh, const Reference_surface<Kernel>* reference,
                             const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GetGeomTraits<PolygonMesh, CGAL_NP_CLASS>::type Traits;
  typedef typename Traits::Point_3 Point;

  const Traits gt = choose_parameter<Traits>(get_parameter(np, internal_np::geom_traits));
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(CGAL::vertex_point, pmesh));
  auto ecm = choose_parameter(get_parameter(np, internal_np::edge_is_constrained),
                              CGAL::Constant_property_map<typename GT::edge_descriptor, bool>(false));
  auto vcm = choose_parameter(get_parameter(np, internal_np::vertex_is_constrained),
                              CGAL::Constant_property_map<vertex_descriptor, bool>(false));
  auto fwm = choose_parameter(get_parameter(np, internal_np::face_weight_map),
                              CGAL::Constant_property_map<face_descriptor, double>(1.));
  const unsigned int iterations = choose_parameter(get_parameter(np, internal_np::number_of_iterations), 5u);

  auto to_p = [](const std::array<double, 3>& a) { return Point(a[0], a[1], a[2]); };
  auto to_a = [](const Point& p) {
    return std::array<double, 3>{ CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()) };
  };

  // is the 1-ring of v still valid if v moves to q? (exact corner test of the operators)
  std::vector<face_descriptor> ring;
  std::vector<std::array<double, 3>> ring_normals;
  double min_quality = 0.; // min(bound, worst scaled Jacobian of the ring before the move)
  auto ring_valid = [&](vertex_descriptor v, const Point& q) {
    return internal::ring_valid_at(v, q, ring, ring_normals, pmesh, vpm, gt, min_quality);
  };

  // the erosion test: the vertices of the reference within e d_B of the ring before a move must
  // stay within it after the move
  // (and, with max_relative_error E, within E d_B, and the ring quads within E d_B of the reference)
  const double erosion_fraction = choose_parameter(get_parameter(np, internal_np::max_relative_erosion), 0.);
  const double error_fraction =
      choose_parameter(get_parameter(np, internal_np::max_relative_error), std::numeric_limits<double>::infinity());
  auto erosion = internal::Erosion_guard<Kernel>::relative(reference, erosion_fraction, error_fraction);
  std::vector<std::array<Point, 4>> ring_quads;
  auto ring_points = [&]() -> const std::vector<std::array<Point, 4>>& {
    ring_quads.clear();
    for(face_descriptor f : ring) ring_quads.push_back(internal::Operators::quad_points(f, pmesh, vpm));
    return ring_quads;
  };
  // the vertices of the reference near the ring are gathered once per vertex, at its first move
  // that passes ring_valid() (most vertices of a relaxed mesh have none)
  bool gathered = false;
  auto erodes = [&](vertex_descriptor v, const Point& q) {
    if(!erosion.active()) return false;
    if(!gathered)
    {
      erosion.set_before(ring_points());
      gathered = true;
    }
    const Point old = get(vpm, v);
    put(vpm, v, q);
    const bool kept = erosion.keeps(ring_points());
    put(vpm, v, old);
    return !kept;
  };

  std::size_t moves = 0;
  const std::vector<vertex_descriptor> vs(vertices(pmesh).begin(), vertices(pmesh).end());
  for(unsigned int it = 0; it < iterations; ++it)
  {
    for(vertex_descriptor v : vs)
    {
      if(halfedge(v, pmesh) == GT::null_halfedge() || get(vcm, v)) continue;
      ring.clear();
      ring_normals.clear();
      bool quads = true;
      for(auto h : CGAL::halfedges_around_target(v, pmesh))
      {
        if(is_border(h, pmesh)) continue;
        if(!internal::Operators::is_quad_face(face(h, pmesh), pmesh)) { quads = false; break; }
        ring.push_back(face(h, pmesh));
        std::array<double, 3> n;
        if(!internal::Operators::quad_reference_normal(internal::Operators::quad_points(face(h, pmesh), pmesh, vpm), n)) { quads = false; break; }
        ring_normals.push_back(n);
      }
      if(!quads || ring.empty()) continue;
      min_quality = internal::Operators::default_quality_bound;
      for(face_descriptor f : ring)
        min_quality = (std::min)(min_quality, scaled_jacobian(internal::Operators::quad_points(f, pmesh, vpm)));

      const std::array<double, 3> p = to_a(get(vpm, v));
      std::array<double, 3> target = p;
      vertex_descriptor nb[2];
      const std::size_t fd = internal::feature_degree(v, pmesh, ecm, nb);
      if(fd == 0)
      {
        double w = 0.;
        std::array<double, 3> c = { 0., 0., 0. }, n = { 0., 0., 0. };
        for(std::size_t i = 0; i < ring.size(); ++i)
        {
          const auto q = internal::Operators::quad_points(ring[i], pmesh, vpm);
          const double a = (std::max)(0., double(get(fwm, ring[i])));
          for(const Point& x : q) { const auto xa = to_a(x); for(int k = 0; k < 3; ++k) c[k] += 0.25 * a * xa[k]; }
          w += a;
          const double l = std::sqrt(ring_normals[i][0] * ring_normals[i][0] + ring_normals[i][1] * ring_normals[i][1] + ring_normals[i][2] * ring_normals[i][2]);
          for(int k = 0; k < 3; ++k) n[k] += ring_normals[i][k] / l;
        }
        if(!(w > 0.)) continue;
        for(int k = 0; k < 3; ++k) c[k] /= w;
        const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if(nl > 0.)
        {
          double d = 0.;
          for(int k = 0; k < 3; ++k) d += (c[k] - p[k]) * n[k] / nl;
          for(int k = 0; k < 3; ++k) c[k] -= d * n[k] / nl;
        }
        target = c;
        if(reference) target = to_a(reference->project(to_p(target)));
      }
      else if(fd == 2 && ring.size() > 1)
      {
        const auto a = to_a(get(vpm, nb[0])), b = to_a(get(vpm, nb[1]));
        for(int k = 0; k < 3; ++k) target[k] = 0.5 * (a[k] + b[k]);
        if(reference) target = to_a(reference->has_features() ? reference->project_to_features(to_p(target))
                                                               : reference->project(to_p(target)));
      }
      else continue; // corner

      gathered = false;
      for(double step : { 1., 0.5, 0.25 })
      {
        std::array<double, 3> q;
        for(int k = 0; k < 3; ++k) q[k] = p[k] + step * (target[k] - p[k]);
        if(q == p) break;
        const Point qp = to_p(q);
        if(ring_valid(v, qp) && !erodes(v, qp)) { put(vpm, v, qp); ++moves; break; }
      }
    }
  }
  return moves;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_SMOOTH_QUAD_MESH_H
