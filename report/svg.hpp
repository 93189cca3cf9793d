#pragma once
// Inline SVG for a self-contained report: time plots on a shared time axis,
// a timeline of states and fault windows, and a top view of the map.
#include <string>
#include <vector>

namespace terrace {

std::string htmlEscape(const std::string& s);
// v with `digits` decimals; "–" when it is not finite (the reports' one number format).
std::string fixed(double v, int digits = 3);

struct Series {
  std::string name, color;
  std::vector<double> t, y;  // [s], value
  bool step = false;         // a step function (commands, limits)
  bool dashed = false;
};

struct Band {  // a shaded time window
  double t0 = 0.0, t1 = 0.0;
  std::string label, color;
};

struct Marker {  // a vertical line
  double t = 0.0;
  std::string label;
};

struct TimePlot {
  std::string title, unit;
  double t0 = 0.0, t1 = 1.0;
  std::vector<Series> series;
  std::vector<Band> bands;
  std::vector<Marker> markers;
  int width = 960, height = 190;
};
// Each series is thinned to the min and max per pixel column (spikes stay).
std::string svgTimePlot(const TimePlot& p);

struct TimelineRow {
  std::string label;
  std::vector<Band> segments;
};
std::string svgTimeline(double t0, double t1, const std::vector<TimelineRow>& rows, const std::vector<Marker>& markers,
                        int width = 960);

struct MapPolygon {
  std::vector<double> xy;  // world x, y pairs
  std::string stroke, fill, title;
  double width = 1.0;
  bool closed = true;  // false: a polyline
};
struct MapPoint {
  double x = 0.0, y = 0.0, radius = 3.0;
  std::string color, title;
};
struct MapView {
  double x0 = 0.0, y0 = 0.0, x1 = 1.0, y1 = 1.0;  // world extent shown
  std::string image_uri;                           // drawn over the extent (north up), may be empty
  std::string caption;
  std::vector<MapPolygon> polygons;
  std::vector<MapPoint> points;
  int width = 470;
};
std::string svgMap(const MapView& m);

}  // namespace terrace
