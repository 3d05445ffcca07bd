// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_OPERATION_RESULT_H
#define CGAL_QUAD_MESH_PROCESSING_OPERATION_RESULT_H

#include <ostream>
#include <string>
#include <utility>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * Why a transactional operator (`collapse_diagonal()`, `remove_doublet()`,
 * `collapse_polychord()`, ...) did or did not modify the mesh.
 */
enum class Operation_status
{
  applied,           ///< the operation was committed
  not_quad,          ///< a face of the affected region is not a quadrilateral
  topology_change,   ///< the operation would change the topology (Link condition, seed 4.2.4.4)
  feature_violation, ///< the operation would move a feature vertex off its feature or change the feature graph (seed 4.2.4.6)
  inversion,         ///< a new or modified quad would have a corner triangle that is not positively oriented against its reference normal
  boundary,          ///< the operation would change the boundary (e.g. merge two boundary vertices)
  degenerate,        ///< the result would contain a degenerate element (doublet, repeated vertex, too low valence)
  invalid_input      ///< the arguments do not describe a valid target for the operation
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * returns the name of `s` as written in the enumeration (e.g. `"topology_change"`).
 */
inline const char* to_string(Operation_status s)
{
  switch(s)
  {
  case Operation_status::applied: return "applied";
  case Operation_status::not_quad: return "not_quad";
  case Operation_status::topology_change: return "topology_change";
  case Operation_status::feature_violation: return "feature_violation";
  case Operation_status::inversion: return "inversion";
  case Operation_status::boundary: return "boundary";
  case Operation_status::degenerate: return "degenerate";
  case Operation_status::invalid_input: return "invalid_input";
  }
  return "unknown";
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The result of a transactional quad-mesh operator. It converts to `true`
 * if and only if the operation was applied. When it was refused,
 * `status()` names the reason and `message()` describes it; the mesh was
 * then left exactly as it was.
 */
class Operation_result
{
public:
  /// a result with status `Operation_status::applied`.
  Operation_result() = default;

  /// a result with status `s` and explanation `message`.
  Operation_result(Operation_status s, std::string message) : status_(s), message_(std::move(message)) {}

  /// `true` iff the operation was applied.
  explicit operator bool() const { return status_ == Operation_status::applied; }
  /// `true` iff the operation was applied.
  bool is_applied() const { return status_ == Operation_status::applied; }
  /// the status (the reason of a refusal).
  Operation_status status() const { return status_; }
  /// a human-readable explanation (empty when applied).
  const std::string& message() const { return message_; }

private:
  Operation_status status_ = Operation_status::applied;
  std::string message_;
};

/// \cond SKIP_IN_MANUAL
inline std::ostream& operator<<(std::ostream& os, Operation_status s) { return os << to_string(s); }
inline std::ostream& operator<<(std::ostream& os, const Operation_result& r)
{
  os << r.status();
  if(!r.message().empty()) os << ": " << r.message();
  return os;
}
/// \endcond

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_OPERATION_RESULT_H
