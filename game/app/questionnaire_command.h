#pragma once
// `hapticboard questionnaire print NAME [--out PATH.md|PATH.pdf]`: a blank
// form of one of the thesis's questionnaires (Appendix C; the definitions in
// assets/questionnaires/, docs/questionnaires.md) for a real study, as
// Markdown (on stdout without --out) or as PDF through pandoc.

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace hb::game::app {

struct QuestionnaireOptions {
  std::string name;
  std::string out;
};

CLI::App* add_questionnaire_command(CLI::App& app, QuestionnaireOptions& options);

int print_questionnaire(const QuestionnaireOptions& options);

// one CSV line's fields: commas separate, double quotes may enclose a field
// ("" inside is one quote); throws InputError naming file and line on an
// unclosed quote
std::vector<std::string> split_csv_line(const std::string& line, const std::string& file,
                                        int line_number);

// the Markdown form of questionnaire `name` of the folder `dir`; throws
// InputError for an unknown name or a broken definition
std::string questionnaire_form(const std::string& dir, const std::string& name);

}  // namespace hb::game::app
