// arges/retrieval/prefetch.hpp: the memory of the objects a scan reaches next, fetched into the
// cache while it works on the current one.
//
// A database's objects each hold their attributes in allocations of their own, scattered in
// memory, which the processor's prefetcher cannot foresee: a scan waited on them for most of
// its time. Asking for the lines of the object a few places ahead hides that wait
// (docs/performance.md, "A query against a large database").
#pragma once

#include <cstddef>
#include <span>

namespace arges::detail {

/// The objects ahead of the current one whose memory a scan asks for.
inline constexpr std::size_t prefetch_ahead = 4;

/// Asks for every cache line of `values` (a hint: no effect on the results).
template <class T>
void prefetch(std::span<const T> values) {
  const char* at = reinterpret_cast<const char*>(values.data());
  const char* const end = at + values.size_bytes();
  for (; at < end; at += 64) __builtin_prefetch(at);
}

}  // namespace arges::detail
