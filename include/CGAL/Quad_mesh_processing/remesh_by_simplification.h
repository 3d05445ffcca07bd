// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_REMESH_BY_SIMPLIFICATION_H
#define CGAL_QUAD_MESH_PROCESSING_REMESH_BY_SIMPLIFICATION_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/Reference_surface.h>
#include <CGAL/Quad_mesh_processing/improve_valences.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/quality_guard.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/qcoarsen.h>
#include <CGAL/Quad_mesh_processing/rotate_quad_edge.h>
#include <CGAL/Quad_mesh_processing/simplification_parameters.h>
#include <CGAL/Quad_mesh_processing/simplify_quad_mesh.h>
#include <CGAL/Quad_mesh_processing/smooth_quad_mesh.h>
#include <CGAL/Quad_mesh_processing/statistics.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>
#include <CGAL/Quad_mesh_processing/internal/mesh_indices.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/// \ingroup PkgQuadMeshProcessingRef
/// The default `isotropic_preprocessing_factor` of `remesh_by_simplification()` when the input has
/// feature edges (measured on CGAL's `fandisk.off`, see the user manual).
constexpr double default_isotropic_preprocessing_factor = 3.3;

/// \ingroup PkgQuadMeshProcessingRef
/// The default `smoothing_error_weight` of `remesh_by_simplification()` (fandisk to 5,000 quads:
/// Hausdorff 0.0142 `d_B` unweighted, 0.0101 at 2, 0.0072 at 10, 0.0050 at 50, 0.0054 at 100).
constexpr double default_smoothing_error_weight = 50.;

/// \ingroup PkgQuadMeshProcessingRef
/// The simplification algorithm of `remesh_by_simplification()`.
enum class Simplification_method { QMS, QCOARSEN };

namespace internal_np {
using namespace CGAL::internal_np;
enum simplification_method_t { simplification_method };
enum isotropic_preprocessing_factor_t { isotropic_preprocessing_factor };
enum smoothing_error_weight_t { smoothing_error_weight };
} // namespace internal_np

namespace parameters {
using namespace CGAL::parameters;
/// \ingroup PkgQuadMeshProcessingRef
/// the simplification algorithm of `remesh_by_simplification()`. Default: `Simplification_method::QMS`.
CGAL_QMP_NAMED_PARAMETER(simplification_method)
/// \ingroup PkgQuadMeshProcessingRef
/// the edge length of the isotropic pre-remeshing of `remesh_by_simplification()`, as a multiple of
/// the final edge length `sqrt(area / target_faces)` (`double`; 0 disables it). Default:
/// `default_isotropic_preprocessing_factor` when the feature curves of the input have more than 1.5
/// times the edges the base mesh can keep (see `remesh_by_simplification()`), 0 otherwise.
CGAL_QMP_NAMED_PARAMETER(isotropic_preprocessing_factor)
/// \ingroup PkgQuadMeshProcessingRef
/// the gain `g` of the error-weighted final smoothing of `remesh_by_simplification()` (`double`,
/// finite and `>= 0`): before each smoothing pass, a quad whose corner average lies at distance
/// `e` from the input gets the weight `1 + g e / e_max` in the centroidal smoothing, so that the
/// vertices gather where the quads cut the surface most. 0 gives the unweighted smoothing of the
/// seed. Default: `default_smoothing_error_weight`.
CGAL_QMP_NAMED_PARAMETER(smoothing_error_weight)
} // namespace parameters

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * What `remesh_by_simplification()` did, phase by phase.
 */
