// graspkit view: a plan, a run or a comparison as one self-contained 3-D HTML page.
#include <fmt/format.h>

#include <cstdio>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "graspkit/util/atomic_file.hpp"
#include "page.hpp"
#include "view_document.hpp"
#include "view_error.hpp"

namespace graspkit::cli {

void add_view_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string result;
    std::string output;
  };
  auto options = std::make_shared<Options>();
  CLI::App* view = app.add_subcommand(
      "view", "Write an interactive 3-D page (HTML, offline) of a plan, a run or a comparison");
  view->add_option("RESULT", options->result,
                   "a plan or run JSON, a run folder, or a compare results folder")
      ->required();
  view->add_option("-o,--output", options->output,
                   "the page (default: beside RESULT: X-view.html, <run>-view.html, view.html)")
      ->type_name("FILE.html");
  view->footer("Open the page in any browser; it needs no network. Docs: docs/view.md");
  view->callback([options, &exit_code] {
    exit_code = run_guarded([&] {
      try {
        const view::ViewDocument document = view::load_view_document(options->result);
        const std::filesystem::path out = options->output.empty()
                                              ? document.default_output
                                              : std::filesystem::path(options->output);
        write_file_atomically(out, view::page_html(document.doc));
        fmt::print("{}\n", out.string());
        return kOk;
      } catch (const view::ViewInputError& e) {
        fmt::print(stderr, "graspkit: view: {}\n", e.what());
        return kUsageOrConfigError;
      }
    });
  });
}

}  // namespace graspkit::cli
