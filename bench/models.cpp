// bench/models: the renderer on models built the way libfive and Fidget
// users build them, by min and max of primitives (issue 22): unions of N
// balls (N = 1, 8, 64, 512, seeded), Fidget's colonnade.vm and bear.vm, and
// two models of ours that mix min, max and smooth parts. Each is one text in
// Fidget's .vm format, read by rangecast::parse_vm and rendered as
// `rangecast-render --model model.vm --box -1,1` renders it (the same
// camera, the renderer's defaults); with --peer, Fidget (bench/peers/fidget)
// renders the same text over the same box, in a process of its own. Prints
// medians, evaluations per pixel, hits, and the issue's targets as verdicts.
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <rangecast/expression.hpp>
#include <rangecast/raycast.hpp>

#include "equation_render.hpp" // examples/: --equation's camera and ray casters
#include "machine.hpp"
#include "measure.hpp"

#ifndef RANGECAST_MODELS_DIR
#define RANGECAST_MODELS_DIR "models"
#endif
#ifndef RANGECAST_BENCH_MODELS_WORK
#define RANGECAST_BENCH_MODELS_WORK "."
#endif

namespace fs = std::filesystem;
using namespace rangecast;
using bench::format;
using bench::median;

namespace {

/// A bad input or a failed peer: one line on stderr, exit status 2.
struct bench_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Fidget's .vm text, written one SSA line at a time: each call appends the
/// line `id op operands...` and returns its id, so that C++ code composes
/// models as it would compose numbers. Constants are written in shortest
/// round-trip form: parse_vm reads them back as the same doubles (Fidget
/// rounds them to f32, as it does every constant).
class vm_writer {
public:
  explicit vm_writer(const std::string& comment) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);)
      text_ += "# " + line + '\n';
    x_ = line("var-x", {}), y_ = line("var-y", {}), z_ = line("var-z", {});
  }
  const std::string& text() const noexcept { return text_; }

  const std::string& x() const noexcept { return x_; }
  const std::string& y() const noexcept { return y_; }
  const std::string& z() const noexcept { return z_; }
  std::string c(double value) {
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof digits, value).ptr;
    return line("const", {std::string(digits, end)});
  }
  std::string add(const std::string& a, const std::string& b) { return line("add", {a, b}); }
  std::string sub(const std::string& a, const std::string& b) { return line("sub", {a, b}); }
  std::string mul(const std::string& a, const std::string& b) { return line("mul", {a, b}); }
  std::string div(const std::string& a, const std::string& b) { return line("div", {a, b}); }
  std::string min(const std::string& a, const std::string& b) { return line("min", {a, b}); }
  std::string max(const std::string& a, const std::string& b) { return line("max", {a, b}); }
  std::string neg(const std::string& a) { return line("neg", {a}); }
  std::string square(const std::string& a) { return line("square", {a}); }
  std::string sqrt(const std::string& a) { return line("sqrt", {a}); }
  std::string abs(const std::string& a) { return line("abs", {a}); }
  std::string sin(const std::string& a) { return line("sin", {a}); }
  std::string cos(const std::string& a) { return line("cos", {a}); }

  // Shapes, as signed distances (or bounds of them) in the usual SDF idiom.
  std::string length(const std::string& a, const std::string& b) {
    return sqrt(add(square(a), square(b)));
  }
  std::string length(const std::string& a, const std::string& b, const std::string& d) {
    return sqrt(add(add(square(a), square(b)), square(d)));
  }
  std::string ball(double cx, double cy, double cz, double r) {
    return sub(length(sub(x_, c(cx)), sub(y_, c(cy)), sub(z_, c(cz))), c(r));
  }
  /// The union of parts as a balanced tree of min: what a union of a list
  /// becomes in a modelling library, log N deep rather than N.
  std::string union_of(std::vector<std::string> parts) {
    while (parts.size() > 1) {
      std::vector<std::string> next;
      for (std::size_t k = 0; k + 1 < parts.size(); k += 2)
        next.push_back(min(parts[k], parts[k + 1]));
      if (parts.size() % 2) next.push_back(parts.back());
      parts = std::move(next);
    }
    return parts.front();
  }
  /// The polynomial smooth minimum of radius k (Inigo Quilez's smin):
  /// min(a, b) - k/4 * max(1 - |a - b|/k, 0)^2, a fillet where a and b meet.
  std::string smooth_min(const std::string& a, const std::string& b, double k) {
    const std::string h = max(sub(c(1), div(abs(sub(a, b)), c(k))), c(0));
    return sub(min(a, b), mul(c(k / 4), square(h)));
  }