struct Remeshing_report
{
  std::size_t preprocessed_faces = 0; ///< faces (triangles and paired quads) after the isotropic pre-remeshing (0 when it did not run)
  double preprocessing_edge_length = 0.; ///< its target edge length (0 when it did not run)
  std::size_t paired_quads = 0;      ///< quads made of two triangles of the pre-remeshed mesh (see `remesh_by_simplification()`)
  std::size_t split_faces = 0;       ///< quads after the first linear split
  std::size_t simplified_faces = 0;  ///< quads after the simplification (target / 4)
  std::size_t final_faces = 0;       ///< quads of the result
  std::size_t polychord_collapses = 0; ///< applied by QMS
  std::size_t diagonal_collapses = 0;  ///< applied by QMS or qCoarsen
  std::size_t quad_edge_merges = 0;    ///< applied by qCoarsen
  std::size_t edge_rotations = 0;      ///< applied by `improve_valences_by_edge_rotations()` on the simplified mesh
  std::size_t valence_collapses = 0;   ///< valence-improving diagonal collapses on the simplified mesh (see `remesh_by_simplification()`)
  double time_preprocess = 0.;       ///< seconds of the isotropic pre-remeshing
  double time_split = 0., time_simplify = 0., time_subdivide = 0., time_smooth = 0.; ///< seconds
};

namespace internal {

// Whether the feature curves of `pm` have more than 1.5 times the edges the base mesh of
// remesh_by_simplification() can keep: its edges are about 2 sqrt(area / target_faces) long,
// and the linear split doubles every feature edge. The area is that of a fan triangulation
// of each face.
template <typename PolygonMesh, typename ECM>
bool feature_curves_too_dense(const PolygonMesh& pm, ECM ecm, std::size_t target_faces)
{
  auto vpm = get(CGAL::vertex_point, pm);
  std::size_t count = 0;
  double length = 0.;
  for(auto e : edges(pm))
    if(get(ecm, e))
    {
      length += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(e, pm)), get(vpm, target(e, pm)))));
      ++count;
    }
  if(count == 0 || target_faces == 0) return false;
  double area = 0.;
  for(auto f : faces(pm))
  {
    const auto h0 = halfedge(f, pm);
    for(auto h = next(h0, pm); target(h, pm) != source(h0, pm); h = next(h, pm))
      area += std::sqrt(CGAL::to_double(CGAL::squared_area(get(vpm, source(h0, pm)), get(vpm, source(h, pm)), get(vpm, target(h, pm)))));
  }
  if(!(area > 0.)) return false;
  const double base_edges = length / (2. * std::sqrt(area / double(target_faces)));
  return double(count) > 1.5 * base_edges;
}

// The triangle pairing that ends the isotropic pre-remeshing (not in the seed). The linear
// split of a triangle makes a valence-3 vertex at its centre and keeps the valence-6 vertices of
// an isotropic mesh, and the simplification does not remove all of them (fandisk to 5,000
// quads: 359 irregular vertices in the result). Two triangles across an edge that is neither a
// feature nor a border edge are joined into a quad when its scaled Jacobian is at least
// `min_quality` and both ends of the edge keep a valence of at least 3 (2 on the border), best
// quads first, ties in the order of `edges(pm)`; each triangle joins at most once. Unmatched
// triangles stay, and the linear split makes three quads of each. Returns the number of joins.
template <typename PolygonMesh, typename FeatureMap>
std::size_t pair_triangles(PolygonMesh& pm, FeatureMap features, double min_quality)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  auto vpm = get(CGAL::vertex_point, pm);
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
  auto keeps_valence = [&pm](vertex_descriptor v) {
    return vertex_valence(v, pm) >= (is_boundary_vertex(v, pm) ? 3u : 4u);
  };
  std::vector<std::pair<double, halfedge_descriptor>> candidates;
  for(auto e : edges(pm))
  {
    const halfedge_descriptor h = halfedge(e, pm), o = opposite(h, pm);
    if(get(features, e) || is_border(h, pm) || is_border(o, pm)) continue;
    if(face_degree(h, pm) != 3 || face_degree(o, pm) != 3) continue;
    if(target(next(h, pm), pm) == target(next(o, pm), pm)) continue;
    if(!keeps_valence(source(h, pm)) || !keeps_valence(target(h, pm))) continue;
    // face(h) is (s, t, x) and face(o) is (t, s, y): the joined quad is (s, y, t, x)
    const std::array<Point, 4> q = { { get(vpm, source(h, pm)), get(vpm, target(next(o, pm), pm)),
                                       get(vpm, target(h, pm)), get(vpm, target(next(h, pm), pm)) } };
    const double sj = scaled_jacobian(q);
    if(sj >= min_quality) candidates.emplace_back(sj, h);
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const std::pair<double, halfedge_descriptor>& a, const std::pair<double, halfedge_descriptor>& b) {
                     return a.first > b.first;
                   });
  auto used = get(CGAL::dynamic_face_property_t<bool>(), pm); // false for every face
  std::size_t joined = 0;
  for(const auto& c : candidates)
  {
    const halfedge_descriptor h = c.second;
    const face_descriptor f = face(h, pm), g = face(opposite(h, pm), pm);
    if(get(used, f) || get(used, g)) continue;
    // an earlier join may have lowered the valence of an end of this edge
    if(!keeps_valence(source(h, pm)) || !keeps_valence(target(h, pm))) continue;
    put(used, f, true);
    put(used, g, true);
    CGAL::Euler::join_face(h, pm);
    ++joined;
  }
  return joined;
}

