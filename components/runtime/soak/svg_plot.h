// Plots as SVG written by the code itself: no plotting package to install, and a browser
// shows them. Line plots over time with shaded fault windows, and bar histograms.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "runtime/soak/soak_result.h"

namespace tether::soak {

// One or more series on a shared time axis; bands are [from, to] shaded (the faults).
std::string svg_lines(const std::string& title, const std::vector<const Series*>& series,
                      const std::vector<std::pair<double, double>>& bands, bool log_y = false);
std::string svg_histogram(const Histogram& h);

}  // namespace tether::soak
