// tfwb bench preint: pre-integration tables' build time and error against the reference, per
// method, table size and TF (smooth, spike, opaque), and the local update after a 10-bin edit.
// A measurement, not a test (docs/preintegration.md, bench/RESULTS.md).
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/parallel.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/preintegration/preintegration_update.h"
#include "classify/tf/tf_builders.h"

namespace tfwb::app {
namespace {

struct BenchPreintArgs {
  std::string sizes = "256,1024";
  std::string tfs = "smooth,spike,opaque,smooth-indirect";
  int repeats = 20;
  double step = 1.0;        // slab length in l0 (l0 = 1 mm)
  int error_grid = 32;      // entries compared with the reference: a grid of this many nodes per axis
  int reference_max = 64;   // the reference table itself is built and timed up to this N
  int threads = 1;
  std::string csv;
};

struct Row {
  std::string kind, tf;  // kind: build or update
  std::size_t n = 0;
  std::string method;
  std::optional<double> median_ms, min_ms, cpu_ms, max_abs, mean_abs;  // cpu_ms: median thread CPU time
  int repeats = 0;
};

Row make_row(const char* kind, const std::string& tf, std::size_t n, const char* method) {
  Row r;
  r.kind = kind;
  r.tf = tf;
  r.n = n;
  r.method = method;
  return r;
}

const char* method_name(PreintegrationMethod m) {
  return m == PreintegrationMethod::Exact ? "exact" : m == PreintegrationMethod::Approximate ? "approx" : "reference";
}

// Grey indirect attenuation of half the opacity, as the default TF has (tf_builders.h).
void set_indirect(TfSample& e) { e.indirect = {0.5f * e.alpha, 0.5f * e.alpha, 0.5f * e.alpha}; }

// The TFs measured, at n nodes, l0 = 1: smooth (a sine bump of opacity, colour map across),
// spike (transparent but for one node of opacity 0.95), opaque (a step to opacity 1 at s = 0.3)
// and smooth-indirect (smooth with indirect channels, which the tables then carry too).
TfTable1D bench_tf(const std::string& name, std::size_t n) {
  if (name == "smooth" || name == "smooth-indirect")
    return sampled_tf(n, 1.0, [&](double s) {
      TfSample e;
      e.alpha = static_cast<float>(0.3 * std::pow(std::sin(std::numbers::pi * s), 2));
      e.color = perceptual_color(s);
      if (name == "smooth-indirect") set_indirect(e);
      return e;
    });
  if (name == "spike") {
    TfTable1D tf = sampled_tf(n, 1.0, [](double s) {
      TfSample e;
      e.color = perceptual_color(s);
      return e;
    });
    tf.entries[n / 2].alpha = 0.95f;
    tf.entries[n / 2].color = {1.0f, 0.5f, 0.2f};
    return tf;
  }
  if (name == "opaque")
    return sampled_tf(n, 1.0, [](double s) {
      TfSample e;
      e.alpha = s < 0.3 ? 0.0f : 1.0f;
      e.color = perceptual_color(s);
      return e;
    });
  throw Error("", "--tfs", "--tfs takes smooth, spike, opaque and smooth-indirect, got '" + name + "'");
}

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// CPU time of the calling thread: what one core spent, whatever else the machine ran.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

struct Times {
  std::vector<double> wall, cpu;
};

template <class F>
Times timed(int repeats, F&& f) {
  Times times;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = thread_cpu_ms();
    f();
    times.cpu.push_back(thread_cpu_ms() - cpu_start);
    times.wall.push_back(ms_since(start));
  }
  return times;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Wall times; the thread's CPU time only where the build ran on this thread alone.
void set_times(Row& row, const Times& times, bool one_thread) {
  row.repeats = static_cast<int>(times.wall.size());
  row.min_ms = *std::min_element(times.wall.begin(), times.wall.end());
  row.median_ms = median(times.wall);
  if (one_thread) row.cpu_ms = median(times.cpu);
}

// The compared entries: nodes i_j = round(j (n - 1) / (g - 1)) on both axes (every node when n <= g).
struct Truth {
  std::vector<std::size_t> nodes;
  std::vector<float> rgba;  // the reference's, for nodes[f] + nodes.size() * nodes[b]
};

Truth reference_truth(const TfTable1D& tf, double length, int grid) {
  Truth t;
  const std::size_t n = tf.size(), g = std::min<std::size_t>(n, static_cast<std::size_t>(grid));
  for (std::size_t j = 0; j < g; ++j)
    t.nodes.push_back(static_cast<std::size_t>(std::lround(static_cast<double>(j) * static_cast<double>(n - 1) / static_cast<double>(g - 1))));
  t.rgba.resize(4 * g * g);
  worker_limit() = 0;  // the truth on every core: it is not what is timed
  parallel_for(0, g * g, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t k = lo; k < hi; ++k) {
      const auto v = reference_table_entry(tf, t.nodes[k % g], t.nodes[k / g], length);
      std::copy(v.begin(), v.end(), &t.rgba[4 * k]);
    }
  });
  return t;
}