// The isotropic pre-remeshing of remesh_by_simplification(): the copy of the input is
// triangulated and remeshed by PMP::isotropic_remeshing() at `factor` times the final edge
// length. Feature edges are split and collapsed along their curves (protect_constraints(false));
// their vertices do not relax (relax_constraints(false)): CGAL's relaxation along the
// constrained polylines took them off the input's curves (fandisk to 5,000 quads: 117 of 211
// feature vertices more than 0.002 d_B away, up to 0.031 d_B; none without it). Feature corners (feature
// valence other than 0 and 2) and border vertices where the border turns by more than 30
// degrees or a feature ends do not move. The triangles are then paired into quads
// (pair_triangles()).
template <typename PolygonMesh, typename FeatureMap, typename Report>
void isotropic_preprocessing(PolygonMesh& pm, FeatureMap features, double factor, std::size_t target_faces, Report& report)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GetGeomTraits<PolygonMesh>::type Traits;
  typedef typename Traits::Vector_3 Vector;
  // triangulate_faces() marks nothing: the diagonals it adds are not features. A face it
  // cannot triangulate leaves the mesh polygonal: the pre-remeshing is skipped (the linear
  // split takes any polygon), and the report says so (preprocessed_faces stays 0).
  if(!PMP::triangulate_faces(pm)) return;
  const double area = CGAL::to_double(PMP::area(pm));
  const double length = factor * std::sqrt(area / double((std::max)(std::size_t(1), target_faces)));
  if(!(length > 0.) || !std::isfinite(length)) return;
  std::unordered_map<vertex_descriptor, bool> corner;
  auto vpm = get(CGAL::vertex_point, pm);
  for(vertex_descriptor v : vertices(pm))
  {
    std::size_t fv = 0;
    typename GTr::halfedge_descriptor in_border = GTr::null_halfedge(), out_border = GTr::null_halfedge();
    for(auto h : CGAL::halfedges_around_target(v, pm))
    {
      if(get(features, edge(h, pm))) ++fv;
      if(is_border(h, pm)) in_border = h;
      if(is_border(opposite(h, pm), pm)) out_border = opposite(h, pm);
    }
    bool c = fv != 0 && fv != 2;
    if(in_border != GTr::null_halfedge() && out_border != GTr::null_halfedge())
    {
      if(fv > 0) c = true;
      const Vector a = get(vpm, v) - get(vpm, source(in_border, pm));
      const Vector b = get(vpm, target(out_border, pm)) - get(vpm, v);
      const double la = std::sqrt(CGAL::to_double(a * a)), lb = std::sqrt(CGAL::to_double(b * b));
      if(la > 0. && lb > 0. && CGAL::to_double(a * b) < std::cos(CGAL_PI / 6.) * la * lb) c = true;
    }
    corner[v] = c;
  }
  auto vcm = boost::make_assoc_property_map(corner);
  PMP::isotropic_remeshing(faces(pm), length, pm,
                           CGAL::parameters::edge_is_constrained_map(features).vertex_is_constrained_map(vcm)
                               .protect_constraints(false).relax_constraints(false).number_of_iterations(5));
  report.paired_quads = pair_triangles(pm, features, 0.3);
  report.preprocessed_faces = static_cast<std::size_t>(std::distance(faces(pm).begin(), faces(pm).end()));
  report.preprocessing_edge_length = length;
}

