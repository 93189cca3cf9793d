#include "report/svg.hpp"

#include "run/json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace terrace {
namespace {

constexpr double kLeft = 64, kRight = 150, kTop = 24, kBottom = 28;

std::string f(double v, int digits = 1) { return fixed(v, digits); }

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// Round tick spacing: 1, 2 or 5 × 10^k giving about `n` ticks over the span.
double tickStep(double span, int n) {
  if (!(span > 0)) return 1.0;
  const double raw = span / n, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  return (r < 1.5 ? 1.0 : r < 3.5 ? 2.0 : r < 7.5 ? 5.0 : 10.0) * mag;
}

std::string timeAxis(double t0, double t1, double x0, double x1, double y_top, double y_bottom) {
  std::ostringstream o;
  const double step = tickStep(t1 - t0, 10);
  const auto X = [&](double t) { return x0 + (t - t0) / (t1 - t0) * (x1 - x0); };
  for (double t = std::ceil(t0 / step) * step; t <= t1 + 1e-9; t += step) {
    o << "<line x1='" << f(X(t)) << "' x2='" << f(X(t)) << "' y1='" << f(y_top) << "' y2='" << f(y_bottom)
      << "' class='grid'/><text x='" << f(X(t)) << "' y='" << f(y_bottom + 14) << "' class='tick' text-anchor='middle'>" << g(t)
      << "</text>";
  }
  o << "<text x='" << f(x1) << "' y='" << f(y_bottom + 14) << "' class='tick' text-anchor='start' dx='6'>t [s]</text>";
  return o.str();
}

}  // namespace

