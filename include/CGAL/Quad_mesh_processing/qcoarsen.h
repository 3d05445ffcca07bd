// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_QCOARSEN_H
#define CGAL_QUAD_MESH_PROCESSING_QCOARSEN_H

#include <CGAL/Quad_mesh_processing/simplification_parameters.h>
#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/internal/qCoarsen/Coarsener.h>
#include <CGAL/Quad_mesh_processing/internal/spatially_sorted_copy.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace CGAL {
namespace Quad_mesh_processing {

namespace internal_np {
using namespace CGAL::internal_np;
enum face_importance_map_t { face_importance_map };
enum face_alignment_map_t { face_alignment_map };
enum cost_offset_t { cost_offset };
enum valence_penalty_t { valence_penalty };
enum irregular_vertex_factor_t { irregular_vertex_factor };
enum geometric_error_scale_t { geometric_error_scale };
enum local_smoothing_iterations_t { local_smoothing_iterations };
enum shape_iterations_t { shape_iterations };
enum partition_face_count_t { partition_face_count };
} // namespace internal_np

namespace parameters {
using namespace CGAL::parameters;

#define CGAL_QMP_QC_PARAM(NAME) CGAL_QMP_NAMED_PARAMETER(NAME)

// target_face_count() and max_relative_error() are shared with simplify_quad_mesh():
// see simplification_parameters.h.
/// \ingroup PkgQuadMeshProcessingRef
/// a readable property map from faces to `double`: the importance scalar of each face (seed 4.3.2);
/// it is rescaled linearly to `[1, 3]`. Default: `compute_curvature_attributes()`.
CGAL_QMP_QC_PARAM(face_importance_map)
/// \ingroup PkgQuadMeshProcessingRef
/// a readable property map from faces to `std::array<double, 3>`: the alignment vector of each face
/// (a null vector means no alignment). Default: `compute_curvature_attributes()`.
CGAL_QMP_QC_PARAM(face_alignment_map)
/// \ingroup PkgQuadMeshProcessingRef
/// the smallest number of faces (`std::size_t`) for which `qcoarsen()` starts with two parts of
/// the mesh simplified separately, at the same time on two threads with a parallel
/// `ConcurrencyTag` (see `qcoarsen()`, "Partitioned start"); 0: never. Default: 100000.
CGAL_QMP_QC_PARAM(partition_face_count)
/// \ingroup PkgQuadMeshProcessingRef
/// the constant `a` added to each factor of the qCoarsen cost (`double`). Default: 0.01.
CGAL_QMP_QC_PARAM(cost_offset)
/// \ingroup PkgQuadMeshProcessingRef
/// the constant `beta` of the worst-valence penalty of the qCoarsen cost (`double`). Default: 100.
CGAL_QMP_QC_PARAM(valence_penalty)
/// \ingroup PkgQuadMeshProcessingRef
/// the factor `c` of the irregular-vertex term of the qCoarsen cost (`double`, at least 1): the cost is
/// multiplied by `c^(n_after - n_before)`, `n` the number of non-ideal vertices among the vertices the
/// operation changes. Default: 8; 1 gives the seed's cost exactly.
CGAL_QMP_QC_PARAM(irregular_vertex_factor)
/// \ingroup PkgQuadMeshProcessingRef
/// the scale `k` of the geometric error factor of the qCoarsen cost (`double`, relative to `d_B`, at least 0):
/// the cost is multiplied by `(1 + e / (k d_B))^2`, `e` the root mean square distance of the merged position
/// to the planes of the merged vertices' quadrics. Default: `2e-4`; 0 leaves the factor out.
CGAL_QMP_QC_PARAM(geometric_error_scale)
/// \ingroup PkgQuadMeshProcessingRef
/// passes of the importance-weighted centroidal smoothing (seed 4.3.3.1) applied to the vertices of the
/// one-ring quads of each operation (`unsigned int`). Default: 1; 0 smooths only at the end.
CGAL_QMP_QC_PARAM(local_smoothing_iterations)
/// \ingroup PkgQuadMeshProcessingRef
/// sweeps of `improve_quad_shapes()` with `Shape_objective::mean_quad` after the final smoothing of
/// `qcoarsen()` (`unsigned int`). Default: 3; 0 leaves them out.
CGAL_QMP_QC_PARAM(shape_iterations)
// edge_rotations() is shared with simplify_quad_mesh(): see simplification_parameters.h.

#undef CGAL_QMP_QC_PARAM
} // namespace parameters

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * qCoarsen (seed section 4.3): local, attribute-aware simplification of the
 * quad mesh `pmesh`, keeping it quad-only, manifold and of the same topology.
 *
 * <b>Operations.</b> One priority queue holds a candidate `merge_quad_edge()`
 * (qeMerge, seed 4.3.1.1) for every interior edge between two quads and two
 * candidate `collapse_diagonal()` (quMerge, one per diagonal) for every quad.
 * The cheapest candidate is popped and given to its operator, which decides
 * validity (topology, boundary, features, inversion; transactional); a refused
 * candidate is dropped and only re-queued when its neighbourhood changes.
 * A qeMerge may contract feature edges (those of the merged quads that collapse), under
 * the rules of `merge_quad_edge()` that keep the feature graph homeomorphic, so the
 * feature curves get coarser with the mesh. (Before, such candidates were not queued:
 * the curves kept every edge of the input, and the linear split of fandisk with its
 * sharp edges, 1,444 feature edges, stopped at 3,849 quads when asked for 1/16, 2,427;
 * now it reaches 2,426 quads with 618 feature edges, 77.0 -> 88.0 % ideal vertices.)
 * After each applied operation, the candidates of the faces in the two-ring of
 * the kept vertices are re-evaluated (stale entries are recognized by face
 * version stamps); candidates farther away keep their cost.
 *
 * <b>Cost</b> (seed 4.3.3):
 * `E = (V_b / V_a + a)^2 (D + a)^2 (A_b / A_a + a)^2`, plus `beta * V^w_a`
 * when the worst valence after is farther from ideal than the worst before;
 * then (not in the seed) multiplied by `c^(n_a - n_b)`, `n` the number of non-ideal
 * vertices among the vertices the operation changes and `c` the `irregular_vertex_factor`
 * (default 8, 1 gives the seed's cost). The seed's ratio of ideal shares barely
 * separates an operation that fixes two extraordinary vertices from one that creates
 * two when the sets are small; on the linear split of elephant.off to 1/4 this factor
 * raises the share of ideal vertices from 70 % to 76 %.
 * Last (not in the seed), the cost is multiplied by the geometric error factor
 * `(1 + e / (k d_B))^2`, `k` the `geometric_error_scale` (default `2e-4`, 0 leaves it out):
 * `e` is the root mean square distance of the merged position (quMerge: the midpoint of
 * the diagonal; qeMerge: the worse of the two group centroids) to the planes of the
 * quadrics of the vertices it merges. The seed's `D` measures how far vertices move, not
 * how far the surface does: on 13 linear splits of CGAL's organic meshes simplified to 1/4,
 * the factor lowers the mean Hausdorff error from 0.0128 to 0.0090 `d_B` (worst 0.037 to
 * 0.031) and raises the share of ideal vertices from 88.0 % to 89.0 % and the median scaled
 * Jacobian from 0.886 to 0.901 (see the simplification chapter of the manual).
 * - `V`: share of ideal vertices (valence 4 inside, 3 on the boundary) among the
 *   vertices whose valence the operation changes, before and after. The valences
 *   after are predicted combinatorially (no dry run): for quMerge of `a` and `c` the
 *   merged vertex gets `val(a) + val(c) - 2`, the two other corners lose one edge, and
 *   a corner left with valence 2 is counted as the removed doublet (its third
 *   neighbour loses one edge, the merged vertex too); for qeMerge the merged vertices
 *   get `val(d) + val(e) - 3` and `val(c) + val(g) - 3`, the one-ring vertices `q_j`
 *   lose one edge and the `s_j` gain one. `V_a` is clamped from below to
 *   half an ideal vertex (`0.5 / n`) to avoid a division by zero.
 *   The worst valence `V^w` is the valence farthest from ideal in the same set.
 * - `D`: importance-weighted merge distance relative to the bounding-box diagonal
 *   `d_B` of the input: quMerge, `|a - c|`; qeMerge, the mean distance of the two
 *   merged vertex groups to their centroids (to the position `merge_quad_edge()` gives a
 *   contracted feature path: its middle vertex, or the midpoint of a path of two);
 *   weighted by the mean importance of the corners.
 *   The alignment after a quMerge is measured from the midpoint of the diagonal
 *   (the QEM point is only computed for the candidate that is applied).
 * - `A`: the alignment metric of a quad, the mean over its 4 dual chords `c_i`
 *   (centroid to edge midpoint, projected on the tangent plane of the quad's normal)
 *   of `(2 <x, c_i>^2 - 1)^2`, `x` the unit alignment vector of the quad (1 for a null
 *   vector); after the operation, the same metric against the edges the quads collapse
 *   to (qeMerge: the merged edge; quMerge: the two edges from the merged vertex to the
 *   remaining corners). `A_a` is clamped from below to `a`.
 *
 * The default attributes are those of `compute_curvature_attributes()`, estimated faster:
 * degree-2 jets on 24 neighbours at a set of vertices touching every face, chosen greedily
 * (for each face without one, its corner touching the most such faces: about a quarter of the
 * vertices of a regular quad mesh, a sixth of a linear quad split, whose original vertices
 * touch six quads), in parallel when TBB is available.
 *
 * Importance and alignment are carried by the vertices during the simplification
 * (a vertex takes the mean importance of its incident faces and the alignment of
 * one of them, merged vertices the mean importance of the group); a quad's
 * importance is the mean of its corners, its alignment vector the 4-RoSy average
 * of its corners' vectors in its tangent plane.
 *
 * <b>Placement.</b> quMerge places the merged vertex at the minimizer of the
 * sum of the two quadrics (`Quad_quadrics`, seed 4.3.3.1; the best point of
 * the diagonal when the minimizer is ill-conditioned or farther than the
 * diagonal's length); when the operator refuses that point because a quad would
 * invert, the midpoint of the diagonal, then either end, are tried (not in the seed).
 * <b>Quality guard</b> (not in the seed): a quMerge is also refused when the worst scaled
 * Jacobian of the quads around the merged vertex (with the quad merged from a removed
 * doublet) would fall below `min(0.3, the worst of the quads they replace)`; a qeMerge
 * likewise, over its new quads and the quads whose corners it moves. Both are counted in
 * `Simplification_report::quality_refusals`. On the linear split of fandisk with its sharp
 * edges, simplified to 1/4, the guard of the qeMerge and the merged doublet quads raise the
 * minimum scaled Jacobian from 0 (269 quads below 0.05, flat corners between two feature
 * edges) to 0.28 and the median from 0.81 to 0.85, for 0.7 points fewer ideal vertices.
 * Corners between two feature or border edges (structural corners) are compared on their
 * own, in both merges and in the edge rotations: the worst of them after must be at least
 * `min(bound, the worst of them before)`. No smoothing moves such a corner off its curves, so
 * a flat one stays flat, and a bad quad of the region (the split of a skinny triangle) must not
 * excuse it (fandisk at 1/4: worst quad 0.024 -> 0.304).
 * qeMerge uses the operator's placement (group centroids).
 * The quadrics of merged vertices are summed and never recomputed after smoothing.
 *
 * <b>Stop.</b> The loop ends when the face count is at most `target_face_count`
 * (within one operation: a qeMerge removes up to 4 faces), when no candidate is
 * left, or when the visitor cancels.
 *
 * <b>Error bound.</b> With `max_relative_error` E (relative to `d_B`), every change of the
 * mesh keeps it within `E d_B` of the input both ways, as in `simplify_quad_mesh()`, in the
 * sense of `hausdorff_error()` (each quad as the two triangles that `hausdorff_error()` makes of it):
 * a qeMerge, a quMerge, a rotation (of the updates, of the sweeps and of the chains of
 * `improve_valences_by_edge_rotations()`), a move of the local smoothing, of the final
 * smoothing and of the shape passes is refused when a vertex of the input within `E d_B` of the
 * quads it replaces would be farther than that from the new quads, or when one of 25 sample
 * points of a new quad (barycentric coordinates (i/4, j/4, k/4) of its two triangles) would be
 * farther than `E d_B` from the input. The merged vertices' new positions are tested first
 * (`Simplification_report::max_vertex_error` is only measured with the bound). So the result
 * keeps every input vertex within `E d_B` of it and its samples within `E d_B` of the input;
 * between the samples the distance can be larger. Measured on the linear split of CGAL's
 * `elephant.off` (16,674 quads) to 1/4 with E = 0.01: Hausdorff error 0.0095 `d_B`, 93.87 %
 * ideal vertices, 12.5 s (without the bound 0.0074 `d_B`, 93.78 %, 1.7 s; the same split read
 * back from a file: 0.0134 `d_B` without the bound, 0.0100 with it). The bound costs time,
 * mostly in the rotation chains, whose every tentative rotation it tests. A mesh with a bound is
 * not partitioned (see below).
 *
 * <b>Smoothing.</b> After each operation, `local_smoothing_iterations` Gauss-Seidel passes of
 * the seed's importance-weighted centroidal smoothing (4.3.3.1) move the vertices of the
 * quads around the kept vertices to the weighted average of their face centroids,
 * projected to their tangent plane (sum of the face normals), then moved along the normal
 * to the minimum of the vertex's quadric on that line, by at most the length of the tangent
 * move (not in the seed: the tangent-plane projection alone shrinks curved parts step after
 * step); a move that would fail the
 * operators' exact corner test on an incident quad is halved twice, then dropped; border
 * and feature vertices stay. The candidates of the two-ring are re-evaluated after it.
 * Once more at the end, as the seed reports is fastest (4.3.4):
 * `smooth_quad_mesh()` with the importance as face weights, projected onto the
 * input (`Reference_surface` of the input with its feature edges); it never inverts a quad.
 * The shape passes (not in the seed): `improve_quad_shapes()` raises the worst quads (below
 * 0.5), and `shape_iterations` sweeps of it with `Shape_objective::mean_quad` raise the
 * typical one: each free vertex moves, in its tangent plane and projected onto the input, to
 * where the mean scaled Jacobian of its quads is largest, the worst of them kept at least
 * `min(0.5, before)` (elephant at 1/4: median 0.931 -> 0.958, Hausdorff 0.0075 -> 0.0070 d_B).
 * With `edge_rotations`, up to four rounds follow the smoothing: `improve_valences_by_edge_rotations()`
 * on the smoothed mesh, whose quads let more chains of rotations pass its quality guard; when
 * it rotated something, passes whose better quads let the next round through: after the
 * first round, one more pass of the same smoothing, which puts the moved ends back on the
 * input, and the shape passes, on the whole mesh; after the later rounds, local passes: two
 * passes of the same smoothing on the ends that the round's rotations moved and on the
 * corners of every quad below 0.3, then the shape passes within three rings of quads
 * of the vertices it changed. A round that rotates nothing ends them.
 * With `max_wide_detour_chain_length` at least 2 (the default
 * is 6), a last round adds the wide detours of `improve_valences_by_edge_rotations()` (chains of
 * up to that many rotations through states with two more irregular vertices, which move lone
 * irregular vertices), without its narrow detours, with the same local passes. Issue 4's
 * four inputs at 1/4 went from 92.96 to 93.82 % ideal vertices on average with them (fandisk
 * with features 92.33 -> 93.11 %, and 87.97 -> 88.51 % at 1/16), bunny00 to 10,000 quads from
 * 93.67 to 94.21 % for 0.8-1.0 s more. Smoothing more vertices after that round moved the lone
 * irregular vertex at the top of the bump of the tests' grid, which lets the coarse quads
 * follow it (Hausdorff 0.015 -> 0.039 `d_B`). The shape passes run on the whole mesh once
 * more at the end. (Whole-mesh passes after every round, as before: bunny00 to 10,000 quads
 * 10.7 s instead of 9.7 s, issue 4's four inputs at 1/4 93.82 % ideal on average instead of
 * 93.84 %. Local passes after the first round too: 0.15 s less, but fandisk, blade, cheese,
 * couplingdown, turbine, elephant and bunny00 at 1/4 88.63 % instead of 89.19 % on average,
 * blade's median scaled Jacobian 0.795 instead of 0.808.)
 *
 * <b>Spatial sorting</b> (not in the seed). With `spatial_sorting` (the default) and the
 * internal vertex points, the simplification runs on a copy of `pmesh` (of the same type)
 * whose vertices are laid out along a Hilbert curve of their points (`CGAL::hilbert_sort()`)
 * and whose faces and edges follow them; the result is copied back into `pmesh`. Every
 * operation walks a neighbourhood, and meshes read from files or refined (the linear quad
 * split appends its new elements at the end) scatter neighbourhoods in memory: on the split of
 * CGAL's `bunny00.off` (226k quads) to 10k quads, the run takes 14 % less time, copies and
 * validation included. The copies are exact (connectivity, points, `edge_is_constrained_map`,
 * the importance and alignment maps). They change what the caller sees: every descriptor of
 * `pmesh` is new afterwards, the values of its other property maps are lost (a `Surface_mesh`
 * keeps the maps themselves, default-valued), and the visitor is given the working copy. With
 * `spatial_sorting(false)` the simplification runs in place and the elements it does not touch
 * keep their descriptors (a rotation that a search of the rotations applies and undoes gives
 * its two quads back with their descriptors). The copy depends only on the points and the
 * connectivity (with distinct points): the points are sorted lexicographically before the
 * Hilbert sort, each face of the copy starts at its first vertex in that order, and each vertex
 * holds its border halfedge or the halfedge from its first neighbour. So the same mesh in
 * another layout (another file of it, the vertices and faces in another order, the corners
 * of the faces rotated) gives the same result; in place, the result depends on the layout.
 *
 * The result is deterministic: the queue breaks ties with pseudo-random numbers
 * drawn from `random_seed`, all traversals follow the mesh's own orders (with spatial
 * sorting, the orders of the copy).
 *
 * <b>Partitioned start.</b> A mesh of at least `partition_face_count` faces (default 100000)
 * with a target below half its faces and no `max_relative_error` is first simplified in two
 * parts. Its faces are split at the median of their centroids along the longest side of the
 * bounding box (faces around a vertex that would have two fans of one part change sides). The
 * second part is copied into a mesh of its own; each part is simplified by the queue above, to
 * its share of the target plus the number of edges between the parts, while the vertices of the
 * faces of the other part stay frozen: no candidate that merges them or changes their faces is
 * queued, and they do not move. So the seam between the parts is unchanged. The second part's
 * result then replaces its faces in the mesh, with its vertices' attributes and feature edges,
 * and the queue goes on over the whole mesh (every candidate evaluated again) to the target,
 * starting with the fine quads along the seam. Each part has its own tie-breaking numbers (seeds
 * `random_seed` and `random_seed + 1`). With a parallel `ConcurrencyTag` the two parts run at
 * the same time on two threads, with `CGAL::Sequential_tag` one after the other: the result is
 * the same. The visitor's `on_operation()` and `on_refused()` are called for the operations of
 * the first part and of the whole-mesh queue, not for those of the second part (whose face
 * count is not the mesh's); the report counts them all, and `partition_seam_edges` is the number
 * of edges between the parts. Cancelling from the visitor stops both parts and leaves a valid
 * mesh. The costs of both parts are those of the whole mesh (its `d_B`, its attributes and
 * quadrics). Measured on the split of CGAL's `bunny00.off` (226,224 quads) to 10,000 quads on 2
 * cores: 9.1 s -> 6.4 s, 94.15 -> 94.31 % ideal vertices, Hausdorff error 0.0055 -> 0.0042 d_B;
 * issue 4's inputs at 1/4 (armadillo and bunny00 are partitioned): armadillo 94.27 -> 94.08 %,
 * bunny00 94.10 -> 93.98 %; at 1/16 94.64 -> 94.38 % and 94.48 -> 94.58 %. On small meshes the
 * seam costs more (a 48 x 32 torus to 1/4 with `partition_face_count(500)`: 97.9 -> 94.3 %),
 * hence the threshold.
 *
 * <b>Concurrency.</b> With `CGAL::Parallel_tag` (the default `CGAL::Parallel_if_available_tag`
 * is it when \cgal is linked with TBB) the two parts of the partitioned start run on two
 * threads, and, without `max_relative_error`, the reference surface of the final smoothing (an
 * AABB tree of a copy of the input) is built on another thread while the simplification runs.
 * The result is identical to the sequential one. (The default attributes are estimated on
 * several threads whenever TBB is linked, see `compute_curvature_attributes()`.)
 *
 * \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
 *         `CGAL::Parallel_if_available_tag`
 * \tparam PolygonMesh a model of `MutableFaceGraph` whose faces are quads
 *         (e.g. `Surface_mesh`, `Polyhedron_3`)
 * \param pmesh the quad mesh, simplified in place
 * \param np optional named parameters among the ones below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{target_face_count} \cgalParamDescription{`Quad_mesh_processing::parameters::target_face_count()`} \cgalParamDefault{0} \cgalParamNEnd
 *   \cgalParamNBegin{max_relative_error} \cgalParamDescription{`Quad_mesh_processing::parameters::max_relative_error()`, relative to `d_B`} \cgalParamDefault{infinite} \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map} \cgalParamDescription{a read-write property map marking the feature edges; passed to the operators, which preserve the feature graph} \cgalParamDefault{no feature} \cgalParamNEnd
 *   \cgalParamNBegin{face_importance_map} \cgalParamDescription{`Quad_mesh_processing::parameters::face_importance_map()`} \cgalParamDefault{`compute_curvature_attributes()` (importance 1 when the mesh has fewer than 24 vertices)} \cgalParamNEnd
 *   \cgalParamNBegin{face_alignment_map} \cgalParamDescription{`Quad_mesh_processing::parameters::face_alignment_map()`} \cgalParamDefault{`compute_curvature_attributes()` (null when the mesh has fewer than 24 vertices)} \cgalParamNEnd
 *   \cgalParamNBegin{cost_offset} \cgalParamDescription{the constant `a`} \cgalParamDefault{0.01} \cgalParamNEnd
 *   \cgalParamNBegin{valence_penalty} \cgalParamDescription{the constant `beta`} \cgalParamDefault{100} \cgalParamNEnd
 *   \cgalParamNBegin{irregular_vertex_factor} \cgalParamDescription{the factor `c` (at least 1)} \cgalParamDefault{8} \cgalParamNEnd
 *   \cgalParamNBegin{geometric_error_scale} \cgalParamDescription{the scale `k` of the geometric error factor, relative to `d_B` (0: none)} \cgalParamDefault{2e-4} \cgalParamNEnd
 *   \cgalParamNBegin{local_smoothing_iterations} \cgalParamDescription{smoothing passes after each operation} \cgalParamDefault{1} \cgalParamNEnd
 *   \cgalParamNBegin{number_of_iterations} \cgalParamDescription{iterations of the final smoothing (0: none, and no shape improvement)} \cgalParamDefault{5} \cgalParamNEnd
 *   \cgalParamNBegin{shape_iterations} \cgalParamDescription{sweeps of the mean-quality shape improvement after the final smoothing (0: none)} \cgalParamDefault{3} \cgalParamNEnd
 *   \cgalParamNBegin{max_wide_detour_chain_length} \cgalParamDescription{`Quad_mesh_processing::parameters::max_wide_detour_chain_length()`: the longest wide detour of a last round of rotations (0 or 1: no such round)} \cgalParamDefault{6} \cgalParamNEnd
 *   \cgalParamNBegin{visitor} \cgalParamDescription{a visitor with the hooks of `Quad_coarsening_visitor_base`; pass `std::ref(v)` to keep its state in `v` (otherwise a copy is used)} \cgalParamDefault{`Quad_coarsening_visitor_base()`} \cgalParamNEnd
 *   \cgalParamNBegin{partition_face_count} \cgalParamDescription{`Quad_mesh_processing::parameters::partition_face_count()`: the smallest mesh simplified in two parts first (see above; 0: never)} \cgalParamDefault{100000} \cgalParamNEnd
 *   \cgalParamNBegin{spatial_sorting} \cgalParamDescription{whether to simplify a spatially sorted copy (see above); ignored with a user `vertex_point_map`} \cgalParamDefault{`true`} \cgalParamNEnd
 *   \cgalParamNBegin{random_seed} \cgalParamDescription{seed of the tie-breaking between equal costs (`unsigned int`)} \cgalParamDefault{0} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`} \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits} \cgalParamDefault{a \cgal Kernel deduced from the point type} \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns a `Simplification_report`.
 * \throws Bad_input_error if `pmesh` is not a valid quad mesh (`require_valid_quad_mesh()`:
 *         empty, non-finite, non-manifold, not quad-only, degenerate), or if
 *         `irregular_vertex_factor` is below 1, `geometric_error_scale` below 0 or not finite, or
 *         `max_relative_error` negative or NaN;
 *         `pmesh` is then unchanged.
 */
template <typename ConcurrencyTag = CGAL::Parallel_if_available_tag, typename PolygonMesh,
          typename CGAL_NP_TEMPLATE_PARAMETERS>
Simplification_report qcoarsen(PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
#ifndef CGAL_LINKED_WITH_TBB
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "qcoarsen: CGAL::Parallel_tag requires TBB; use CGAL::Parallel_if_available_tag");
#endif
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GetVertexPointMap<PolygonMesh, CGAL_NP_CLASS>::type VPM;
  typedef typename GetGeomTraits<PolygonMesh, CGAL_NP_CLASS>::type GT;
  typedef Static_boolean_property_map<typename GTr::edge_descriptor, false> Default_ECM;
  typedef typename internal_np::Lookup_named_param_def<internal_np::edge_is_constrained_t, CGAL_NP_CLASS, Default_ECM>::type ECM;

  internal::qCoarsen::Settings s;
  s.target = choose_parameter(get_parameter(np, internal_np::target_face_count), std::size_t(0));
  s.max_error = choose_parameter(get_parameter(np, internal_np::max_relative_error), std::numeric_limits<double>::infinity());
  if(!(s.max_error >= 0.))
    throw Bad_input_error(Bad_input_error::OTHER, "qcoarsen: max_relative_error must be a number >= 0");
  s.a = choose_parameter(get_parameter(np, internal_np::cost_offset), 0.01);
  s.beta = choose_parameter(get_parameter(np, internal_np::valence_penalty), 100.);
  s.irregular_factor = choose_parameter(get_parameter(np, internal_np::irregular_vertex_factor), 8.);
  if(!(s.irregular_factor >= 1.) || !std::isfinite(s.irregular_factor))
    throw Bad_input_error(Bad_input_error::OTHER, "qcoarsen: irregular_vertex_factor must be a finite number >= 1");
  s.error_scale = choose_parameter(get_parameter(np, internal_np::geometric_error_scale), 2e-4);
  if(!(s.error_scale >= 0.) || !std::isfinite(s.error_scale))
    throw Bad_input_error(Bad_input_error::OTHER, "qcoarsen: geometric_error_scale must be a finite number >= 0");
  s.local_smoothing_iterations = choose_parameter(get_parameter(np, internal_np::local_smoothing_iterations), 1u);
  s.smoothing_iterations = choose_parameter(get_parameter(np, internal_np::number_of_iterations), 5u);
  s.shape_iterations = choose_parameter(get_parameter(np, internal_np::shape_iterations), 3u);
  s.edge_rotations = choose_parameter(get_parameter(np, internal_np::edge_rotations), true);
  s.max_wide_detour_chain_length =
      choose_parameter(get_parameter(np, internal_np::max_wide_detour_chain_length), s.max_wide_detour_chain_length);
  s.seed = choose_parameter(get_parameter(np, internal_np::random_seed), 0u);
  s.parallel = std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
  s.partition_face_count = choose_parameter(get_parameter(np, internal_np::partition_face_count), s.partition_face_count);

  VPM vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(CGAL::vertex_point, pmesh));
  GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  ECM ecm = choose_parameter<Default_ECM>(get_parameter(np, internal_np::edge_is_constrained));

  typedef typename internal_np::Lookup_named_param_def<internal_np::visitor_t, CGAL_NP_CLASS,
                                                       Quad_coarsening_visitor_base>::type Visitor_arg;
  Visitor_arg visitor_arg = choose_parameter<Visitor_arg>(get_parameter(np, internal_np::visitor));
  auto& vis = internal::qCoarsen::unwrap(visitor_arg);

  typedef std::remove_reference_t<decltype(vis)> Visitor;
  constexpr bool has_imp = !is_default_parameter<CGAL_NP_CLASS, internal_np::face_importance_map_t>::value;
  constexpr bool has_align = !is_default_parameter<CGAL_NP_CLASS, internal_np::face_alignment_map_t>::value;
  auto uimp = choose_parameter(get_parameter(np, internal_np::face_importance_map),
                               CGAL::Constant_property_map<typename GTr::face_descriptor, double>(1.));
  auto ualign = choose_parameter(get_parameter(np, internal_np::face_alignment_map),
                                 CGAL::Constant_property_map<typename GTr::face_descriptor, std::array<double, 3>>(
                                     std::array<double, 3>{ { 0., 0., 0. } }));
  // the engine on `mesh` with the maps of `mesh`
  auto run_on = [&](PolygonMesh& mesh, auto mvpm, auto mecm, const auto& mimp, const auto& malign) {
    internal::qCoarsen::Coarsener<PolygonMesh, decltype(mvpm), GT, decltype(mecm), Visitor> engine(mesh, mvpm, gt, mecm, &vis, s);
    engine.init_attributes(has_imp, has_align, mimp, malign);
    return engine.run();
  };

  require_valid_quad_mesh(pmesh, parameters::vertex_point_map(vpm));

  // Spatial sorting: the simplification runs on a copy of the mesh whose elements are laid out
  // along a Hilbert curve of the points, which is then copied back (see spatially_sorted_copy.h).
  // Only with the internal points, which the copy carries with it.
  constexpr bool can_sort = is_default_parameter<CGAL_NP_CLASS, internal_np::vertex_point_t>::value &&
                            std::is_default_constructible<PolygonMesh>::value;
  if constexpr(can_sort)
  {
    if(choose_parameter(get_parameter(np, internal_np::spatial_sorting), true))
    {
      constexpr bool has_ecm = !std::is_same<ECM, Default_ECM>::value;
      internal::Spatially_sorted_copy<PolygonMesh> sorted(pmesh, vpm, gt);
      PolygonMesh& work = sorted.work();
      // the feature edges of the copy (without a map, none: the engine is then the same type as in place)
      auto wecm = [&]() {
        if constexpr(has_ecm) return sorted.work_edge_map(ecm);
        else return ecm;
      }();
      // the attribute maps of the copy (the constant defaults when none is given: then the
      // engine is the same type as in place)
      auto wimp = [&]() {
        if constexpr(has_imp)
        {
          auto m = get(CGAL::dynamic_face_property_t<double>(), work);
          for(auto f : faces(pmesh)) put(m, sorted.work_face(f), double(get(uimp, f)));
          return m;
        }
        else
          return uimp;
      }();
      auto walign = [&]() {
        if constexpr(has_align)
        {
          auto m = get(CGAL::dynamic_face_property_t<std::array<double, 3>>(), work);
          for(auto f : faces(pmesh))
          {
            const auto& a = get(ualign, f);
            put(m, sorted.work_face(f), std::array<double, 3>{ { double(a[0]), double(a[1]), double(a[2]) } });
          }
          return m;
        }
        else
          return ualign;
      }();
      const Simplification_report r = run_on(work, VPM(get(CGAL::vertex_point, work)), wecm, wimp, walign);
      if constexpr(has_ecm) sorted.copy_back(ecm, wecm);
      else sorted.copy_back();
      return r;
    }
  }
  return run_on(pmesh, vpm, ecm, uimp, ualign);
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_QCOARSEN_H
