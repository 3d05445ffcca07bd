// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: index-returning k-nearest-neighbour and radius queries over a
// vector of points, on top of CGAL::Kd_tree. The tree is built eagerly in
// the constructor so that const queries may run concurrently.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_POINT_SEARCH_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_POINT_SEARCH_H

#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/property_map.h>

#include <boost/tuple/tuple.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Feature_curves {

template <class GeomTraits>
class Point_search
{
public:
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;
  typedef boost::tuple<Point_3, std::size_t> Entry;
  typedef CGAL::Nth_of_tuple_property_map<0, Entry> Entry_point_map;
  typedef CGAL::Search_traits_3<GeomTraits> Base_traits;
  typedef CGAL::Search_traits_adapter<Entry, Entry_point_map, Base_traits> Traits;
  typedef CGAL::Euclidean_distance<Base_traits> Base_distance;
  typedef CGAL::Distance_adapter<Entry, Entry_point_map, Base_distance> Distance;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits, Distance> Knn;
  typedef typename Knn::Tree Tree;
  typedef CGAL::Fuzzy_sphere<Traits> Sphere;

  static constexpr std::size_t no_index = (std::numeric_limits<std::size_t>::max)();

  Point_search() {}

  explicit Point_search(const std::vector<Point_3>& points) { reset(points); }

  void reset(const std::vector<Point_3>& points)
  {
    entries_.clear();
    entries_.reserve(points.size());
    for(std::size_t i = 0; i < points.size(); ++i)
      entries_.push_back(Entry(points[i], i));
    tree_.reset(new Tree(entries_.begin(), entries_.end()));
    if(!entries_.empty())
      tree_->build();
  }

  std::size_t size() const { return entries_.size(); }

  /// the point of index i (as given to reset())
  const Point_3& point(std::size_t i) const { return boost::get<0>(entries_[i]); }

  /// indices of the (at most) k nearest points of q, nearest first;
  /// `sq_dist` receives the squared distances.
  void k_nearest(const Point_3& q, std::size_t k, std::vector<std::size_t>& out,
                 std::vector<FT>* sq_dist = nullptr) const
  {
    out.clear();
    if(sq_dist) sq_dist->clear();
    if(entries_.empty() || k == 0) return;
    Knn search(*tree_, q, unsigned(k), FT(0), true, Distance());
    for(typename Knn::iterator it = search.begin(); it != search.end(); ++it)
    {
      out.push_back(boost::get<1>(it->first));
      if(sq_dist) sq_dist->push_back(it->second);
    }
  }

  /// sorts indices below `size()` in increasing order: an LSD radix sort with 11-bit digits for
  /// the large balls of noisy clouds (std::sort of them took a quarter of the extraction time
  /// on fandisk at 100000 points and noise 0.02 d_B), std::sort for small ones
  void sort_indices(std::vector<std::size_t>& v) const
  {
    if(v.size() < 256) { std::sort(v.begin(), v.end()); return; }
    radix_sort(v, 0);
  }

  /// sorts indices below `size()` by increasing `key[i]`, `key` a permutation of
  /// 0 .. `size()` - 1: the radix sort of sort_indices() on the keys, each carrying its index
  /// in the low 32 bits (std::sort by key for small sets and beyond 2^32 points)
  void sort_indices_by_key(std::vector<std::size_t>& v, const std::vector<std::size_t>& key) const
  {
    if constexpr(sizeof(std::size_t) >= 8)
    {
      constexpr std::size_t low = 0xFFFFFFFFu;
      if(v.size() >= 256 && entries_.size() <= low)
      {
        for(std::size_t& x : v) x = (key[x] << 32) | x;
        radix_sort(v, 32);
        for(std::size_t& x : v) x &= low;
        return;
      }
    }
    std::sort(v.begin(), v.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  }

  /// indices of all points within distance r of q, in increasing index order, or in increasing
  /// order of `(*key)[i]` when `key` is given (a permutation of 0 .. `size()` - 1); either way
  /// deterministic, independent of the tree traversal.
  void in_ball(const Point_3& q, FT r, std::vector<std::size_t>& out,
               const std::vector<std::size_t>* key = nullptr) const
  {
    out.clear();
    if(entries_.empty()) return;
    std::vector<Entry> found;
    Sphere sphere(Entry(q, no_index), r, FT(0));
    tree_->search(std::back_inserter(found), sphere);
    out.reserve(found.size());
    for(const Entry& e : found)
      out.push_back(boost::get<1>(e));
    if(key) sort_indices_by_key(out, *key);
    else sort_indices(out);
  }

  /// index of the nearest point of q, or `no_index` when the set is empty.
  std::size_t nearest(const Point_3& q) const
  {
    std::vector<std::size_t> out;
    k_nearest(q, 1, out);
    return out.empty() ? no_index : out.front();
  }

private:
  // LSD radix sort of v by the bits from `shift` on that can hold an index below `size()`
  void radix_sort(std::vector<std::size_t>& v, int shift) const
  {
    constexpr int bits = 11;
    constexpr std::size_t radix = std::size_t(1) << bits, mask = radix - 1;
    int passes = 0;
    for(std::size_t n = entries_.size(); n > 0; n >>= bits) ++passes;
    std::vector<std::size_t> tmp(v.size());
    std::array<std::size_t, radix> count;   // on the stack: this runs once per ball query
    for(int pass = 0; pass < passes; ++pass)
    {
      const int at = shift + pass * bits;
      std::fill(count.begin(), count.end(), std::size_t(0));
      for(std::size_t x : v) ++count[(x >> at) & mask];
      std::size_t sum = 0;
      for(std::size_t& c : count) { const std::size_t t = c; c = sum; sum += t; }
      for(std::size_t x : v) tmp[count[(x >> at) & mask]++] = x;
      v.swap(tmp);
    }
  }

  std::vector<Entry> entries_;
  std::unique_ptr<Tree> tree_;
};

} // namespace Feature_curves
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_POINT_SEARCH_H
