// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_MESH_INDICES_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_MESH_INDICES_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <cmath>
#include <algorithm>
#include <cstddef>
#include <numeric>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {

// Orders of descriptors that drive decisions must not depend on where the elements live in
// memory. Descriptors that are indices (those of Surface_mesh convert to their index, and
// compare and hash by it) give such orders; the handles of Polyhedron_3 compare and hash by
// address, so that a sorted range or the iteration order of an unordered container of them
// changes from run to run (address randomization, allocation history).
template <class Descriptor>
struct Is_index_descriptor : std::is_convertible<Descriptor, std::size_t> {};

// Removes the repeated descriptors of `v` in an order that does not depend on addresses:
// sorted by index for index descriptors, in the order of first occurrence otherwise.
template <class Descriptor>
void remove_repeated_descriptors(std::vector<Descriptor>& v)
{
  if constexpr(Is_index_descriptor<Descriptor>::value)
  {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return;
  }
  std::unordered_set<Descriptor> seen;
  v.erase(std::remove_if(v.begin(), v.end(), [&seen](const Descriptor& d) { return !seen.insert(d).second; }), v.end());
}

// A set of descriptors whose iteration order does not depend on addresses: for index
// descriptors an unordered set (its order is a function of the indices and of the order of
// insertion), otherwise the order of first insertion.
template <class Descriptor, bool = Is_index_descriptor<Descriptor>::value>
class Descriptor_set : public std::unordered_set<Descriptor>
{};

template <class Descriptor>
class Descriptor_set<Descriptor, false>
{
public:
  typedef typename std::vector<Descriptor>::const_iterator const_iterator;
  typedef const_iterator iterator;
  bool insert(const Descriptor& d)
  {
    if(!members_.insert(d).second) return false;
    order_.push_back(d);
    return true;
  }
  std::size_t count(const Descriptor& d) const { return members_.count(d); }
  std::size_t size() const { return order_.size(); }
  bool empty() const { return order_.empty(); }
  void clear() { members_.clear(); order_.clear(); }
  const_iterator begin() const { return order_.begin(); }
  const_iterator end() const { return order_.end(); }
private:
  std::unordered_set<Descriptor> members_;
  std::vector<Descriptor> order_;
};

// A map from descriptors to values (`default_value` for a descriptor never set) that, like an
// std::unordered_map of descriptors, keeps a value with its descriptor whatever happens to the
// mesh: a property map of Surface_mesh resets the values of a removed element when the mesh
// recycles it. For index descriptors a vector indexed by them (grown on demand), otherwise a
// hash map.
template <class Descriptor, class T, bool = Is_index_descriptor<Descriptor>::value>
class Descriptor_map
{
public:
  explicit Descriptor_map(const T& default_value = T()) : default_(default_value) {}
  const T& get(const Descriptor& d) const
  {
    const std::size_t i = static_cast<std::size_t>(d);
    return i < values_.size() ? values_[i] : default_;
  }
  T& operator[](const Descriptor& d)
  {
    const std::size_t i = static_cast<std::size_t>(d);
    if(i >= values_.size()) values_.resize((std::max)(i + 1, 2 * values_.size()), default_);
    return values_[i];
  }
  void set(const Descriptor& d, const T& value) { (*this)[d] = value; }
private:
  std::vector<T> values_;
  T default_;
};

template <class Descriptor, class T>
class Descriptor_map<Descriptor, T, false>
{
public:
  explicit Descriptor_map(const T& default_value = T()) : default_(default_value) {}
  const T& get(const Descriptor& d) const
  {
    const auto it = values_.find(d);
    return it != values_.end() ? it->second : default_;
  }
  T& operator[](const Descriptor& d) { return values_.emplace(d, default_).first->second; }
  void set(const Descriptor& d, const T& value) { (*this)[d] = value; }
private:
  std::unordered_map<Descriptor, T> values_;
  T default_;
};

// Minimal union-find on [0, n).
class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t i)
  {
    while(parent_[i] != i) { parent_[i] = parent_[parent_[i]]; i = parent_[i]; }
    return i;
  }
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a); b = find(b);
    if(a == b) return false;
    if(a < b) std::swap(a, b);
    parent_[a] = b;
    return true;
  }
private:
  std::vector<std::size_t> parent_;
};

// One past the largest index that `index_map` gives to an element of `range`
// (Surface_mesh with removed elements has indices beyond its element count).
template <class Range, class IndexMap>
std::size_t index_bound(const Range& range, const IndexMap& index_map)
{
  std::size_t n = 0;
  for(auto x : range) n = (std::max)(n, static_cast<std::size_t>(get(index_map, x)) + 1);
  return n;
}

// Number of vertices on the face of `h` (the face degree).
template <class PolygonMesh>
std::size_t face_degree(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                        const PolygonMesh& pm)
{
  std::size_t d = 0;
  for(auto hh : CGAL::halfedges_around_face(h, pm)) { (void)hh; ++d; }
  return d;
}

// Number of edges incident to `v` (0 for an isolated vertex).
template <class PolygonMesh>
std::size_t vertex_valence(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v,
                           const PolygonMesh& pm)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  if(halfedge(v, pm) == GT::null_halfedge()) return 0;
  std::size_t d = 0;
  for(auto hh : CGAL::halfedges_around_target(halfedge(v, pm), pm)) { (void)hh; ++d; }
  return d;
}

// true iff `v` has a border halfedge among its incoming halfedges.
template <class PolygonMesh>
bool is_boundary_vertex(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v,
                        const PolygonMesh& pm)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  if(halfedge(v, pm) == GT::null_halfedge()) return false;
  for(auto hh : CGAL::halfedges_around_target(halfedge(v, pm), pm))
    if(is_border(hh, pm) || is_border(opposite(hh, pm), pm)) return true;
  return false;
}

template <class Point>
bool is_finite_point(const Point& p)
{
  return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
         std::isfinite(CGAL::to_double(p.z()));
}

} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_MESH_INDICES_H
