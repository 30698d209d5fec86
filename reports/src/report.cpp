#include "f15/reports/report.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <time.h>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "f15/aircraft/two_parameter_problem.hpp"
#include "f15/golden/baselines.hpp"
#include "f15/golden/run_kinds.hpp"
#include "f15/golden/scorecard.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/io/atomic_file.hpp"
#include "f15/io/output_folder.hpp"
#include "f15/model/variant.hpp"
#include "f15/reports/composite_figure.hpp"
#include "f15/reports/figure_config.hpp"
#include "f15/reports/figures.hpp"
#include "f15/reports/region_maps.hpp"
#include "axis_labels.hpp"

namespace f15::reports {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
// A part's wall time and the CPU time of the report's threads (on a shared machine the CPU time
// says what a quiet one would take: about CPU / threads where the part computes on all of them).
struct Lap {
    Clock::time_point wall = Clock::now();
    std::clock_t cpu = std::clock();
    std::pair<double, double> seconds() const { return {since(wall), double(std::clock() - cpu) / CLOCKS_PER_SEC}; }
};
// The same for the calling thread alone (a job of run_jobs).
double thread_cpu() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
struct ThreadLap {
    Clock::time_point wall = Clock::now();
    double cpu = thread_cpu();
    std::pair<double, double> seconds() const { return {since(wall), thread_cpu() - cpu}; }
};

std::string esc(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
            case '&': o += "&amp;"; break;
            case '<': o += "&lt;"; break;
            case '>': o += "&gt;"; break;
            case '"': o += "&quot;"; break;
            default: o += c;
        }
    }
    return o;
}
std::string num(double x) {
    if (!std::isfinite(x)) return "&mdash;";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
}
std::string command_output(const std::string& cmd) {
    std::string out;
    if (FILE* p = popen(cmd.c_str(), "r")) {
        char buf[256];
        while (fgets(buf, sizeof buf, p)) out += buf;
        pclose(p);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    return out.empty() ? "unknown" : out;
}
// A check whose thesis value and tolerance say "holds (1) or not (0)" reads as yes or no.
bool yes_no_check(const golden::CheckResult& k) { return k.tolerance == 0 && k.precision == 0 && (k.thesis == 0 || k.thesis == 1); }
std::string check_value(const golden::CheckResult& k, double v) {
    if (yes_no_check(k) && (v == 0 || v == 1)) return v == 1 ? "yes" : "no";
    return num(v);
}
// A moved quantity's cells (baseline, now, change): a structural change (a point that changed
// type, a run that failed) has no numbers, its note says what changed.
std::string drift_cells(const golden::DriftItem& d) {
    if (!d.note.empty() && d.old_value == 0 && d.new_value == 0)
        return "<td class=\"num\">&mdash;</td><td>" + esc(d.note) + "</td><td>&mdash;</td>";
    return "<td class=\"num\">" + num(d.old_value) + "</td><td class=\"num\">" + num(d.new_value) + "</td><td class=\"num\">" +
           num(d.new_value - d.old_value) + "</td>";
}

// The engine's messages call the continuation parameter "lambda"; the report names it.
std::string name_the_parameter(std::string text, const std::string& name) {
    for (std::size_t p = 0; (p = text.find("lambda", p)) != std::string::npos; p += name.size()) text.replace(p, 6, name);
    return text;
}

std::string status_class(const std::string& s) {
    return s == "reproduced" ? "ok" : s == "reproduced-within-tolerance" ? "tol" : s == "discrepant" ? "bad" : "pend";
}

const char* kCss = R"(body{font-family:Helvetica,Arial,sans-serif;margin:2em auto;max-width:1100px;color:#222}
h1{font-size:1.6em}h2{border-bottom:2px solid #1f4e9c;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;width:100%;font-size:.9em}td,th{border:1px solid #ccc;padding:.3em .5em;vertical-align:top}
th{background:#eef2f8;text-align:left}.ok{background:#dff0d8}.tol{background:#fcf3cf}.bad{background:#f8d7da}.pend{background:#eeeeee}
.num{text-align:right;font-family:monospace}figure{margin:1em 0}figure img{max-width:100%;border:1px solid #ddd}
.small{font-size:.85em;color:#555}.badge{display:inline-block;padding:.2em .6em;margin-right:.4em;border-radius:.3em}
.composite{display:flex;flex-wrap:wrap;gap:1em;align-items:flex-start}.composite figure{flex:1 1 640px;min-width:0}
.composite table{flex:1 1 300px;width:auto}details{margin:.4em 0;border:1px solid #e3e3e3;padding:.3em .6em}
summary{cursor:pointer})";

}  // namespace

ReportSummary write_report(const fs::path& out, std::ostream& progress) {
    const Lap t_all;
    ReportSummary summary;
    const fs::path root = golden::repository_root();
    // Checked before any computing; the report is built in its staging folder and replaces the
    // old report only when complete and on disk (f15/io/output_folder.hpp).
    io::OutputFolder folder(out, "report");
    const fs::path tmp = folder.staging();
    fs::create_directories(tmp / "figures");
    std::map<std::string, std::pair<double, double>> part_seconds;  // wall, CPU

    {
        const json claims = golden::load_claims();
        // What to draw beyond one figure per run (reports/figures.json), checked before computing.
        KnownNames known{golden::thesis_run_names(), golden::thesis_cycle_names(), golden::thesis_curve_names(), {}, {}};
        for (const auto& c : claims.at("claims")) {
            known.claims.push_back(c.at("id"));
            for (const auto& k : c.at("checks")) known.checks.push_back(k.at("measure"));
        }
        const FigureConfig figure_config = load_figure_config(root / "reports" / "figures.json", known, root / "checks" / "f15" / "runs");
        // Thesis values to overlay, per run.
        std::map<std::string, std::vector<Overlay>> overlays;
        for (const auto& c : claims.at("claims"))
            for (const auto& k : c.at("checks"))
                if (k.contains("overlay"))
                    overlays[k["overlay"].at("run")].push_back({c.at("id").get<std::string>() + " thesis",
                                                                k["overlay"].at("axis"), k.at("thesis"), k.at("tolerance")});

        // Every thesis run of every kind, independent runs on the machine's cores (the results are
        // those of one thread: golden/run_kinds.hpp).
        Lap t0;
        const int jobs = golden::default_jobs();
        progress << "[report] computing the thesis's runs on " << jobs << (jobs == 1 ? " thread\n" : " threads\n") << std::flush;
        golden::compute_thesis_runs(jobs);
        part_seconds["thesis runs, computed on " + std::to_string(jobs) + (jobs == 1 ? " thread" : " threads")] = t0.seconds();

        // Copies of the cached results that the figures and the page read.
        t0 = Lap{};
        const auto cycle_names = golden::thesis_cycle_names();
        std::map<std::string, aircraft::CycleRunResult> cycle_results;
        std::map<std::string, std::vector<const aircraft::CycleRunResult*>> cycles_of_run;
        for (const auto& name : cycle_names) {
            const auto& c = cycle_results[name] = golden::thesis_cycles(name);
            cycles_of_run[c.spec.equilibrium_run()].push_back(&c);
        }
        const auto runs = golden::thesis_run_names();
        std::map<std::string, aircraft::RunResult> run_results;
        for (const auto& name : runs) run_results[name] = golden::thesis_run(name);
        const auto sims = golden::thesis_simulation_names();
        std::map<std::string, aircraft::SimulationResult> sim_results;
        for (const auto& name : sims) sim_results[name] = golden::thesis_simulation(name);
        std::map<std::string, aircraft::CurveRunResult> curve_results;
        for (const auto& name : golden::thesis_curve_names()) curve_results[name] = golden::thesis_curve(name);

        // The region maps: the two-parameter curves, with the one-parameter diagrams' special
        // points and the thesis's values marked.
        auto thesis_value = [&](const std::string& measure) {
            for (const auto& c : claims.at("claims"))
                for (const auto& k : c.at("checks"))
                    if (k.at("measure") == measure) return k.at("thesis").get<double>();
            throw std::runtime_error("golden/thesis_claims.json: no check " + measure);
        };
        const std::map<std::string, std::string> mark_style = {{"hopf", "pt 5 ps 1.1 lc rgb '#000000'"},
                                                               {"fold", "pt 9 ps 1.3 lc rgb '#2e7d32'"},
                                                               {"thesis", "pt 3 ps 2.0 lw 2 lc rgb '#b8860b'"}};
        std::vector<std::pair<std::string, RegionMap>> maps;
        for (const auto& spec : figure_config.region_maps) {
            RegionMap m{spec.title, {}, {}, {spec.shade_a, spec.shade_b}, spec.shade_label};
            for (const auto& c : spec.curves) m.curves.push_back({c.label, &curve_results.at(c.run), c.colour});
            for (const auto& mk : spec.marks) {
                MapMarks marks{mk.label, {}, mark_style.at(mk.style)};
                for (const auto& [check, y] : mk.thesis_points) marks.xy.emplace_back(thesis_value(check), y);
                // The located points of a type (alpha in a window) of one-parameter runs, at the
                // run's held y_parameter on the map's second axis.
                for (const auto& run : mk.runs) {
                    const auto& r = run_results.at(run);
                    const int yi = aircraft::curve_parameter_index(mk.y_parameter, "reports/figures.json");
                    const double y = yi == aircraft::kThrustDifference
                                         ? r.start_params[model::kThrustLeftKlbf] - r.start_params[model::kThrustRightKlbf]
                                         : r.start_params[yi];
                    for (const auto& br : r.branches)
                        for (const auto& sp : br.branch.special)
                            if (engine::to_string(sp.type) == mk.type && sp.u[0] >= mk.alpha_lo && sp.u[0] <= mk.alpha_hi)
                                marks.xy.emplace_back(sp.lambda, y);
                }
                m.marks.push_back(std::move(marks));
            }
            maps.emplace_back(spec.id, std::move(m));
        }
        part_seconds["copies of the results, region maps laid out"] = t0.seconds();

        // The scorecard.
        t0 = Lap{};
        progress << "[report] scorecard\n" << std::flush;
        const auto results = golden::evaluate_claims(claims);
        part_seconds["scorecard"] = t0.seconds();
        for (const auto& c : results) {
            ++summary.claims;
            if (c.status == "reproduced") ++summary.reproduced;
            else if (c.status == "reproduced-within-tolerance") ++summary.within_tolerance;
            else if (c.status == "discrepant") ++summary.discrepant;
            else ++summary.pending;
        }

        // Drift against the pinned baselines (an error is the page's "No drift check", and then
        // there are no variants).
        t0 = Lap{};
        json pinned;
        golden::DriftComparison comparison;
        std::exception_ptr no_drift;
        try {
            pinned = golden::load_baselines();
            comparison = golden::compare_with_baselines(pinned, golden::compute_baselines(), claims);
        } catch (...) {
            no_drift = std::current_exception();
        }
        part_seconds["drift"] = t0.seconds();

        // The rest of the computing and drawing, side by side on the machine's cores: each
        // variant's study (its edit, its runs and claims), the run outputs and the figures of the
        // runs as written, and the transcription sensitivity's jobs (the model as written and
        // each candidate). Each job runs on one thread with its own model edit, so everything
        // has the bits of one thread (golden/run_kinds.hpp: run_jobs); the page is written from
        // the results afterwards, in its order.
        struct VariantStudy {
            std::vector<golden::DriftItem> moved;
            std::vector<golden::ClaimResult> edited;
            // The edited model's runs of each thesis figure where something moved, to draw over the baseline's.
            std::map<std::string, aircraft::RunResult> edited_runs;
            std::vector<const CompositeSpec*> redrawn;
            std::exception_ptr error;
        };
        auto variant_figure_title = [](const CompositeSpec& spec, const std::string& v) {
            return spec.title + ": " + v + " (red) over the baseline model (grey)";
        };
        std::vector<const model::NamedVariant*> variants;
        for (const auto& named : model::named_variants())
            if (named.in_report && !no_drift) variants.push_back(&named);
        std::vector<VariantStudy> studies(variants.size());
        auto study_variant = [&](std::size_t i) {
            VariantStudy& study = studies[i];
            try {
                const golden::ScopedModelEdit edit([apply = variants[i]->apply](model::ModelVariant& m) { apply(m); }, variants[i]->name);
                study.moved = golden::compare_baselines(pinned, golden::compute_baselines(), claims);
                study.edited = golden::evaluate_claims(claims, true);
                std::set<std::string> moved_runs;
                for (const auto& d : study.moved) moved_runs.insert(d.what.substr(0, d.what.find(':')));
                for (const auto& spec : figure_config.composites) {
                    if (std::none_of(spec.runs.begin(), spec.runs.end(), [&](const std::string& r) { return moved_runs.count(r) > 0; })) continue;
                    study.redrawn.push_back(&spec);
                    for (const auto& run : spec.runs) {
                        try {
                            study.edited_runs.emplace(run, golden::thesis_run(run));
                        } catch (const std::exception&) {
                            // A run that fails under the edit is listed in the moved table; nothing to draw.
                        }
                    }
                }
                // Its figures here, beside the other jobs (the page links them).
                const std::string v = variants[i]->name;
                for (const auto* spec : study.redrawn) {
                    Composite comp{variant_figure_title(*spec, v), {}, {}, {}, {}};
                    for (const auto& run : spec->runs) {
                        comp.runs.emplace_back(comp.runs.empty() ? "baseline model" : "", &run_results.at(run));
                        comp.colours.push_back("#9e9e9e");
                    }
                    bool first = true;
                    for (const auto& run : spec->runs)
                        if (study.edited_runs.count(run)) {
                            comp.runs.emplace_back(first ? v : "", &study.edited_runs.at(run));
                            comp.colours.push_back("#c0392b");
                            first = false;
                        }
                    composite_figure(comp, tmp / "figures" / (spec->id + "-" + v + ".svg"));
                }
            } catch (...) {
                study.error = std::current_exception();  // the page says so where the variant's section would be
            }
        };
        auto outputs_and_figures = [&] {
            for (const auto* kind : golden::run_kinds())
                for (const auto& name : golden::thesis_names(*kind)) kind->write(name, tmp / kind->outputs() / name);
            for (const auto& name : cycle_names) cycle_figure(cycle_results.at(name), tmp / "figures" / ("cycles-" + name + ".svg"));
            for (const auto& name : runs) bifurcation_figure(run_results.at(name), overlays[name], cycles_of_run[name], tmp / "figures" / (name + ".svg"));
            for (const auto& name : sims) history_figure(sim_results.at(name), tmp / "figures" / (name + ".svg"));
            for (const auto& [name, m] : maps) region_map_figure(m, tmp / "figures" / (name + ".svg"));
            // The thesis's composite diagrams, which the page shows beside the claims' values.
            for (const auto& spec : figure_config.composites) {
                Composite comp{spec.title, {}, {}, {}, {}};
                for (const auto& run : spec.runs) {
                    comp.runs.emplace_back(run, &run_results.at(run));
                    for (const auto& o : overlays[run]) comp.overlays.push_back(o);
                }
                for (const auto& cy : spec.cycles) comp.cycles.push_back(&cycle_results.at(cy));
                composite_figure(comp, tmp / "figures" / (spec.id + ".svg"));
            }
        };
        golden::TranscriptionSensitivity sensitivity;
        // The variants first (the longest jobs), then the figures, then the candidates.
        const std::size_t figures_job = variants.size(), all_jobs = variants.size() + 1 + sensitivity.jobs();
        std::vector<std::pair<double, double>> job_seconds(all_jobs);  // each job's wall and CPU time, on its thread
        t0 = Lap{};
        progress << "[report] run outputs and figures, variants and transcription sensitivity on " << jobs
                 << (jobs == 1 ? " thread\n" : " threads\n") << std::flush;
        // The candidates' jobs wait for the model as written's, whose records they read.
        std::vector<std::vector<std::size_t>> needs(all_jobs);
        for (std::size_t i = figures_job + 1; i < all_jobs; ++i)
            for (const std::size_t j : sensitivity.needs(i - figures_job - 1)) needs[i].push_back(j + figures_job + 1);
        golden::run_jobs(jobs, all_jobs, [&](std::size_t i) {
            const ThreadLap lap;
            if (i < figures_job) study_variant(i);
            else if (i == figures_job) outputs_and_figures();
            else sensitivity.job(i - figures_job - 1);
            job_seconds[i] = lap.seconds();
        }, needs);
        part_seconds["outputs, figures, variants and transcription sensitivity, side by side"] = t0.seconds();
        auto jobs_seconds = [&](std::size_t from, std::size_t to) {
            std::pair<double, double> sum{0.0, 0.0};
            for (std::size_t i = from; i < to; ++i) sum.first += job_seconds[i].first, sum.second += job_seconds[i].second;
            return sum;
        };
        part_seconds["of which run outputs and figures (the job's own time)"] = jobs_seconds(figures_job, figures_job + 1);
        part_seconds["of which variants (the jobs' own time)"] = jobs_seconds(0, figures_job);
        part_seconds["of which transcription sensitivity (the jobs' own time)"] = jobs_seconds(figures_job + 1, all_jobs);
        t0 = Lap{};

        // The page.
        std::ostringstream h;
        h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>F-15B model validation report</title><style>"
          << kCss << "</style></head><body>\n";
        h << "<h1>F-15B high-alpha model (McDonnell 1990): validation report</h1>\n";
        h << "<p>Every result the thesis states (chapter V), measured on this build's model. <span class=\"badge ok\">"
          << summary.reproduced << " reproduced</span><span class=\"badge tol\">" << summary.within_tolerance
          << " within tolerance</span><span class=\"badge bad\">" << summary.discrepant << " discrepant</span><span class=\"badge pend\">"
          << summary.pending << " pending</span> of " << summary.claims << " claims.</p>\n";
        h << "<p class=\"small\">Contents: <a href=\"#scorecard\">golden scorecard</a> &middot; <a href=\"#thesis-figures\">thesis figures</a> &middot; "
             "<a href=\"#diagrams\">bifurcation diagrams</a> &middot; "
             "<a href=\"#cycles\">periodic orbits</a> &middot; <a href=\"#curves\">two-parameter curves</a> &middot; "
             "<a href=\"#histories\">time histories</a> &middot; <a href=\"#drift\">drift</a> &middot; <a href=\"#variants\">variants</a> &middot; "
             "<a href=\"#sensitivity\">transcription sensitivity</a> &middot; <a href=\"#metadata\">run metadata</a></p>\n";

        h << "<h2 id=\"scorecard\">Golden scorecard</h2>\n<p class=\"small\">Thesis values with the precision the thesis gives and the "
             "tolerance used (and why); a discrepant check carries the measured value and the cause found. Source: "
             "golden/thesis_claims.json.</p>\n<table><tr><th>claim</th><th>check</th><th>thesis</th><th>computed</th><th>tolerance</th>"
             "<th>status</th><th>figure</th></tr>\n";
        for (const auto& c : results) {
            const std::string fig = c.runs.empty() ? "" : "<a href=\"#fig-" + c.runs.front() + "\">" + esc(c.runs.front()) + "</a>";
            if (c.checks.empty()) {
                h << "<tr class=\"pend\"><td><b>" << c.id << "</b></td><td>" << esc(c.statement) << "<br><span class=\"small\">pending: "
                  << esc(c.pending) << "</span></td><td></td><td></td><td></td><td>pending</td><td></td></tr>\n";
                continue;
            }
            for (std::size_t i = 0; i < c.checks.size(); ++i) {
                const auto& k = c.checks[i];
                h << "<tr class=\"" << status_class(k.status) << "\">";
                // The claim's cell takes the claim's colour, the worst of its checks' (not the first's,
                // which hid half the discrepant claims from a reader skimming colours).
                if (i == 0)
                    h << "<td rowspan=\"" << c.checks.size() << "\" class=\"" << status_class(c.status) << "\" data-claim-status=\""
                      << c.status << "\" title=\"" << esc(c.statement) << "\"><b>" << c.id << "</b><br><span class=\"small\">"
                      << esc(c.where) << "</span></td>";
                std::string tried;
                for (const auto& a : k.alternatives)
                    tried += "<li>" + esc(a.reading) + ": " + num(a.measured) + " (" + a.status + (a.measure.empty() ? ", recorded" : "") + ")" +
                             (a.note.empty() ? "" : " &mdash; " + esc(a.note)) + "</li>";
                if (!tried.empty()) tried = "<br><span class=\"small\">alternative readings tried:</span><ul class=\"small\">" + tried + "</ul>";
                h << "<td>" << esc(k.quantity) << (k.cause.empty() ? "" : "<br><span class=\"small\">cause: " + esc(k.cause) + "</span>") << tried
                  << "</td><td class=\"num\">" << check_value(k, k.thesis) << "</td><td class=\"num\">" << check_value(k, k.measured) << "</td><td class=\"num\" title=\""
                  << esc(k.tolerance_reason) << "\">" << num(k.tolerance) << "</td><td>" << k.status << "</td><td>" << fig << "</td></tr>\n";
            }
            if (!c.notes.empty())
                h << "<tr><td></td><td colspan=\"6\" class=\"small\">" << c.id << " notes: " << esc(c.notes) << "</td></tr>\n";
        }
        h << "</table>\n";

        // The thesis's composite diagrams (reports/figures.json), each beside the printed values
        // of the claims it shows.
        h << "<h2 id=\"thesis-figures\">Thesis figures</h2>\n<p class=\"small\">The thesis's chapter-V diagrams drawn again: "
             "every branch of the runs named, alpha against their parameter, each run a colour, stable solid, unstable dashed; "
             "HB Hopf, LP fold, BP branch point, NS-fit a change of stability at a curve-fit breakpoint; small circles the limit "
             "cycles' largest and smallest alpha (filled stable, open unstable), large squares the Hopf points the cycle families "
             "start from; shaded bands the thesis's values with their tolerance. Beside each, the thesis's values of its claims "
             "and what this build computes. Which runs each figure draws: reports/figures.json.</p>\n";
        for (const auto& spec : figure_config.composites) {
            // Drawn in the figures job (outputs_and_figures).
            h << "<div class=\"composite\"><figure id=\"fig-" << spec.id << "\"><img src=\"figures/" << spec.id << ".svg\" alt=\""
              << esc(spec.title) << "\"><figcaption><b>" << esc(spec.title) << "</b>. Runs:";
            for (const auto& run : spec.runs) h << " <a href=\"#fig-" << run << "\">" << esc(run) << "</a>";
            if (!spec.cycles.empty()) {
                h << "; cycle families:";
                for (const auto& cy : spec.cycles) h << " <a href=\"#fig-cycles-" << cy << "\">" << esc(cy) << "</a>";
            }
            h << ".</figcaption></figure>\n<table><tr><th>check</th><th>thesis</th><th>computed</th><th>status</th></tr>\n";
            for (const auto& id : spec.claims)
                for (const auto& c : results)
                    if (c.id == id)
                        for (const auto& k : c.checks)
                            h << "<tr class=\"" << status_class(k.status) << "\"><td><b>" << c.id << "</b> <span class=\"small\">"
                              << esc(k.quantity) << "</span></td><td class=\"num\">" << check_value(k, k.thesis) << "</td><td class=\"num\">"
                              << check_value(k, k.measured) << "</td><td>" << k.status << "</td></tr>\n";
            h << "</table></div>\n";
        }

        h << "<h2 id=\"diagrams\">Bifurcation diagrams</h2>\n<p class=\"small\">Alpha against the swept parameter: stable "
             "equilibria solid, unstable dashed; HB Hopf, LP fold, BP branch point, NS-fit a change of stability at a curve-fit "
             "breakpoint; circles are the limit cycles born at the Hopf points (largest and smallest alpha of each orbit; filled "
             "stable, open unstable); shaded bands are thesis values with their tolerance. Each run's branch.json, special_points.json, "
             "branch.csv and AUTO-07p files (b., s., d.) are in runs/NAME/.</p>\n";
        for (const auto& name : runs) {
            const auto& r = run_results.at(name);
            // Folded: the thesis figures above are the overview; a reader opens the runs wanted.
            h << "<details id=\"fig-" << name << "\"><summary><b>" << name << "</b>: " << esc(r.spec.description)
              << "</summary><figure><img src=\"figures/" << name << ".svg\" alt=\"" << name << "\"><figcaption><b>" << name
              << "</b>: " << esc(r.spec.description) << " <a href=\"runs/" << name << "/special_points.json\">special points</a>, <a href=\"runs/"
              << name << "/b." << name << "\">b." << name << "</a></figcaption></figure>\n<table><tr><th>type</th><th>"
              << esc(axis_label(r.spec.parameter)) << "</th><th>alpha (deg)</th><th>unstable before/after</th><th>frequency</th><th>l1</th><th>note</th></tr>\n";
            for (const auto& b : r.branches)
                for (const auto& sp : b.branch.special) {
                    if (sp.type == engine::PointType::EP) continue;
                    h << "<tr><td>" << engine::to_string(sp.type) << "</td><td class=\"num\">" << num(sp.lambda) << "</td><td class=\"num\">"
                      << num(sp.u[0]) << "</td><td class=\"num\">" << sp.unstable_before << " / " << sp.unstable_after << "</td><td class=\"num\">"
                      << (sp.type == engine::PointType::HB ? num(sp.frequency) : "") << "</td><td class=\"num\">"
                      << (sp.type == engine::PointType::HB ? num(sp.lyapunov1) : "") << "</td><td>" << esc(sp.note) << "</td></tr>\n";
                }
            h << "</table></details>\n";
        }

        h << "<h2 id=\"cycles\">Periodic orbits</h2>\n<p class=\"small\">The limit-cycle families born at the thesis's Hopf points, "
             "by orthogonal collocation (Gauss points, adaptive mesh) and pseudo-arclength continuation; stability from the Floquet "
             "multipliers (all nontrivial ones inside the unit circle). LPC fold of cycles, PD period doubling, TR torus "
             "(Neimark-Sacker), BPC branch point of cycles. The trivial multiplier's distance from 1 measures the accuracy: the "
             "model's curve fits have kinks in |beta| and breakpoints in alpha, which collocation resolves only to first order "
             "there. Each family's orbits.json, special_points.json (with full profiles) and orbits.csv are in cycles/NAME/.</p>\n";
        // Each old-Cmq family (old_cmq_X, Baumann's fit) right after the new model's family X, so
        // that the two models' cycles are read side by side; one without a counterpart (the old
        // model's low-alpha cycles: the new model has no Hopf point there) after wing_rock_cycles.
        std::vector<std::string> cycle_order;
        const std::string old_prefix = "old_cmq_";
        auto counterpart = [&](const std::string& n) {
            if (n.rfind(old_prefix, 0) != 0) return std::string();
            const std::string m = n.substr(old_prefix.size());
            return cycle_results.count(m) ? m : std::string(cycle_results.count("wing_rock_cycles") ? "wing_rock_cycles" : "");
        };
        for (const auto& name : cycle_names) {
            if (!counterpart(name).empty()) continue;
            cycle_order.push_back(name);
            for (const auto& other : cycle_names)
                if (counterpart(other) == name) cycle_order.push_back(other);
        }
        for (const auto& name : cycle_order) {
            const auto& c = cycle_results.at(name);
            const std::string twin = counterpart(name);
            std::vector<double> triv;
            for (const auto& o : c.family.orbits) triv.push_back(o.stability.trivial_error);
            std::sort(triv.begin(), triv.end());
            const std::string pname(model::kParamNames[c.spec.equilibrium.parameter]);
            h << "<details id=\"fig-cycles-" << name << "\"><summary><b>" << name << "</b>: " << esc(c.spec.description)
              << "</summary><figure><img src=\"figures/cycles-" << name << ".svg\" alt=\"" << name
              << "\"><figcaption><b>" << name << "</b>: " << esc(c.spec.description) << " " << c.family.orbits.size() << " orbits from the Hopf point at "
              << pname << " = " << num(c.hopf.lambda) << " (l1 = " << num(c.hopf.lyapunov1) << "); ended: "
              << esc(name_the_parameter(c.family.stop_reason, pname))
              << ". Trivial multiplier error: median " << num(triv.empty() ? NAN : triv[triv.size() / 2]) << ", worst "
              << num(triv.empty() ? NAN : triv.back()) << ". <a href=\"cycles/" << name << "/special_points.json\">special points</a>, <a href=\"cycles/"
              << name << "/orbits.json\">orbits</a>, drawn also on <a href=\"#fig-" << c.spec.equilibrium_run() << "\">"
              << esc(c.spec.equilibrium_run()) << "</a>"
              << (twin.empty() ? ""
                  : name == old_prefix + twin
                      ? "; Baumann's old Cmq fit: compare the new model's <a href=\"#fig-cycles-" + twin + "\">" + esc(twin) + "</a> above"
                      : "; Baumann's old Cmq fit: the new model has no such family (compare <a href=\"#fig-cycles-" + twin + "\">" + esc(twin) + "</a> above)")
              << "</figcaption></figure>\n<table><tr><th>type</th><th>" << esc(axis_label(c.spec.equilibrium.parameter))
              << "</th><th>period (s)</th><th>alpha min .. max</th><th>unstable before/after</th><th>largest |multiplier|</th><th>note</th></tr>\n";
            for (const auto& sp : c.family.special) {
                const auto& o = sp.orbit;
                double largest = 0.0;
                for (int k = 0; k < static_cast<int>(o.stability.multipliers.size()); ++k)
                    if (k != o.stability.trivial) largest = std::max(largest, std::abs(o.stability.multipliers[k]));
                h << "<tr><td>" << engine::to_string(sp.type) << "</td><td class=\"num\">" << num(o.lambda) << "</td><td class=\"num\">"
                  << num(o.period) << "</td><td class=\"num\">" << num(o.profile.nodes.row(0).minCoeff()) << " .. "
                  << num(o.profile.nodes.row(0).maxCoeff()) << "</td><td class=\"num\">" << sp.unstable_before << " / " << sp.unstable_after
                  << "</td><td class=\"num\">" << num(largest) << "</td><td>" << esc(sp.note) << "</td></tr>\n";
            }
            h << "</table></details>\n";
        }
        h << "<h2 id=\"curves\">Two-parameter curves: where the stable spin and wing rock exist</h2>\n<p class=\"small\">Fold (LP) and "
             "Hopf (HB) curves continued in two parameters from a located point of a one-parameter run (standard augmented "
             "systems); CP cusp, BT Bogdanov-Takens, ZH zero-Hopf, GH generalised Hopf (l1 changes sign), HH double Hopf. "
             "Black squares and green diamonds: the one-parameter diagrams' Hopf and fold points; gold crosses: the thesis's "
             "values. Each curve's curve.json, special_points.json and curve.csv are in curves/NAME/. Note: the low-alpha "
             "branch at zero thrust difference lies exactly at beta = 0, where the model's |beta| terms have a kink, so l1 "
             "there (central differences across the kink) is not a smooth-system coefficient.</p>\n";
        for (const auto& [name, m] : maps)
            h << "<figure id=\"fig-" << name << "\"><img src=\"figures/" << name << ".svg\" alt=\"" << name << "\"><figcaption>" << esc(m.title)
              << "</figcaption></figure>\n";
        h << "<table><tr><th>curve</th><th>points</th><th>wall time (ms)</th><th>special points</th><th>ends</th></tr>\n";
        for (const auto& [name, r] : curve_results) {
            std::string sp, ends;
            for (const auto& c : r.curves) {
                ends += esc(c.origin + ": " + c.curve.stop_reason) + "<br>";
                for (const auto& s : c.curve.special)
                    if (s.type != engine::Codim2Type::EP)
                        sp += std::string(engine::to_string(s.type)) + " (" + num(s.point.a) + ", " + num(s.point.b) + ") ";
            }
            h << "<tr><td><b>" << name << "</b><br><span class=\"small\">" << esc(r.spec.description) << " <a href=\"curves/" << name
              << "/special_points.json\">special points</a></span></td><td class=\"num\">" << r.total_points() << "</td><td class=\"num\">"
              << num(1e3 * r.wall_seconds) << "</td><td>" << sp << "</td><td class=\"small\">" << ends << "</td></tr>\n";
        }
        h << "</table>\n";

        h << "<h2 id=\"histories\">Time histories</h2>\n<p class=\"small\">From the stable spin at elevator -19.14 deg; event times marked "
             "(recovery: alpha below 30 deg and |r| below 0.5 rad/s held for 2 s).</p>\n";
        for (const auto& name : sims) {
            const auto& r = sim_results.at(name);
            h << "<details id=\"fig-" << name << "\"><summary><b>" << name << "</b>: " << esc(r.spec.description)
              << "</summary><figure><img src=\"figures/" << name << ".svg\" alt=\"" << name << "\"><figcaption><b>" << name
              << "</b>: " << esc(r.spec.description) << " <a href=\"simulations/" << name << "/events.json\">events</a>, <a href=\"simulations/"
              << name << "/history.csv\">history</a>. Events:";
            for (const auto& e : r.events)
                if (e.type != "control" && e.type != "end") h << " " << e.type << " at " << num(e.t) << " s;";
            h << "</figcaption></figure></details>\n";
        }

        h << "<h2 id=\"drift\">Drift against the pinned baselines</h2>\n";
        try {
            if (no_drift) std::rethrow_exception(no_drift);
            const auto& items = comparison.moves;
            h << "<p>" << items.size() << " quantities moved against golden/baselines.json (written by <code>f15check bless</code>; "
                 "tolerances calibrated against last-bit noise, docs/drift.md).</p>\n";
            // Points whose type or existence changes with the last bits, compared by a looser rule
            // and listed apart: never a move, never skipped.
            if (!comparison.fragile.empty()) {
                h << "<details><summary>" << comparison.fragile.size()
                  << " fragile items changed (points marked fragile at bless: their type or existence changes under "
                     "last-bit noise)</summary><ul class=\"small\">\n";
                for (const auto& d : comparison.fragile) h << "<li>" << esc(d.what) << (d.note.empty() ? "" : ": " + esc(d.note)) << "</li>\n";
                h << "</ul></details>\n";
            }
            // The calibration's detection table, as bless computed it.
            if (pinned.contains("calibration") && pinned["calibration"].contains("detection")) {
                const json& t = pinned["calibration"]["detection"];
                h << "<details><summary>Detection table: each coefficient family's literals times 1 + " << num(t.at("relative_edit").get<double>())
                  << " alone; per quantity kind, the pinned quantities drift reports / those sensitive to the edit beyond their "
                     "tolerance (an independent difference of two runs). Written by <code>f15check bless</code>, recomputed by "
                     "<code>ctest -L drift</code>.</summary><table><tr><th>family</th>";
                for (const auto& k : t.at("kinds")) h << "<th>" << esc(k.get<std::string>()) << "</th>";
                h << "</tr>\n";
                for (const auto& row : t.at("families")) {
                    h << "<tr><td>" << esc(row.at("family").get<std::string>()) << "</td>";
                    for (const auto& k : t.at("kinds")) {
                        const json& cell = row.at("kinds").value(k.get<std::string>(), json::object());
                        const int sensitive = cell.value("sensitive", 0), reported = cell.value("reported", 0);
                        h << "<td class=\"num " << (sensitive == reported ? "ok" : "bad") << "\">" << reported << " / " << sensitive << "</td>";
                    }
                    h << "</tr>\n";
                }
                h << "</table></details>\n";
            }
            if (const std::string m = golden::trigonometry_mismatch(pinned); !m.empty()) h << "<p><b>Note:</b> " << esc(m) << ".</p>\n";
            if (!items.empty()) {
                h << "<table><tr><th>quantity</th><th>baseline</th><th>now</th><th>tolerance</th><th>claims</th></tr>\n";
                for (std::size_t i = 0; i < items.size() && i < 200; ++i) {
                    std::string cl;
                    for (const auto& c : items[i].claims) cl += c + " ";
                    const auto& d = items[i];
                    // A structural change (a point that changed type, a run that failed) has no numbers: its note says what changed.
                    const bool structural = !d.note.empty() && d.old_value == 0 && d.new_value == 0;
                    h << "<tr class=\"bad\"><td>" << esc(d.what) << (structural ? std::string() : " " + esc(d.note)) << "</td>"
                      << (structural ? "<td class=\"num\">&mdash;</td><td>" + esc(d.note) + "</td><td class=\"num\">&mdash;</td>"
                                     : "<td class=\"num\">" + num(d.old_value) + "</td><td class=\"num\">" + num(d.new_value) +
                                           "</td><td class=\"num\">" + num(d.tolerance) + "</td>")
                      << "<td>" << esc(cl) << "</td></tr>\n";
                }
                h << "</table>\n";
            }
            h << "<h2 id=\"variants\">Variants</h2>\n<p class=\"small\">Each variant's change applied to every run; what moves against the "
                 "pinned baselines (special-point parameters and event times), and which claim checks change.</p>\n";
            for (std::size_t vi = 0; vi < variants.size(); ++vi) {
                if (studies[vi].error) std::rethrow_exception(studies[vi].error);
                const std::string v = variants[vi]->name;
                const auto& [moved, edited, edited_runs, redrawn, error] = studies[vi];
                h << "<h3>" << v << "</h3>\n<table><tr><th>moved</th><th>baseline</th><th>" << v << "</th><th>change</th></tr>\n";
                int shown = 0;
                for (const auto& d : moved) {
                    const bool key = d.what.find(": parameter") != std::string::npos || d.what.find(" time") != std::string::npos || !d.note.empty();
                    if (!key || shown++ > 60) continue;
                    const bool structural = !d.note.empty() && d.old_value == 0 && d.new_value == 0;
                    h << "<tr><td>" << esc(d.what) << (structural ? std::string() : " " + esc(d.note)) << "</td>" << drift_cells(d) << "</tr>\n";
                }
                h << "</table>\n";
                for (const auto* spec : redrawn) {  // drawn in the variant's job
                    const std::string id = spec->id + "-" + v;
                    h << "<details id=\"fig-" << id << "\"><summary>" << esc(spec->title) << ": " << v << " over the baseline model</summary>"
                      << "<figure><img src=\"figures/" << id << ".svg\" alt=\"" << id << "\"><figcaption>" << esc(variant_figure_title(*spec, v))
                      << "</figcaption></figure></details>\n";
                }
                h << "<p>Claim checks that change:</p><table><tr><th>check</th><th>baseline model</th><th>" << v << "</th></tr>\n";
                for (std::size_t i = 0; i < results.size(); ++i)
                    for (std::size_t j = 0; j < results[i].checks.size(); ++j) {
                        const auto& a = results[i].checks[j];
                        const auto& b = edited[i].checks[j];
                        if (a.status == b.status && !(std::abs(a.measured - b.measured) > 1e-6 * (1 + std::abs(a.measured)))) continue;
                        h << "<tr><td>" << results[i].id << " " << esc(a.measure) << "</td><td class=\"" << status_class(a.status) << "\">" << num(a.measured)
                          << " (" << a.status << ")</td><td class=\"" << status_class(b.status) << "\">" << num(b.measured) << " (" << b.status << ")</td></tr>\n";
                    }
                h << "</table>\n";
            }
        } catch (const std::runtime_error& e) {
            h << "<p class=\"bad\">No drift check: " << esc(e.what()) << "</p>\n";
        }
        h << "<h2 id=\"sensitivity\">Transcription sensitivity</h2>\n<p class=\"small\">Each numeric rejected candidate of the spec's "
             "ambiguity table (model/spec/MODEL-SPEC.md section 12) put in alone: how many claim checks move, the largest move in units of "
             "its tolerance, and the status changes. It tells which uncertain readings of the listing matter. The checks on cycle families "
             "are left out here (continuing eight families for each of the 23 candidates would cost minutes).</p>\n"
             "<table><tr><th>ambiguity</th><th>source</th><th>literal</th><th>checks moved</th><th>largest move / tolerance</th><th>status changes</th></tr>\n";
        for (const auto& r : sensitivity.rows()) {
            std::string changes;
            for (const auto& c : r.status_changes) changes += esc(c) + "<br>";
            h << "<tr class=\"" << (r.status_changes.empty() ? (r.checks_moved ? "tol" : "ok") : "bad") << "\"><td>" << r.ambiguity << "</td><td>"
              << r.source << "</td><td class=\"num\">" << esc(r.text) << "</td><td class=\"num\">" << r.checks_moved << "</td><td class=\"num\">"
              << num(r.largest_move_over_tolerance) << " " << esc(r.largest_move_check) << "</td><td class=\"small\">" << changes << "</td></tr>\n";
        }
        h << "</table>\n";
        part_seconds["the page"] = t0.seconds();

        h << "<h2 id=\"metadata\">Run metadata</h2>\n<table>\n";
        const std::time_t now = std::time(nullptr);
        char date[64];
        std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
        h << "<tr><th>commit</th><td>" << esc(command_output("git -C '" + root.string() + "' rev-parse HEAD 2>/dev/null")) << "</td></tr>\n";
        h << "<tr><th>compiler</th><td>" << esc(__VERSION__) << "</td></tr>\n<tr><th>flags</th><td>" << esc(F15_CXX_FLAGS) << "</td></tr>\n";
        h << "<tr><th>date</th><td>" << date << "</td></tr>\n";
        for (const auto& [part, s] : part_seconds)
            h << "<tr><th>wall time: " << esc(part) << "</th><td>" << num(s.first) << " s (CPU " << num(s.second) << " s)</td></tr>\n";
        const auto [wall, cpu] = t_all.seconds();
        summary.seconds = wall;
        h << "<tr><th>wall time: whole report</th><td>" << num(wall) << " s (CPU " << num(cpu) << " s)</td></tr>\n</table>\n</body></html>\n";
        io::write_file_checked(tmp / "index.html", h.str());
    }
    folder.commit();
    return summary;
}

}  // namespace f15::reports
