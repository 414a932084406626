#include "monitor_command.h"
namespace tether::cli { int run_plot(const PlotOptions&) { return 1; } }
