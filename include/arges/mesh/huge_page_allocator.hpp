// arges/mesh/huge_page_allocator.hpp: an allocator for the large arrays of a `topology` that
// asks the kernel for transparent huge pages.
//
// Why: a fresh topology writes its arrays into new memory, and in 4 KiB pages the page faults
// of a large mesh cost more than the build's computation on a virtual machine; in 2 MiB pages
// the same arrays take a few hundred times fewer faults (docs/performance.md, "Measured choices
// cited by the code"; bench_mesh.cpp).
//
// An allocation of at least `threshold` bytes is mapped on its own (mmap), its address and size
// rounded up to 2 MiB, and marked MADV_HUGEPAGE. The kernel honours the mark when transparent
// huge pages are `madvise` or `always` (/sys/kernel/mm/transparent_hugepage/enabled); when they
// are `never`, or no huge page is free, the mapping simply gets small pages. Smaller
// allocations, where rounding up to 2 MiB would cost more zeroing than the faults it saves, and
// every allocation off Linux go to std::allocator.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace arges {

/// A stateless std::allocator that maps large arrays in transparent huge pages (see above).
/// Two instances are always equal, so containers using it move, copy and swap as with
/// std::allocator.
template <class T>
struct huge_page_allocator {
  using value_type = T;
  using is_always_equal = std::true_type;
  using propagate_on_container_move_assignment = std::true_type;

  /// The size of a huge page on x86-64 and the default on aarch64.
  static constexpr std::size_t huge_page = std::size_t{1} << 21;
  /// Allocations from this size up get their own huge-page mapping. From 1 MiB, rounding up to
  /// 2 MiB at most doubles an array's memory. A lower threshold speeds up smaller meshes too
  /// (docs/performance.md, "Measured choices cited by the code") but wastes up to 16 times an
  /// array's size in memory, which a caller holding many topologies would pay.
  static constexpr std::size_t threshold = std::size_t{1} << 20;

  huge_page_allocator() = default;
  template <class U>
  constexpr huge_page_allocator(const huge_page_allocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= threshold) return static_cast<T*>(map(rounded(bytes)));
#endif
    return std::allocator<T>().allocate(n);
  }

  void deallocate(T* p, std::size_t n) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n * sizeof(T) >= threshold) {
      ::munmap(p, rounded(n * sizeof(T)));
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }

  template <class U>
  friend constexpr bool operator==(const huge_page_allocator&,
                                   const huge_page_allocator<U>&) noexcept {
    return true;
  }

 private:
  static std::size_t rounded(std::size_t bytes) {
    return (bytes + huge_page - 1) / huge_page * huge_page;
  }

#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Maps `size` bytes (a multiple of 2 MiB) at an address aligned to 2 MiB: mmap only aligns to
  // 4 KiB, so one extra huge page is mapped and the misaligned ends are returned.
  static void* map(std::size_t size) {
    void* raw = ::mmap(nullptr, size + huge_page, PROT_READ | PROT_WRITE,
                       MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto begin = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (begin + huge_page - 1) / huge_page * huge_page;
    if (aligned != begin) ::munmap(raw, aligned - begin);
    if (const std::size_t tail = begin + huge_page - aligned; tail != 0)
      ::munmap(reinterpret_cast<void*>(aligned + size), tail);
    // Advice, not a requirement: without huge pages the mapping still works in small pages.
    ::madvise(reinterpret_cast<void*>(aligned), size, MADV_HUGEPAGE);
    return reinterpret_cast<void*>(aligned);
  }
#endif
};

/// The array type of `topology`: a std::vector in huge pages when it is large.
template <class T>
using huge_page_vector = std::vector<T, huge_page_allocator<T>>;

}  // namespace arges