private:
  std::string line(const char* op, std::initializer_list<std::string> operands) {
    char id[16];
    std::snprintf(id, sizeof id, "_%x", next_++); // Fidget's own ids: _0, _1, ..., _1a
    text_ += id;
    text_ += ' ';
    text_ += op;
    for (const std::string& o : operands)
      text_ += ' ' + o;
    text_ += '\n';
    return id;
  }

  std::string text_, x_, y_, z_;
  unsigned next_ = 0;
};

/// The union of n = k^3 balls of radius 0.5 / k, centred uniformly in
/// [-0.75, 0.75]^3 from a fixed seed. The mapping from mt19937's words
/// (which the standard fixes) is ours, not a std:: distribution's (which
/// the standard leaves to the library): the same balls everywhere. Centres
/// lie on a grid of 1/1024, exact in decimal, double and f32.
std::string balls(int k) {
  const int n = k * k * k;
  vm_writer w("A union (min) of " + std::to_string(n) + (n == 1 ? " ball" : " balls") +
              " of radius 0.5/" + std::to_string(k) +
              ", centres uniform in [-0.75, 0.75]^3\n(bench/models: mt19937, seed 22)");
  std::mt19937 words(22);
  const auto centre = [&] {
    const std::uint64_t step = (std::uint64_t(words()) * 1537) >> 32; // 0..1536
    return (double(step) - 768) / 1024;
  };
  std::vector<std::string> parts;
  for (int b = 0; b < n; ++b) {
    const double cx = centre(), cy = centre(), cz = centre();
    parts.push_back(w.ball(cx, cy, cz, 0.5 / k));
  }
  w.union_of(std::move(parts));
  return w.text();
}

/// CSG: a rounded box drilled through along x and y and by four holes along
/// z, with a torus around it joined by a smooth union (a fillet).
std::string bracket() {
  vm_writer w("bracket (bench/models, rangecast's own, MIT): a rounded box drilled along\n"
              "x, y and by four holes along z, a torus around it joined by a smooth union");
  const std::string &x = w.x(), &y = w.y(), &z = w.z();
  // The rounded box, half sides (0.6, 0.6, 0.35), edges of radius 0.1:
  // |max(q, 0)| + min(max(qx, qy, qz), 0) - 0.1, q = |p| - (half - 0.1).
  const std::string qx = w.sub(w.abs(x), w.c(0.5)), qy = w.sub(w.abs(y), w.c(0.5)),
                    qz = w.sub(w.abs(z), w.c(0.25));
  const std::string zero = w.c(0);
  const std::string outside = w.length(w.max(qx, zero), w.max(qy, zero), w.max(qz, zero));
  const std::string inside = w.min(w.max(qx, w.max(qy, qz)), zero);
  std::string part = w.sub(w.add(outside, inside), w.c(0.1));
  // Drilled: the box minus cylinders, max(box, r - |axis distance|).
  part = w.max(part, w.sub(w.c(0.2), w.length(y, z)));
  part = w.max(part, w.sub(w.c(0.2), w.length(x, z)));
  std::vector<std::string> holes;
  for (const double hx : {-0.35, 0.35})
    for (const double hy : {-0.35, 0.35})
      holes.push_back(w.sub(w.length(w.sub(x, w.c(hx)), w.sub(y, w.c(hy))), w.c(0.08)));
  part = w.max(part, w.neg(w.union_of(std::move(holes))));
  // The torus in the plane z = 0, radii 0.75 and 0.1, through the box's sides.
  const std::string torus = w.sub(w.length(w.sub(w.length(x, y), w.c(0.75)), z), w.c(0.1));
  w.smooth_min(part, torus, 0.1);
  return w.text();
}

