#pragma once
// A small SVG plotting kit for the report: axes with round ticks, poly-lines that break at NaN,
// markers, labels. Output is a self-contained <svg> element (no scripts, no external assets).

#include <string>
#include <vector>

namespace bi::report {

std::string escapeXml(const std::string& text);

// Round tick positions covering [lo, hi], about `count` of them.
std::vector<double> niceTicks(double lo, double hi, int count);

struct Series {
  std::vector<double> x;
  std::vector<double> y;  // NaN breaks the line
  std::string color = "#1f77b4";
  std::string label;
  double width = 1.5;
  std::string dash;  // SVG stroke-dasharray, empty for solid
};

class Chart {
 public:
  // `equal_aspect`: one metre is as long on both axes (the bridge views).
  Chart(double width_px, double height_px, std::string title, std::string x_label,
        std::string y_label);
  // Widens the data ranges to include these values (non-finite ones are ignored).
  void include(double x, double y);
  void includeSeries(const Series& series);
  void setEqualAspect(bool equal) { equal_aspect_ = equal; }

  // Elements are drawn in the order added, after the axes.
  void addSeries(const Series& series);
  void addPolygon(const std::vector<double>& x, const std::vector<double>& y,
                  const std::string& fill, const std::string& stroke, const std::string& label);
  void addMarker(double x, double y, const std::string& color, const std::string& label);
  void addText(double x, double y, const std::string& text, const std::string& color);
  void addHorizontalLine(double y, const std::string& color, const std::string& label);

  std::string svg() const;

 private:
  struct Element {
    enum Kind { Line, Polygon, Marker, Text, HLine } kind = Line;
    Series series;
    std::string fill;
    std::string label;
    double value = 0.0;
  };
  void finalizeRanges(double& x0, double& x1, double& y0, double& y1) const;

  double width_, height_;
  std::string title_, x_label_, y_label_;
  double x_min_, x_max_, y_min_, y_max_;
  bool equal_aspect_ = false;
  std::vector<Element> elements_;
};

}  // namespace bi::report