// Valence-improving diagonal collapses on the simplified base mesh (not in the seed): the
// merge of two opposite corners a, c of a quad (a, b, c, d), at least one of them free (no
// feature edge), gives a vertex of valence v_a + v_c - 2 and takes an edge from b and d; it
// is applied when it is a strict Pareto improvement on these vertices (fewer irregular ones,
// no larger sum of squared deviations from 4), none of the four is on the border, b and d
// keep at least 3 edges (no doublet), and collapse_diagonal() accepts it with the quality
// guard of qCoarsen's quMerge. Typical case: a quad with corners 3, 5, 3, 5 becomes three
// regular vertices. Sweeps over the faces until one applies nothing (at most `sweeps`).
template <typename PolygonMesh, typename FeatureMap>
std::size_t valence_collapse_sweep(PolygonMesh& pm, FeatureMap features, unsigned int sweeps = 4)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  auto free_vertex = [&](vertex_descriptor v) {
    for(halfedge_descriptor k : CGAL::halfedges_around_target(v, pm))
      if(is_border(k, pm) || is_border(opposite(k, pm), pm) || get(features, edge(k, pm))) return false;
    return true;
  };
  auto val = [&](vertex_descriptor v) { return int(internal::vertex_valence(v, pm)); };
  auto sq = [](int x) { return (x - 4) * (x - 4); };
  auto op_np = parameters::edge_is_constrained_map(features);
  std::size_t applied = 0;
  for(unsigned int sweep = 0; sweep < sweeps; ++sweep)
  {
    std::size_t n = 0;
    // the faces of this sweep; a collapse removes its quad and changes the faces around a and
    // c, which are skipped until the next sweep
    std::vector<face_descriptor> fs(faces(pm).begin(), faces(pm).end());
    std::unordered_set<face_descriptor> dirty;
    for(face_descriptor f : fs)
    {
      if(dirty.count(f)) continue;
      const halfedge_descriptor h0 = halfedge(f, pm);
      for(halfedge_descriptor h : { h0, next(h0, pm) })
      {
        const vertex_descriptor a = source(h, pm), b = target(h, pm), c = target(next(h, pm), pm),
                                d = target(next(next(h, pm), pm), pm);
        const int va = val(a), vb = val(b), vc = val(c), vd = val(d);
        if(vb < 4 || vd < 4) continue;
        if(!free_vertex(a) && !free_vertex(c)) continue;
        bool border = false;
        for(vertex_descriptor x : { a, b, c, d }) border = border || internal::is_boundary_vertex(x, pm);
        if(border) continue;
        const int m = va + vc - 2;
        const int fewer = (va != 4) + (vb != 4) + (vc != 4) + (vd != 4) - (m != 4) - (vb - 1 != 4) - (vd - 1 != 4);
        const int closer = sq(va) + sq(vb) + sq(vc) + sq(vd) - sq(m) - sq(vb - 1) - sq(vd - 1);
        // the Pareto rule of the rotations, with strictly fewer irregular vertices
        if(fewer <= 0 || !internal::Operators::is_valence_improvement(fewer, closer)) continue;
        std::vector<face_descriptor> around;
        for(vertex_descriptor x : { a, c })
          for(halfedge_descriptor k : CGAL::halfedges_around_target(x, pm)) around.push_back(face(k, pm));
        const Operation_result r = internal::Operators::collapse_diagonal_if(h, pm, op_np, [&](const auto& plan) {
          return internal::Operators::diagonal_collapse_quality(plan, pm, get(CGAL::vertex_point, pm))
              .acceptable(internal::Operators::default_quality_bound);
        });
        if(r)
        {
          ++n;
          dirty.insert(around.begin(), around.end());
          break;
        }
      }
    }
    applied += n;
    if(n == 0) break;
  }
  return applied;
}

