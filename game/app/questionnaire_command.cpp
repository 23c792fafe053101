#include "game/app/questionnaire_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "game/app/atomic_file.h"
#include "game/app/exit_status.h"
#include "game/app/report_command.h"
#include "game/assets_dir.h"
#include "game/input_error.h"

namespace hb::game::app {
namespace {

namespace fs = std::filesystem;

// risk: pandoc's own engines need TeX (hundreds of MB); weasyprint renders
// the HTML pandoc makes and is a few MB (docs/questionnaires.md)
constexpr const char* kPdfEngine = "weasyprint";
// the thesis's forms ask each statement for games A, B and C (L1920, L2156)
constexpr const char* kConditionRows[] = {"A", "B", "C"};

struct Scale {
  int min = 0;
  int max = 0;
  std::vector<std::string> labels;
};

struct Item {
  std::string number;
  std::string scale;
  std::string text;
};

struct Questionnaire {
  std::map<std::string, std::string> info;  // index.csv's row
  std::map<std::string, Scale> scales;
  std::vector<Item> items;
};

using Row = std::map<std::string, std::string>;

std::vector<Row> read_rows(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), 0, "", "cannot open");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split_csv_line(line, path.string(), 1);
  std::vector<Row> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split_csv_line(line, path.string(), n);
    if (fields.size() != header.size()) {
      throw InputError(path.string(), n, "",
                       std::to_string(fields.size()) + " fields, the header has " +
                           std::to_string(header.size()));
    }
    Row row;
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<std::string> split_labels(const std::string& text) {
  std::vector<std::string> labels;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const std::size_t end = text.find(';', start);
    labels.push_back(text.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return labels;
}

std::map<std::string, Scale> read_scales(const fs::path& dir) {
  std::map<std::string, Scale> scales;
  for (const Row& r : read_rows(dir / "scales.csv")) {
    Scale s;
    if (!r.at("min").empty()) s.min = std::stoi(r.at("min"));
    if (!r.at("max").empty()) s.max = std::stoi(r.at("max"));
    s.labels = split_labels(r.at("labels"));
    scales[r.at("scale")] = s;
  }
  return scales;
}

std::string known_names(const std::vector<Row>& index) {
  std::string names;
  for (const Row& r : index) names += (names.empty() ? "" : ", ") + r.at("name");
  return names;
}

Questionnaire load(const fs::path& dir, const std::string& name) {
  const std::vector<Row> index = read_rows(dir / "index.csv");
  Questionnaire q;
  for (const Row& r : index) {
    if (r.at("name") == name) q.info = r;
  }
  if (q.info.empty()) {
    throw InputError("", 0, "NAME",
                     "no questionnaire " + quote(name) + " (" + known_names(index) + ")");
  }
  q.scales = read_scales(dir);
  for (const Row& r : read_rows(dir / (name + ".items.csv"))) {
    q.items.push_back({r.at("item"), r.at("scale"), r.at("text")});
  }
  return q;
}

// a row of answer boxes: one per scale point, or one per condition's row
std::string table_scale(const Scale& s, bool per_condition) {
  std::string head = "|   |";
  std::string rule = "|---|";
  for (const std::string& label : s.labels) {
    head += " " + label + " |";
    rule += ":---:|";
  }
  std::string out = head + "\n" + rule + "\n";
  const std::vector<std::string> rows =
      per_condition ? std::vector<std::string>(std::begin(kConditionRows), std::end(kConditionRows))
                    : std::vector<std::string>{" "};
  for (const std::string& r : rows) {
    out += "| " + r + " |";
    for (std::size_t i = 0; i < s.labels.size(); ++i) out += " ( ) |";
    out += "\n";
  }
  return out;
}

std::string numbered_scale(const Scale& s, bool per_condition) {
  std::string points;
  for (int v = s.min; v <= s.max; ++v) {
    points += (points.empty() ? "( " : " ( ") + std::to_string(v) + " )";
  }
  std::string anchors;
  for (const std::string& a : s.labels) anchors += (anchors.empty() ? "" : ", ") + a;
  std::string out;
  if (!per_condition) return points + "\n\n(" + anchors + ")\n";
  for (const char* r : kConditionRows) out += std::string(r) + ": " + points + "\\\n";
  return out + "\n(" + anchors + ")\n";
}

std::string item_answer(const Questionnaire& q, const Item& item, bool per_condition) {
  const auto it = q.scales.find(item.scale);
  if (it == q.scales.end() || it->second.max == 0)
    return "\\_\\_\\_\\_\\_\\_\\_\\_\\_\\_\\_\\_\\_\\_\\_\\_\n";
  const Scale& s = it->second;
  // a scale whose every point has its label is a table; anchors only, numbers
  const bool labelled = static_cast<int>(s.labels.size()) == s.max - s.min + 1;
  return labelled ? table_scale(s, per_condition) : numbered_scale(s, per_condition);
}

void write_markdown(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  file.write(text);
  file.commit();
}

void write_pdf(const std::string& path, const std::string& text) {
  const std::string md = path + ".tmp-" + std::to_string(getpid()) + ".md";
  const std::string pdf = path + ".tmp-" + std::to_string(getpid()) + ".pdf";
  write_markdown(md, text);
  const int rc = run_and_wait(
      {"pandoc", md, "--standalone", "--metadata", "pagetitle=hapticboard questionnaire",
       std::string("--pdf-engine=") + kPdfEngine, "-o", pdf},
      "pandoc and weasyprint");
  fs::remove(md);
  if (rc != 0) {
    fs::remove(pdf);
    throw std::runtime_error("pandoc failed (exit " + std::to_string(rc) + ") writing " + path);
  }
  fs::rename(pdf, path);
}

}  // namespace

std::vector<std::string> split_csv_line(const std::string& line, const std::string& file,
                                        int line_number) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  if (quoted) throw InputError(file, line_number, "", "a quote is not closed");
  return fields;
}