/// Smooth parts: a gyroid sheet clipped by a ball, smoothly joined to a
/// solid core ball, an octant cut away to show the inside.
std::string gyroid_ball() {
  vm_writer w("gyroid ball (bench/models, rangecast's own, MIT): a gyroid sheet clipped by\n"
              "a ball, joined to a core ball by a smooth union, an octant cut away");
  const std::string &x = w.x(), &y = w.y(), &z = w.z();
  const std::string f = w.c(10); // 10 radians a unit: about 3 periods across the box
  const std::string sx = w.mul(x, f), sy = w.mul(y, f), sz = w.mul(z, f);
  const std::string g = w.add(w.add(w.mul(w.sin(sx), w.cos(sy)), w.mul(w.sin(sy), w.cos(sz))),
                              w.mul(w.sin(sz), w.cos(sx)));
  // |g| / 10 is about the distance to g = 0 near it; the sheet is 0.06 thick.
  const std::string sheet = w.sub(w.div(w.abs(g), f), w.c(0.03));
  const std::string clipped = w.max(sheet, w.ball(0, 0, 0, 0.85));
  const std::string shape = w.smooth_min(clipped, w.ball(0, 0, 0, 0.3), 0.15);
  // The octant x > 0, y < 0, z > 0 that the camera (from +x, -y, +z) looks
  // into cut away: max(shape, -octant), the octant's bound being
  // -min(x, -y, z).
  w.max(shape, w.min(w.min(x, w.neg(y)), z));
  return w.text();
}

struct model {
  std::string name, title;
  std::function<std::string()> generate; ///< the .vm text; empty for a file of --models-dir
};

const std::vector<model> models = {
    {"balls-1", "union of 1 ball", [] { return balls(1); }},
    {"balls-8", "union of 8 balls", [] { return balls(2); }},
    {"balls-64", "union of 64 balls", [] { return balls(4); }},
    {"balls-512", "union of 512 balls", [] { return balls(8); }},
    {"colonnade", "Fidget's colonnade.vm", {}},
    {"bear", "Fidget's bear.vm", {}},
    {"bracket", "bracket (CSG, smooth union)", bracket},
    {"gyroid-ball", "gyroid ball (sin/cos, smooth union)", gyroid_ball},
};

std::string read_file(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw bench_error("'" + path.string() +
                      "': " + (fs::exists(path, ec) ? "not a regular file" : "no such file") +
                      " (--models-dir sets where colonnade.vm and bear.vm are)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw bench_error("'" + path.string() + "': cannot read it");
  return text.str();
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out.flush()) throw bench_error("cannot write '" + path.string() + "'");
}

/// A word for sh -c: single-quoted, any ' inside spelled '\''.
std::string shell_quoted(const std::string& word) {
  std::string quoted = "'";
  for (const char ch : word)
    quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return quoted + "'";
}

struct timing {
  double median_ms = 0, min_ms = 0, max_ms = 0;
  int reps = 0;
  std::size_t hits = 0;
};

timing summarise(const std::vector<double>& ms) {
  timing t;
  t.median_ms = median(ms);
  t.min_ms = *std::min_element(ms.begin(), ms.end());
  t.max_ms = *std::max_element(ms.begin(), ms.end());
  t.reps = int(ms.size());
  return t;
}

