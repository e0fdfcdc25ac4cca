#include "plot_run.hpp"

#include <filesystem>
#include <stdexcept>

#include "plan_view.hpp"
#include "profile_view.hpp"

namespace tma::plot {

int run_plot(const PlotOptions& o, std::ostream& out, std::ostream& err) {
  try {
    const PlotInput in = load_plot_input(o.input);
    for (const std::string& w : in.warnings) err << "tma-plot: warning: " << w << "\n";
    const std::filesystem::path dir = o.out_dir.empty() ? o.input.run_dir : o.out_dir;
    std::filesystem::create_directories(dir);
    const std::string plan = (dir / "plan").string(), profile = (dir / "profile").string();
    render_plan(in, plan, o.plan_width_px, o.plan_height_px);
    render_profile(in, profile, o.profile_width_px, o.profile_height_px);
    out << "wrote " << plan << ".png, " << plan << ".svg, " << profile << ".png and " << profile << ".svg\n";
    return 0;
  } catch (const std::exception& e) {
    err << "tma-plot: " << e.what() << "\n";
    return 2;
  }
}

} // namespace tma::plot
