// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: an open-addressing hash map (linear probing, power-of-two capacity,
// load factor at most 1/2, no erase) for the short-lived lookup tables of an
// operator plan. Unlike std::unordered_map it allocates nothing per entry, and
// clear() keeps the capacity. Keys are hashed with std::hash and mixed
// (Fibonacci hashing), so that descriptors that are consecutive indices or
// aligned pointers spread over the table.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_FLAT_HASH_MAP_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_FLAT_HASH_MAP_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Operators {

template <typename Key, typename Value>
class Flat_hash_map
{
  struct Slot
  {
    Key key{};
    Value value{};
    bool used = false;
  };

public:
  std::size_t size() const { return n_; }
  bool empty() const { return n_ == 0; }
  void clear()
  {
    for(Slot& s : slots_) s.used = false;
    n_ = 0;
  }

  const Value* find(const Key& k) const
  {
    if(n_ == 0) return nullptr;
    for(std::size_t i = slot(k);; i = (i + 1) & mask_)
    {
      const Slot& s = slots_[i];
      if(!s.used) return nullptr;
      if(s.key == k) return &s.value;
    }
  }
  Value* find(const Key& k) { return const_cast<Value*>(static_cast<const Flat_hash_map&>(*this).find(k)); }
  bool contains(const Key& k) const { return find(k) != nullptr; }

  // inserts (k, v) if k is absent; the stored value and whether it was inserted
  std::pair<Value*, bool> emplace(const Key& k, const Value& v)
  {
    if(2 * (n_ + 1) > slots_.size()) grow();
    std::size_t i = slot(k);
    for(; slots_[i].used; i = (i + 1) & mask_)
      if(slots_[i].key == k) return { &slots_[i].value, false };
    Slot& s = slots_[i];
    s.used = true;
    s.key = k;
    s.value = v;
    ++n_;
    return { &s.value, true };
  }
  Value& operator[](const Key& k) { return *emplace(k, Value()).first; }

  // f(key, value) for every entry, in slot order, until f returns false; false if it did
  template <typename F>
  bool all_of(const F& f) const
  {
    for(const Slot& s : slots_)
      if(s.used && !f(s.key, s.value)) return false;
    return true;
  }

private:
  std::size_t slot(const Key& k) const
  {
    const std::uint64_t h = std::uint64_t(std::hash<Key>()(k)) * 0x9E3779B97F4A7C15ull;
    return std::size_t(h >> shift_) & mask_;
  }
  void grow()
  {
    const std::size_t cap = slots_.empty() ? 16 : 2 * slots_.size();
    std::vector<Slot> old(cap);
    old.swap(slots_);
    mask_ = cap - 1;
    shift_ = 64;
    for(std::size_t c = cap; c > 1; c >>= 1) --shift_;
    n_ = 0;
    for(const Slot& s : old)
      if(s.used) emplace(s.key, s.value);
  }

  std::vector<Slot> slots_;
  std::size_t n_ = 0, mask_ = 0;
  int shift_ = 64;
};

} // namespace Operators
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_OPERATORS_FLAT_HASH_MAP_H
