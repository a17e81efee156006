// sievelab-gui: the vibrating sieve live (DESIGN.md "What the program is").
#include "app/gui/gui_app.hpp"
#include "app/gui/gui_options.hpp"

int main(int argc, char** argv) {
  sievelab::GuiOptions options;
  if (const int status = sievelab::parse_gui_options(argc, argv, options); status >= 0) return status;
  return sievelab::run_gui(options);
}
