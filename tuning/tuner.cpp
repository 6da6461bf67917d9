#include "tuning/tuner.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <stdexcept>

#include "scheduler/scope_writer.hpp"
#include "tuning/cluster.hpp"
#include "tuning/evaluator.hpp"
#include "tuning/output.hpp"
#include "tuning/progress.hpp"
#include "tuning/pso/checkpoint.hpp"
#include "tuning/spec.hpp"
#include "util/number_format.hpp"

namespace blocksim::tuning {

namespace fs = std::filesystem;

std::string checkpoint_path(const std::string& out_dir) {
  return (fs::path(out_dir) / "checkpoint.txt").string();
}

std::string default_out_dir(const std::string& spec) {
  return (fs::path("out") / "tune" / fs::path(spec).stem()).string();
}

namespace {

pso::Options options_for(const Spec& spec, const TuneArgs& a) {
  pso::Options o = spec.pso;
  if (a.seed) o.seed = *a.seed;
  if (a.variant && *a.variant != o.variant) {
    const pso::Options d = pso::Options::defaults(*a.variant);
    o.variant = d.variant;
    o.w_start = d.w_start;
    o.w_end = d.w_end;
    o.c1 = d.c1;
    o.c2 = d.c2;
  }
  if (a.iterations) o.iterations = *a.iterations;
  if (a.particles) o.particles = *a.particles;
  o.penalty = spec.penalty;
  try {
    pso::validate(o);
  } catch (const std::invalid_argument& e) {
    throw InputError({"<command line>", 0, 0}, e.what());
  }
  return o;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Re-runs the best point once per scenario and writes its scopes (one scenario: into `dir`; several: into
// dir/scenario_<k>/). Returns the files written.
std::vector<std::string> write_best_scopes(const Evaluator& ev, const ParameterSet& best,
                                           const std::string& dir, std::ostream& err) {
  std::vector<std::string> files;
  for (std::size_t s = 0; s < ev.scenarios(); ++s) {
    const std::string sdir =
        ev.scenarios() == 1 ? dir : (fs::path(dir) / ("scenario_" + std::to_string(s + 1))).string();
    RunResult run;
    const auto ctx = ev.run_scenario(best, s, run);
    if (!run.ok) err << "warning: the best point's re-run failed: " << run.message << "\n";
    for (const auto& w : write_scopes(*ctx, sdir, run.ok))
      files.push_back(fs::relative(w.path, dir).string());
  }
  return files;
}

}  // namespace

TuneOutcome run_tune(const TuneArgs& a, std::ostream& out, std::ostream& err) {
  const Spec spec = load_spec(a.spec);
  require_tunables(spec);
  const pso::Options options = options_for(spec, a);
  const auto diagram = Diagram::load(spec.diagram);
  for (const auto& w : diagram->warnings()) err << w << "\n";
  Evaluator ev(diagram, spec, a.threads);
  pso::Problem problem = make_problem(spec, ev);

  TuneOutcome oc;
  oc.out_dir = a.out.empty() ? default_out_dir(a.spec) : a.out;
  oc.checkpoint = checkpoint_path(oc.out_dir);
  for (const auto& t : spec.tunables) oc.names.push_back(t.name);
  fs::create_directories(oc.out_dir);

  std::optional<pso::Swarm> swarm;
  if (a.resume) {
    std::error_code ec;
    if (!fs::exists(oc.checkpoint, ec))
      throw InputError({oc.checkpoint, 0, 0}, "no checkpoint to resume from",
                       {"run without --resume to start a new tuning"});
    swarm.emplace(pso::Swarm::resume(problem, options, oc.checkpoint));
  } else {
    swarm.emplace(problem, options);
  }
  const pso::State& st0 = swarm->state();
  const std::size_t start_iter = st0.iteration, start_evals = st0.evaluations;
  const double start_seconds = st0.seconds;
  if (a.resume && !a.quiet)
    err << "resuming " << oc.checkpoint << " at iteration " << start_iter << " of " << options.iterations
        << "\n";

  // On MPI ranks the swarm's points go to every rank; what a lost rank's message says about the checkpoint.
  std::optional<ClusterEvaluator> shared;
  if (a.cluster) {
    shared.emplace(*a.cluster, ev, [&ev](std::span<const double> x) { return ev.tunable_set(x); });
    a.cluster->watch(a.stop);
    a.cluster->set_loss_note(a.resume ? "the checkpoint " + oc.checkpoint + " (iteration " +
                                            std::to_string(start_iter) + " of " +
                                            std::to_string(options.iterations) +
                                            ") is intact: continue with --resume, on any number of ranks"
                                      : "no iteration was complete, so there is no checkpoint: start again");
  }
  pso::Evaluator& evaluator = shared ? static_cast<pso::Evaluator&>(*shared) : ev;

  Progress progress(err, a.terminal, "tune", options.iterations, start_iter, start_seconds);
  std::size_t failures_seen = st0.failures;
  bool failure_noted = false;
  const pso::RunResult r = pso::run(*swarm, evaluator, [&](const pso::Swarm& s) {
    s.save(oc.checkpoint);
    const pso::IterationRecord& h = s.state().history.back();
    if (a.cluster)
      a.cluster->set_loss_note("the last complete iteration is " + std::to_string(h.iteration) + " of " +
                               std::to_string(options.iterations) + ", saved in " + oc.checkpoint +
                               " (intact): continue with --resume, on any number of ranks");
    if (!a.quiet) {
      if (h.failures > failures_seen && !failure_noted) {
        progress.note("note: " + std::to_string(h.failures - failures_seen) +
                      " evaluation(s) failed in iteration " + std::to_string(h.iteration) +
                      " (they cost the penalty " + format_number(options.penalty) +
                      "); first: " + s.last_error());
        failure_noted = true;
      }
      progress.update(h.iteration, h.best, h.failures, h.seconds);
    }
    failures_seen = h.failures;
    const bool go_on = !a.after_iteration || a.after_iteration(s);
    return go_on && !(a.stop && a.stop->load());
  });
  if (!a.quiet) progress.finish();
  // Under mpirun a stop signal is also how a lost rank shows: tell the two apart before reporting a stop.
  if (r.interrupted && a.cluster) a.cluster->check_ranks();
  oc.result = r;
  oc.interrupted = r.interrupted;

  const pso::State& st = swarm->state();
  write_file_atomic((fs::path(oc.out_dir) / "convergence.csv").string(), convergence_csv(st.history));
  const ParameterSet best_set = ev.tunable_set(r.best_position);
  const std::vector<std::string> header = {"blocksim tune " + a.spec + ": best of " +
                                               std::to_string(r.evaluations) + " evaluations (seed " +
                                               std::to_string(options.seed) + ")",
                                           "objective " + format_number(r.best_value) +
                                               (r.interrupted ? " (interrupted: not the final result)" : ""),
                                           "use: blocksim run " + spec.diagram + " --params best.yaml"};
  write_file_atomic((fs::path(oc.out_dir) / "best.yaml").string(),
                    best_yaml(header, oc.names, r.best_position));

  if (r.interrupted) {
    if (!a.quiet)
      err << "interrupted after iteration " << r.iterations << " of " << options.iterations << "; checkpoint "
          << oc.checkpoint << " (continue with --resume)\n";
    return oc;
  }

  std::vector<std::string> files = {"best.yaml", "convergence.csv"};
  std::string plot_note;
  if (a.plot) {
    plot_note = plot_convergence((fs::path(oc.out_dir) / "convergence.csv").string(),
                                 (fs::path(oc.out_dir) / "convergence.png").string(),
                                 "PSO convergence: " + fs::path(a.spec).filename().string());
    if (plot_note.empty()) files.push_back("convergence.png");
  }
  // The best point once more, to write its scopes and to show what each term contributes; it must give the
  // same value bit for bit (each evaluation is a pure function of its point).
  const PointResult check = ev.evaluate_one(best_set);
  for (auto& f : write_best_scopes(ev, best_set, oc.out_dir, err)) files.push_back(f);
  if (check.ok && !same_bits(check.total, r.best_value))
    err << "warning: re-running the best point gave " << format_number(check.total) << ", not "
        << format_number(r.best_value) << " (is the diagram nondeterministic, or a wall budget involved?)\n";
  if (a.quiet) return oc;

  if (!plot_note.empty()) err << "note: " << plot_note << "\n";
  const double session_s = st.seconds - start_seconds;
  const std::size_t session_evals = st.evaluations - start_evals;
  out << "best objective " << format_number(r.best_value) << " after " << r.iterations << " iterations";
  if (r.reason == pso::StopReason::stalled)
    out << " (stopped early: no improvement over " << options.stall_iterations << " iterations)";
  out << "\n";
  for (std::size_t d = 0; d < oc.names.size(); ++d)
    out << "  " << oc.names[d] << " = " << format_number(r.best_position[d]) << "\n";
  if (check.ok) {
    out << "terms:";
    for (std::size_t k = 0; k < ev.objective().size(); ++k)
      out << (k ? "," : "") << " " << ev.objective().term(k).name << " = " << format_number(check.terms[k])
          << " (weight " << format_number(ev.objective().term(k).weight) << ")";
    out << "\n";
  }
  out << "evaluations " << r.evaluations << ", failed " << r.failures;
  if (r.evaluations)
    out << " ("
        << format_number(
               std::round(1000.0 * static_cast<double>(r.failures) / static_cast<double>(r.evaluations)) /
               10.0)
        << " %)";
  out << ", wall time " << Progress::duration(st.seconds);
  const unsigned threads = a.cluster ? a.cluster->threads(ev) : ev.threads();
  if (session_s > 0 && session_evals > 0) {
    out << " (" << format_number(std::round(static_cast<double>(session_evals) / session_s * 10.0) / 10.0)
        << " evaluations/s on " << threads << " thread" << (threads == 1 ? "" : "s");
    if (a.cluster) out << " over " << a.cluster->size() << " rank" << (a.cluster->size() == 1 ? "" : "s");
    out << ")";
  }
  out << "\n";
  const Evaluator::Effort effort = a.cluster ? ev.effort() + a.cluster->remote_effort() : ev.effort();
  if (const Evaluator::Effort& e = effort; ev.early_stop() && e.evaluations > 0 && e.full_s > 0) {
    // The best-point check above counts too: one evaluation, run to the end.
    out << "early stop: " << e.stopped << " of " << e.evaluations << " runs stopped once worse than their "
        << "particle's best; simulated "
        << format_number(std::round(1000.0 * e.simulated_s / e.full_s) / 10.0) << " % of the full "
        << format_number(e.full_s) << " s (results unchanged)\n";
  }
  if (r.failures == r.evaluations) out << "every evaluation failed: best.yaml holds no tuned result\n";
  out << "wrote " << oc.out_dir << "/:";
  for (const auto& f : files) out << " " << f;
  out << "\n";
  return oc;
}

void serve_tune(const TuneArgs& a, Cluster& cluster) {
  std::optional<Spec> spec;
  std::unique_ptr<Evaluator> ev;
  std::string error;
  try {
    spec.emplace(load_spec(a.spec));
    require_tunables(*spec);
    ev = std::make_unique<Evaluator>(Diagram::load(spec->diagram), *spec, a.threads);
  } catch (const InputError& e) {
    error = e.formatted();
  } catch (const std::exception& e) {
    error = e.what();
  }
  Evaluator* local = ev.get();
  cluster.serve(
      local, [local](std::span<const double> x) { return local->tunable_set(x); }, error);
}

}  // namespace blocksim::tuning
