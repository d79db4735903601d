// `flotilla experiment FILE [--reps N] [--jobs N] [-o DIR] [--shard K/N] [--resume]` runs an
// experiment (docs/experiments.md): every configuration x condition x seed as one deterministic
// job through session::RunSession, on N threads, on the ranks of `mpirun -np N` (rank 0 gathers
// and writes), or on the K-th of N shards; then writes runs.csv, report.md, table.csv and the
// plots. `flotilla experiment merge DIR... -o OUT` joins shards into the output one process gives.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/flotilla/cmd_experiment_mpi.h"
#include "apps/flotilla/command_registry.h"
#include "apps/flotilla/progress_bar.h"
#include "engine/experiment/analysis.h"
#include "engine/experiment/experiment_loader.h"
#include "engine/experiment/output_dir.h"
#include "engine/experiment/report.h"

namespace flotilla::cli {
namespace {

using namespace flotilla::experiment;

struct ExperimentOptions {
  std::string file;
  int reps = 0;
  int jobs = 1;
  std::string out;
  std::string shard = "1/1";
  bool resume = false;
  bool quiet = false;
};

struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
  bool quiet = false;
};

std::string default_out(const ExperimentSpec& e) {
  return "results/" + e.name;
}

// The results of one rank as text (one JSON line per job) for the gather.
std::string serialise(const std::vector<JobResult>& results) {
  std::string out;
  for (const JobResult& r : results) {
    out += nlohmann::json{{"job", r.index}, {"wall_s", r.wall_s}, {"row", csv_line(r.row)}}.dump();
    out += "\n";
  }
  return out;
}

std::vector<JobResult> deserialise(const std::string& text) {
  std::vector<JobResult> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    auto row = parse_csv_line(j["row"].get<std::string>());
    if (row) {
      out.push_back({j["job"].get<std::size_t>(), std::move(*row), j["wall_s"].get<double>()});
    }
  }
  return out;
}

void write_outputs(const std::string& dir, const ExperimentSpec& e, const std::vector<Job>& jobs,
                   const RunsByJob& runs) {
  write_manifest(dir, manifest_of(e));
  write_runs_csv(dir, runs);
  write_report(dir, e, jobs, runs, analyze(e, jobs, runs));
}

int run_experiment(const ExperimentOptions& o) {
  const ProcessGroup group;
  ExperimentSpec e;
  Shard shard;
  try {
    shard = parse_shard(o.shard);
    e = load_experiment(o.file, o.reps);
    e.path = std::filesystem::absolute(o.file).lexically_normal().string();
    check_scenarios(e);
  } catch (const LoadError& err) {
    if (group.is_root()) {
      for (const Diagnostic& d : err.diagnostics()) std::cerr << d.format() << "\n";
      report_error("the experiment cannot run: fix the errors above");
    }
    return exit_status::kBadInput;
  } catch (const std::invalid_argument& err) {
    if (group.is_root()) report_error(err.what());
    return exit_status::kBadInput;
  }
  const std::string dir = o.out.empty() ? default_out(e) : o.out;
  const std::vector<Job> jobs = all_jobs(e);
  RunsByJob runs;
  int status = exit_status::kOk;
  if (group.is_root()) {
    try {
      std::filesystem::create_directories(dir);
      if (o.resume && std::filesystem::exists(dir + "/manifest.json")) {
        const Manifest m = read_manifest(dir);
        if (m.fingerprint != e.fingerprint) {
          throw std::runtime_error("'" + dir +
                                   "' holds results of another experiment (or of this one before "
                                   "it was edited, or with other --reps): use another -o DIR");
        }
      }
      write_manifest(dir, manifest_of(e));
      if (!o.resume) {
        const ProgressLog fresh(dir, false);  // starts an empty stream
      }
    } catch (const std::exception& err) {
      report_error(err.what());
      status = exit_status::kBadInput;
    }
  }
  status = group.broadcast(status);
  if (status != exit_status::kOk) return status;
  group.barrier();
  if (o.resume) runs = read_progress(dir, jobs);
  std::vector<Job> todo;
  std::size_t shard_jobs = 0;
  for (const Job& j : jobs) {
    if (!shard.takes(j.index)) continue;
    ++shard_jobs;
    if (runs.contains(j.index)) continue;
    todo.push_back(j);
  }
  std::vector<Job> mine;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(group.size())) == group.rank()) {
      mine.push_back(todo[i]);
    }
  }
  const std::size_t already = shard_jobs - todo.size();
  const auto start = std::chrono::steady_clock::now();
  std::vector<JobResult> results;
  {
    TerminalJob terminal(!o.quiet && group.is_root(), "experiment", " runs/s");
    std::unique_ptr<ProgressLog> log;
    if (group.is_root()) log = std::make_unique<ProgressLog>(dir, true);
    SweepOptions so;
    so.threads = o.jobs;
    so.stop = terminal.control().stop;  // Ctrl-C
    std::size_t done = 0;
    so.on_done = [&](const JobResult& r) {
      ++done;
      if (log) log->add(jobs[r.index], r);
      terminal.control().progress_to(
          static_cast<double>(done * static_cast<std::size_t>(group.size())),
          static_cast<double>(todo.size()));
    };
    results = run_jobs(e, mine, so);
    if (terminal.control().stop_requested()) status = exit_status::kInterrupted;
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::vector<std::string> gathered = group.gather(serialise(results));
  status = std::max(status, group.broadcast(status));
  if (!group.is_root()) return status;
  std::size_t ran = 0;
  ProgressLog log(dir, true);
  for (std::size_t r = 0; r < gathered.size(); ++r) {
    for (JobResult& jr : r == 0 ? results : deserialise(gathered[r])) {
      if (r > 0) log.add(jobs[jr.index], jr);  // rank 0 logged its own as they finished
      runs[jr.index] = std::move(jr.row);
      ++ran;
    }
  }
  try {
    write_outputs(dir, e, jobs, runs);
  } catch (const std::exception& err) {
    report_error(err.what());
    return exit_status::kBadInput;
  }
  std::size_t completed = 0;
  for (const auto& [index, row] : runs) completed += row.completed() ? 1 : 0;
  if (!o.quiet) {
    std::ostringstream msg;
    msg.precision(3);
    msg << "experiment " << e.name << ": ran " << ran << " jobs in " << wall_s << " s ("
        << (wall_s > 0 ? static_cast<double>(ran) / wall_s : 0.0) << " runs/s, " << o.jobs
        << " threads x " << group.size() << " processes)";
    if (already > 0) msg << ", " << already << " from before (--resume)";
    msg << "; " << runs.size() << " of " << jobs.size() << " results, " << completed
        << " completed -> " << dir << "/report.md\n";
    std::cout << msg.str() << std::flush;
  }
  if (status == exit_status::kInterrupted) {
    report_error("interrupted: " + std::to_string(runs.size()) + " of " +
                 std::to_string(jobs.size()) + " jobs have results; --resume runs the rest");
  }
  return status;
}

