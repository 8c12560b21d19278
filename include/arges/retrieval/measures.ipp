// arges/retrieval/measures.ipp: the definitions of measures.hpp. Included by measures.hpp when
// header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include "arges/retrieval/measures.hpp"

namespace arges {

ARGES_INLINE query_scores detail::score_relevance(const std::vector<char>& relevant, std::size_t r,
                                                  const retrieval_options& options) {
  const std::size_t m = relevant.size();
  const auto rd = static_cast<double>(r);
  auto hits_in_first = [&](std::size_t k) {
    std::size_t h = 0;
    for (std::size_t i = 0; i < std::min(k, m); ++i) h += relevant[i] ? 1 : 0;
    return h;
  };
  query_scores q;
  auto& s = q.scores;
  s.nn = m > 0 && relevant[0] ? 1.0 : 0.0;
  s.ft = static_cast<double>(hits_in_first(r)) / rd;
  s.st = static_cast<double>(hits_in_first(2 * r)) / rd;
  const std::size_t depth = std::min(m, static_cast<std::size_t>(options.e_measure_depth));
  const std::size_t hits = hits_in_first(depth);
  if (hits > 0) {
    const double p = static_cast<double>(hits) / static_cast<double>(depth);
    const double rc = static_cast<double>(hits) / rd;
    s.e = 2 / (1 / p + 1 / rc);
  }
  double dcg = 0, ideal = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double gain = i == 0 ? 1.0 : 1.0 / std::log2(static_cast<double>(i + 1));
    if (relevant[i]) dcg += gain;
    if (i < r) ideal += gain;
  }
  s.dcg = dcg / ideal;

  // best[k] = max precision over the k-th relevant retrieval and later ones (k = 1..R).
  std::vector<double> best(r + 2, 0.0);
  {
    std::vector<double> at;
    for (std::size_t i = 0; i < m; ++i)
      if (relevant[i])
        at.push_back(static_cast<double>(at.size() + 1) / static_cast<double>(i + 1));
    for (std::size_t k = r; k >= 1; --k) best[k] = std::max(best[k + 1], at[k - 1]);
  }
  const auto levels = static_cast<std::size_t>(options.recall_levels);
  for (std::size_t l = 1; l <= levels; ++l)
    q.precision.push_back(best[(l * r + levels - 1) / levels]);  // the least k with k/R >= l/L
  return q;
}

ARGES_INLINE void detail::check_retrieval_options(const retrieval_options& o) {
  if (o.e_measure_depth < 1 || o.recall_levels < 1)
    throw invalid_argument("evaluate_retrieval: e_measure_depth and recall_levels must be >= 1");
}

ARGES_INLINE retrieval_evaluation evaluate_rankings(std::span<const std::vector<index_t>> rankings,
                                                    std::span<const std::string> labels,
                                                    const retrieval_options& options) {
  detail::check_retrieval_options(options);
  const std::size_t n = labels.size();
  if (rankings.size() != n)
    throw invalid_argument("evaluate_rankings: " + std::to_string(rankings.size()) +
                           " rankings for " + std::to_string(n) + " labels");
  std::map<std::string, std::size_t> class_size;
  for (const auto& l : labels) ++class_size[l];

  retrieval_evaluation ev;
  ev.per_query.resize(n);
  const auto levels = static_cast<std::size_t>(options.recall_levels);
  std::map<std::string, std::vector<double>> class_precision;
  std::vector<double> precision(levels, 0.0);
  std::vector<char> seen(n), relevant;
  for (std::size_t q = 0; q < n; ++q) {
    const auto& ranking = rankings[q];
    std::fill(seen.begin(), seen.end(), 0);
    seen[q] = 1;
    bool ok = ranking.size() + 1 == n;
    for (std::size_t i = 0; ok && i < ranking.size(); ++i) {
      const index_t o = ranking[i];
      ok = o >= 0 && static_cast<std::size_t>(o) < n && !seen[static_cast<std::size_t>(o)];
      if (ok) seen[static_cast<std::size_t>(o)] = 1;
    }
    if (!ok)
      throw invalid_argument("evaluate_rankings: the ranking of query " + std::to_string(q) +
                             " does not list each of the other " + std::to_string(n - 1) +
                             " objects exactly once");
    const std::string& c = labels[q];
    const std::size_t r = class_size[c] - 1;
    if (r == 0) {
      ++ev.excluded;
      continue;
    }
    relevant.resize(ranking.size());
    for (std::size_t i = 0; i < ranking.size(); ++i)
      relevant[i] = labels[static_cast<std::size_t>(ranking[i])] == c ? 1 : 0;
    auto qs = detail::score_relevance(relevant, r, options);
    for (auto* s : {&ev.all, &ev.classes[c]}) {
      s->nn += qs.scores.nn;
      s->ft += qs.scores.ft;
      s->st += qs.scores.st;
      s->e += qs.scores.e;
      s->dcg += qs.scores.dcg;
    }
    auto& cp = class_precision[c];
    cp.resize(levels, 0.0);
    for (std::size_t l = 0; l < levels; ++l) {
      precision[l] += qs.precision[l];
      cp[l] += qs.precision[l];
    }
    ++ev.queries;
    ++ev.class_queries[c];
    ev.per_query[q] = std::move(qs);
  }

  auto divide = [](retrieval_scores& s, double k) {
    s.nn /= k;
    s.ft /= k;
    s.st /= k;
    s.e /= k;
    s.dcg /= k;
  };
  auto curve = [&](const std::vector<double>& sum, double k) {
    std::vector<precision_recall_point> pr;
    for (std::size_t l = 0; l < levels; ++l)
      pr.push_back({static_cast<double>(l + 1) / static_cast<double>(levels), sum[l] / k});
    return pr;
  };
  if (ev.queries > 0) {
    divide(ev.all, ev.queries);
    ev.pr_curve = curve(precision, ev.queries);
  }
  for (auto& [c, s] : ev.classes) {
    divide(s, ev.class_queries[c]);
    ev.class_pr_curves[c] = curve(class_precision[c], ev.class_queries[c]);
  }
  return ev;
}

ARGES_INLINE retrieval_evaluation evaluate_retrieval(const Eigen::MatrixXd& distances,
                                                     std::span<const std::string> labels,
                                                     const retrieval_options& options) {
  if (distances.rows() != distances.cols())
    throw invalid_argument("evaluate_retrieval: the distance matrix is " +
                           std::to_string(distances.rows()) + " x " +
                           std::to_string(distances.cols()) + ", not square");
  return evaluate_retrieval(
      static_cast<std::size_t>(distances.rows()),
      [&](index_t q, index_t o) { return distances(q, o); }, labels, options);
}

}  // namespace arges
