// libFuzzer target: the results JSON Lines reader and what `bench report`
// computes from its records (report_records, the family summary, every view).
#include "exsched/runner/jsonl.hpp"
#include "exsched/runner/report.hpp"
#include "exsched/runner/views.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace exsched;
  const std::string text = fuzz::text_of(data, size);
  fuzz::expect_input_error_only([&] {
    const runner::RecordSet set =
        runner::report_records(runner::parse_jsonl_text(text, fuzz::kSource, [](const std::string&) {}), fuzz::kSource);
    (void)runner::summarize(set, 1.0);
    for (const std::string& v : runner::view_names()) {
      if (v == "families") continue;
      runner::ViewOptions o;
      o.view = v;
      std::vector<runner::Table> tables;
      try {
        tables = runner::make_view(set, o);
      } catch (const InputError& e) {
        // The view's options ("--baseline: no backend label ...") are not the file's fault; a field of the wrong
        // type is, and names the file.
        const std::string m = e.what();
        if (m.rfind("--", 0) != 0) fuzz::expect_one_line(e);
        continue;
      }
      (void)runner::table_text(tables);
      (void)runner::table_csv(tables);
    }
  });
  return 0;
}
