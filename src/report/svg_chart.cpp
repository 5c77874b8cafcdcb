#include "report/svg_chart.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>

namespace bi::report {
namespace {

constexpr double kLeft = 60.0, kRight = 20.0, kTop = 30.0, kBottom = 45.0;  // px margins
constexpr std::size_t kMaxPoints = 4000;  // per line: enough for the eye, keeps the page small

// Ids must be unique in the page and the same on every run: derived from the title (FNV-1a).
std::uint32_t clipId(const std::string& title) {
  std::uint32_t hash = 2166136261u;
  for (const char c : title) hash = (hash ^ static_cast<std::uint8_t>(c)) * 16777619u;
  return hash;
}

}  // namespace

std::string escapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<double> niceTicks(double lo, double hi, int count) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo || count < 1) return ticks;
  const double raw = (hi - lo) / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) {
    ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
    if (ticks.size() > 50) break;
  }
  return ticks;
}

Chart::Chart(double width_px, double height_px, std::string title, std::string x_label,
             std::string y_label)
    : width_(width_px),
      height_(height_px),
      title_(std::move(title)),
      x_label_(std::move(x_label)),
      y_label_(std::move(y_label)),
      x_min_(std::numeric_limits<double>::infinity()),
      x_max_(-std::numeric_limits<double>::infinity()),
      y_min_(std::numeric_limits<double>::infinity()),
      y_max_(-std::numeric_limits<double>::infinity()) {}

void Chart::include(double x, double y) {
  if (std::isfinite(x)) {
    x_min_ = std::min(x_min_, x);
    x_max_ = std::max(x_max_, x);
  }
  if (std::isfinite(y)) {
    y_min_ = std::min(y_min_, y);
    y_max_ = std::max(y_max_, y);
  }
}

void Chart::includeSeries(const Series& series) {
  for (std::size_t i = 0; i < std::min(series.x.size(), series.y.size()); ++i) {
    if (std::isfinite(series.x[i]) && std::isfinite(series.y[i])) include(series.x[i], series.y[i]);
  }
}

void Chart::addSeries(const Series& series) {
  includeSeries(series);
  Element e;
  e.kind = Element::Line;
  e.series = series;
  elements_.push_back(std::move(e));
}

void Chart::addPolygon(const std::vector<double>& x, const std::vector<double>& y,
                       const std::string& fill, const std::string& stroke,
                       const std::string& label) {
  Element e;
  e.kind = Element::Polygon;
  e.series.x = x;
  e.series.y = y;
  e.series.color = stroke;
  e.fill = fill;
  e.label = label;
  includeSeries(e.series);
  elements_.push_back(std::move(e));
}

void Chart::addMarker(double x, double y, const std::string& color, const std::string& label) {
  Element e;
  e.kind = Element::Marker;
  e.series.x = {x};
  e.series.y = {y};
  e.series.color = color;
  e.label = label;
  include(x, y);
  elements_.push_back(std::move(e));
}

void Chart::addText(double x, double y, const std::string& text, const std::string& color) {
  Element e;
  e.kind = Element::Text;
  e.series.x = {x};
  e.series.y = {y};
  e.series.color = color;
  e.label = text;
  elements_.push_back(std::move(e));
}

void Chart::addHorizontalLine(double y, const std::string& color, const std::string& label) {
  Element e;
  e.kind = Element::HLine;
  e.value = y;
  e.series.color = color;
  e.label = label;
  include(std::numeric_limits<double>::quiet_NaN(), y);
  elements_.push_back(std::move(e));
}

void Chart::finalizeRanges(double& x0, double& x1, double& y0, double& y1) const {
  x0 = x_min_, x1 = x_max_, y0 = y_min_, y1 = y_max_;
  if (!(x1 >= x0)) x0 = 0.0, x1 = 1.0;
  if (!(y1 >= y0)) y0 = 0.0, y1 = 1.0;
  if (x1 - x0 < 1e-9) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-9) y0 -= 0.5, y1 += 0.5;
  const double pad_x = 0.03 * (x1 - x0), pad_y = 0.05 * (y1 - y0);
  x0 -= pad_x, x1 += pad_x, y0 -= pad_y, y1 += pad_y;
  if (equal_aspect_) {
    const double plot_w = width_ - kLeft - kRight, plot_h = height_ - kTop - kBottom;
    const double scale = std::max((x1 - x0) / plot_w, (y1 - y0) / plot_h);  // m per px
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    x0 = cx - 0.5 * scale * plot_w, x1 = cx + 0.5 * scale * plot_w;
    y0 = cy - 0.5 * scale * plot_h, y1 = cy + 0.5 * scale * plot_h;
  }
}