void set_errors(Row& row, const PreintegrationTable& table, const Truth& truth) {
  const std::size_t g = truth.nodes.size();
  double max_abs = 0.0, sum = 0.0;
  for (std::size_t k = 0; k < g * g; ++k) {
    const float* e = &table.rgba[4 * table.index(truth.nodes[k % g], truth.nodes[k / g])];
    for (int c = 0; c < 4; ++c) {
      const double d = std::abs(static_cast<double>(e[c]) - truth.rgba[4 * k + c]);
      max_abs = std::max(max_abs, d);
      sum += d;
    }
  }
  row.max_abs = max_abs;
  row.mean_abs = sum / static_cast<double>(4 * g * g);
}

// The 10-bin edit: nodes c+1 .. c+9 about the middle change opacity (and the indirect channels
// with it, where the TF has them), so bins c .. c+9 change.
Row local_update(const std::string& tf, std::size_t n, PreintegrationMethod method, double length, int repeats,
                 bool one_thread) {
  const TfTable1D before = bench_tf(tf, n);
  TfTable1D after = before;
  const std::size_t c = n / 2 - 5;  // n >= 16
  for (std::size_t j = 1; j <= 9; ++j) {
    TfSample& e = after.entries[c + j];
    e.alpha = 0.5f * e.alpha + 0.2f;
    if (tf == "smooth-indirect") set_indirect(e);
  }
  PreintegrationCache cache;
  cache.table(before, length, method);
  cache.table(after, length, method);  // the first update fills the slabs it keeps
  bool flip = false;
  Row row = make_row("update", tf, n, method_name(method));
  set_times(row,
            timed(repeats,
                  [&] {
                    cache.table(flip ? after : before, length, method);
                    flip = !flip;
                  }),
            one_thread);
  return row;
}

std::string cell(const std::optional<double>& v, const char* format) {
  if (!v) return "-";
  char text[32];
  std::snprintf(text, sizeof text, format, *v);
  return text;
}

void print_row(const Row& r) {
  std::printf("%-7s %-15s %5zu %-9s %10s %10s %10s %10s %10s\n", r.kind.c_str(), r.tf.c_str(), r.n, r.method.c_str(),
              cell(r.median_ms, "%.3f").c_str(), cell(r.min_ms, "%.3f").c_str(), cell(r.cpu_ms, "%.3f").c_str(),
              cell(r.max_abs, "%.3g").c_str(), cell(r.mean_abs, "%.3g").c_str());
  std::fflush(stdout);
}

std::string rows_csv(const std::vector<Row>& rows) {
  std::string out = "kind,tf,n,method,median_ms,min_ms,cpu_median_ms,max_abs_error,mean_abs_error,repeats\n";
  const auto v = [](const std::optional<double>& x) { return x ? cell(x, "%.9g") : std::string(); };
  for (const Row& r : rows)
    out += r.kind + "," + r.tf + "," + std::to_string(r.n) + "," + r.method + "," + v(r.median_ms) + "," + v(r.min_ms) +
           "," + v(r.cpu_ms) + "," + v(r.max_abs) + "," + v(r.mean_abs) + "," + std::to_string(r.repeats) + "\n";
  return out;
}

std::vector<std::size_t> parse_sizes(const std::string& text) {
  std::vector<std::size_t> sizes;
  for (const double v : parse_positive_numbers(text, "--sizes")) {
    if (v != std::floor(v) || v < 16 || v > 4096)
      throw Error("", "--sizes", "--sizes takes whole table sizes from 16 to 4096, got " + cell(v, "%g"));
    sizes.push_back(static_cast<std::size_t>(v));
  }
  return sizes;
}