/// Runs the peer on one model file with one evaluator: its own medians.
/// header receives Fidget's version and rustc's, from the peer's first line.
timing run_peer(const std::string& peer, const fs::path& file, const char* evaluator, int size,
                unsigned threads, int reps, int warmup, std::string& header) {
  const std::string command = shell_quoted(peer) + " --model " + shell_quoted(file.string()) +
                              " --evaluator " + evaluator + " --size " + std::to_string(size) +
                              " --threads " + std::to_string(threads) + " --reps " +
                              std::to_string(reps) + " --warmup " + std::to_string(warmup);
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw bench_error("cannot run the peer: " + command);
  std::optional<timing> found;
  char buffer[1024];
  while (std::fgets(buffer, sizeof buffer, pipe)) {
    std::istringstream words(buffer);
    std::string word;
    words >> word;
    if (word == "#") { // "# fidget-peer: fidget 0.5.1, vm, ...; rustc ...; warmup W reps R"
      std::string line;
      std::getline(words >> std::ws, line);
      const auto version = line.find("fidget "), comma = line.find(','),
                 rustc = line.find("; rustc");
      if (version != std::string::npos && comma != std::string::npos && rustc != std::string::npos)
        header = line.substr(version, comma - version) + ", " +
                 line.substr(rustc + 2, line.find(';', rustc + 2) - rustc - 2);
    }
    if (word != "fidget") continue;
    // fidget <evaluator> <name> size N threads T median_ms M min_ms A max_ms B hits H ...
    std::map<std::string, std::string> fields;
    std::string key, value;
    words >> word >> word;
    while (words >> key >> value)
      fields[key] = value;
    timing t;
    try {
      t.median_ms = std::stod(fields.at("median_ms"));
      t.min_ms = std::stod(fields.at("min_ms"));
      t.max_ms = std::stod(fields.at("max_ms"));
      t.hits = std::stoul(fields.at("hits"));
    } catch (const std::exception&) {
      continue; // not a timing line after all: the check below reports it
    }
    t.reps = reps;
    found = t;
  }
  const int status = pclose(pipe);
  if (status != 0 || !found)
    throw bench_error("the peer failed on " + file.string() + " (" + evaluator + ", " +
                      (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                         : std::string("killed")) +
                      (found ? ")" : ", no timing line)") + ": " + command);
  return *found;
}

struct row {
  const model* m;
  std::size_t ops = 0;
  arithmetic arith = arithmetic::raa;      ///< what -a auto picks for the model
  arithmetic other_arith = arithmetic::ia; ///< the other of ia and raa
  timing ours;
  timing other; ///< in other_arith, rendered in the same rounds
  double evals_per_px = 0, instructions_per_px = 0;
  std::optional<timing> jit, vm;

  /// Fidget's faster evaluator here: its name and time.
  std::pair<const char*, double> fidget_best() const {
    return jit->median_ms <= vm->median_ms ? std::pair{"JIT", jit->median_ms}
                                           : std::pair{"VM", vm->median_ms};
  }
};

std::string renders(int n) { return std::to_string(n) + (n == 1 ? " render" : " renders"); }

std::string ms_text(double ms) { return format(ms >= 100 ? "%.0f" : "%.1f", ms); }

/// One target of the issue, with the numbers that decide it.
std::string verdict(bool met, const std::string& numbers) {
  return std::string(met ? "**met**" : "**not met**") + " (" + numbers + ")";
}

