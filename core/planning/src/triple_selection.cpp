#include "graspkit/planning/triple_selection.hpp"

#include "graspkit/planning/planar.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "graspkit/mechanics/contact_margin.hpp"
#include "graspkit/mechanics/force_closure.hpp"

namespace graspkit {
namespace {

constexpr std::array<std::array<int, 3>, 6> kPermutations = {
    {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};

// `colons` = how many ": " separators to keep: the details after them (values) differ per
// candidate, the sentence before them does not.
std::string reason_key(const std::string& why, int colons) {
  // Parenthesised details (values, vectors) differ per candidate; the sentence around them not.
  std::string key;
  int depth = 0;
  for (char ch : why) {
    if (ch == '(' || ch == '[') ++depth;
    if (depth == 0) key += ch;
    if ((ch == ')' || ch == ']') && depth > 0) --depth;
  }
  key = key.substr(0, key.find(';'));
  std::size_t from = 0;
  for (int k = 0; k <= colons; ++k) {
    const std::size_t at = key.find(": ", from);
    if (at == std::string::npos) break;
    if (k == colons) key.resize(at);
    from = at + 2;
  }
  for (std::size_t at; (at = key.find("  ")) != std::string::npos;) key.erase(at, 1);
  while (!key.empty() && (key.back() == ' ' || key.back() == ',' || key.back() == ':' ||
                          key.back() == '=' || key.back() == '-')) {
    key.pop_back();
  }
  if (key.size() > 120) key.resize(120);
  return key.empty() ? std::string("no reason given") : key;
}

double wrap(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

// Finger orders sorted by angular mismatch between each contact's bearing from O_obj and its
// finger's base bearing; without a hand, the identity only.
std::vector<int> assignment_order(const std::array<const mechanics::EdgeCandidate*, 3>& c,
                                  const std::vector<double>& finger_bearing) {
  if (finger_bearing.size() != 3) return {0};
  std::array<double, 6> cost{};
  for (int k = 0; k < 6; ++k) {
    for (int f = 0; f < 3; ++f) {
      const auto& p = c[kPermutations[k][f]]->p_OC;
      const double d = wrap(std::atan2(p.y(), p.x()) - finger_bearing[f]);
      cost[k] += d * d;
    }
  }
  std::vector<int> order = {0, 1, 2, 3, 4, 5};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost[a] < cost[b]; });
  return order;
}

void fill(ContactSet& set, const GraspProblem& problem,
          const std::array<const mechanics::EdgeCandidate*, 3>& c, int perm) {
  set.contacts.resize(3);
  for (int f = 0; f < 3; ++f) {
    const mechanics::EdgeCandidate& e = *c[kPermutations[perm][f]];
    set.contacts[f].p_OC = Eigen::Vector3d(e.p_OC.x(), e.p_OC.y(), problem.contact_height_m);
    set.contacts[f].n_hat_O = Eigen::Vector3d(e.n_hat.x(), e.n_hat.y(), 0.0);
  }
}

struct Scored {
  double score;
  int triple;  // index into triples
  int order_rank;
};

}  // namespace

std::vector<std::array<int, 3>> all_triples(int count) {
  std::vector<std::array<int, 3>> out;
  if (count >= 3) out.reserve(static_cast<std::size_t>(count) * (count - 1) * (count - 2) / 6);
  for (int a = 0; a < count; ++a)
    for (int b = a + 1; b < count; ++b)
      for (int c = b + 1; c < count; ++c) out.push_back({a, b, c});
  return out;
}

double geometric_psi_bound(const GraspProblem& problem,
                           const std::array<const mechanics::EdgeCandidate*, 3>& contacts) {
  const double dr_max = std::sqrt(problem.f_max_n / problem.fingertip.stiffness_n_per_m2);
  double psi = std::numeric_limits<double>::infinity();
  for (const auto* c : contacts) {
    psi = std::min(psi, mechanics::contact_margin_phi(c->p_OC, c->n_hat, problem.fingertip.radius_m,
                                                      dr_max, problem.phi_rad));
  }
  return psi;
}

std::string candidate_label(const mechanics::EdgeCandidate& c) {
  return fmt::format("edge {} at {:.1f} mm", c.edge + 1, c.s_m * 1e3);
}

TripleSearchResult search_triples(const GraspProblem& problem, const SelectionContext& context,
                                  std::span<const mechanics::EdgeCandidate> candidates,
                                  std::vector<std::array<int, 3>> triples,
                                  const TripleSearchOptions& options) {
  TripleSearchResult out;
  ContactSelection& sel = out.selection;
  sel.considered = triples.size();
  if (options.max_triples > 0 && triples.size() > options.max_triples) {
    std::mt19937_64 rng(options.seed);
    std::shuffle(triples.begin(), triples.end(), rng);
    sel.dropped["not sampled (max_triples)"] = triples.size() - options.max_triples;
    triples.resize(options.max_triples);
    std::sort(triples.begin(), triples.end());
  }
  auto at = [&](const std::array<int, 3>& t) {
    return std::array<const mechanics::EdgeCandidate*, 3>{&candidates[t[0]], &candidates[t[1]],
                                                          &candidates[t[2]]};
  };
  auto score_of = [&](ContactSet& set, const std::array<const mechanics::EdgeCandidate*, 3>& c,
                      int perm, std::string* why) {
    if (!context.score) return geometric_psi_bound(problem, c);
    fill(set, problem, c, perm);
    return context.score(set, why);
  };

  std::vector<Scored> scored;
  ContactSet scratch;
  std::string why;
  for (std::size_t t = 0; t < triples.size(); ++t) {
    const auto c = at(triples[t]);
    mechanics::PlanarContacts planar;
    for (int i = 0; i < 3; ++i) {
      planar.p_OC[i] = c[i]->p_OC;
      planar.n_hat[i] = c[i]->n_hat;
    }
    if (options.distinct_edges &&
        (c[0]->edge == c[1]->edge || c[1]->edge == c[2]->edge || c[0]->edge == c[2]->edge)) {
      ++sel.dropped["two contacts on one edge"];
      continue;
    }
    if (!mechanics::force_closure(planar, problem.friction)) {
      ++sel.dropped["not force closure"];
      continue;
    }
    const int perm = assignment_order(c, context.finger_bearing_rad).front();
    why.clear();
    const double s = score_of(scratch, c, perm, &why);
    if (!std::isfinite(s)) {
      ++sel.dropped["score: " + reason_key(why, 1)];
      continue;
    }
    scored.push_back({s, static_cast<int>(t), 0});
  }
  std::sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) {
    return a.score != b.score ? a.score > b.score : a.triple < b.triple;
  });
  auto clearance = [&](const Scored& s) {
    const auto c = at(triples[s.triple]);
    return std::min({c[0]->end_clearance(), c[1]->end_clearance(), c[2]->end_clearance()});
  };
  for (std::size_t begin = 0; begin < scored.size();) {
    std::size_t end = begin + 1;
    const double tol = 1e-9 * std::abs(scored[begin].score);
    while (end < scored.size() && scored[begin].score - scored[end].score <= tol) ++end;
    std::stable_sort(scored.begin() + static_cast<std::ptrdiff_t>(begin),
                     scored.begin() + static_cast<std::ptrdiff_t>(end),
                     [&](const Scored& a, const Scored& b) { return clearance(a) > clearance(b); });
    begin = end;
  }

  for (std::size_t k = 0; k < scored.size(); ++k) {
    if (sel.candidates.size() >= options.top_k) {
      sel.dropped["below the top K"] += scored.size() - k;
      break;
    }
    const auto& tri = triples[scored[k].triple];
    const auto c = at(tri);
    const std::vector<int> order = assignment_order(c, context.finger_bearing_rad);
    const int tries =
        std::min<int>(static_cast<int>(order.size()), std::max(1, options.assignments_tried));
    bool kept = false;
    std::string unreachable_why;
    for (int a = 0; a < tries && !kept; ++a) {
      const int perm = order[a];
      ContactSet set;
      fill(set, problem, c, perm);
      double s = scored[k].score;
      if (a > 0) {  // another finger order: its own score (the index may depend on the order)
        why.clear();
        s = score_of(set, c, perm, &why);
        if (!std::isfinite(s)) continue;
      }
      if (options.min_separation_m > 0.0) {
        bool duplicate = false;
        for (const ContactSet& better : sel.candidates) {
          bool all_close = true;
          for (int f = 0; f < 3 && all_close; ++f) {
            all_close =
                (better.contacts[f].p_OC - set.contacts[f].p_OC).norm() <= options.min_separation_m;
          }
          duplicate = duplicate || all_close;
        }
        if (duplicate) {
          unreachable_why = "#duplicate";
          break;
        }
      }
      std::string ik_why;
      if (context.reachable && !context.reachable(set, &ik_why)) {
        if (unreachable_why.empty()) unreachable_why = ik_why;
        continue;
      }
      set.score = s;
      set.scores["score"] = s;
      for (int f = 0; f < 3; ++f) set.labels.push_back(candidate_label(*c[kPermutations[perm][f]]));
      out.chosen.push_back(
          {tri[kPermutations[perm][0]], tri[kPermutations[perm][1]], tri[kPermutations[perm][2]]});
      sel.candidates.push_back(std::move(set));
      kept = true;
    }
    if (!kept) {
      if (unreachable_why == "#duplicate") {
        ++sel.dropped["near duplicate of a better candidate"];
      } else {
        ++sel.dropped["unreachable: " + reason_key(unreachable_why, 0)];
      }
    }
  }
  if (sel.candidates.empty()) {
    sel.status = StageStatus::kInfeasible;
    std::string counts;
    for (const auto& [reason, n] : sel.dropped) {
      counts += (counts.empty() ? "" : "; ") + reason + ": " + std::to_string(n);
    }
    sel.reason = "no candidate triple survived (" + std::to_string(sel.considered) + " considered" +
                 (counts.empty() ? "" : "; " + counts) + ")";
  }
  return out;
}