// The error-weighted final smoothing of remesh_by_simplification() (not in the seed; the
// weighting is the importance-weighted centroidal smoothing of seed 4.3.3.1 with the chordal
// error as the importance): `iterations` passes of smooth_quad_mesh(), each with the face
// weights 1 + gain e_f / max e, where e_f is the distance from the centroid of the corners of
// quad f to the reference surface, measured before the pass.
template <typename PolygonMesh, typename Kernel, typename FeatureMap>
void error_weighted_smoothing(PolygonMesh& pm, const Reference_surface<Kernel>& reference, FeatureMap features,
                              unsigned int iterations, double gain)
{
  auto vpm = get(CGAL::vertex_point, pm);
  auto weight = get(CGAL::dynamic_face_property_t<double>(), pm);
  for(unsigned int it = 0; it < iterations; ++it)
  {
    double emax = 0.;
    for(const auto f : faces(pm))
    {
      const auto q = Operators::quad_points(f, pm, vpm);
      const double e = std::sqrt(reference.squared_distance(CGAL::centroid(q[0], q[1], q[2], q[3])));
      put(weight, f, e);
      emax = (std::max)(emax, e);
    }
    for(const auto f : faces(pm)) put(weight, f, 1. + (emax > 0. ? gain * get(weight, f) / emax : 0.));
    smooth_quad_mesh(pm, &reference,
                     parameters::face_weight_map(weight, parameters::edge_is_constrained_map(features).number_of_iterations(1u)));
  }
}

} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * the default `isotropic_preprocessing_factor` of `remesh_by_simplification()` for
 * `input` with the feature edges `ecm` and `target_faces` quads:
 * `default_isotropic_preprocessing_factor` when the feature edges are more than
 * 1.5 times the feature length divided by the base edge length
 * `2 sqrt(area / target_faces)`, otherwise 0.
 *
 * \tparam PolygonMesh a model of `FaceGraph`
 * \tparam EdgeIsConstrainedMap a readable property map from edges to `bool`
 */