std::string htmlEscape(const std::string& s) { return xmlEscape(s); }

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string svgTimePlot(const TimePlot& p) {
  const double W = p.width, H = p.height, x0 = kLeft, x1 = W - kRight, y0 = kTop, y1 = H - kBottom;
  const double t0 = p.t0, t1 = p.t1 > p.t0 ? p.t1 : p.t0 + 1.0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : p.series)
    for (std::size_t i = 0; i < s.y.size(); ++i)
      if (std::isfinite(s.y[i]) && s.t[i] >= t0 && s.t[i] <= t1) lo = std::min(lo, s.y[i]), hi = std::max(hi, s.y[i]);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (hi - lo < 1e-9) lo -= 0.5 * std::max(1e-3, std::fabs(lo)), hi += 0.5 * std::max(1e-3, std::fabs(hi));
  const double pad = 0.06 * (hi - lo);
  lo -= pad, hi += pad;
  const auto X = [&](double t) { return x0 + (t - t0) / (t1 - t0) * (x1 - x0); };
  const auto Y = [&](double v) { return y1 - (v - lo) / (hi - lo) * (y1 - y0); };
  std::ostringstream o;
  o << "<svg class='plot' viewBox='0 0 " << W << " " << H << "' width='" << W << "' height='" << H << "' data-t0='" << t0
    << "' data-t1='" << t1 << "' data-x0='" << x0 << "' data-x1='" << x1 << "' role='img' aria-label='" << htmlEscape(p.title)
    << "'>";
  o << "<text x='" << f(x0) << "' y='15' class='title'>" << htmlEscape(p.title) << (p.unit.empty() ? "" : " [" + htmlEscape(p.unit) + "]")
    << "</text>";
  for (const Band& b : p.bands) {
    const double a = X(std::max(b.t0, t0)), c = X(std::min(b.t1, t1));
    if (c <= a) continue;
    o << "<rect x='" << f(a) << "' y='" << f(y0) << "' width='" << f(c - a) << "' height='" << f(y1 - y0) << "' fill='"
      << b.color << "' opacity='0.18'><title>" << htmlEscape(b.label) << "</title></rect>";
  }
  const double vstep = tickStep(hi - lo, 4);
  for (double v = std::ceil(lo / vstep) * vstep; v <= hi; v += vstep)
    o << "<line x1='" << f(x0) << "' x2='" << f(x1) << "' y1='" << f(Y(v)) << "' y2='" << f(Y(v)) << "' class='grid'/><text x='"
      << f(x0 - 6) << "' y='" << f(Y(v) + 4) << "' class='tick' text-anchor='end'>" << g(std::fabs(v) < vstep * 1e-6 ? 0.0 : v)
      << "</text>";
  o << timeAxis(t0, t1, x0, x1, y0, y1);
  o << "<rect x='" << f(x0) << "' y='" << f(y0) << "' width='" << f(x1 - x0) << "' height='" << f(y1 - y0) << "' class='frame'/>";
  for (const Marker& m : p.markers) {
    if (m.t < t0 || m.t > t1) continue;
    o << "<line x1='" << f(X(m.t)) << "' x2='" << f(X(m.t)) << "' y1='" << f(y0) << "' y2='" << f(y1)
      << "' class='marker'><title>" << htmlEscape(m.label) << "</title></line>";
  }
  int legend = 0;
  for (const Series& s : p.series) {
    // Thin to min/max per pixel column.
    std::vector<std::pair<double, double>> pts;
    const int columns = static_cast<int>(x1 - x0);
    int col = -1;
    double cmin = 0, cmax = 0, tmin = 0, tmax = 0, last_y = NAN;
    const auto flush = [&]() {
      if (col < 0) return;
      if (tmin <= tmax) pts.emplace_back(tmin, cmin), pts.emplace_back(tmax, cmax);
      else pts.emplace_back(tmax, cmax), pts.emplace_back(tmin, cmin);
    };
    std::string path;
    const auto emitPath = [&]() {
      if (pts.empty()) return;
      std::ostringstream d;
      for (std::size_t i = 0; i < pts.size(); ++i) d << (i ? "L" : "M") << f(X(pts[i].first)) << "," << f(Y(pts[i].second));
      path += d.str();
      pts.clear();
    };
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      if (s.t[i] < t0 || s.t[i] > t1) continue;
      const double v = s.y[i];
      if (!std::isfinite(v)) {
        flush(), col = -1, emitPath();
        continue;
      }
      if (s.step && std::isfinite(last_y) && v != last_y) {
        flush(), col = -1;
        pts.emplace_back(s.t[i], last_y);
      }
      last_y = v;
      const int c = std::min(columns, static_cast<int>((s.t[i] - t0) / (t1 - t0) * columns));
      if (c != col) {
        flush();
        col = c, cmin = cmax = v, tmin = tmax = s.t[i];
      } else {
        if (v < cmin) cmin = v, tmin = s.t[i];
        if (v > cmax) cmax = v, tmax = s.t[i];
      }
    }
    flush();
    if (s.step && std::isfinite(last_y)) pts.emplace_back(t1, last_y);
    emitPath();
    if (!path.empty())
      o << "<path d='" << path << "' fill='none' stroke='" << s.color << "' stroke-width='1.3'"
        << (s.dashed ? " stroke-dasharray='5,3'" : "") << "><title>" << htmlEscape(s.name) << "</title></path>";
    const double ly = y0 + 12 + 15 * legend++;
    o << "<line x1='" << f(x1 + 10) << "' x2='" << f(x1 + 28) << "' y1='" << f(ly - 4) << "' y2='" << f(ly - 4) << "' stroke='"
      << s.color << "' stroke-width='2'" << (s.dashed ? " stroke-dasharray='5,3'" : "") << "/><text x='" << f(x1 + 32) << "' y='"
      << f(ly) << "' class='legend'>" << htmlEscape(s.name) << "</text>";
  }
  o << "<line class='cursor' x1='0' x2='0' y1='" << f(y0) << "' y2='" << f(y1) << "' visibility='hidden'/>";
  o << "</svg>";
  return o.str();
}

