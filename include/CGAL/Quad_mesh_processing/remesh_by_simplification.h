// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_REMESH_BY_SIMPLIFICATION_H
#define CGAL_QUAD_MESH_PROCESSING_REMESH_BY_SIMPLIFICATION_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/Reference_surface.h>
#include <CGAL/Quad_mesh_processing/improve_valences.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/qcoarsen.h>
#include <CGAL/Quad_mesh_processing/simplification_parameters.h>
#include <CGAL/Quad_mesh_processing/simplify_quad_mesh.h>
#include <CGAL/Quad_mesh_processing/smooth_quad_mesh.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <chrono>
#include <unordered_map>

namespace CGAL {
namespace Quad_mesh_processing {

/// \ingroup PkgQuadMeshProcessingRef
/// The simplification algorithm of `remesh_by_simplification()`.
enum class Simplification_method { QMS, QCOARSEN };

namespace internal_np {
using namespace CGAL::internal_np;
enum simplification_method_t { simplification_method };
} // namespace internal_np

namespace parameters {
using namespace CGAL::parameters;
/// \ingroup PkgQuadMeshProcessingRef
/// the simplification algorithm of `remesh_by_simplification()`. Default: `Simplification_method::QMS`.
template <typename NP = CGAL::parameters::Default_named_parameters>
CGAL::Named_function_parameters<Simplification_method, internal_np::simplification_method_t, NP>
simplification_method(Simplification_method m, const NP& np = CGAL::parameters::default_values())
{
  return CGAL::Named_function_parameters<Simplification_method, internal_np::simplification_method_t, NP>(m, np);
}
} // namespace parameters

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * What `remesh_by_simplification()` did, phase by phase.
 */
struct Remeshing_report
{
  std::size_t split_faces = 0;       ///< quads after the first linear split
  std::size_t simplified_faces = 0;  ///< quads after the simplification (target / 4)
  std::size_t final_faces = 0;       ///< quads of the result
  std::size_t polychord_collapses = 0; ///< applied by QMS
  std::size_t diagonal_collapses = 0;  ///< applied by QMS or qCoarsen
  std::size_t quad_edge_merges = 0;    ///< applied by qCoarsen
  std::size_t edge_rotations = 0;      ///< applied by `improve_valences_by_edge_rotations()` on the simplified mesh
  double time_split = 0., time_simplify = 0., time_subdivide = 0., time_smooth = 0.; ///< seconds
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * simplification-based quad remeshing (seed section 4.5): `input`, any polygon
 * mesh, is copied into `output`, made quad-only by `linear_quad_split()`,
 * simplified with QMS (`simplify_quad_mesh()`) or `qcoarsen()` to a quarter of
 * `target_faces`, its valences are improved by edge rotations
 * (`improve_valences_by_edge_rotations()`, which keeps the face count and the
 * feature edges), it is split once more, and its vertices are relaxed with
 * `smooth_quad_mesh()` and projected onto `input` (an AABB tree of it) and,
 * for vertices on features or on the boundary, onto the input's feature curves
 * and boundary. The result has about `target_faces` quads (four times the
 * simplified count; the simplification stops at or just above a quarter).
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
 * \cgalNamedParamsEnd
 * \throws Bad_input_error if `input` is empty, has a non-finite coordinate or a degenerate face.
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
  linear_quad_split(output, parameters::edge_is_constrained_map(output_features));
  report.split_faces = static_cast<std::size_t>(std::distance(faces(output).begin(), faces(output).end()));
  auto t2 = now();
  report.time_split = secs(t, t2);

  const std::size_t quarter = (std::max)(std::size_t(1), (target_faces + 2) / 4);
  if(method == Simplification_method::QMS)
  {
    const Quad_simplification_report r = simplify_quad_mesh(
        output, parameters::target_face_count(quarter).edge_is_constrained_map(output_features).number_of_iterations(5u));
    report.polychord_collapses = r.polychord_collapses;
    report.diagonal_collapses = r.diagonal_collapses;
  }
  else
  {
    // without qCoarsen's interleaved rotations, which cost accuracy at this reduction (torus of
    // the tests: Hausdorff 0.02 -> 0.07-0.14 d_B); the rotation pass below runs on its result
    const Simplification_report r = qcoarsen(
        output, parameters::edge_rotations(false, parameters::target_face_count(quarter)
                                                      .edge_is_constrained_map(output_features).number_of_iterations(5u)));
    report.quad_edge_merges = r.qe_merges;
    report.diagonal_collapses = r.qu_merges;
  }
  // valence-improving rotations on the base mesh before it is subdivided
  report.edge_rotations = improve_valences_by_edge_rotations(output, parameters::edge_is_constrained_map(output_features));
  report.simplified_faces = static_cast<std::size_t>(std::distance(faces(output).begin(), faces(output).end()));
  auto t3 = now();
  report.time_simplify = secs(t2, t3);

  linear_quad_split(output, parameters::edge_is_constrained_map(output_features));
  auto t4 = now();
  report.time_subdivide = secs(t3, t4);
  smooth_quad_mesh(output, &reference, parameters::edge_is_constrained_map(output_features).number_of_iterations(iterations));
  report.final_faces = static_cast<std::size_t>(std::distance(faces(output).begin(), faces(output).end()));
  report.time_smooth = secs(t4, now());
  return report;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_REMESH_BY_SIMPLIFICATION_H