template <typename PolygonMesh, typename EdgeIsConstrainedMap>
double default_isotropic_preprocessing(const PolygonMesh& input, std::size_t target_faces, EdgeIsConstrainedMap ecm)
{
  return internal::feature_curves_too_dense(input, ecm, target_faces) ? default_isotropic_preprocessing_factor : 0.;
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * simplification-based quad remeshing (seed section 4.5): `input`, any polygon
 * mesh, is copied into `output`, optionally remeshed isotropically (below), made quad-only by `linear_quad_split()`,
 * simplified with QMS (`simplify_quad_mesh()`) or `qcoarsen()` to a quarter of
 * `target_faces`, its valences are improved by edge rotations
 * (`improve_valences_by_edge_rotations()`, which keeps the face count and the
 * feature edges) and by valence-improving diagonal collapses (below), it is split once more, and its vertices are relaxed with
 * `smooth_quad_mesh()` and projected onto `input` (an AABB tree of it) and,
 * for vertices on features or on the boundary, onto the input's feature curves
 * and boundary. The result has about `target_faces` quads (four times the
 * simplified count; the simplification stops at or just above a quarter).
 *
 * <b>Valence-improving diagonal collapses</b> (not in the seed). After the rotations, a
 * quad `(a, b, c, d)` of the simplified mesh is collapsed along its diagonal `(a, c)`
 * (`collapse_diagonal()`, with the quality guard of qCoarsen's quMerge) when the merge is
 * a strict Pareto improvement on the valences of `a, b, c, d` (fewer irregular vertices, no
 * larger sum of squared deviations from 4: typically corners of valence 3, 5, 3, 5, which
 * become three regular vertices), at least one of `a, c` has no feature edge, none of the
 * four is on the border, and `b, d` keep at least 3 edges. Rotations run again when a
 * collapse applied. Each collapse removes one quad of the simplified mesh (four of the
 * result). `qmp remesh --faces 5000`: fandisk with QMS 94.94 -> 95.01 % ideal vertices
 * (2 collapses), joint with QMS 90.82 -> 92.67 %, anchor with qCoarsen 90.53 -> 91.40 %;
 * no case got worse (`Remeshing_report::valence_collapses` counts them).
 *
 * <b>Error-weighted smoothing</b> (not in the seed). The final smoothing is the
 * importance-weighted centroidal smoothing of seed section 4.3.3.1 with the
 * chordal error as the importance: before each of its `number_of_iterations`
 * passes, a quad whose corner average lies at distance `e` from `input` gets the
 * weight `1 + g e / e_max` (`g`: `smoothing_error_weight`, default 50), so that
 * vertices move towards the quads that cut the surface most, such as the ones
 * spanning a small fillet. fandisk to 5,000 quads: Hausdorff 0.0142 `d_B` without
 * the weights, 0.0050 with them, median scaled Jacobian 0.951 -> 0.942.
 *
 * <b>Isotropic pre-remeshing</b> (not in the seed). The linear split keeps every
 * feature edge of the input, and the deletion operators shorten a feature curve
 * only where a collapse crosses it without inverting a quad; on CAD tessellations,
 * whose feature curves are as finely sampled as the triangles are thin, the curves
 * then keep far more vertices than the base mesh can afford (fandisk to 5,000
 * quads: 954 feature edges on a 1,587-quad base where about 320 are needed), which
 * leaves fans of needle quads. When `isotropic_preprocessing_factor` is positive,
 * the copy is first triangulated and remeshed with
 * `CGAL::Polygon_mesh_processing::isotropic_remeshing()` at that multiple of the
 * final edge length `sqrt(area / target_faces)`: feature edges are split and
 * collapsed along their curves (their vertices stay on the input's polylines),
 * feature corners and sharp border corners stay. The triangles are then paired greedily
 * into quads across non-feature edges, best quads first (scaled Jacobian at least
 * 0.3; `Remeshing_report::paired_quads`): the linear split of a triangle leaves a
 * valence-3 vertex at its centre, which the simplification does not always remove,
 * while a paired quad splits into regular vertices (fandisk to 5,000 quads: 95.5 %
 * ideal vertices instead of 92.8 %). The factor 3.3 gives, after the pairing, a
 * linear split of about `0.57 target_faces` quads; 0 is the seed's pipeline. By default it runs only
 * when the input's feature edges are more than 1.5 times the number the base mesh
 * can keep (the feature length divided by the base edge length
 * `2 sqrt(area / target_faces)`): elsewhere it costs accuracy (elephant without
 * features to 5,000 quads: Hausdorff 0.023 -> 0.043 `d_B`; fandisk to 20,000
 * quads: 0.0034 -> 0.0049 `d_B`).
 *
 * Feature edges of `input` (`edge_is_constrained_map`) are carried through
 * every phase: the splits keep both halves marked, the operators keep the
 * feature graph, and feature vertices stay on the input's feature curves.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 * \param input the polygon mesh to remesh (not modified)
 * \param output receives the quad mesh; must be empty (it is not cleared, so that property
 *        maps already attached to it, such as `output_features`, stay valid)
 * \param target_faces the requested number of quads
 * \param output_features writable edge property map of `output` receiving the feature marks
 *        (pass a `CGAL::Static_boolean_property_map<edge, false>`-like dummy map to ignore them)
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{edge_is_constrained_map} \cgalParamDescription{feature edges of `input`} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{simplification_method} \cgalParamDefault{`Simplification_method::QMS`} \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations} \cgalParamDescription{smoothing passes of the last phase} \cgalParamDefault{10} \cgalParamNEnd
 *   \cgalParamNBegin{smoothing_error_weight} \cgalParamDescription{`Quad_mesh_processing::parameters::smoothing_error_weight()`} \cgalParamDefault{`default_smoothing_error_weight` (50)} \cgalParamNEnd
 *   \cgalParamNBegin{isotropic_preprocessing_factor} \cgalParamDescription{`Quad_mesh_processing::parameters::isotropic_preprocessing_factor()`} \cgalParamDefault{`default_isotropic_preprocessing_factor` (3.3) when the feature curves are too densely sampled, else 0} \cgalParamNEnd
 * \cgalNamedParamsEnd
 * \throws Bad_input_error if `input` is empty, has a non-finite coordinate or a degenerate face,
 *         if `output` is not empty, or if `isotropic_preprocessing_factor` or
 *         `smoothing_error_weight` is negative or not finite.
 */
template <typename PolygonMesh, typename OutputFeatureMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
Remeshing_report remesh_by_simplification(const PolygonMesh& input, PolygonMesh& output, std::size_t target_faces,
                                          OutputFeatureMap output_features,
                                          const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GetGeomTraits<PolygonMesh, CGAL_NP_CLASS>::type Traits;
  typedef CGAL::Static_boolean_property_map<typename GTr::edge_descriptor, false> No_ecm;
  auto ecm = choose_parameter<No_ecm>(get_parameter(np, internal_np::edge_is_constrained));
  const Simplification_method method = choose_parameter(get_parameter(np, internal_np::simplification_method), Simplification_method::QMS);
  const unsigned int iterations = choose_parameter(get_parameter(np, internal_np::number_of_iterations), 10u);
  auto now = [] { return std::chrono::steady_clock::now(); };
  auto secs = [](std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };

  const Mesh_validity v = check_mesh_validity(input);
  if(v.is_empty()) throw Bad_input_error(Bad_input_error::EMPTY, "remesh_by_simplification: the input is empty");
  if(!v.is_finite()) throw Bad_input_error(Bad_input_error::NON_FINITE, "remesh_by_simplification: " + v.first_problem());
  if(!v.combinatorially_valid || v.faces_with_repeated_vertices > 0)
    throw Bad_input_error(Bad_input_error::DEGENERATE, "remesh_by_simplification: " + v.first_problem());

  const double factor = choose_parameter(get_parameter(np, internal_np::isotropic_preprocessing_factor),
                                         default_isotropic_preprocessing(input, target_faces, ecm));
  if(!(factor >= 0.) || !std::isfinite(factor))
    throw Bad_input_error(Bad_input_error::OTHER, "remesh_by_simplification: isotropic_preprocessing_factor must be finite and >= 0");
  const double error_weight = choose_parameter(get_parameter(np, internal_np::smoothing_error_weight), default_smoothing_error_weight);
  if(!(error_weight >= 0.) || !std::isfinite(error_weight))
    throw Bad_input_error(Bad_input_error::OTHER, "remesh_by_simplification: smoothing_error_weight must be finite and >= 0");
  Remeshing_report report;
  const Reference_surface<Traits> reference(input, parameters::edge_is_constrained_map(ecm));

  auto t = now();
  if(!CGAL::is_empty(output))
    throw Bad_input_error(Bad_input_error::OTHER, "remesh_by_simplification: the output mesh must be empty");
  std::unordered_map<typename GTr::halfedge_descriptor, typename GTr::halfedge_descriptor> h2h;
  CGAL::copy_face_graph(input, output, parameters::halfedge_to_halfedge_map(boost::make_assoc_property_map(h2h)));
  for(auto e : edges(output)) put(output_features, e, false);
  for(auto e : edges(input))
    if(get(ecm, e)) put(output_features, edge(h2h.at(halfedge(e, input)), output), true);
  if(factor > 0.)
  {
    internal::isotropic_preprocessing(output, output_features, factor, target_faces, report);
    report.time_preprocess = secs(t, now());
    t = now();
  }
  linear_quad_split(output, parameters::edge_is_constrained_map(output_features));
  report.split_faces = static_cast<std::size_t>(std::distance(faces(output).begin(), faces(output).end()));
  auto t2 = now();
  report.time_split = secs(t, t2);

  const std::size_t quarter = (std::max)(std::size_t(1), (target_faces + 2) / 4);
  // The simplifiers run in place (spatial_sorting(false)): the base mesh is small (fandisk to
  // 5,000 quads: 2,906 quads, simplified in 0.12 s), so the sorted copy saves nothing here. The
  // results depend on the element order: with the sorted copy, fandisk to 5,000 quads with QMS
  // gives 94.93 % ideal and 0.0088 d_B instead of 95.01 % and 0.0046 d_B (and 95.11 % and
  // 0.0037 d_B instead of 95.2 % and 0.0056 d_B with qCoarsen).
  if(method == Simplification_method::QMS)
  {
    // without QMS's own rotations: the rotation pass below runs on its result
    const Quad_simplification_report r = simplify_quad_mesh(
        output, parameters::feature_quality_guard(
                    report.preprocessed_faces > 0,
                    parameters::edge_rotations(false, parameters::target_face_count(quarter, parameters::spatial_sorting(false))
                                                          .edge_is_constrained_map(output_features)
                                                          .number_of_iterations(5u))));
    report.polychord_collapses = r.polychord_collapses;
    report.diagonal_collapses = r.diagonal_collapses;
  }
  else
  {
    // without qCoarsen's interleaved rotations, which cost accuracy at this reduction (torus of
    // the tests: Hausdorff 0.02 -> 0.07-0.14 d_B); the rotation pass below runs on its result
    const Simplification_report r = qcoarsen(
        output, parameters::edge_rotations(false, parameters::target_face_count(quarter, parameters::spatial_sorting(false))
                                                      .edge_is_constrained_map(output_features).number_of_iterations(5u)));
    report.quad_edge_merges = r.qe_merges;
    report.diagonal_collapses = r.qu_merges;
  }
  // valence-improving rotations on the base mesh before it is subdivided, with pairs of
  // rotations only: the longer chains of improve_valences_by_edge_rotations()'s defaults have
  // no error bound, and on the coarse base of the tests' torus they made quads that cut across
  // the surface (Hausdorff of the remeshed torus with qCoarsen: 0.096 d_B, bound 0.04)
  const auto rotation_np = parameters::max_neutral_chain_length(
      2u, parameters::max_detour_chain_length(
              0u, parameters::max_wide_detour_chain_length(0u, parameters::edge_is_constrained_map(output_features))));
  report.edge_rotations = improve_valences_by_edge_rotations(output, rotation_np);
  // then valence-improving diagonal collapses, and rotations again where they applied
  report.valence_collapses = internal::valence_collapse_sweep(output, output_features);
  if(report.valence_collapses > 0)
    report.edge_rotations += improve_valences_by_edge_rotations(output, rotation_np);
  report.simplified_faces = static_cast<std::size_t>(std::distance(faces(output).begin(), faces(output).end()));
  auto t3 = now();
  report.time_simplify = secs(t2, t3);

  linear_quad_split(output, parameters::edge_is_constrained_map(output_features));
  auto t4 = now();
  report.time_subdivide = secs(t3, t4);
  if(error_weight > 0.)
    internal::error_weighted_smoothing(output, reference, output_features, iterations, error_weight);
  else
    smooth_quad_mesh(output, &reference, parameters::edge_is_constrained_map(output_features).number_of_iterations(iterations));
  report.final_faces = static_cast<std::size_t>(std::distance(faces(output).begin(), faces(output).end()));
  report.time_smooth = secs(t4, now());
  return report;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_REMESH_BY_SIMPLIFICATION_H
