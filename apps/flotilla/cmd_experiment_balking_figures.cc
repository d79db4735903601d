// Figures 6.1-6.16 of `flotilla experiment balking`: CSV, charts and the report section of each.
#include "apps/flotilla/cmd_experiment_balking_figures.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "engine/plot/charts.h"
#include "engine/stats/descriptive.h"
#include "engine/stats/t_test.h"

namespace flotilla::cli {
namespace {

using namespace flotilla::queueing;

std::string fmt(double v, int digits = 1) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string csv_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string stem_of(const std::string& id) {
  std::string s = "fig" + id;
  for (char& c : s) c = c == '.' ? '_' : c;
  return s;
}

void check_line(std::ostringstream& md, bool holds, const std::string& what) {
  md << "- " << (holds ? "holds" : "DIFFERS") << ": " << what << "\n";
}

// --- learning curves (Figs. 6.1-6.5) ---

std::string write_curve(const CurveFigure& f, int block, const std::string& out) {
  const std::string stem = stem_of(f.id);
  std::ofstream csv(out + "/" + stem + ".csv");
  csv << "series,first_episode,episodes,seeds,mean_reward,sem_reward\n";
  plot::LineChart chart;
  chart.title = f.title;
  chart.x_label = "training episode";
  chart.y_label = f.y_label + " (mean of " + std::to_string(block) + ")";
  if (f.switch_at >= 0) chart.x_marks.push_back(f.switch_at);
  for (const CurveSeries& s : f.series) {
    plot::LineSeries line;
    line.label = s.label + " (mean +- SEM over " + std::to_string(s.reward.size()) + " seeds)";
    for (const CurveBlock& b : block_curve(s, block)) {
      csv << s.label << "," << b.first_episode << "," << b.episodes << "," << s.reward.size() << ","
          << csv_number(b.mean) << "," << csv_number(b.sem) << "\n";
      line.x.push_back(b.first_episode + 0.5 * b.episodes);
      line.y.push_back(b.mean);
      line.band.push_back(b.sem);
    }
    chart.series.push_back(line);
  }
  if (!csv) throw std::runtime_error("cannot write '" + out + "/" + stem + ".csv'");
  plot::draw(chart, out + "/" + stem);

  std::ostringstream md;
  md << "## " << f.title << "\n\n`" << stem << ".png` / `.svg`, `" << stem
     << ".csv`. Mean episode reward over the seeds in windows of episodes:\n\n";
  const int episodes = static_cast<int>(f.series.front().reward.front().size());
  const int w = std::max(1, std::min(500, episodes / 4));
  const bool switched = f.switch_at >= 100 && f.switch_at + 100 <= episodes;
  if (f.switch_at >= 0 && !switched) {
    md << "The switch at episode " << f.switch_at << " needs 100 episodes on either side; with "
       << episodes << " training episodes it is not shown.\n\n";
  }
  md << "| series | first " << w << " | last " << w << " |";
  if (switched) md << " 100 before switch | 100 after switch |";
  md << "\n|---|---|---|" << (switched ? "---|---|" : "") << "\n";
  std::vector<double> first, last, before, after;
  for (const CurveSeries& s : f.series) {
    first.push_back(window_mean(s, 0, w));
    last.push_back(window_mean(s, episodes - w, episodes));
    md << "| " << s.label << " | " << fmt(first.back()) << " | " << fmt(last.back()) << " |";
    if (switched) {
      before.push_back(window_mean(s, f.switch_at - 100, f.switch_at));
      after.push_back(window_mean(s, f.switch_at, f.switch_at + 100));
      md << " " << fmt(before.back()) << " | " << fmt(after.back()) << " |";
    }
    md << "\n";
  }
  md << "\nWhat the thesis reports, checked:\n\n";
  if (f.id == "6.1") {
    check_line(md, last[0] > first[0],
               "the single learner's reward rises as it learns (first " + fmt(first[0], 4) +
                   ", last " + fmt(last[0], 4) + ")");
  } else if (f.id == "6.2") {
    // series: FullState, UQ, OQ
    check_line(md, first[2] > first[0],
               "LocalState-OQ converges faster than FullState (first-window reward " +
                   fmt(first[2]) + " vs " + fmt(first[0]) + ")");
    check_line(md, last[1] < last[2],
               "LocalState-UQ plateaus below LocalState-OQ (last window " + fmt(last[1]) + " vs " +
                   fmt(last[2]) + ")");
    check_line(md, std::abs(last[0] - last[2]) <= 0.1 * std::abs(last[2]),
               "FullState and OQ reach a similar team reward (within 10 %: " + fmt(last[0]) +
                   " vs " + fmt(last[2]) + ")");
  } else if (f.id == "6.3" || f.id == "6.4") {
    const bool rise = f.id == "6.3";
    if (switched) {
      check_line(md, rise ? after[0] > before[0] : after[0] < before[0],
                 std::string("a sudden ") + (rise ? "rise" : "drop") +
                     " of the team reward at the switch (100 episodes before " + fmt(before[0]) +
                     ", after " + fmt(after[0]) + ")");
      check_line(md, rise ? last[0] > before[0] : last[0] < before[0],
                 std::string("a new stationary level ") + (rise ? "above" : "below") +
                     " the old one (last window " + fmt(last[0]) + ")");
    }
  } else if (f.id == "6.5") {
    bool ordered = true;
    std::string chain;
    for (std::size_t i = 0; i < last.size(); ++i) {
      if (i > 0 && !(last[i - 1] < last[i])) ordered = false;
      chain += (i > 0 ? " < " : "") + fmt(last[i]);
    }
    check_line(md, ordered,
               "more E1 (battery) requests after the switch give a lower plateau: H100 < H80-ML20 "
               "< H50-ML50 < H10-ML90 < ML100 in the last window (" +
                   chain + ")");
  }
  md << "\n";
  return md.str();
}

// --- bars (Figs. 6.6-6.16) ---

std::string write_bars(const BarFigure& f, const std::string& out) {
  const std::string stem = stem_of(f.id);
  std::ofstream csv(out + "/" + stem + ".csv");
  std::ofstream runs(out + "/" + stem + "_runs.csv");
  csv << "bar,runs," << f.metric << "_mean," << f.metric << "_sem\n";
  runs << "bar,run," << f.metric << "\n";
  plot::PointChart chart;
  chart.title = f.title;
  chart.y_label = f.y_label;
  plot::PointSeries series{"ours (mean +- SEM)", {}, {}};
  std::vector<stats::SampleSummary> sum;
  for (const Bar& b : f.bars) {
    sum.push_back(stats::summarize(b.runs));
    csv << b.label << "," << b.runs.size() << "," << csv_number(sum.back().mean) << ","
        << csv_number(sum.back().sem) << "\n";
    for (std::size_t r = 0; r < b.runs.size(); ++r) {
      runs << b.label << "," << r << "," << csv_number(b.runs[r]) << "\n";
    }
    chart.categories.push_back(b.label);
    series.y.push_back(sum.back().mean);
    series.err.push_back(sum.back().sem);
  }
  chart.series.push_back(series);
  if (!csv || !runs) throw std::runtime_error("cannot write '" + out + "/" + stem + ".csv'");
  plot::draw(chart, out + "/" + stem);

  std::ostringstream md;
  md << "## " << f.title << "\n\n`" << stem << ".png` / `.svg`, `" << stem << ".csv`, `" << stem
     << "_runs.csv`.\n\n| bar | runs | " << f.metric << " (mean +- SEM) |\n|---|---|---|\n";
  for (std::size_t i = 0; i < f.bars.size(); ++i) {
    md << "| " << f.bars[i].label << " | " << f.bars[i].runs.size() << " | " << fmt(sum[i].mean)
       << " +- " << fmt(sum[i].sem) << " |\n";
  }
  md << "\nWhat the thesis reports, checked:\n\n";
  const auto index = [&](const std::string& label) {
    for (std::size_t i = 0; i < f.bars.size(); ++i) {
      if (f.bars[i].label == label) return i;
    }
    throw std::logic_error("no bar " + label);
  };
  const auto welch = [&](std::size_t a, std::size_t b) {
    const auto t = stats::welch_t_test(f.bars[a].runs, f.bars[b].runs);
    if (!t) return std::string("t-test n/a");
    char buf[96];
    std::snprintf(buf, sizeof buf, "Welch t = %.2f, p = %.3g", t->t, t->p);
    return std::string(buf);
  };
  const bool reward = f.metric == "team_reward";
  const auto better = [&](std::size_t a, std::size_t b) {
    return reward ? sum[a].mean > sum[b].mean : sum[a].mean < sum[b].mean;
  };
  // "a ahead of b": holds (significant or not at alpha = 0.05) or DIFFERS, with the t-test.
  const auto ahead = [&](std::size_t a, std::size_t b, const std::string& what) {
    const auto t = stats::welch_t_test(f.bars[a].runs, f.bars[b].runs);
    const char* status = !better(a, b)                ? "DIFFERS"
                         : t && stats::significant(t) ? "holds"
                                                      : "holds, not significant";
    md << "- " << status << ": " << what << " (" << welch(a, b) << ")\n";
  };
  if (f.id.rfind("7.2", 0) == 0) {
    const std::size_t blind = index("OQ trained, queue unseen"), uq = index("LocalState-UQ"),
                      oq = index("LocalState-OQ"), fifo = index("FIFO");
    md << "No thesis values (its future work). Where the trained-with-the-queue policy stands:\n\n";
    ahead(blind, uq, "queue unseen after training ahead of LocalState-UQ (never sees it)");
    ahead(blind, fifo, "queue unseen ahead of FIFO");
    ahead(oq, blind, "LocalState-OQ (queue always seen) ahead of queue unseen");
    ahead(index("OQ + Leave rule"), oq, "OQ with the Leave rule ahead of OQ");
    md << "\n";
    return md.str();
  }
  const int n = std::stoi(f.id.substr(2));
  if (n <= 8) {
    const std::size_t oq = index("LocalState-OQ"), uq = index("LocalState-UQ"),
                      fs = index("FullState");
    ahead(oq, uq, "LocalState-OQ ahead of LocalState-UQ");
    ahead(oq, fs, "LocalState-OQ ahead of FullState");
    if (n == 6) {
      md << "- OQ's gain over UQ: (OQ - UQ) / |UQ| = "
         << fmt(100.0 * (sum[oq].mean - sum[uq].mean) / std::abs(sum[uq].mean))
         << " % (thesis: \"56% gain\"; our rewards are time costs, spec 2.8)\n";
    } else if (n == 7) {
      md << "- OQ below UQ by " << fmt(100.0 * (1.0 - sum[oq].mean / sum[uq].mean))
         << " % (thesis: 40 %)\n";
    } else {
      const std::size_t fifo = index("FIFO");
      ahead(oq, fifo, "LocalState-OQ ahead of FIFO on idle time");
      bool worst = true;
      for (std::size_t i = 0; i < sum.size(); ++i) worst = worst && sum[fifo].mean >= sum[i].mean;
      check_line(md, worst, "FIFO has the most idle time");
      md << "- **idle-time reduction of LocalState-OQ against FIFO: "
         << fmt(100.0 * (1.0 - sum[oq].mean / sum[fifo].mean))
         << " %** (thesis: \"up to 68%\"); against SJF: "
         << fmt(100.0 * (1.0 - sum[oq].mean / sum[index("SJF")].mean)) << " %\n";
    }
  } else if (n <= 14) {
    const double main = sum.front().mean;
    md << "- change from the main (noise-free) bar to the largest level (" << f.bars.back().label
       << "): " << fmt(100.0 * (sum.back().mean - main) / std::abs(main)) << " % ("
       << welch(0, f.bars.size() - 1)
       << "); the thesis says OQ \"is able to cope with a significant amount of noise\" and is "
          "more sensitive to noise on mu (compare Figs. 6.11-6.12 with 6.13-6.14)\n";
  } else {
    bool rising = true;
    for (std::size_t i = 1; i < sum.size(); ++i) rising = rising && sum[i].mean > sum[i - 1].mean;
    if (f.metric == "idle_s") {
      check_line(md, rising, "idle time increases with the number of test events");
    } else {
      md << "- team reward " << (rising ? "rises" : "does not rise monotonically")
         << " with the number of test events; the thesis' rises (\"extra actions\"), while "
            "under the time-cost reading (spec 2.8) every join costs time, so ours is expected "
            "to fall: a sign convention, not a different behaviour\n";
    }
    md << "- one task per event (spec 2.4): for a run of more events than the team's tasks, the "
          "boats get as many tasks as events (7 per boat at 35), which the learners read as 6\n";
  }
  md << "\n";
  return md.str();
}

}  // namespace

std::string write_balking_figures(FigureLab& lab, const std::vector<std::string>& ids, int block,
                                  const std::string& out) {
  std::string md;
  for (const std::string& id : ids) {
    md += is_curve_figure(id) ? write_curve(lab.curve(id), block, out)
                              : write_bars(lab.bars(id), out);
  }
  return md;
}

}  // namespace flotilla::cli
