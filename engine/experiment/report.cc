// report.md, table.csv, the shape checks and the plots.
#include "engine/experiment/report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "engine/experiment/thesis_values.h"
#include "engine/plot/charts.h"

namespace flotilla::experiment {
namespace {

constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();  // a point not drawn

// `v` with `decimals` digits after the point ("%.*f"), with a sign when `plus`.
std::string fixed(double v, int decimals, bool plus = false) {
  char buf[64];
  if (plus) {
    std::snprintf(buf, sizeof buf, "%+.*f", decimals, v);
  } else {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

std::string p_text(const std::optional<stats::TTestResult>& t) {
  if (!t) return "";
  if (t->p == 0.0) return "0";  // an exact difference (no variance)
  if (t->p >= 1e-4) return fixed(t->p, 4);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1e", t->p);
  return buf;
}

// A thesis column and the quantity of ours it is compared with.
struct Column {
  std::string thesis;    // "time_gain", "std_rec"; empty when the thesis has none
  std::string quantity;  // "time", "std_rec"
  bool is_gain = false;
};

std::vector<Column> columns_of(const ExperimentSpec& e, const ThesisTable& t) {
  std::vector<Column> out;
  auto is_ours = [&](const std::string& q, bool gain) {
    if (gain) {
      for (const GainSpec& g : e.gains) {
        if (g.name == q) return true;
      }
      return false;
    }
    for (const MeanSpec& m : e.means) {
      if (m.name == q) return true;
    }
    return false;
  };
  for (const std::string& c : t.columns) {
    if (c.ends_with("_sem") || c.ends_with("_significant")) continue;
    const bool gain = c.ends_with("_gain");
    const std::string q = gain ? c.substr(0, c.size() - 5) : c;
    if (is_ours(q, gain)) out.push_back({c, q, gain});
  }
  auto listed = [&](const std::string& q) {
    for (const Column& c : out) {
      if (c.quantity == q) return true;
    }
    return false;
  };
  for (const MeanSpec& m : e.means) {
    if (!listed(m.name)) out.push_back({"", m.name, false});
  }
  for (const GainSpec& g : e.gains) {
    if (!listed(g.name)) out.push_back({"", g.name, true});
  }
  return out;
}

ThesisTable thesis_of(const ExperimentSpec& e) {
  if (e.thesis_table.empty() || e.thesis_values.empty()) return {};
  return read_thesis_table(e.thesis_values, e.thesis_table);
}

bool thesis_significant(const ThesisTable& t, const std::string& row, const std::string& column) {
  const ThesisCell* flag = t.find(row, column + "_significant");
  return !(flag && flag->text == "no");
}

double sign(double v) {
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

std::string count_text(int passed, int total, const char* noun) {
  return std::to_string(passed) + " of " + std::to_string(total) + " " + noun;
}

bool enough(int passed, int total, int at_least) {
  return at_least < 0 ? passed == total : passed >= at_least;
}

// The configurations that differ from `c` only in `factor`, at its next level.
std::vector<std::pair<std::size_t, std::size_t>> rising_pairs(const ExperimentSpec& e,
                                                              std::size_t factor) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t a = 0; a < e.configurations.size(); ++a) {
    for (std::size_t b = 0; b < e.configurations.size(); ++b) {
      const auto& la = e.configurations[a].levels;
      const auto& lb = e.configurations[b].levels;
      bool ok = lb[factor] == la[factor] + 1;
      for (std::size_t f = 0; f < la.size() && ok; ++f) ok = f == factor || la[f] == lb[f];
      if (ok) out.emplace_back(a, b);
    }
  }
  return out;
}

}  // namespace

std::vector<CheckResult> shape_checks(const ExperimentSpec& e, const Analysis& a) {
  std::vector<CheckResult> out;
  {
    CheckResult c{"every run completed its plan", a.completed == a.jobs, ""};
    c.detail = std::to_string(a.completed) + " of " + std::to_string(a.jobs) + " runs";
    out.push_back(c);
  }
  if (e.spare_seeds > 0 || e.keep_factor) {
    CheckResult c{"every configuration has ", true, ""};
    c.text += std::to_string(e.repetitions);
    c.text += " usable seeds";
    std::string short_of;
    for (const ConfigResult& cr : a.configs) {
      if (cr.seeds.size() < static_cast<std::size_t>(e.repetitions)) {
        c.passed = false;
        short_of += " ";
        short_of += cr.id;
        short_of += " (";
        short_of += std::to_string(cr.seeds.size());
        short_of += ")";
      }
    }
    c.detail = c.passed ? "all" : "short:" + short_of;
    out.push_back(c);
  }
  const ThesisTable t = thesis_of(e);
  if (!t.cells.empty()) {
    CheckResult c{"every gain the thesis prints has our sign and significance", false, ""};
    int passed = 0, total = 0;
    std::string failing;
    for (const ConfigResult& cr : a.configs) {
      for (const GainResult& g : cr.gains) {
        const ThesisCell* cell = t.find(cr.id, g.name + "_gain");
        if (!cell || !cell->value) continue;
        ++total;
        const bool sig = thesis_significant(t, cr.id, g.name + "_gain");
        if (g.pairs > 0 && sign(g.gain) == sign(*cell->value) && g.significant == sig) {
          ++passed;
        } else {
          failing += " " + cr.id + "/" + g.name;
        }
      }
    }
    c.passed = passed == total;
    c.detail = count_text(passed, total, "cells") + (failing.empty() ? "" : "; differ:" + failing);
    out.push_back(c);
  }
  for (const CheckSpec& s : e.checks) {
    CheckResult c{s.text, false, ""};
    int passed = 0, total = 0;
    std::string failing;
    switch (s.kind) {
      case CheckKind::kWithin:
        if (c.text.empty()) {
          c.text =
              s.quantity + " gain within +-" + format_double(s.points) + " points of the thesis";
        }
        for (const ConfigResult& cr : a.configs) {
          const ThesisCell* cell = t.find(cr.id, s.quantity + "_gain");
          const auto ours = cr.value(s.quantity);
          if (!cell || !cell->value) continue;
          ++total;
          if (ours && std::fabs(*ours - *cell->value) <= s.points) {
            ++passed;
          } else {
            failing += " " + cr.id;
          }
        }
        break;
      case CheckKind::kRisesWith: {
        if (c.text.empty()) c.text = s.quantity + " rises with " + s.factor;
        std::size_t f = 0;
        while (f < e.factors.size() && e.factors[f].name != s.factor) ++f;
        for (const auto& [lo, hi] : rising_pairs(e, f)) {
          const auto a_v = a.configs[lo].value(s.quantity);
          const auto b_v = a.configs[hi].value(s.quantity);
          ++total;
          if (a_v && b_v && *b_v > *a_v) {
            ++passed;
          } else {
            failing += " " + a.configs[lo].id + "->" + a.configs[hi].id;
          }
        }
        break;
      }
      case CheckKind::kNotLess:
      case CheckKind::kGreater: {
        const bool strict = s.kind == CheckKind::kGreater;
        if (c.text.empty()) c.text = s.quantity + (strict ? " > " : " >= ") + s.other;
        for (const ConfigResult& cr : a.configs) {
          const auto x = cr.value(s.quantity);
          const auto y = cr.value(s.other);
          ++total;
          if (x && y && (strict ? *x > *y : *x >= *y)) {
            ++passed;
          } else {
            failing += " " + cr.id;
          }
        }
        break;
      }
      case CheckKind::kNotSignificant:
        if (c.text.empty()) c.text = s.quantity + " gain not significant";
        for (const ConfigResult& cr : a.configs) {
          const GainResult* g = cr.gain(s.quantity);
          if (!g) continue;
          ++total;
          if (!g->significant) {
            ++passed;
          } else {
            failing += " " + cr.id;
          }
        }
        break;
    }
    c.passed = total > 0 && enough(passed, total, s.at_least);
    c.detail = count_text(passed, total, s.kind == CheckKind::kRisesWith ? "pairs" : "rows");
    if (s.at_least >= 0) c.detail += " (needs " + std::to_string(s.at_least) + ")";
    if (!failing.empty()) c.detail += "; not:" + failing;
    out.push_back(c);
  }
  return out;
}

namespace {

std::string gain_cell(double value, double sem, bool significant, bool has_sem) {
  std::string v = fixed(value, 1);
  if (!significant) v = "(" + v + ")";
  if (has_sem) v += " [" + fixed(sem, 1) + "]";
  return v;
}

std::string thesis_gain_cell(const ThesisTable& t, const std::string& row, const Column& c) {
  if (c.thesis.empty()) return "n.p.";
  const ThesisCell* v = t.find(row, c.thesis);
  if (!v) return "n.p.";
  std::string out = thesis_significant(t, row, c.thesis) ? v->text : "(" + v->text + ")";
  const ThesisCell* sem = t.find(row, c.thesis + "_sem");
  if (sem && sem->text != "NA") out += " [" + sem->text + "]";
  return out;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

void write_plots(const std::string& dir, const ExperimentSpec& e, const std::vector<Job>& jobs,
                 const RunsByJob& runs, const Analysis& a, const ThesisTable& t) {
  std::vector<std::string> categories;
  for (const ConfigResult& cr : a.configs) categories.push_back(cr.id);
  plot::PointChart gains;
  gains.title = e.name + ": gain per configuration (ours with SEM, thesis where printed)";
  gains.y_label = "gain (%)";
  gains.categories = categories;
  for (const GainSpec& g : e.gains) {
    plot::PointSeries ours{"ours: " + g.name, {}, {}};
    plot::PointSeries theirs{"thesis: " + g.name, {}, {}};
    bool any_thesis = false;
    for (const ConfigResult& cr : a.configs) {
      const GainResult* r = cr.gain(g.name);
      ours.y.push_back(r && r->pairs > 0 ? r->gain : kNoValue);
      ours.err.push_back(r ? r->gain_sem : 0.0);
      const ThesisCell* cell = t.find(cr.id, g.name + "_gain");
      const ThesisCell* sem = t.find(cr.id, g.name + "_gain_sem");
      theirs.y.push_back(cell && cell->value ? *cell->value : kNoValue);
      theirs.err.push_back(sem && sem->value ? *sem->value : 0.0);
      any_thesis = any_thesis || (cell && cell->value);
    }
    gains.series.push_back(std::move(ours));
    if (any_thesis) gains.series.push_back(std::move(theirs));
  }
  if (!gains.series.empty()) plot::draw(gains, dir + "/gains");
  plot::StripChart times;
  times.title = e.name + ": completion time per configuration and condition (bar: median)";
  times.y_label = "completion time (s)";
  times.categories = categories;
  for (std::size_t k = 0; k < e.conditions.size(); ++k) {
    plot::StripSeries s{e.conditions[k].name, std::vector<std::vector<double>>(categories.size())};
    for (const auto& [index, row] : runs) {
      const Job& j = jobs[index];
      if (j.condition != k || !row.completed()) continue;
      if (const auto v = row.number("completion_time_s")) s.samples[j.configuration].push_back(*v);
    }
    times.series.push_back(std::move(s));
  }
  plot::draw(times, dir + "/completion_times");
}

}  // namespace

void write_report(const std::string& dir, const ExperimentSpec& e, const std::vector<Job>& jobs,
                  const RunsByJob& runs, const Analysis& a) {
  const ThesisTable t = thesis_of(e);
  const std::vector<Column> cols = columns_of(e, t);
  std::string md = "# Experiment " + e.name + "\n\n";
  if (!e.description.empty()) md += e.description + "\n\n";
  md += "Runs: " + std::to_string(a.runs) + " of " + std::to_string(a.jobs) + " jobs, " +
        std::to_string(a.completed) + " completed; " + std::to_string(e.repetitions) +
        " seeds per configuration and condition (" + std::to_string(e.first_seed) + ".." +
        std::to_string(e.first_seed + e.repetitions - 1) + "), paired across conditions";
  if (e.spare_seeds > 0) {
    std::size_t redrawn = 0;
    for (const ConfigResult& cr : a.configs) redrawn += cr.redrawn.size();
    md += "; ";
    md += std::to_string(e.spare_seeds);
    md += " spare seeds (";
    md += std::to_string(e.first_seed + e.repetitions);
    md += "..) stand in for unusable ones: ";
    md += std::to_string(redrawn);
    md += " re-drawn (see \"Re-drawn seeds\")";
  }
  md += ".\n\n";
  md += "## " + (e.thesis_table.empty() ? std::string("Results") : "Table " + e.thesis_table) +
        ": thesis / ours / difference\n\n";
  md +=
      "Gains in percent, standard error of the mean in [brackets] (percentage points); a value in "
      "(parentheses) is not significant (Welch t-test, alpha 0.05); n.p.: the thesis prints none "
      "(not significant there).\n\n| configuration |";
  std::string rule = "|---|";
  for (const Column& c : cols) {
    const std::string label = c.is_gain ? c.quantity + " gain" : c.quantity;
    md += " " + label + " thesis | ours | diff |";
    rule += "---|---|---|";
  }
  md += "\n" + rule + "\n";
  std::string csv =
      "table,row,quantity,value,sem,n,mean_std,mean_int,p_welch,p_paired,significant,"
      "thesis_value,thesis_sem,thesis_significant,delta\n";
  const std::string table = e.thesis_table.empty() ? e.name : e.thesis_table;
  for (const ConfigResult& cr : a.configs) {
    md += "| " + cr.id + " |";
    for (const Column& c : cols) {
      const ThesisCell* tv = c.thesis.empty() ? nullptr : t.find(cr.id, c.thesis);
      const ThesisCell* ts = c.thesis.empty() ? nullptr : t.find(cr.id, c.thesis + "_sem");
      const auto ours = cr.value(c.quantity);
      std::string thesis_text, ours_text, diff;
      if (ours && tv && tv->value) diff = fixed(*ours - *tv->value, 1, true);
      std::string csv_row = table + "," + cr.id + "," + c.quantity + ",";
      if (c.is_gain) {
        const GainResult* g = cr.gain(c.quantity);
        thesis_text = thesis_gain_cell(t, cr.id, c);
        ours_text = g && g->pairs > 0 ? gain_cell(g->gain, g->gain_sem, g->significant, true) : "-";
        if (g) {
          csv_row += (g->pairs ? fixed(g->gain, 4) : "") + "," + fixed(g->gain_sem, 4) + "," +
                     std::to_string(g->pairs) + "," + fixed(g->mean_standard, 4) + "," +
                     fixed(g->mean_interrupt, 4) + "," + p_text(g->welch) + "," +
                     p_text(g->paired) + "," + (g->significant ? "yes" : "no");
        }
      } else {
        thesis_text = tv ? tv->text : "-";
        ours_text = ours ? fixed(*ours, 1) : "-";
        std::size_t n = 0;
        double sd = 0.0;
        for (const MeanResult& m : cr.means) {
          if (m.name == c.quantity) n = m.n, sd = m.sd;
        }
        csv_row +=
            (ours ? fixed(*ours, 4) : "") + "," + fixed(sd, 4) + "," + std::to_string(n) + ",,,,,";
      }
      csv_row += "," + (tv ? tv->text : "") + "," + (ts ? ts->text : "") + "," +
                 (tv ? (thesis_significant(t, cr.id, c.thesis) ? "yes" : "no") : "") + "," +
                 (diff.empty() ? "" : diff.substr(diff.front() == '+' ? 1 : 0)) + "\n";
      csv += csv_row;
      md += " " + thesis_text + " | " + ours_text + " | " + diff + " |";
    }
    md += "\n";
  }
  md +=
      "\n## Every gain\n\n| configuration | gain | pairs | mean std | mean int | gain % | SEM | "
      "p Welch | p paired | significant |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ConfigResult& cr : a.configs) {
    for (const GainResult& g : cr.gains) {
      md += "| " + cr.id + " | " + g.name + " | " + std::to_string(g.pairs) + " | " +
            fixed(g.mean_standard, 2) + " | " + fixed(g.mean_interrupt, 2) + " | " +
            fixed(g.gain, 1) + " | " + fixed(g.gain_sem, 2) + " | " + p_text(g.welch) + " | " +
            p_text(g.paired) + " | " + (g.significant ? "yes" : "no") + " |\n";
    }
  }
  md += "\n## Shape checks\n\n";
  for (const CheckResult& c : shape_checks(e, a)) {
    md += std::string("- **") + (c.passed ? "PASS" : "FAIL") + "** " + c.text + ": " + c.detail +
          "\n";
  }
  if (e.spare_seeds > 0 || e.keep_factor) {
    md += "\n## Re-drawn seeds\n\n";
    md += "A seed is usable when the runs of every condition completed";
    if (e.keep_factor) {
      md += " and their " + e.keep_metric + " equals the configuration's " +
            e.factors[*e.keep_factor].name;
    }
    md += "; the first ";
    md += std::to_string(e.repetitions);
    md +=
        " usable seeds are scored, spare seeds standing in for the others.\n\n"
        "| configuration | seeds scored | re-drawn |\n|---|---|---|\n";
    for (const ConfigResult& cr : a.configs) {
      std::string scored;
      for (long long s : cr.seeds) {
        if (!scored.empty()) scored += " ";
        scored += std::to_string(s);
      }
      std::string why;
      for (const std::string& r : cr.redrawn) {
        if (!why.empty()) why += "; ";
        why += r;
      }
      md += "| ";
      md += cr.id;
      md += " | ";
      md += scored;
      md += " | ";
      md += std::to_string(cr.redrawn.size());
      if (!why.empty()) {
        md += " (";
        md += why;
        md += ")";
      }
      md += " |\n";
    }
  }
  md += "\n## Runs that did not complete (left out of the statistics)\n\n";
  if (a.not_completed.empty()) md += "None.\n";
  for (const std::string& s : a.not_completed) md += "- " + s + "\n";
  if (a.runs < a.jobs) {
    md += "\n" + std::to_string(a.jobs - a.runs) +
          " jobs have no result yet (an interrupted or sharded sweep: `--resume`, or `flotilla "
          "experiment merge`).\n";
  }
  md += "\n## Plots\n\n![gains](gains.png)\n\n![completion times](completion_times.png)\n";
  write_file(dir + "/report.md", md);
  write_file(dir + "/table.csv", csv);
  write_plots(dir, e, jobs, runs, a, t);
}

}  // namespace flotilla::experiment
