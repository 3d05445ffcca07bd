// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: an index loop that runs with TBB for CGAL::Parallel_tag (when
// CGAL is linked with TBB) and sequentially otherwise. Every iteration
// writes only its own output slot, so results do not depend on the tag.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_PARALLEL_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_PARALLEL_H

#include <CGAL/tags.h>

#include <cstddef>
#include <type_traits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Feature_curves {

template <class ConcurrencyTag, class Function>
void parallel_for_index(std::size_t n, const Function& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value)
  {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
                      });
    return;
  }
#else
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "CGAL::Parallel_tag requires TBB; use CGAL::Parallel_if_available_tag");
#endif
  for(std::size_t i = 0; i < n; ++i) f(i);
}

} // namespace Feature_curves
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_PARALLEL_H
