// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_BAD_INPUT_ERROR_H
#define CGAL_QUAD_MESH_PROCESSING_BAD_INPUT_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * Exception thrown by the functions of this package when the caller passes
 * data that violates a documented precondition that cannot be checked
 * cheaply by the caller itself: a non-quad face where quads are required,
 * a non-manifold vertex, a non-finite coordinate, an empty mesh.
 *
 * It is never used to report an internal failure. `what()` is a one-line
 * message naming the problem.
 */
class Bad_input_error : public std::invalid_argument
{
public:
  /// The reason, as a short machine-friendly code.
  enum Reason { EMPTY, NOT_QUAD, NON_MANIFOLD, NON_FINITE, DEGENERATE, INVALID, OTHER };

  Bad_input_error(Reason reason, const std::string& message)
    : std::invalid_argument(message), reason_(reason)
  {}

  /// returns the reason code.
  Reason reason() const { return reason_; }

private:
  Reason reason_;
};

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_BAD_INPUT_ERROR_H
