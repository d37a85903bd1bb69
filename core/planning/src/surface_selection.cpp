#include "graspkit/planning/surface_selection.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "graspkit/mechanics/epsilon_spatial.hpp"
#include "graspkit/mechanics/spatial_closure.hpp"
#include "graspkit/mechanics/spatial_contacts.hpp"
#include "graspkit/planning/load_capacity.hpp"

namespace graspkit {
namespace {

constexpr int kMaxFingers = 3;
// The closure test's friction cones: 8 edges (ferrari_canny's default); an inner polytope of the
// cone, so epsilon > 0 with it implies closure with the exact cone.
constexpr int kClosureConeEdges = 8;
// Tuples whose load capacity explains an infeasible selection: a bisection each (~12 force
// solves), only when nothing survived; the ones with the largest lift bound.
constexpr std::size_t kCapacityTuples = 8;

// A drop reason without its per-candidate details: parenthesised parts removed, cut after the
// second ": " (scores' reasons begin with the plugin's name), so candidates failing alike count
// together.
std::string reason_key(const std::string& why) {
  std::string key;
  int depth = 0;
  // The host's score prefixes the plugin's name, which the plugin's reason may repeat.
  std::string text = why;
  if (const std::size_t at = text.find(": "); at != std::string::npos) {
    const std::string prefix = text.substr(0, at + 2);
    if (text.compare(at + 2, prefix.size(), prefix) == 0) text.erase(0, prefix.size());
  }
  for (char ch : text) {
    if (ch == '(' || ch == '[') ++depth;
    if (depth == 0) key += ch;
    if ((ch == ')' || ch == ']') && depth > 0) --depth;
  }
  std::size_t from = 0;
  for (int k = 0; k < 2; ++k) {
    const std::size_t at = key.find(": ", from);
    if (at == std::string::npos) break;
    if (k == 1) key.resize(at);
    from = at + 2;
  }
  for (std::size_t at; (at = key.find("  ")) != std::string::npos;) key.erase(at, 1);
  while (!key.empty() && (key.back() == ' ' || key.back() == ',' || key.back() == ':')) {
    key.pop_back();
  }
  if (key.size() > 200) key.resize(200);
  return key.empty() ? std::string("no reason given") : key;
}

struct Tuple {
  std::array<int, kMaxFingers> index{};
  double cone_margin_rad = 0.0;
  double lift_bound_n = 0.0;
  double priority = 0.0;  // larger first, see the sort
  int order = 0;          // the reachability batches' class (0 first), see step 4
  int off_axis = -1;      // step 4's axis class: -1 not computed yet, 0 on the axis, 1 off it
};

struct ScoredTuple {
  double score;
  std::size_t tuple;  // into the survivors
  double epsilon;
  std::size_t axis = 0;  // 0, or the reachability order's penalty for normals off one axis
};

// The radius of the smallest ball holding k = 2 or 3 points: half the longest side when the
// triangle has an angle of 90 deg or more (that side's midpoint is the centre), else the
// circumradius abc / (4 area).
double enclosing_radius(const std::array<Eigen::Vector3d, 3>& q, int k) {
  if (k == 2) return 0.5 * (q[0] - q[1]).norm();
  const double a2 = (q[1] - q[2]).squaredNorm(), b2 = (q[0] - q[2]).squaredNorm(),
               c2 = (q[0] - q[1]).squaredNorm();
  const double longest2 = std::max({a2, b2, c2});
  if (2.0 * longest2 >= a2 + b2 + c2) return 0.5 * std::sqrt(longest2);
  const double area2 = (q[1] - q[0]).cross(q[2] - q[0]).squaredNorm() / 4.0;
  return std::sqrt(a2 * b2 * c2 / (16.0 * area2));
}

std::string counts_text(const std::map<std::string, std::size_t>& dropped) {
  std::string out;
  for (const auto& [reason, n] : dropped)
    out += (out.empty() ? "" : "; ") + reason + ": " + std::to_string(n);
  return out;
}

ContactSelection infeasible(std::string reason, ContactSelection sel = {}) {
  sel.status = StageStatus::kInfeasible;
  sel.reason = std::move(reason);
  sel.candidates.clear();
  return sel;
}

}  // namespace

SurfaceSelectionSettings surface_selection_settings(const Params& params) {
  SurfaceSelectionSettings s;
  s.samples = static_cast<std::size_t>(params.get_int("samples"));
  s.seed = static_cast<std::uint64_t>(params.get_int("seed"));
  s.edge_margin_m = params.get_double("edge_margin");
  s.max_normal_spread_rad = params.get_double("max_normal_spread");
  s.min_spacing_m = params.get_double("min_spacing");
  s.support_plane = params.get_bool("support_plane");
  s.max_scored = static_cast<std::size_t>(params.get_int("max_scored"));
  s.top_k = static_cast<std::size_t>(params.get_int("top_k"));
  s.min_separation_m = params.get_double("min_separation");
  s.time_limit_s = params.get_double("time_limit");
  s.reach_batches = static_cast<std::size_t>(params.get_int("reach_batches"));
  s.reach_patience = static_cast<std::size_t>(params.get_int("reach_patience"));
  s.reach_axis = params.get_double("reach_axis");
  s.hand_span_m = params.get_double("hand_span");
  s.hand_reach_m = params.get_double("hand_reach");
  return s;
}

ContactSelection select_on_surface(const GraspProblem& problem, const SelectionContext& context,
                                   const SurfaceSelectionSettings& settings, const char* selector) {
  const auto start = std::chrono::steady_clock::now();
  ContactSelection sel;
  if (problem.model != GraspModel::kSpatial) {
    return infeasible(fmt::format(
        "{} chooses contacts on a solid's surface for spatial problems (grasp.model: spatial); "
        "for the planar problem use force_closure or box_model",
        selector));
  }
  const int k = static_cast<int>(problem.finger_count);
  if (k != 2 && k != 3) {
    return infeasible(fmt::format("{} chooses two or three contacts; the problem has {} fingers",
                                  selector, problem.finger_count));
  }
  SurfaceSamples sampled = sample_surface_candidates(problem, settings);
  sel.dropped = sampled.dropped;
  if (!sampled.error.empty())
    return infeasible(fmt::format("{}: {}", selector, sampled.error), sel);
  const std::vector<SurfaceCandidate>& c = sampled.candidates;
  const int m = static_cast<int>(c.size());
  if (m < k) {
    return infeasible(
        fmt::format("{}: only {} of {} sampled points have a flat patch for the fingertip ({}); "
                    "lower edge_margin or raise max_normal_spread",
                    selector, m, settings.samples, counts_text(sel.dropped)),
        sel);
  }

  // The weight and the most any contact can lift against it.
  const double mu = problem.friction;
  const double g = problem.gravity_O_m_s2.norm();
  const double weight = problem.object_mass_kg * g;
  const Eigen::Vector3d up =
      g > 0.0 ? Eigen::Vector3d(-problem.gravity_O_m_s2 / g) : Eigen::Vector3d::UnitZ();
  std::vector<double> lift(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i)
    lift[i] = mechanics::contact_lift_bound_n(c[i].n_hat, up, mu, problem.f_max_n);
  if (weight > 0.0) {
    std::vector<double> best = lift;
    std::partial_sort(best.begin(), best.begin() + k, best.end(), std::greater<>());
    double bound = 0.0;
    for (int i = 0; i < k; ++i) bound += best[i];
    if (weight > bound) {
      return infeasible(
          fmt::format("weight {:.2f} N exceeds the largest vertical force the friction cones allow "
                      "at f_max: {:.2f} N (any {} of the {} sampled contacts, mu = {:g}, f_max = "
                      "{:g} N)",
                      weight, bound, k, m, mu, problem.f_max_n),
          sel);
    }
  }

  // Step 2: every tuple through the point-contact tests and the weight bound.
  std::vector<Tuple> survivors;
  double best_lift = 0.0;  // over the tuples that pass the closure tests
  std::size_t tuples = 0;
  // Counted here and folded into `dropped` once: a map lookup per triple would cost as much as
  // the tests.
  std::array<std::size_t, 5> by_verdict{};
  static_assert(static_cast<std::size_t>(mechanics::TupleVerdict::kNotAntipodal) + 1 == 5);
  std::size_t cannot_lift = 0;
  // The span test. The fingertip centre of contact i is t_i = p_i - (r - dr_i) n_i with the
  // deformation 0 <= dr_i <= dr_max unknown before the forces, so within dr_max of
  // q_i = p_i - r n_i: |t_i - t_j| >= |q_i - q_j| - 2 dr_max, and the smallest ball holding the
  // t_i is at most dr_max smaller than the one holding the q_i. A tuple is dropped only when
  // even those lower bounds exceed what the hand can span: no finger assignment, palm pose or
  // deformation could reach it.
  const double r_tip = problem.fingertip.radius_m;
  const double dr_tip =
      std::min(r_tip, std::sqrt(problem.f_max_n / problem.fingertip.stiffness_n_per_m2));
  std::vector<Eigen::Vector3d> q_tip(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) q_tip[i] = c[i].p_OC - r_tip * c[i].n_hat;
  const bool span_test = settings.hand_span_m > 0.0;
  const bool reach_test = settings.hand_reach_m > 0.0;
  const double span2 = span_test ? std::pow(settings.hand_span_m + 2.0 * dr_tip, 2) : 0.0;
  std::size_t out_of_span = 0, out_of_reach = 0;
  auto consider = [&](const std::array<int, kMaxFingers>& idx) {
    ++tuples;
    std::array<Eigen::Vector3d, kMaxFingers> p, n;
    for (int f = 0; f < k; ++f) {
      p[f] = c[idx[f]].p_OC;
      n[f] = c[idx[f]].n_hat;
    }
    const mechanics::TupleTest t =
        mechanics::point_contact_closure_prune(std::span(p.data(), k), std::span(n.data(), k), mu);
    if (t.verdict != mechanics::TupleVerdict::kPasses) {
      ++by_verdict[static_cast<std::size_t>(t.verdict)];
      return;
    }
    double l = 0.0;
    for (int f = 0; f < k; ++f) l += lift[idx[f]];
    best_lift = std::max(best_lift, l);
    if (weight > 0.0 && l < weight) {
      ++cannot_lift;
      return;
    }
    if (span_test || reach_test) {
      std::array<Eigen::Vector3d, kMaxFingers> q;
      for (int f = 0; f < k; ++f) q[f] = q_tip[idx[f]];
      if (span_test) {
        for (int a = 0; a < k; ++a) {
          for (int b = a + 1; b < k; ++b) {
            if ((q[a] - q[b]).squaredNorm() > span2) {
              ++out_of_span;
              return;
            }
          }
        }
      }
      if (reach_test && enclosing_radius(q, k) - dr_tip > settings.hand_reach_m) {
        ++out_of_reach;
        return;
      }
    }
    survivors.push_back({idx, t.cone_margin_rad, l});
  };
  if (k == 2) {
    for (int a = 0; a < m; ++a)
      for (int b = a + 1; b < m; ++b) consider({a, b, -1});
  } else {
    for (int a = 0; a < m; ++a)
      for (int b = a + 1; b < m; ++b)
        for (int d = b + 1; d < m; ++d) consider({a, b, d});
  }
  sel.considered = tuples;
  for (std::size_t v = 1; v < by_verdict.size(); ++v) {
    if (by_verdict[v] > 0) {
      sel.dropped[mechanics::to_string(static_cast<mechanics::TupleVerdict>(v))] = by_verdict[v];
    }
  }
  if (cannot_lift > 0) sel.dropped["cones cannot lift the weight at f_max"] = cannot_lift;
  if (out_of_span > 0) {
    sel.dropped[fmt::format("span: fingertips farther apart than the hand spans ({:.3f} m)",
                            settings.hand_span_m)] = out_of_span;
  }
  if (out_of_reach > 0) {
    sel.dropped[fmt::format("span: fingertips outside any ball the hand reaches (radius {:.3f} m)",
                            settings.hand_reach_m)] = out_of_reach;
  }
  if (survivors.empty()) {
    std::string reason;
    if (weight > 0.0 && best_lift > 0.0 && best_lift < weight) {
      reason = fmt::format(
          "weight {:.2f} N exceeds the largest vertical force the friction cones allow at f_max: "
          "{:.2f} N (the best force-closure tuple of {} samples; mu = {:g}, f_max = {:g} N)",
          weight, best_lift, m, mu, problem.f_max_n);
    } else {
      reason = fmt::format(
          "no tuple of {} contacts among {} samples has force closure with mu = "
          "{:g} ({} tuples; {})",
          k, m, mu, tuples, counts_text(sel.dropped));
    }
    return infeasible(std::move(reason), sel);
  }
  // Most promising first, by the weaker of two dimensionless margins: the cone margin over alpha
  // (a contact plane deep inside every cone tolerates the most error) and, with gravity on, the
  // share of the lift bound left over after the weight (tuples that can barely lift it rarely
  // balance its moment too). Ties by the indices: a deterministic order.
  const double alpha = std::atan(mu);
  for (Tuple& t : survivors) {
    t.priority = t.cone_margin_rad / alpha;
    if (weight > 0.0) t.priority = std::min(t.priority, (t.lift_bound_n - weight) / t.lift_bound_n);
  }
  // Only the batches examined are ever sorted: a partial sort of the next batch is enough.
  const auto by_priority = [](const Tuple& x, const Tuple& y) {
    if (x.priority != y.priority) return x.priority > y.priority;
    return x.index < y.index;
  };
  std::size_t sorted_end = 0;  // survivors[0, sorted_end) are in priority order
  const auto sort_batch = [&](std::size_t upto) {
    upto = std::min(upto, survivors.size());
    if (upto <= sorted_end) return;
    std::partial_sort(survivors.begin() + static_cast<std::ptrdiff_t>(sorted_end),
                      survivors.begin() + static_cast<std::ptrdiff_t>(upto), survivors.end(),
                      by_priority);
    sorted_end = upto;
  };
  // Step 3: the 6-D closure test and the host's score, best first, within the budgets.
  mechanics::SpatialEpsilonParams eps;
  eps.friction_coefficient = mu;
  eps.cone_edges = kClosureConeEdges;
  // rho: the largest distance from O_obj to the surface, as ferrari_canny's default.
  eps.torque_scale_m = 0.0;
  for (const Eigen::Vector3d& v : problem.mesh.vertices_O_m) {
    eps.torque_scale_m = std::max(eps.torque_scale_m, v.norm());
  }
  for (const Eigen::Vector2d& v : problem.prism.polygon_O_m) {  // a prism problem: its corners
    if (!problem.mesh.vertices_O_m.empty()) break;
    eps.torque_scale_m = std::max({eps.torque_scale_m, v.norm(),
                                   Eigen::Vector3d(v.x(), v.y(), problem.prism.height_m).norm()});
  }
  if (!(eps.torque_scale_m > 0.0)) eps.torque_scale_m = 1.0;
  const double dr_max = std::sqrt(problem.f_max_n / problem.fingertip.stiffness_n_per_m2);
  const double lever = problem.torsion == TorsionModel::kSoft
                           ? mechanics::torsion_lever_m(problem.fingertip.radius_m, dr_max)
                           : 0.0;
  const std::vector<double> levers(problem.torsion == TorsionModel::kSoft ? k : 0, lever);
  auto fill = [&](ContactSet& set, const Tuple& t) {
    set.contacts.resize(static_cast<std::size_t>(k));
    for (int f = 0; f < k; ++f) {
      set.contacts[f].p_OC = c[t.index[f]].p_OC;
      set.contacts[f].n_hat_O = c[t.index[f]].n_hat;
    }
  };
  std::vector<ScoredTuple> scored;
  std::vector<std::size_t> closed;  // examined tuples that passed the 6-D epsilon test
  std::string why;
  ContactSet scratch;
  std::size_t next = 0;
  bool out_of_time = false;
  // Scores survivors[next, upto) (in priority order) onto `scored`.
  // The budget counts every tuple examined here, whether it fails the epsilon test, the score or
  // neither: a failed force solve (phase I proving infeasibility) costs as much as a good one.
  const auto score_batch = [&](std::size_t upto) {
    sort_batch(upto);
    for (; next < survivors.size() && next < upto; ++next) {
      if (settings.time_limit_s > 0.0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
              settings.time_limit_s) {
        out_of_time = true;
        break;
      }
      const Tuple& t = survivors[next];
      fill(scratch, t);
      std::array<Eigen::Vector3d, kMaxFingers> p, n;
      for (int f = 0; f < k; ++f) {
        p[f] = scratch.contacts[f].p_OC;
        n[f] = scratch.contacts[f].n_hat_O;
      }
      const mechanics::SpatialEpsilonResult e = mechanics::epsilon_l1_spatial(
          std::span(p.data(), k), std::span(n.data(), k), levers, eps);
      if (!e.ok || !(e.epsilon > 0.0)) {
        ++sel.dropped[e.ok ? "not force closure (6-D epsilon 0)"
                           : "closure test failed: " + reason_key(e.reason)];
        continue;
      }
      closed.push_back(next);
      double s = e.epsilon;
      if (context.score) {
        why.clear();
        s = context.score(scratch, &why);
        if (!std::isfinite(s)) {
          ++sel.dropped["score: " + reason_key(why)];
          continue;
        }
      }
      scored.push_back({s, next, e.epsilon});
    }
  };
  score_batch(settings.max_scored);

  // Step 4: near duplicates, reachability, top K. Without a reachability check the candidates
  // are the best scores in order. With one, the checks (a palm search each, ~10-30 ms on a scan)
  // go in score order, but a tuple whose samples were in tuples found unreachable waits behind
  // those whose samples were not: the scans' unreachable tuples share samples (on the cracker
  // box the top 200 share a few contacts near its top and bottom edges, none of which any
  // reachable tuple uses), so a count of failed checks per sample steers the checks to other
  // contacts without a hand model in the selector. While none is reachable, the next max_scored
  // tuples are scored and checked (reach_batches).
  std::vector<std::size_t> failed(static_cast<std::size_t>(m), 0);  // per sample
  // The normals' axis: the largest eigenvalue of (1/k) sum n n^T, 1 when every normal lies along
  // one axis. Tuples below reach_axis go after every tuple above it: each penalty step counts
  // one failed check, so kOffAxis outweighs any count a selection reaches.
  constexpr std::size_t kOffAxis = std::size_t{1} << 40;
  const auto axis_class = [&](Tuple& t) -> std::size_t {
    if (!(settings.reach_axis > 0.0)) return 0;
    if (t.off_axis >= 0) return t.off_axis > 0 ? kOffAxis : 0;  // each batch asks again
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for (int f = 0; f < k; ++f) M += c[t.index[f]].n_hat * c[t.index[f]].n_hat.transpose();
    const double largest =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(M / k, Eigen::EigenvaluesOnly)
            .eigenvalues()
            .maxCoeff();
    t.off_axis = largest >= settings.reach_axis ? 0 : 1;
    return t.off_axis > 0 ? kOffAxis : 0;
  };
  const auto penalty = [&](const ScoredTuple& s) {
    const Tuple& t = survivors[s.tuple];
    std::size_t sum = s.axis;
    for (int f = 0; f < k; ++f) sum += failed[static_cast<std::size_t>(t.index[f])];
    return sum;
  };
  std::vector<ScoredTuple> kept;     // in the order found
  std::vector<ScoredTuple> pending;  // scored, not yet decided, best score first
  std::size_t taken = 0;             // scored[0, taken) moved to pending
  std::size_t failed_in_a_row = 0, batches = 0, unreachable = 0;
  bool patience_ended = false;
  const auto add_pending = [&] {
    std::vector<ScoredTuple> fresh(scored.begin() + static_cast<std::ptrdiff_t>(taken),
                                   scored.end());
    taken = scored.size();
    if (context.reachable) {
      for (ScoredTuple& f : fresh) f.axis = axis_class(survivors[f.tuple]);
    }
    std::stable_sort(fresh.begin(), fresh.end(),
                     [](const ScoredTuple& x, const ScoredTuple& y) { return x.score > y.score; });
    // A later batch after what is pending: its tuples were less promising before the scores.
    pending.insert(pending.end(), fresh.begin(), fresh.end());
  };
  add_pending();
  while (true) {
    while (!pending.empty() && kept.size() < settings.top_k && !patience_ended) {
      std::size_t pick = 0;
      if (context.reachable) {
        std::size_t least = penalty(pending[0]);
        for (std::size_t i = 1; i < pending.size() && least > 0; ++i) {
          const std::size_t p = penalty(pending[i]);
          if (p < least) {
            least = p;
            pick = i;
          }
        }
      }
      const ScoredTuple cand = pending[pick];
      pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(pick));
      const Tuple& t = survivors[cand.tuple];
      ContactSet set;
      fill(set, t);
      if (settings.min_separation_m > 0.0 &&
          std::any_of(kept.begin(), kept.end(), [&](const ScoredTuple& other) {
            if (other.score < cand.score) return false;  // only a better one makes it a duplicate
            const Tuple& o = survivors[other.tuple];
            for (int f = 0; f < k; ++f) {
              if ((c[o.index[f]].p_OC - set.contacts[f].p_OC).norm() > settings.min_separation_m)
                return false;
            }
            return true;
          })) {
        ++sel.dropped["near duplicate of a better candidate"];
        continue;
      }
      std::string ik_why;
      if (context.reachable && !context.reachable(set, &ik_why)) {
        ++sel.dropped["unreachable: " + reason_key(ik_why)];
        for (int f = 0; f < k; ++f) ++failed[static_cast<std::size_t>(t.index[f])];
        ++failed_in_a_row;
        ++unreachable;
        if (!kept.empty() && settings.reach_patience > 0 &&
            failed_in_a_row >= settings.reach_patience)
          patience_ended = true;
        continue;
      }
      failed_in_a_row = 0;
      kept.push_back(cand);
    }
    // Only reachability widens the search: a selection whose scored tuples all failed the score
    // (the drill: too heavy) reports that as before.
    if (!kept.empty() || unreachable == 0 || batches >= settings.reach_batches || out_of_time ||
        next >= survivors.size())
      break;
    ++batches;
    // The next batch by the checks' order as well: tuples on one axis and with no sample that
    // failed a check first, then by priority (on the mustard bottle the reachable tuples rank
    // past the 600th by priority alone).
    for (std::size_t i = next; i < survivors.size(); ++i) {
      Tuple& t = survivors[i];
      ScoredTuple probe{0.0, i, 0.0, axis_class(t)};
      t.order = penalty(probe) > 0 ? 1 : 0;
      if (probe.axis > 0) t.order = 2;
    }
    std::sort(survivors.begin() + static_cast<std::ptrdiff_t>(next), survivors.end(),
              [&](const Tuple& x, const Tuple& y) {
                if (x.order != y.order) return x.order < y.order;
                return by_priority(x, y);
              });
    sorted_end = survivors.size();
    score_batch(next + settings.max_scored);
    add_pending();
  }
  if (!pending.empty()) {
    sel.dropped[patience_ended ? "not checked (reach_patience)" : "below the top K"] +=
        pending.size();
  }
  if (next < survivors.size()) {
    sel.dropped[out_of_time ? "not examined (time_limit)" : "not examined (max_scored)"] +=
        survivors.size() - next;
  }
  if (batches > 0) sel.dropped["scored in further batches (reach_batches)"] = batches;
  std::stable_sort(kept.begin(), kept.end(),
                   [](const ScoredTuple& x, const ScoredTuple& y) { return x.score > y.score; });
  for (const ScoredTuple& r : kept) {
    const Tuple& t = survivors[r.tuple];
    ContactSet set;
    fill(set, t);
    set.score = r.score;
    set.scores["score"] = r.score;
    set.scores["epsilon_l1_closure_test"] = r.epsilon;
    set.scores["cone_margin_rad"] = t.cone_margin_rad;
    set.scores["lift_bound_n"] = t.lift_bound_n;
    for (int f = 0; f < k; ++f) {
      set.labels.push_back(
          fmt::format("sample {} (triangle {})", t.index[f] + 1, c[t.index[f]].triangle));
    }
    sel.candidates.push_back(std::move(set));
  }
  sel.score_name = context.score ? context.score_name
                                 : "epsilon_l1 (6-D, unit_force, 8 cone edges: the closure test)";
  if (sel.candidates.empty() && weight > 0.0 && !closed.empty()) {
    // Gravity on and nothing held: how much could the best force-closed tuples hold?
    std::stable_sort(closed.begin(), closed.end(), [&](std::size_t x, std::size_t y) {
      return survivors[x].lift_bound_n > survivors[y].lift_bound_n;
    });
    closed.resize(std::min(closed.size(), kCapacityTuples));
    double holdable = 0.0;
    for (const std::size_t t : closed) {
      fill(scratch, survivors[t]);
      const LoadCapacity capacity = load_capacity(problem, scratch);
      if (capacity.ok) holdable = std::max(holdable, capacity.holdable_n);
    }
    if (holdable < weight) {
      const std::size_t unexamined = survivors.size() - next;
      const std::string searched =
          unexamined == 0
              ? fmt::format("every force-closed tuple of the {} samples was examined", m)
              : fmt::format(
                    "{} more tuples passed the cheap tests unexamined: raise max_scored "
                    "or samples to search further",
                    unexamined);
      return infeasible(
          fmt::format("weight {:.2f} N exceeds the largest load the {} force-closed tuples with "
                      "the most lift (of {} examined) can hold at f_max = {:g} N with mu = {:g}: "
                      "{:.2f} N (balanced forces inside the friction cones{}; the cones alone "
                      "would lift at most {:.2f} N); {}",
                      weight, closed.size(), next, problem.f_max_n, mu, holdable,
                      problem.torsion == TorsionModel::kSoft ? " and torsion limits" : "",
                      best_lift, searched),
          sel);
    }
  }
  if (sel.candidates.empty()) {
    // With gravity on, say how the weight compares with what the cones could lift: below that
    // bound the moments (where the contacts are) are what no tuple could balance.
    const std::string load =
        weight > 0.0 ? fmt::format(
                           "; weight {:.2f} N, the best tuple's lift bound at f_max = {:g} "
                           "N and mu = {:g}: {:.2f} N",
                           weight, problem.f_max_n, mu, best_lift)
                     : std::string();
    return infeasible(fmt::format("no candidate tuple survived ({} tuples of {} samples "
                                  "considered; {}{})",
                                  tuples, m, counts_text(sel.dropped), load),
                      sel);
  }
  return sel;
}

}  // namespace graspkit
