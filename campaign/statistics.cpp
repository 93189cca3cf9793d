#include "campaign/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace terrace {
namespace {

// P(X >= k) for X ~ Binomial(n, p), summed in log space (exact enough for any campaign size).
double upperTail(std::size_t k, std::size_t n, double p) {
  if (k == 0) return 1.0;
  if (p <= 0.0) return 0.0;
  if (p >= 1.0) return 1.0;
  const double lp = std::log(p), lq = std::log1p(-p), lgn = std::lgamma(n + 1.0);
  double sum = 0.0;
  for (std::size_t i = k; i <= n; ++i)
    sum += std::exp(lgn - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) + i * lp + (n - i) * lq);
  return std::min(sum, 1.0);
}

// The p in [0, 1] where f(p), increasing in p, crosses `target` (bisection to 1e-12).
template <class F>
double solve(F f, double target) {
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The standard normal quantile (Acklam's rational approximation, |error| < 1.2e-9).
double normalQuantile(double q) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01,  -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00, 3.754408661907416e+00};
  if (q < 0.02425) {
    const double t = std::sqrt(-2 * std::log(q));
    return (((((c[0] * t + c[1]) * t + c[2]) * t + c[3]) * t + c[4]) * t + c[5]) / ((((d[0] * t + d[1]) * t + d[2]) * t + d[3]) * t + 1);
  }
  if (q > 1 - 0.02425) return -normalQuantile(1 - q);
  const double t = q - 0.5, r = t * t;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * t /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

}  // namespace

double lowerBound(std::size_t passed, std::size_t cases, double confidence) {
  if (cases == 0 || passed == 0) return 0.0;
  // The p at which `passed` or more successes has probability 1 - confidence.
  return solve([&](double p) { return upperTail(passed, cases, p); }, 1.0 - confidence);
}

Interval clopperPearson(std::size_t passed, std::size_t cases, double confidence) {
  if (cases == 0) return {};
  const double alpha = 1.0 - confidence;
  Interval i;
  i.lo = lowerBound(passed, cases, 1.0 - alpha / 2);
  // The upper bound mirrors the lower one on the failures.
  i.hi = passed == cases ? 1.0 : 1.0 - lowerBound(cases - passed, cases, 1.0 - alpha / 2);
  return i;
}

Interval wilson(std::size_t passed, std::size_t cases, double confidence) {
  if (cases == 0) return {};
  const double z = normalQuantile(1.0 - (1.0 - confidence) / 2), n = static_cast<double>(cases);
  const double p = passed / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::size_t casesNeeded(double target, double confidence, std::size_t failures) {
  if (!(target > 0.0 && target < 1.0) || !(confidence > 0.0 && confidence < 1.0)) return 0;
  // The lower bound of (n - failures) of n grows with n: double, then bisect.
  const auto enough = [&](std::size_t n) { return lowerBound(n - failures, n, confidence) >= target; };
  std::size_t lo = failures, hi = failures + 1;
  while (!enough(hi)) {
    lo = hi;
    hi *= 2;
    if (hi > (std::size_t{1} << 24)) return 0;  // beyond any campaign
  }
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    (enough(mid) ? hi : lo) = mid;
  }
  return hi;
}

std::string rateWithInterval(std::size_t passed, std::size_t cases) {
  if (cases == 0) return "-";
  const Interval i = clopperPearson(passed, cases);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f %% [%.0f, %.0f]", 100.0 * passed / cases, 100.0 * i.lo, 100.0 * i.hi);
  return buf;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5))];
}

}  // namespace terrace