std::string verdicts(const std::vector<row>& rows, bool peer) {
  const auto find = [&](const char* name) -> const row* {
    for (const row& r : rows)
      if (r.m->name == name) return &r;
    return nullptr;
  };
  const char* unmeasured = "not measured: the model was not run";
  const char* no_peer = "not measured: no --peer";
  std::ostringstream out;
  out << "**Targets** (issue 22), this run:\n\n";
  const row *b8 = find("balls-8"), *b512 = find("balls-512");
  out << "- union of 512 balls no slower than Fidget's JIT: ";
  if (!b512)
    out << unmeasured;
  else if (!peer)
    out << no_peer;
  else
    out << verdict(b512->ours.median_ms <= b512->jit->median_ms,
                   ms_text(b512->ours.median_ms) + " ms against " + ms_text(b512->jit->median_ms) +
                       " ms, " + format("%.2fx", b512->ours.median_ms / b512->jit->median_ms));
  out << "\n- time at 512 balls at most 5x the time at 8: ";
  if (!b8 || !b512)
    out << unmeasured;
  else {
    const double ratio = b512->ours.median_ms / b8->ours.median_ms;
    out << verdict(ratio <= 5, ms_text(b512->ours.median_ms) + " ms / " +
                                   ms_text(b8->ours.median_ms) + " ms = " + format("%.1fx", ratio));
  }
  for (const char* name : {"colonnade", "bear"}) {
    out << "\n- " << name << " no slower than Fidget's faster evaluator: ";
    const row* r = find(name);
    if (!r)
      out << unmeasured;
    else if (!peer)
      out << no_peer;
    else {
      const auto [evaluator, best] = r->fidget_best();
      out << verdict(r->ours.median_ms <= best, ms_text(r->ours.median_ms) + " ms against " +
                                                    ms_text(best) + " ms (" + evaluator + "), " +
                                                    format("%.2fx", r->ours.median_ms / best));
    }
  }
  std::size_t faster = 0;
  std::string slower;
  for (const row& r : rows) {
    if (r.ours.median_ms <= r.other.median_ms)
      ++faster;
    else
      slower += std::string(slower.empty() ? " (not on " : ", ") + r.m->name;
  }
  out << "\n- `-a auto` picks the faster of ia and raa: "
      << verdict(faster == rows.size(), "on " + std::to_string(faster) + " of " +
                                            std::to_string(rows.size()) + " models" +
                                            (slower.empty() ? "" : slower + ")"));
  out << '\n';
  return out.str();
}