void check_args(const BenchPreintArgs& a) {
  if (a.repeats < 1) throw Error("", "--repeats", "--repeats must be at least 1");
  if (!(std::isfinite(a.step) && a.step > 0.0 && a.step <= 1e6)) throw Error("", "--step", "--step must be in (0, 1e6] l0");
  if (a.error_grid < 2) throw Error("", "--error-grid", "--error-grid must be at least 2 nodes");
  if (a.threads < 0) throw Error("", "--threads", "--threads must be 0 (every core) or more");
  if (a.reference_max < 0) throw Error("", "--reference-max", "--reference-max must be 0 (never) or more nodes");
}

// Every core again once the bench ends, however it ends.
struct WorkerLimitReset {
  ~WorkerLimitReset() { worker_limit() = 0; }
};

void run_bench_preint(const BenchPreintArgs& a) {
  check_args(a);
  const WorkerLimitReset reset;
  const std::vector<std::size_t> sizes = parse_sizes(a.sizes);
  const std::vector<std::string> tfs = split_list(a.tfs, "--tfs");
  for (const std::string& name : tfs) bench_tf(name, 16);  // an unknown name fails before any work
  if (!a.csv.empty()) check_output_paths({{"--csv", a.csv}});
  std::cout << "tfwb bench preint: slab " << a.step << " l0, median and min of " << a.repeats << " builds on "
            << (a.threads == 0 ? std::string("every core") : std::to_string(a.threads) + " thread(s)")
            << "; errors over premultiplied RGBA at " << a.error_grid << " x " << a.error_grid
            << " entries against the reference\n"
            << "kind    tf                  N method    median_ms     min_ms     cpu_ms    max_abs   mean_abs\n";
  std::vector<Row> rows;
  const auto keep = [&](const Row& r) {
    print_row(r);
    rows.push_back(r);
  };
  for (const std::string& name : tfs)
    for (const std::size_t n : sizes) {
      const TfTable1D tf = bench_tf(name, n);
      const Truth truth = reference_truth(tf, a.step, a.error_grid);
      worker_limit() = static_cast<unsigned>(a.threads);
      for (const PreintegrationMethod m :
           {PreintegrationMethod::Exact, PreintegrationMethod::Approximate, PreintegrationMethod::Reference}) {
        Row row = make_row("build", name, n, method_name(m));
        const bool built = m != PreintegrationMethod::Reference || n <= static_cast<std::size_t>(a.reference_max);
        if (built) {
          PreintegrationTable table = build_preintegration_table(tf, a.step, m);
          set_errors(row, table, truth);
          const int repeats = m == PreintegrationMethod::Reference ? std::min(a.repeats, 3) : a.repeats;
          set_times(row, timed(repeats, [&] { table = build_preintegration_table(tf, a.step, m); }), a.threads == 1);
        }
        keep(row);
      }
    }
  worker_limit() = static_cast<unsigned>(a.threads);
  for (const std::string& name : tfs) {
    if (name != "smooth" && name != "smooth-indirect") continue;
    for (const std::size_t n : sizes)
      for (const PreintegrationMethod m : {PreintegrationMethod::Exact, PreintegrationMethod::Approximate})
        keep(local_update(name, n, m, a.step, a.repeats, a.threads == 1));
  }
  if (!a.csv.empty()) {
    write_file_atomic(a.csv, rows_csv(rows));
    std::cout << "wrote " << a.csv << "\n";
  }
}

}  // namespace

void add_bench_preint_command(CLI::App& bench) {
  auto a = std::make_shared<BenchPreintArgs>();
  auto* cmd = bench.add_subcommand("preint", "Pre-integration tables: build time and error against the reference per "
                                             "method, size and TF; local update after a 10-bin edit");
  cmd->add_option("--sizes", a->sizes, "Table sizes N, comma-separated (16 to 4096)")->capture_default_str();
  cmd->add_option("--tfs", a->tfs, "TFs: smooth, spike, opaque (comma-separated)")->capture_default_str();
  cmd->add_option("--repeats", a->repeats, "Builds (and updates) timed per row; median and min reported")
      ->capture_default_str();
  cmd->add_option("--step", a->step, "Slab length D in units of l0 (l0 = 1 mm)")->capture_default_str();
  cmd->add_option("--error-grid", a->error_grid, "Entries compared with the reference: this many nodes per axis")
      ->capture_default_str();
  cmd->add_option("--reference-max", a->reference_max,
                  "Largest N whose whole reference table is built and timed (3 builds at most: it is O(N^3))")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "Threads per build (0: every core)")->capture_default_str();
  cmd->add_option("--csv", a->csv, "Also write the rows as CSV");
  cmd->callback([a] { run_bench_preint(*a); });
}

}  // namespace tfwb::app
