// arges/matching/column_kernels.inl: the kernels of column_distances.hpp, written once for every
// lane set L and compiled once per instruction set: column_distances.hpp includes this file
// (no include guard) in a region whose functions all carry that set's target (GCC's
// `#pragma GCC target`, Clang's `#pragma clang attribute`), as the struct ARGES_KERNELS. So no
// function passes or returns a vector of a set it is not compiled for: GCC would otherwise warn
// of the ABI (-Wpsabi) and Clang refuse to compile.
struct ARGES_KERNELS {
  // The first `lanes` lanes of v through `map` to out[0..lanes), in a loop of its own over the
  // lanes, which the compiler vectorises at the set's width when `map` allows (the amplifiers).
  // v by reference, which costs nothing once inlined.
  template <class L, class Map>
  static void store_mapped(double* out, const typename L::vec& v, std::size_t lanes,
                           const Map& map) {
    alignas(64) double mapped[L::width];
    L::store(mapped, v, L::width);
    for (std::size_t t = 0; t < L::width; ++t) mapped[t] = map(mapped[t]);
    L::store(out, L::load(mapped), lanes);
  }

  // sums[r] += f(x[r][k] - y[k * stride + j]) for k < values, over the vector of columns from j,
  // f the square (`squares`) or the magnitude: a block's unary sums, and its binary sums.
  template <class L, bool squares, std::size_t block>
  [[gnu::always_inline]] static void add_components(typename L::vec (&sums)[block],
                                                    const double* const (&x)[block],
                                                    const double* y, std::size_t values,
                                                    std::size_t stride, std::size_t j) {
    for (std::size_t k = 0; k < values; ++k) {
      const typename L::vec column = L::load(y + k * stride + j);
      for (std::size_t r = 0; r < block; ++r) {
        const typename L::vec d = L::sub(L::broadcast(x[r][k]), column);
        sums[r] = L::add(sums[r], squares ? L::mul(d, d) : L::abs(d));
      }
    }
  }

  // column_distances at lane set L: `block` rows against every column, `width` columns a time.
  template <class L, component_sum S, lane_result R, std::size_t block, class Map>
  static void column_distances(attribute_rows rows, const attribute_columns& c, double* out,
                               std::size_t out_stride, const Map& map) {
    using vec = typename L::vec;
    constexpr bool squares = S == component_sum::squares;
    const std::size_t n = rows.unary.size();
    const std::size_t binary_size = rows.binary.empty() ? 0 : c.binary_size;
    for (std::size_t r0 = 0; r0 < n; r0 += block) {
      const std::size_t live = std::min(block, n - r0);
      // A short last block repeats its last row; the repeats are not stored.
      const double* xu[block];
      const double* xb[block];
      for (std::size_t r = 0; r < block; ++r) {
        xu[r] = rows.unary[r0 + std::min(r, live - 1)];
        xb[r] = binary_size > 0 ? rows.binary[r0 + std::min(r, live - 1)] : nullptr;
      }
      for (std::size_t j = 0; j < c.count; j += L::width) {
        vec su[block], sb[block];
        for (std::size_t r = 0; r < block; ++r) su[r] = sb[r] = L::zero();
        add_components<L, squares>(su, xu, c.unary.data(), c.unary_size, c.stride, j);
        add_components<L, squares>(sb, xb, c.binary.data(), binary_size, c.stride, j);
        const std::size_t lanes = std::min(L::width, c.count - j);
        for (std::size_t r = 0; r < live; ++r) {
          vec v = su[r];
          if constexpr (R == lane_result::root_of_sum)
            v = L::sqrt(L::add(su[r], sb[r]));
          else if constexpr (R == lane_result::root_of_squares)
            v = L::sqrt(L::add(L::mul(su[r], su[r]), L::mul(sb[r], sb[r])));
          store_mapped<L>(out + (r0 + r) * out_stride + j, v, lanes, map);
        }
      }
    }
  }

  // map_in_place at lane set L.
  template <class L, bool root, class Map>
  static void map_in_place(double* x, std::size_t n, const Map& map) {
    for (std::size_t k = 0; k < n; k += L::width) {
      const std::size_t lanes = std::min(L::width, n - k);
      typename L::vec v = L::load(x + k, lanes);
      if constexpr (root) v = L::sqrt(v);
      store_mapped<L>(x + k, v, lanes, map);
    }
  }
};