int run(int argc, char** argv) {
  CLI::App app{"Times the renderer on models built of min and max (issue 22): unions of N balls, "
               "Fidget's colonnade and bear, two models of ours; optionally beside Fidget on "
               "the same .vm text.",
               "models"};
  int size = 512, reps = 5, warmup = 1;
  unsigned threads = 2;
  double jit_cap_ms = 2000;
  std::string peer, markdown_path, csv_path;
  std::string models_dir = RANGECAST_MODELS_DIR, work_dir = RANGECAST_BENCH_MODELS_WORK;
  std::vector<std::string> names;
  for (const model& m : models)
    names.push_back(m.name);
  std::vector<std::string> chosen = names;
  bool no_shrink = false;
  app.add_option("--size", size, "Image side in pixels (Fidget: voxels per axis, at least 8)")
      ->check(CLI::Range(8, 8192))
      ->capture_default_str();
  app.add_option("--reps", reps, "Timed renders per model and renderer; medians are kept")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--warmup", warmup, "Untimed renders before them")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_option("-j,--threads", threads, "Render threads (ours and Fidget's)")
      ->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  app.add_option("--models", chosen, "The models to run, in the order given")
      ->check(CLI::IsMember(names))
      ->capture_default_str();
  app.add_option("--models-dir", models_dir, "Where colonnade.vm and bear.vm are")
      ->capture_default_str();
  app.add_option("--work-dir", work_dir, "Where the generated models' .vm files are written")
      ->capture_default_str();
  app.add_option("--peer", peer,
                 "Fidget's peer binary (bench/peers/fidget): renders each model with its VM, "
                 "then its JIT, in a process of its own");
  app.add_option("--jit-cap-ms", jit_cap_ms,
                 "Fidget's JIT renders a model once first; if that takes longer than this, it "
                 "is the JIT's time there (the JIT takes about 20 s a render on bear)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--no-shrink", no_shrink,
               "Run the whole tape everywhere, not the tape shrunk per region, as "
               "rangecast-render --no-shrink does (the same roots; for comparison)");
  app.add_option("--markdown", markdown_path, "Also write the table and verdicts as markdown");
  app.add_option("--csv", csv_path, "Also write every timing as CSV");
  CLI11_PARSE(app, argc, argv);

  if (!peer.empty()) {
    std::error_code ec;
    if (!fs::is_regular_file(peer, ec))
      throw bench_error("--peer '" + peer +
                        "': " + (fs::exists(peer, ec) ? "not a regular file" : "no such file") +
                        " (cargo build --release in bench/peers/fidget builds it)");
    if (access(peer.c_str(), X_OK) != 0) throw bench_error("--peer '" + peer + "': not executable");
  }
  fs::create_directories(work_dir);

  // Every model written or read, and parsed, before any render: a bad
  // file stops the run before it has cost anything.
  struct input {
    const model* m;
    fs::path file; ///< what the peer reads
    expression h;
  };
  std::vector<input> inputs;
  for (const std::string& name : chosen) {
    const model& m =
        *std::find_if(models.begin(), models.end(), [&](const model& k) { return k.name == name; });
    fs::path file;
    std::string text;
    if (m.generate) {
      text = m.generate();
      file = fs::path(work_dir) / (m.name + ".vm");
      write_file(file, text); // the text parse_vm reads, for Fidget
    } else {
      file = fs::path(models_dir) / (m.name + ".vm");
      text = read_file(file);
    }
    try {
      inputs.push_back({&m, file, parse_vm(text)});
    } catch (const parse_error& e) {
      throw bench_error(file.string() + ": " + e.what());
    }
  }

  bench::print_machine(threads);
  // `rangecast-render --equation @FILE --box -1,1`: the box, its camera and
  // the renderer's defaults.
  const box cube{glm::dvec3(-1.0), glm::dvec3(1.0)};
  const scene view =
      examples::framing(cube, 1.0, examples::default_fov, std::nullopt, std::nullopt);
  render_options o;
  o.width = o.height = size;
  o.threads = threads;
  o.shrink_tapes = !no_shrink;

  std::vector<row> rows;
  std::string peer_header;
  for (const input& in : inputs) {
    const arithmetic suited = suited_arithmetic(in.h.as_tape());
    row r{in.m,
          in.h.operations(),
          suited,
          suited == arithmetic::ia ? arithmetic::raa : arithmetic::ia,
          {},
          {},
          0,
          0,
          std::nullopt,
          std::nullopt};
    render_options model_options = o, other_options = o;
    model_options.arith = r.arith;
    other_options.arith = r.other_arith;
    std::vector<double> ms, other_ms;
    frame f;
    for (int k = -warmup; k < reps; ++k) {
      f = examples::render_equation(in.h, view, model_options);
      if (k >= 0) ms.push_back(f.totals.seconds * 1e3);
      const frame g = examples::render_equation(in.h, view, other_options);
      if (k >= 0) other_ms.push_back(g.totals.seconds * 1e3);
    }
    r.ours = summarise(ms);
    r.other = summarise(other_ms);
    r.ours.hits = f.totals.hits;
    r.evals_per_px = double(f.totals.inclusion_evaluations()) / double(f.totals.pixels);
    r.instructions_per_px = double(f.totals.instructions) / double(f.totals.pixels);
    std::cerr << "models: " << in.m->title << " (" << r.ops << " ops): rangecast "
              << ms_text(r.ours.median_ms) << " ms" << std::endl;
    if (!peer.empty()) {
      r.vm = run_peer(peer, in.file, "vm", size, threads, reps, warmup, peer_header);
      r.jit = run_peer(peer, in.file, "jit", size, threads, 1, 0, peer_header);
      if (r.jit->median_ms <= jit_cap_ms)
        r.jit = run_peer(peer, in.file, "jit", size, threads, reps, warmup, peer_header);
      std::cerr << "models: " << in.m->title << ": Fidget VM " << ms_text(r.vm->median_ms)
                << " ms, JIT " << ms_text(r.jit->median_ms) << " ms" << std::endl;
    }
    rows.push_back(std::move(r));
  }

  std::ostringstream md;
  md << "`bench/models`: " << size << "x" << size << ", " << threads
     << " threads, the box [-1, 1]^3 seen by `rangecast-render --model model.vm --box -1,1` "
        "with its defaults (the arithmetic `-a auto` picks for the model, beams, "
     << (no_shrink ? "but the whole tape everywhere (--no-shrink)" : "tapes shrunk per region")
     << ", verification, outward rounding); medians of " << renders(reps) << " after "
     << renders(warmup) << " of warm-up";
  if (!peer.empty())
    md << ". Fidget 0.5.1 (`bench/peers/fidget --model`) renders the same .vm text after ours, "
          "in a process of its own: its VM, then its JIT, each as many renders, but where one "
          "JIT render takes over "
       << ms_text(jit_cap_ms) << " ms that one render is the JIT's time";
  md << ".\n\n| model | ops | arithmetic | rangecast ms | the other arithmetic ms | min - max ms | "
        "evaluations / px | instructions / px "
        "| hits |"
     << (peer.empty() ? "" : " Fidget JIT ms | Fidget VM ms | ours / Fidget's best |")
     << "\n|---|---:|---|---:|---:|---:|---:|---:|---:|" << (peer.empty() ? "" : "---:|---:|---:|")
     << '\n';
  for (const row& r : rows) {
    md << "| " << r.m->title << " | " << r.ops << " | " << to_string(r.arith) << " | "
       << ms_text(r.ours.median_ms) << " | " << to_string(r.other_arith) << ' '
       << ms_text(r.other.median_ms) << " | " << ms_text(r.ours.min_ms) << " - "
       << ms_text(r.ours.max_ms) << " | " << format("%.2f", r.evals_per_px) << " | "
       << format("%.0f", r.instructions_per_px) << " | " << r.ours.hits << " |";
    if (!peer.empty())
      md << ' ' << ms_text(r.jit->median_ms) << (r.jit->reps == 1 && reps > 1 ? " (1 render)" : "")
         << " | " << ms_text(r.vm->median_ms) << " | "
         << format("%.2f", r.ours.median_ms / r.fidget_best().second) << " |";
    md << '\n';
  }
  md << "\nops: the tape's operations (`expression::operations()`, after parse_vm's folding and "
        "sharing). Arithmetic: ia where the model has sin or cos or at least "
     << ia_from_choices
     << " min and max, else raa (`suited_arithmetic` in raycast.hpp). Hits: pixels with a "
        "surface, of "
     << size * size
     << ". What each side computes: ours, perspective rays from the Table 1 views' direction "
        "(z up), the first root of h along each to the tolerance, proven where it can be; "
        "Fidget, the orthographic depth of a voxel grid of the same box seen along its -z (y "
        "up: another view of the model), f32, the first voxel with h < 0.\n\n"
     << verdicts(rows, !peer.empty()) << "\nmachine: " << bench::cpu_model()
     << "; compiler: " << bench::compiler() << "; flags: " << RANGECAST_BUILD_FLAGS;
  if (!peer_header.empty()) md << "; peer: " << peer_header;
  md << '\n';
  std::cout << '\n' << md.str();
  if (!markdown_path.empty()) write_file(markdown_path, md.str());
  if (!csv_path.empty()) {
    std::ostringstream csv;
    csv << "model,ops,renderer,median_ms,min_ms,max_ms,reps,evals_per_pixel,"
           "instructions_per_pixel,hits\n";
    const auto line = [&](const row& r, const char* renderer, const timing& t,
                          const std::string& evals, const std::string& instructions) {
      csv << r.m->name << ',' << r.ops << ',' << renderer << ',' << t.median_ms << ',' << t.min_ms
          << ',' << t.max_ms << ',' << t.reps << ',' << evals << ',' << instructions << ','
          << t.hits << '\n';
    };
    for (const row& r : rows) {
      line(r, "rangecast", r.ours, format("%.4f", r.evals_per_px),
           format("%.1f", r.instructions_per_px));
      line(r, "rangecast-other", r.other, "none", "none");
      if (r.jit) line(r, "fidget-jit", *r.jit, "none", "none");
      if (r.vm) line(r, "fidget-vm", *r.vm, "none", "none");
    }
    write_file(csv_path, csv.str());
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const bench_error& e) {
    std::cerr << "models: " << e.what() << '\n';
    return 2;
  } catch (const fs::filesystem_error& e) {
    std::cerr << "models: " << e.what() << '\n';
    return 2;
  }
}
