// Plots of `ics bench`: line plots with a legend, and small multiples on common axes.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ics::figures {

/// Every series on one plot (log10 of y with logy), a legend beside it.
std::string plot_svg(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                     const std::map<std::string, std::vector<std::pair<double, double>>>& series, bool logy);
/// One panel per series, on common axes (the same x and y ranges), three to a row.
std::string small_multiples_svg(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                                const std::map<std::string, std::vector<std::pair<double, double>>>& series);

}  // namespace ics::figures
