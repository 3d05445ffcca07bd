// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_QUAD_COARSENING_VISITOR_BASE_H
#define CGAL_QUAD_MESH_PROCESSING_QUAD_COARSENING_VISITOR_BASE_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>

#include <array>
#include <cstddef>
#include <ostream>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The operators used by `qcoarsen()`.
 */
enum class Coarsening_operation
{
  qe_merge,  ///< `merge_quad_edge()` (qeMerge, seed 4.3.1.1)
  qu_merge   ///< `collapse_diagonal()` (quMerge, seed 4.2.1.2), with the doublets it creates removed
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * What `qcoarsen()` did.
 */
struct Simplification_report
{
  /// why the loop ended
  enum Stop_reason
  {
    target_reached,  ///< the face count reached the target
    queue_empty,     ///< no valid candidate is left (or every candidate exceeds the error bound)
    cancelled        ///< the visitor returned `false`
  };
  std::size_t faces_before = 0;       ///< face count of the input
  std::size_t faces_after = 0;        ///< face count of the result
  std::size_t qe_merges = 0;          ///< applied `merge_quad_edge()`
  std::size_t qu_merges = 0;          ///< applied `collapse_diagonal()`
  /// refusals by the operators, indexed by `Operation_status` (index 0, `applied`, stays 0)
  std::array<std::size_t, 8> refusals{ {} };
  std::size_t error_bound_refusals = 0; ///< candidates and rotations refused by the error bound (`max_relative_error`)
  std::size_t quality_refusals = 0;   ///< quMerge and qeMerge candidates refused by the quality guard (scaled Jacobian, see `qcoarsen()`)
  std::size_t edge_rotations = 0;     ///< applied `rotate_quad_edge()` (valence-improving rotations, see `qcoarsen()`)
  std::size_t rotation_refusals = 0;  ///< valence-improving rotations refused by `rotate_quad_edge()`
  std::size_t rotation_quality_refusals = 0; ///< valence-improving rotations refused by the quality guard of `qcoarsen()`
  std::size_t queue_pops = 0;         ///< entries popped from the queue (including stale ones)
  std::size_t stale_pops = 0;         ///< popped entries whose neighbourhood had changed since their evaluation
  std::size_t evaluations = 0;        ///< candidate cost evaluations
  std::size_t requeued = 0;           ///< popped candidates whose cost had grown since their evaluation (pushed back with the new cost)
  std::size_t partition_seam_edges = 0; ///< edges between the two parts of a partitioned start (see `qcoarsen()`, "Partitioned start"; 0: none)
  std::size_t smoothing_moves = 0;    ///< accepted vertex moves of the final smoothing
  std::size_t shape_moves = 0;        ///< vertex moves of `improve_quad_shapes()` after the final smoothing (both objectives)
  double max_vertex_error = 0.;       ///< largest distance, relative to `d_B`, of a merged vertex to the input when it was placed
  double bbox_diagonal = 0.;          ///< `d_B` of the input
  double time_attributes = 0.;        ///< seconds spent in the default attributes, the quadrics and the reference surface
  double time_simplification = 0.;    ///< seconds in the queue loop
  double time_smoothing = 0.;         ///< seconds in the final smoothing
  double time_total = 0.;             ///< total seconds
  Stop_reason stop_reason = queue_empty; ///< why the loop ended

  /// total number of refusals by the operators
  std::size_t total_refusals() const
  {
    std::size_t n = 0;
    for(std::size_t r : refusals) n += r;
    return n;
  }
};

/// \ingroup PkgQuadMeshProcessingRef
/// prints the report on one line per item.
inline std::ostream& operator<<(std::ostream& os, const Simplification_report& r)
{
  os << "faces " << r.faces_before << " -> " << r.faces_after << "\n"
     << "qeMerge " << r.qe_merges << ", quMerge " << r.qu_merges << "\n"
     << "refusals:";
  for(std::size_t i = 1; i < r.refusals.size(); ++i)
    if(r.refusals[i]) os << " " << to_string(Operation_status(i)) << "=" << r.refusals[i];
  os << " error_bound=" << r.error_bound_refusals << " quality=" << r.quality_refusals << "\n"
     << "edge rotations " << r.edge_rotations << " (refused " << r.rotation_refusals << ", quality " << r.rotation_quality_refusals << ")\n"
     << "pops " << r.queue_pops << " (stale " << r.stale_pops << ", requeued " << r.requeued << "), evaluations " << r.evaluations << "\n"
     << "max vertex error " << r.max_vertex_error << " d_B, smoothing moves " << r.smoothing_moves << ", shape moves " << r.shape_moves << "\n"
     << "time: attributes " << r.time_attributes << " s, simplification " << r.time_simplification
     << " s, smoothing " << r.time_smoothing << " s, total " << r.time_total << " s\n"
     << "stop: " << (r.stop_reason == Simplification_report::target_reached ? "target reached"
                     : r.stop_reason == Simplification_report::cancelled ? "cancelled" : "queue empty") << "\n";
  return os;
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The default (no-op) visitor of `qcoarsen()`. A visitor is any class with
 * these member functions (pass it as `CGAL::parameters::visitor(std::ref(v))`
 * to keep its state in `v`); the `bool` hooks cancel the
 * simplification by returning `false`. Cancelling always leaves a valid mesh,
 * because every operation is transactional; the final smoothing is skipped.
 */
struct Quad_coarsening_visitor_base
{
  /// called once before the first operation with the initial face count; `false` cancels.
  template <typename PolygonMesh>
  bool on_started(const PolygonMesh&, std::size_t /*faces*/) { return true; }
  /// called after each applied operation with the current face count; `false` cancels. (Not
  /// for the operations of the second part of a partitioned start, see `qcoarsen()`.)
  template <typename PolygonMesh>
  bool on_operation(const PolygonMesh&, Coarsening_operation /*op*/, std::size_t /*faces*/) { return true; }
  /// called when an operator refuses a candidate taken from the queue (not in the second part
  /// of a partitioned start).
  void on_refused(Coarsening_operation /*op*/, Operation_status /*reason*/) {}
  /// called every 1024 queue pops and at the end, with the fraction of the work done in `[0, 1]`; `false` cancels.
  /// (In a partitioned start on two threads, for the pops of the first part only, on the caller's thread.)
  bool on_progress(double /*fraction*/) { return true; }
  /// called once at the end (also after a cancel), with the report.
  void on_finished(const Simplification_report&) {}
};

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_QUAD_COARSENING_VISITOR_BASE_H