std::string questionnaire_form(const std::string& dir, const std::string& name) {
  const Questionnaire q = load(dir, name);
  const bool per_condition = q.info.at("per_condition") == "yes";
  std::string out = "# " + q.info.at("title") + "\n\n*" + q.info.at("source") + "*\n\n";
  out += "Subject: \\_\\_\\_\\_\\_\\_\\_\\_ Date: \\_\\_\\_\\_\\_\\_\\_\\_";
  if (!per_condition) out += " Condition: \\_\\_\\_\\_\\_\\_\\_\\_";
  out += "\n\n" + q.info.at("instructions") + "\n\n";
  for (const Item& item : q.items) {
    out += "**" + item.number + ".** " + item.text + "\n\n" + item_answer(q, item, per_condition) +
           "\n";
  }
  return out + "Thank you for your participation.\n";
}

CLI::App* add_questionnaire_command(CLI::App& app, QuestionnaireOptions& o) {
  CLI::App* questionnaire =
      app.add_subcommand("questionnaire", "the thesis's questionnaires (Appendix C)");
  questionnaire->require_subcommand(1);
  CLI::App* print = questionnaire->add_subcommand("print", "a blank form, Markdown or PDF");
  print->add_option("name", o.name, "exp1, exp2, table or nasa-tlx")->required();
  print->add_option("--out", o.out, "PATH.md or PATH.pdf (default: Markdown on stdout)");
  return questionnaire;
}

int print_questionnaire(const QuestionnaireOptions& o) {
  const std::string text =
      questionnaire_form((fs::path(assets_dir()) / "questionnaires").string(), o.name);
  if (o.out.empty()) {
    std::fwrite(text.data(), 1, text.size(), stdout);
    return kExitOk;
  }
  const std::string ext = fs::path(o.out).extension().string();
  if (ext == ".md") {
    write_markdown(o.out, text);
  } else if (ext == ".pdf") {
    write_pdf(o.out, text);
  } else {
    throw InputError("", 0, "--out", "a .md or .pdf path: " + quote(o.out));
  }
  return kExitOk;
}

}  // namespace hb::game::app