int merge_experiments(const MergeOptions& o) {
  try {
    if (o.dirs.empty()) throw std::runtime_error("merge needs at least one DIR");
    const Manifest first = read_manifest(o.dirs.front());
    for (const std::string& d : o.dirs) {
      const Manifest m = read_manifest(d);
      if (m.fingerprint != first.fingerprint || m.experiment != first.experiment) {
        throw std::runtime_error("'" + d + "' holds results of another experiment than '" +
                                 o.dirs.front() + "' (" + m.experiment + " against " +
                                 first.experiment + ")");
      }
    }
    const ExperimentSpec e = load_experiment(first.experiment, first.repetitions);
    if (e.fingerprint != first.fingerprint) {
      throw std::runtime_error("'" + first.experiment +
                               "' (or a scenario it names) changed since these results were made");
    }
    const std::vector<Job> jobs = all_jobs(e);
    RunsByJob runs;
    for (const std::string& d : o.dirs) {
      for (auto& [index, row] : read_runs_csv(d, jobs, e)) {
        auto it = runs.find(index);
        if (it != runs.end() && csv_line(it->second) != csv_line(row)) {
          throw std::runtime_error("job " + jobs[index].id + " has different results in '" + d +
                                   "' than in an earlier folder");
        }
        runs[index] = std::move(row);
      }
    }
    std::filesystem::create_directories(o.out);
    ExperimentSpec named = e;
    named.path = first.experiment;
    write_outputs(o.out, named, jobs, runs);
    if (!o.quiet) {
      std::cout << "merged " << o.dirs.size() << " folders: " << runs.size() << " of "
                << jobs.size() << " results -> " << o.out << "/report.md\n";
    }
    if (runs.size() < jobs.size()) {
      report_error(std::to_string(jobs.size() - runs.size()) +
                   " jobs have no result in these folders (a shard missing?)");
      return exit_status::kBadInput;
    }
  } catch (const LoadError& err) {
    for (const Diagnostic& d : err.diagnostics()) std::cerr << d.format() << "\n";
    report_error("cannot read the experiment of these results");
    return exit_status::kBadInput;
  } catch (const std::exception& err) {
    report_error(err.what());
    return exit_status::kBadInput;
  }
  return exit_status::kOk;
}

const CommandRegistration kRegistration(40, [](CLI::App& app) {
  auto opts = std::make_shared<ExperimentOptions>();
  auto merge_opts = std::make_shared<MergeOptions>();
  CLI::App* sub = app.add_subcommand(
      "experiment",
      "Run an experiment: configurations x conditions x seeds, statistics, report and plots "
      "(docs/experiments.md)");
  sub->add_option("file", opts->file, "Experiment file (experiments/table5_1.yaml, ...)");
  sub->add_option("--reps", opts->reps, "Repetitions (seeds) per configuration and condition")
      ->check(CLI::Range(1, 100000));
  sub->add_option("-j,--jobs", opts->jobs, "Runs in parallel (threads)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("-o,--out", opts->out, "Output folder (default results/<experiment name>)");
  sub->add_option("--shard", opts->shard, "Run only the K-th of N shares of the jobs (K/N)");
  sub->add_flag("--resume", opts->resume, "Keep the results already in the output folder");
  sub->add_flag("-q,--quiet", opts->quiet, "No progress bar and no summary line");
  CLI::App* merge = sub->add_subcommand(
      "merge", "Join the output folders of shards (or of MPI and resumed runs) into one");
  merge->add_option("dirs", merge_opts->dirs, "Output folders of the same experiment")->required();
  merge->add_option("-o,--out", merge_opts->out, "Folder for the joined output")->required();
  merge->add_flag("-q,--quiet", merge_opts->quiet, "No summary line");
  merge->callback([merge_opts] { set_exit_code(merge_experiments(*merge_opts)); });
  sub->callback([opts, merge, sub] {
    if (merge->parsed() || !sub->get_subcommands().empty()) return;  // merge, balking, ...
    if (opts->file.empty()) {
      report_error("experiment: give an experiment FILE (or `flotilla experiment merge DIR...`)");
      set_exit_code(exit_status::kBadInput);
      return;
    }
    set_exit_code(run_experiment(*opts));
  });
});

}  // namespace
}  // namespace flotilla::cli