std::string svgTimeline(double t0, double t1, const std::vector<TimelineRow>& rows, const std::vector<Marker>& markers, int width) {
  const double row_h = 22, label_w = 150;
  const double W = width, x0 = label_w, x1 = W - 44, y0 = 8, H = y0 + row_h * rows.size() + 28;
  if (!(t1 > t0)) t1 = t0 + 1.0;
  const auto X = [&](double t) { return x0 + (std::clamp(t, t0, t1) - t0) / (t1 - t0) * (x1 - x0); };
  std::ostringstream o;
  o << "<svg class='timeline' viewBox='0 0 " << W << " " << H << "' width='" << W << "' height='" << H << "' data-t0='" << t0
    << "' data-t1='" << t1 << "' data-x0='" << x0 << "' data-x1='" << x1 << "' role='img' aria-label='timeline'>";
  const double yb = y0 + row_h * rows.size();
  o << timeAxis(t0, t1, x0, x1, y0, yb);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = y0 + row_h * r;
    o << "<text x='" << f(x0 - 8) << "' y='" << f(y + 15) << "' class='legend' text-anchor='end'>" << htmlEscape(rows[r].label)
      << "</text>";
    for (const Band& b : rows[r].segments) {
      const double a = X(b.t0), c = X(b.t1);
      o << "<rect x='" << f(a) << "' y='" << f(y + 3) << "' width='" << f(std::max(1.5, c - a)) << "' height='" << f(row_h - 6)
        << "' fill='" << b.color << "'><title>" << htmlEscape(b.label) << " (" << g(b.t0) << " – " << g(b.t1) << " s)</title></rect>";
      if (c - a > 7.5 * static_cast<double>(b.label.size()))
        o << "<text x='" << f(a + 4) << "' y='" << f(y + 15) << "' class='inbar'>" << htmlEscape(b.label) << "</text>";
    }
  }
  for (const Marker& m : markers)
    o << "<line x1='" << f(X(m.t)) << "' x2='" << f(X(m.t)) << "' y1='" << f(y0) << "' y2='" << f(yb)
      << "' class='marker'><title>" << htmlEscape(m.label) << "</title></line>";
  o << "<line class='cursor' x1='0' x2='0' y1='" << f(y0) << "' y2='" << f(yb) << "' visibility='hidden'/>";
  o << "</svg>";
  return o.str();
}

std::string svgMap(const MapView& m) {
  const double sx = m.x1 - m.x0, sy = m.y1 - m.y0;
  const double W = m.width, H = std::round(W * sy / std::max(sx, 1e-9));
  const auto X = [&](double x) { return (x - m.x0) / sx * W; };
  const auto Y = [&](double y) { return (m.y1 - y) / sy * H; };
  std::ostringstream o;
  o << "<svg class='map' viewBox='0 0 " << W << " " << H << "' width='" << W << "' height='" << H
    << "' role='img' aria-label='" << htmlEscape(m.caption) << "'>";
  if (!m.image_uri.empty())
    o << "<image href='" << m.image_uri << "' x='0' y='0' width='" << W << "' height='" << H
      << "' preserveAspectRatio='none' style='image-rendering:pixelated'/>";
  else
    o << "<rect width='" << W << "' height='" << H << "' fill='#eee'/>";
  for (const MapPolygon& p : m.polygons) {
    if (p.xy.size() < (p.closed ? 6u : 4u)) continue;
    const char* tag = p.closed ? "polygon" : "polyline";
    o << "<" << tag << " points='";
    for (std::size_t i = 0; i + 1 < p.xy.size(); i += 2) o << f(X(p.xy[i]), 1) << "," << f(Y(p.xy[i + 1]), 1) << " ";
    o << "' fill='" << (p.fill.empty() ? "none" : p.fill) << "' stroke='" << p.stroke << "' stroke-width='" << p.width << "'>";
    if (!p.title.empty()) o << "<title>" << htmlEscape(p.title) << "</title>";
    o << "</" << tag << ">";
  }
  for (const MapPoint& p : m.points) {
    o << "<circle cx='" << f(X(p.x)) << "' cy='" << f(Y(p.y)) << "' r='" << p.radius << "' fill='" << p.color
      << "' stroke='white' stroke-width='0.6'>";
    if (!p.title.empty()) o << "<title>" << htmlEscape(p.title) << "</title>";
    o << "</circle>";
  }
  // A 0.5 m scale bar.
  o << "<line x1='10' x2='" << f(10 + 0.5 / sx * W) << "' y1='" << f(H - 12) << "' y2='" << f(H - 12)
    << "' stroke='white' stroke-width='3'/><text x='12' y='" << f(H - 17) << "' class='scale'>0.5 m</text>";
  o << "</svg>";
  return o.str();
}

}  // namespace terrace