std::string Chart::svg() const {
  double x0, x1, y0, y1;
  finalizeRanges(x0, x1, y0, y1);
  const double plot_w = width_ - kLeft - kRight, plot_h = height_ - kTop - kBottom;
  auto px = [&](double x) { return kLeft + (x - x0) / (x1 - x0) * plot_w; };
  auto py = [&](double y) { return kTop + (y1 - y) / (y1 - y0) * plot_h; };

  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"sans-serif\" font-size=\"11\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "<text x=\"{:.1f}\" y=\"18\" font-size=\"13\" font-weight=\"bold\">{}</text>\n",
      width_, height_, width_, height_, kLeft, escapeXml(title_));
  // Grid and ticks.
  for (const double t : niceTicks(x0, x1, 8)) {
    out += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#e5e5e5\"/>"
        "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4:g}</text>\n",
        px(t), kTop, kTop + plot_h, kTop + plot_h + 14, t);
  }
  for (const double t : niceTicks(y0, y1, 6)) {
    out += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#e5e5e5\"/>"
        "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:g}</text>\n",
        kLeft, py(t), kLeft + plot_w, kLeft - 4, py(t) + 4, t);
  }
  out += fmt::format(
      "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"none\" "
      "stroke=\"#444\"/>\n<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n"
      "<text transform=\"translate(14 {:.1f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n",
      kLeft, kTop, plot_w, plot_h, kLeft + 0.5 * plot_w, height_ - 8, escapeXml(x_label_),
      kTop + 0.5 * plot_h, escapeXml(y_label_));
  out += fmt::format(
      "<clipPath id=\"c{0}\"><rect x=\"{1:.1f}\" y=\"{2:.1f}\" width=\"{3:.1f}\" "
      "height=\"{4:.1f}\"/></clipPath><g clip-path=\"url(#c{0})\">\n",
      clipId(title_), kLeft, kTop, plot_w, plot_h);

  double legend_y = kTop + 14;
  auto legend = [&](const std::string& label, const std::string& color) {
    if (label.empty()) return;
    out += fmt::format(
        "<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"10\" height=\"10\" fill=\"{}\"/>"
        "<text x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n",
        kLeft + plot_w - 190, legend_y - 9, color, kLeft + plot_w - 176, legend_y,
        escapeXml(label));
    legend_y += 14;
  };
  for (const auto& e : elements_) {
    const auto& s = e.series;
    switch (e.kind) {
      case Element::Line: {
        const std::size_t n = std::min(s.x.size(), s.y.size());
        const std::size_t stride = std::max<std::size_t>(1, n / kMaxPoints);
        std::string path;
        bool pen_down = false;
        for (std::size_t i = 0; i < n; i += stride) {
          if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
            pen_down = false;
            continue;
          }
          path += fmt::format("{}{:.1f} {:.1f}", pen_down ? "L" : "M", px(s.x[i]), py(s.y[i]));
          pen_down = true;
        }
        if (!path.empty()) {
          out += fmt::format(
              "<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:g}\"{}/>\n", path,
              s.color, s.width,
              s.dash.empty() ? std::string() : " stroke-dasharray=\"" + s.dash + "\"");
        }
        break;
      }
      case Element::Polygon: {
        std::string points;
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
          points += fmt::format("{:.1f},{:.1f} ", px(s.x[i]), py(s.y[i]));
        }
        out += fmt::format(
            "<polygon points=\"{}\" fill=\"{}\" fill-opacity=\"0.55\" stroke=\"{}\" "
            "stroke-width=\"1\"><title>{}"
            "</title></polygon>\n",
            points, e.fill, s.color, escapeXml(e.label));
        break;
      }
      case Element::Marker:
        out += fmt::format(
            "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" stroke=\"black\" "
            "stroke-width=\"0.5\"><title>{}</title></circle>\n",
            px(s.x[0]), py(s.y[0]), s.color, escapeXml(e.label));
        break;
      case Element::Text:
        out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"{}\" text-anchor=\"middle\" "
                           "font-weight=\"bold\">{}</text>\n",
                           px(s.x[0]), py(s.y[0]) + 4, s.color, escapeXml(e.label));
        break;
      case Element::HLine:
        out += fmt::format(
            "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
            "stroke-dasharray=\"6 3\"/>\n",
            kLeft, py(e.value), kLeft + plot_w, py(e.value), s.color);
        break;
    }
  }
  out += "</g>\n";
  for (const auto& e : elements_) {
    if (e.kind == Element::Line) legend(e.series.label, e.series.color);
    if (e.kind == Element::HLine) legend(e.label, e.series.color);
  }
  out += "</svg>\n";
  return out;
}

}  // namespace bi::report
