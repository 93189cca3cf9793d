#include "falsify/search.hpp"

#include <nlopt.h>

#include <algorithm>
#include <limits>
#include <map>
#include <stdexcept>

#include "engine/core/rng.hpp"

namespace terrace {
namespace {

struct State {
  const Objective* f = nullptr;
  const SearchOptions* o = nullptr;
  SearchResult* r = nullptr;
  nlopt_opt running = nullptr;
  int limit = 0;  // evaluations allowed so far (the phase's end)
  std::map<std::vector<double>, Evaluation> seen;  // every point evaluated: a restarted phase replays them free
};

bool done(const State& s) { return s.r->evaluations >= s.limit || (s.o->stop_at_failure && s.r->first_failure > 0); }

Evaluation evaluate(State& s, const std::vector<double>& x) {
  if (const auto it = s.seen.find(x); it != s.seen.end()) return it->second;
  const Evaluation e = (*s.f)(x);
  s.seen.emplace(x, e);
  ++s.r->evaluations;
  if (e.fails && s.r->first_failure == 0) s.r->first_failure = s.r->evaluations;
  // The lowest value, a failing point before any passing one.
  const bool better = s.r->best.empty() || (e.fails && !s.r->best_value.fails) ||
                      (e.fails == s.r->best_value.fails && e.value < s.r->best_value.value);
  if (better) s.r->best = x, s.r->best_value = e;
  return e;
}

double nloptObjective(unsigned n, const double* x, double*, void* data) {
  State& s = *static_cast<State*>(data);
  if (done(s)) {
    nlopt_force_stop(s.running);
    return std::numeric_limits<double>::max();
  }
  const Evaluation e = evaluate(s, std::vector<double>(x, x + n));
  if (done(s)) nlopt_force_stop(s.running);
  return e.value;
}

// One NLopt phase over the unit box from `start`, until the state's limit
// (new points; the ones already seen cost nothing) or the optimizer's end.
void runPhase(State& s, nlopt_algorithm algorithm, std::size_t d, std::vector<double> start) {
  nlopt_opt opt = nlopt_create(algorithm, static_cast<unsigned>(d));
  if (!opt) throw std::runtime_error("NLopt cannot create its optimizer");
  s.running = opt;
  const std::vector<double> lo(d, 0.0), hi(d, 1.0), step(d, 0.1);
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, nloptObjective, &s);
  nlopt_set_maxeval(opt, static_cast<int>(s.seen.size()) + s.limit - s.r->evaluations + 1);
  nlopt_set_xtol_abs1(opt, 1e-6);  // a local phase that has converged hands back to the global one
  nlopt_set_initial_step(opt, step.data());
  double value = 0.0;
  nlopt_optimize(opt, start.data(), &value);  // a forced stop, the budget or convergence ends it: all are expected
  nlopt_destroy(opt);
  s.running = nullptr;
}

}  // namespace

SearchResult searchMinimum(std::size_t d, const Objective& f, const SearchOptions& o) {
  if (o.budget < 1) throw std::invalid_argument("the budget must be at least 1 evaluation");
  if (d == 0) throw std::invalid_argument("nothing to search: no drawn field");
  SearchResult r;
  State s;
  s.f = &f;
  s.o = &o;
  s.r = &r;
  if (o.algorithm == "random") {
    Rng rng(deriveSeed(o.seed, "falsify/random"));
    s.limit = o.budget;
    while (!done(s)) {
      std::vector<double> x(d);
      for (double& v : x) v = rng.uniform();
      evaluate(s, x);
    }
    return r;
  }
  nlopt_algorithm global;
  if (o.algorithm == "direct") global = NLOPT_GN_DIRECT_L_RAND;
  else if (o.algorithm == "crs") global = NLOPT_GN_CRS2_LM;
  else throw std::invalid_argument("unknown search algorithm '" + o.algorithm + "' (direct, crs, random)");
  const nlopt_algorithm local = d >= 2 ? NLOPT_LN_BOBYQA : NLOPT_LN_NELDERMEAD;
  // Rounds of a global phase and a local refinement of the best point so far,
  // each round's global phase longer by one chunk. A restarted phase replays
  // its earlier points from the memo (the same search seed, the same
  // sequence), so a round costs only its new points: the local phase can
  // follow a slope the global one found long before the global phase alone
  // would have reached the box's edge.
  const int chunk = static_cast<int>(4 * d + 1);  // DIRECT's first two levels: the centre and 2d points, and a few more
  while (r.evaluations < o.budget && !(o.stop_at_failure && r.first_failure > 0)) {
    const int before = r.evaluations;
    nlopt_srand(o.seed);  // DIRECT-L's and CRS2's randomness: the search seed, so a search reproduces
    s.limit = std::min(o.budget, r.evaluations + chunk);
    runPhase(s, global, d, std::vector<double>(d, 0.5));
    s.limit = std::min(o.budget, r.evaluations + (chunk + 1) / 2);
    if (!done(s) && !r.best.empty()) runPhase(s, local, d, r.best);
    if (r.evaluations == before) break;  // both phases have nothing new to try
  }
  return r;
}

}  // namespace terrace
