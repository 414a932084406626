#include "runtime/soak/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace tether::soak {
namespace {

constexpr double W = 900, H = 320, L = 70, R = 20, T = 30, B = 40;
const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string header(const std::string& title) {
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
     << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
        "fill=\"white\"/>\n<text x=\""
     << W / 2 << "\" y=\"18\" text-anchor=\"middle\" font-size=\"14\">" << title << "</text>\n";
  return os.str();
}

}  // namespace

std::string svg_lines(const std::string& title, const std::vector<const Series*>& series,
                      const std::vector<std::pair<double, double>>& bands, bool log_y) {
  double t0 = 1e300, t1 = -1e300, y0 = 0.0, y1 = -1e300;
  const auto fy = [log_y](double v) { return log_y ? std::log10(std::max(v, 1e-3)) : v; };
  if (log_y) y0 = 1e300;
  for (const Series* s : series) {
    for (std::size_t i = 0; i < s->t.size(); ++i) {
      if (!std::isfinite(s->v[i])) continue;
      t0 = std::min(t0, s->t[i]);
      t1 = std::max(t1, s->t[i]);
      y1 = std::max(y1, fy(s->v[i]));
      if (log_y) y0 = std::min(y0, fy(s->v[i]));
    }
  }
  if (!(t1 > t0)) t1 = t0 + 1.0;
  if (!(y1 > y0)) y1 = y0 + 1.0;
  const auto X = [&](double t) { return L + (t - t0) / (t1 - t0) * (W - L - R); };
  const auto Y = [&](double v) { return H - B - (fy(v) - y0) / (y1 - y0) * (H - T - B); };
  std::ostringstream os;
  os << header(title);
  for (const auto& [a, b] : bands) {
    os << "<rect x=\"" << X(a) << "\" y=\"" << T << "\" width=\"" << std::max(1.0, X(b) - X(a))
       << "\" height=\"" << H - T - B << "\" fill=\"#f5c6c6\" opacity=\"0.6\"/>\n";
  }
  os << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\""
     << H - T - B << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int i = 0; i <= 4; ++i) {
    const double yv = y0 + (y1 - y0) * i / 4.0;
    const double py = H - B - (H - T - B) * i / 4.0;
    os << "<text x=\"" << L - 5 << "\" y=\"" << py + 4 << "\" text-anchor=\"end\">"
       << num(log_y ? std::pow(10.0, yv) : yv) << "</text>\n";
    const double tv = t0 + (t1 - t0) * i / 4.0;
    os << "<text x=\"" << X(tv) << "\" y=\"" << H - B + 16 << "\" text-anchor=\"middle\">"
       << num(tv) << " s</text>\n";
  }
  for (std::size_t j = 0; j < series.size(); ++j) {
    const Series& s = *series[j];
    os << "<polyline fill=\"none\" stroke-width=\"1\" stroke=\"" << kColours[j % 6]
       << "\" points=\"";
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      if (std::isfinite(s.v[i])) os << X(s.t[i]) << "," << Y(s.v[i]) << " ";
    }
    os << "\"/>\n<text x=\"" << L + 10 + 150 * static_cast<double>(j) << "\" y=\"" << T + 15
       << "\" fill=\"" << kColours[j % 6] << "\">" << s.name << " [" << s.unit << "]</text>\n";
  }
  os << "</svg>\n";
  return os.str();
}

std::string svg_histogram(const Histogram& h) {
  std::ostringstream os;
  os << header(h.name + " (log count)");
  const std::size_t nb = h.counts.size();
  const double bw = (W - L - R) / static_cast<double>(std::max<std::size_t>(1, nb));
  double cmax = 1.0;
  for (auto c : h.counts) cmax = std::max(cmax, static_cast<double>(c));
  const double lmax = std::log10(cmax + 1.0);
  for (std::size_t i = 0; i < nb; ++i) {
    const double hgt = std::log10(static_cast<double>(h.counts[i]) + 1.0) / lmax * (H - T - B);
    const double x = L + bw * static_cast<double>(i);
    os << "<rect x=\"" << x + 1 << "\" y=\"" << H - B - hgt << "\" width=\"" << bw - 2
       << "\" height=\"" << hgt << "\" fill=\"#1f77b4\"/>\n";
    if (nb <= 24 || i % 5 == 0) {
      os << "<text x=\"" << x + bw / 2 << "\" y=\"" << H - B + 14
         << "\" text-anchor=\"middle\" font-size=\"10\">" << num(h.edges[i]) << "</text>\n";
    }
  }
  os << "<text x=\"" << W / 2 << "\" y=\"" << H - 6 << "\" text-anchor=\"middle\">bin lower edge ["
     << h.unit << "]; p50 " << num(h.p50) << ", p99 " << num(h.p99) << ", max " << num(h.max)
     << ", n " << h.n << "</text>\n</svg>\n";
  return os.str();
}

}  // namespace tether::soak