TripleSelectionSettings triple_selection_settings(const Params& params) {
  TripleSelectionSettings s;
  s.sampling.spacing_m = params.get_double("spacing");
  s.sampling.max_candidates = static_cast<std::size_t>(params.get_int("max_candidates"));
  s.sampling.edge_margin_m = params.get_double("edge_margin");
  s.sampling.corner_angle_rad = params.get_double("corner_angle");
  s.respect_fingertip = params.get_bool("respect_fingertip");
  s.options.top_k = static_cast<std::size_t>(params.get_int("top_k"));
  s.options.min_separation_m = params.get_double("min_separation");
  s.options.assignments_tried = static_cast<int>(params.get_int("assignments_tried"));
  return s;
}

SampledCandidates sample_candidates(const char* selector, const GraspProblem& problem,
                                    const TripleSelectionSettings& settings) {
  SampledCandidates out;
  auto fail = [&](const std::string& reason) {
    ContactSelection empty;
    empty.status = StageStatus::kInfeasible;
    empty.reason = reason;
    out.failed = std::move(empty);
    return out;
  };
  if (const std::string why = planar_only(problem, selector); !why.empty()) return fail(why);
  if (problem.finger_count != 3) {
    return fail(fmt::format("{} chooses three contacts; the problem has {} fingers", selector,
                            problem.finger_count));
  }
  mechanics::EdgeSampling sampling = settings.sampling;
  if (settings.respect_fingertip) {
    const double dr_max = std::sqrt(problem.f_max_n / problem.fingertip.stiffness_n_per_m2);
    sampling.corner_clearance_m =
        mechanics::contact_disc_half_width(problem.fingertip.radius_m, dr_max);
  }
  std::string why;
  out.candidates = mechanics::sample_edge_candidates(problem.prism.polygon_O_m, sampling, &why);
  if (out.candidates.empty()) return fail("no candidate contacts: " + why);
  return out;
}

}  // namespace graspkit
