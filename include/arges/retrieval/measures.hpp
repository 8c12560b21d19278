// arges/retrieval/measures.hpp: the retrieval measures of the Princeton Shape Benchmark
// (Shilane, Min, Kazhdan and Funkhouser, "The Princeton Shape Benchmark", SMI 2004), the layout
// of the paper's Table 1 (Agathos et al. 2009, section 4).
//
// Every object is a query against all the others, the query itself excluded. For a query of
// class size C, the R = C - 1 other objects of its class are relevant; over the ranked list of
// the n - 1 others (G_i = 1 when the i-th is relevant):
//   - Nearest Neighbour: G_1.
//   - First Tier: the relevant objects among the first R, over R.
//   - Second Tier: the relevant objects among the first 2R, over R.
//   - E-Measure: over the first 32 results (all n - 1 when fewer), P = relevant / 32 and
//     R' = relevant / R, E = 2 / (1/P + 1/R'); 0 when none is relevant.
//   - DCG: DCG_1 = G_1, DCG_i = DCG_{i-1} + G_i / log2(i) over the whole list, divided by the
//     ideal (all relevant first): 1 + sum_{i=2..R} 1 / log2(i).
//   - Precision-recall: precision when the k-th relevant object is retrieved at rank p_k is k/p_k,
//     at recall k/R; the curve is sampled at the recall levels l/L, l = 1..L (L = 20 by default)
//     with the usual interpolation: precision(r) = max over k with k/R >= r of k/p_k.
// Each measure is averaged over the queries of a class and over all queries (the PSB's "micro"
// average, which is what Table 1's whole-database row reports). All values are in [0, 1];
// `percent` converts for printing.
//
// Conventions: objects at equal distance from the query are ranked by increasing object index
// (deterministic; an evaluator that averages over tie orders would give slightly different
// figures only where distances tie exactly). A query whose class has a single object has no
// relevant object: it is excluded from every average (counted in `excluded`), and its class has
// no entry in `classes`; its object still appears, irrelevant, in the rankings of other queries.
// Definitions: measures.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/error.hpp"
#include "arges/mesh/triangle_mesh.hpp"

namespace arges {

/// Options of `evaluate_retrieval`; defaults are the Princeton Shape Benchmark's.
struct retrieval_options {
  int e_measure_depth = 32;  // E-Measure over the first 32 results (Shilane et al. 2004)
  int recall_levels = 20;    // precision-recall curve at recall 1/20, 2/20, ..., 1
};

/// Nearest Neighbour, First Tier, Second Tier, E-Measure and normalised DCG, each in [0, 1].
struct retrieval_scores {
  double nn = 0, ft = 0, st = 0, e = 0, dcg = 0;
};

/// The same scores times 100, as the paper's Table 1 prints them.
inline retrieval_scores percent(const retrieval_scores& s) {
  return {100 * s.nn, 100 * s.ft, 100 * s.st, 100 * s.e, 100 * s.dcg};
}

/// One point of a precision-recall curve.
struct precision_recall_point {
  double recall = 0, precision = 0;
};

/// The scores of one query: its measures and its interpolated precision at each recall level.
struct query_scores {
  retrieval_scores scores;
  std::vector<double> precision;  // recall_levels entries, at recall l / recall_levels
};

/// Everything `evaluate_retrieval` measures. Per-class maps are keyed by class label.
struct retrieval_evaluation {
  retrieval_scores all;                            // mean over the counted queries
  std::map<std::string, retrieval_scores> classes;  // mean over the class's queries
  std::map<std::string, int> class_queries;         // queries counted per class
  std::vector<precision_recall_point> pr_curve;     // mean over the counted queries
  std::map<std::string, std::vector<precision_recall_point>> class_pr_curves;
  std::vector<std::optional<query_scores>> per_query;  // n; empty for an excluded query
  int queries = 0;   // counted queries
  int excluded = 0;  // queries whose class has a single object
};

namespace detail {

// The scores of one query from the relevance of its ranked list (`relevant[i]`: the (i+1)-th
// result is of the query's class), R >= 1 relevant objects in all.
query_scores score_relevance(const std::vector<char>& relevant, std::size_t r,
                             const retrieval_options& options);

void check_retrieval_options(const retrieval_options& o);

}  // namespace detail

/// Evaluates per-query rankings: `rankings[q]` lists the other n - 1 objects, best first (each
/// exactly once, the query itself absent), `labels[q]` is the class of object q. Throws
/// `invalid_argument` naming the query when a ranking is not such a list or sizes differ.
retrieval_evaluation evaluate_rankings(std::span<const std::vector<index_t>> rankings,
                                       std::span<const std::string> labels,
                                       const retrieval_options& options = {});

/// Evaluates a distance given as a callable: `distance(q, o)` (q, o in [0, n)) is the distance
/// of object o from query q (it need not be symmetric). Each query's ranking sorts the others by
/// (distance, index). Throws `invalid_argument` on a NaN distance (naming q and o) or when
/// `labels` does not have n entries.
template <class Distance>
  requires std::invocable<const Distance&, index_t, index_t>
retrieval_evaluation evaluate_retrieval(std::size_t n, const Distance& distance,
                                        std::span<const std::string> labels,
                                        const retrieval_options& options = {}) {
  if (labels.size() != n)
    throw invalid_argument("evaluate_retrieval: " + std::to_string(labels.size()) +
                           " labels for " + std::to_string(n) + " objects");
  std::vector<std::vector<index_t>> rankings(n);
  std::vector<std::pair<double, index_t>> row;
  for (std::size_t q = 0; q < n; ++q) {
    row.clear();
    for (std::size_t o = 0; o < n; ++o) {
      if (o == q) continue;
      const auto qi = static_cast<index_t>(q), oi = static_cast<index_t>(o);
      const double d = static_cast<double>(distance(qi, oi));
      if (std::isnan(d))
        throw invalid_argument("evaluate_retrieval: the distance of object " + std::to_string(o) +
                               " from query " + std::to_string(q) + " is NaN");
      row.emplace_back(d, oi);
    }
    std::sort(row.begin(), row.end());  // ties by index: the pairs compare the index second
    for (const auto& [d, o] : row) rankings[q].push_back(o);
  }
  return evaluate_rankings(rankings, labels, options);
}

/// Evaluates a distance matrix (n x n; row q holds the distances from query q, the diagonal is
/// ignored). Throws `invalid_argument` when it is not square or does not match `labels`.
retrieval_evaluation evaluate_retrieval(const Eigen::MatrixXd& distances,
                                        std::span<const std::string> labels,
                                        const retrieval_options& options = {});

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/retrieval/measures.ipp"
#endif
