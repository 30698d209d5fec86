// The validation report (label `report`): built whole, it is complete (every claim id, every
// figure it references exists and is well-formed SVG, no broken links), and its AUTO-07p files
// read back to the same special points as the JSON.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <iostream>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <unistd.h>

#include "f15/golden/scorecard.hpp"
#include "f15/golden/thesis_runs.hpp"
#include "f15/aircraft/auto_format.hpp"
#include "f15/reports/report.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The report: the one CTest's fixture test built ("report: build the validation report", with
// `f15check report`), which every test case of this binary reads; run alone (no fixture), the
// binary builds it once into a temporary folder.
const fs::path& report_dir() {
    static bool temporary = false;
    static const fs::path dir = [] {
        const fs::path fixture = F15_REPORT_FIXTURE_DIR;
        if (fs::exists(fixture / "index.html")) return fixture;
        const fs::path d = fs::temp_directory_path() / ("f15check_report_" + std::to_string(::getpid()));
        std::ostringstream progress;
        f15::reports::write_report(d, progress);
        temporary = true;
        return d;
    }();
    // A temporary report is removed when the test binary exits.
    static const struct Cleanup {
        ~Cleanup() {
            std::error_code ec;
            if (temporary) fs::remove_all(dir, ec);
        }
    } cleanup;
    return dir;
}

// The plot frames and the legend boxes of a gnuplot SVG, from gnuplot's own output: closed
// axis-aligned rectangles stroked in the report's border colour (#444444) and in its key-box
// colour (#bbbbbb). gnuplot draws a frame twice (behind and in front of the data): once each here.
struct Rect {
    double x0, y0, x1, y1;
    bool operator==(const Rect& o) const { return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1; }
};
struct Geometry {
    std::vector<Rect> frames, keys;
};
Geometry frames_and_key_boxes(const std::string& svg) {
    static const std::regex rect(
        R"re(<path stroke='rgb\(\s*([0-9]+),\s*([0-9]+),\s*([0-9]+)\)'\s+d='M([0-9.]+),([0-9.]+) L([0-9.]+),([0-9.]+) L([0-9.]+),([0-9.]+) L([0-9.]+),([0-9.]+) L([0-9.]+),([0-9.]+) Z\s*'/>)re");
    Geometry g;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), rect); it != std::sregex_iterator(); ++it) {
        const std::string colour = std::string((*it)[1]) + "," + std::string((*it)[2]) + "," + std::string((*it)[3]);
        double v[10];
        for (int k = 0; k < 10; ++k) v[k] = std::stod((*it)[k + 4]);
        const Rect r{std::min(v[0], v[4]), std::min(v[1], v[5]), std::max(v[0], v[4]), std::max(v[1], v[5])};
        if (colour != "68,68,68" && colour != "187,187,187") continue;  // e.g. a key sample's outline
        auto& list = colour == "68,68,68" ? g.frames : g.keys;
        if (std::find(list.begin(), list.end(), r) == list.end()) list.push_back(r);
    }
    return g;
}
bool overlap(const Rect& a, const Rect& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

}  // namespace

// One test case, one report build: each SECTION re-enters the case (Catch2), and the report is
// built on first use only (report_dir); three test cases would build it three times over.
TEST_CASE("the validation report is complete, its links resolve, and its AUTO files agree with the JSON", "[report]") {
    SECTION("the report names every claim id with its status") {
        const std::string html = slurp(report_dir() / "index.html");
        REQUIRE_FALSE(html.empty());
        const auto claims = f15::golden::load_claims();
        for (const auto& c : claims.at("claims")) {
            INFO(c.at("id").get<std::string>());
            CHECK(html.find("<b>" + c.at("id").get<std::string>() + "</b>") != std::string::npos);
        }
        CHECK(html.find("id=\"metadata\"") != std::string::npos);
        CHECK(html.find("</html>") != std::string::npos);
    }
    SECTION("each claim's cell has the colour of its worst check, and as many are red as are discrepant") {
        const std::string html = slurp(report_dir() / "index.html");
        const std::regex cell(R"re(class="(ok|tol|bad|pend)" data-claim-status="([a-z-]+)")re");
        const std::map<std::string, std::string> colour = {
            {"reproduced", "ok"}, {"reproduced-within-tolerance", "tol"}, {"discrepant", "bad"}};
        int cells = 0, red = 0;
        for (auto it = std::sregex_iterator(html.begin(), html.end(), cell); it != std::sregex_iterator(); ++it) {
            ++cells;
            const std::string cls = (*it)[1], status = (*it)[2];
            INFO(status);
            CHECK(cls == (colour.count(status) ? colour.at(status) : std::string("pend")));
            red += cls == "bad";
        }
        int discrepant = 0, with_checks = 0;
        for (const auto& c : f15::golden::evaluate_claims(f15::golden::load_claims())) {
            with_checks += !c.checks.empty();
            discrepant += c.status == "discrepant";
        }
        CHECK(cells == with_checks);
        CHECK(red == discrepant);
    }
    SECTION("every link and figure of the report resolves, and every figure is SVG") {
        const std::string html = slurp(report_dir() / "index.html");
        const std::regex ref(R"re((?:src|href)="([^"#][^"]*)")re");
        int links = 0, figures = 0;
        for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator(); ++it) {
            const std::string target = (*it)[1];
            INFO(target);
            ++links;
            CHECK(fs::exists(report_dir() / target));
            if (target.size() > 4 && target.substr(target.size() - 4) == ".svg") {
                ++figures;
                const std::string svg = slurp(report_dir() / target);
                CHECK(svg.rfind("<?xml", 0) == 0);
                CHECK(svg.find("<svg") != std::string::npos);
                CHECK(svg.find("</svg>") != std::string::npos);
            }
        }
        // In-page anchors: every #fig-NAME link has its figure.
        const std::regex anchor(R"re(href="#([^"]+)")re");
        for (auto it = std::sregex_iterator(html.begin(), html.end(), anchor); it != std::sregex_iterator(); ++it) {
            INFO((*it)[1]);
            CHECK(html.find("id=\"" + std::string((*it)[1]) + "\"") != std::string::npos);
        }
        CHECK(figures >= 52);  // 27 diagrams, 8 thesis figures, 4 region maps and 14 time histories
        CHECK(links > figures);
        // The two-parameter curves' outputs and the region maps.
        const auto names = f15::golden::thesis_curve_names();
        REQUIRE(names.size() == 6);
        for (const auto& name : names) {
            INFO(name);
            const auto doc = nlohmann::json::parse(slurp(report_dir() / "curves" / name / "curve.json"));
            CHECK(doc.at("schema") == "f15check-curve/1");
            CHECK(nlohmann::json::parse(slurp(report_dir() / "curves" / name / "special_points.json")).is_array());
            CHECK(fs::exists(report_dir() / "curves" / name / "curve.csv"));
        }
        for (const char* map : {"map_stable_spin", "map_wing_rock_total_thrust", "map_wing_rock_thrust_difference", "map_spin_fold_right_engine"}) {
            INFO(map);
            const std::string svg = slurp(report_dir() / "figures" / (std::string(map) + ".svg"));
            CHECK(svg.find("<svg") != std::string::npos);
            CHECK(slurp(report_dir() / "index.html").find("figures/" + std::string(map) + ".svg") != std::string::npos);
        }
    }
    SECTION("no legend box lies on a plot frame: every key is outside the data (gnuplot's own geometry)") {
        int figures = 0;
        for (const auto& e : fs::directory_iterator(report_dir() / "figures")) {
            if (e.path().extension() != ".svg") continue;
            ++figures;
            const auto g = frames_and_key_boxes(slurp(e.path()));
            INFO(e.path().filename().string());
            CHECK(g.frames.size() >= 1);
            CHECK(g.keys.size() >= 1);
            for (const auto& k : g.keys)
                for (const auto& f : g.frames) {
                    INFO("key [" << k.x0 << ", " << k.x1 << "] x [" << k.y0 << ", " << k.y1 << "], frame [" << f.x0 << ", " << f.x1
                                 << "] x [" << f.y0 << ", " << f.y1 << "]");
                    CHECK_FALSE(overlap(k, f));
                }
        }
        CHECK(figures >= 52);
    }
    SECTION("the thesis figures of reports/figures.json are drawn, first, each beside its claims' values") {
        const std::string html = slurp(report_dir() / "index.html");
        const auto cfg = nlohmann::json::parse(slurp(fs::path(F15_SOURCE_DIR) / "reports" / "figures.json"));
        REQUIRE(cfg.at("composites").size() >= 8);
        const auto first_run_figure = html.find("<details id=\"fig-");
        for (const auto& c : cfg.at("composites")) {
            const std::string id = c.at("id");
            INFO(id);
            CHECK(fs::exists(report_dir() / "figures" / (id + ".svg")));
            const auto at = html.find("<figure id=\"fig-" + id + "\">");
            REQUIRE(at != std::string::npos);
            CHECK(at < first_run_figure);
            for (const auto& claim : c.at("claims")) {
                const auto table = html.find("<table>", at);
                const auto end = html.find("</div>", at);
                CHECK(html.substr(table, end - table).find("<b>" + claim.get<std::string>() + "</b>") != std::string::npos);
            }
        }
    }
    SECTION("the AUTO-format files read back to the special points of the JSON") {
        int runs = 0;
        for (const auto& e : fs::directory_iterator(report_dir() / "runs")) {
            const std::string name = e.path().filename().string();
            INFO(name);
            const auto all_labels = f15::aircraft::read_auto_labels(slurp(e.path() / ("b." + name)));
            const auto specials = nlohmann::json::parse(slurp(e.path() / "special_points.json"));
            // Each branch's first row is labelled EP (AUTO's start), which the JSON does not list;
            // its end, EP or MX (-9) after a failure, is the JSON's EP.
            std::vector<f15::aircraft::AutoLabel> labels;
            for (std::size_t i = 0; i < all_labels.size(); ++i) {
                CHECK(all_labels[i].label == static_cast<int>(i + 1));
                if (std::abs(all_labels[i].point) != 1) labels.push_back(all_labels[i]);
            }
            REQUIRE(labels.size() == specials.size());
            const std::map<std::string, int> code = {{"BP", 1}, {"LP", 2}, {"HB", 3}, {"EP", 9}, {"NS-fit", -4}};
            for (std::size_t i = 0; i < labels.size(); ++i) {
                CHECK(std::abs(labels[i].type) == code.at(specials[i]["type"]) * (specials[i]["type"] == "NS-fit" ? -1 : 1));
                CHECK(labels[i].branch == specials[i]["branch"].get<int>() + 1);
                // ES19.10E3 keeps 11 significant digits.
                const double v = specials[i]["parameter"]["value"];
                CHECK(std::abs(labels[i].parameter - v) <= 1e-10 * std::max(1.0, std::abs(v)));
            }
            ++runs;
        }
        int files = 0;
        for (const auto& f : fs::directory_iterator(f15::golden::repository_root() + "/checks/f15/runs"))
            files += f.path().extension() == ".json" && f15::aircraft::run_file_kind(f.path()) == "equilibrium";
        CHECK(runs == files);
    }
}

namespace {

// The browser: Debian's chromium (tools/install-chromium.sh installs it), or none.
std::string find_chromium() {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string d; std::getline(dirs, d, ':');)
        for (const char* name : {"chromium", "chromium-browser"})
            if (!d.empty() && fs::exists(fs::path(d) / name)) return (fs::path(d) / name).string();
    return "";
}

// A page that shows the report in a 1280-pixel-wide frame, opens every folded section, waits for
// every image, and writes what it saw as JSON into <pre id="result">.
std::string probe_page(const fs::path& report) {
    return R"(<!DOCTYPE html><html><body><pre id="result">pending</pre>
<iframe id="f" style="width:1280px;height:900px;border:0" src="file://)" + report.string() + R"(/index.html"></iframe>
<script>
const f = document.getElementById('f');
f.addEventListener('load', async () => {
  const out = {};
  try {
    const d = f.contentDocument;
    d.querySelectorAll('details').forEach(x => x.open = true);
    const imgs = [...d.images];
    await Promise.all(imgs.map(i => i.complete ? null : new Promise(r => { i.onload = r; i.onerror = r; })));
    out.images = imgs.length;
    out.broken = imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src'));
    out.scroll_width = d.documentElement.scrollWidth;
    out.client_width = d.documentElement.clientWidth;
    out.claims = [...d.querySelectorAll('td[data-claim-status]')].map(td => {
      const rows = [];
      let tr = td.parentElement;
      for (let k = 0; k < td.rowSpan && tr; ++k, tr = tr.nextElementSibling) rows.push(tr.className);
      return {id: td.querySelector('b').textContent, status: td.dataset.claimStatus,
              colour: getComputedStyle(td).backgroundColor, rows: rows};
    });
  } catch (e) { out.error = String(e); }
  document.getElementById('result').textContent = JSON.stringify(out);
});
</script></body></html>)";
}

}  // namespace

// What a person sees: the report rendered by headless Chromium. Skipped (CTest SKIP) where
// chromium is not installed.
TEST_CASE("the report in a browser: every image loads, no horizontal overflow, claim colours are the worst status", "[report][browser]") {
    const std::string chromium = find_chromium();
    if (chromium.empty()) {
        std::cout << "browser checks SKIPPED: chromium is not installed (tools/install-chromium.sh installs it)\n";
        return;
    }
    const fs::path work = fs::temp_directory_path() / ("f15check_browser_" + std::to_string(::getpid()));
    fs::create_directories(work / "profile");
    std::ofstream(work / "probe.html") << probe_page(fs::absolute(report_dir()));
    const std::string cmd = "'" + chromium + "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                            "--disable-background-networking --disable-component-update --disable-sync --allow-file-access-from-files "
                            "--window-size=1400,1000 --virtual-time-budget=60000 --user-data-dir='" + (work / "profile").string() +
                            "' --dump-dom 'file://" + (work / "probe.html").string() + "' > '" + (work / "dom.html").string() + "' 2> '" +
                            (work / "chromium.log").string() + "'";
    const int rc = std::system(cmd.c_str());
    INFO(slurp(work / "chromium.log"));
    REQUIRE(WIFEXITED(rc));
    REQUIRE(WEXITSTATUS(rc) == 0);
    const std::string dom = slurp(work / "dom.html");
    const auto a = dom.find("<pre id=\"result\">"), b = dom.find("</pre>");
    REQUIRE(a != std::string::npos);
    REQUIRE(b != std::string::npos);
    std::string text = dom.substr(a + 17, b - a - 17);
    for (const auto& [entity, c] : {std::pair<std::string, std::string>{"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}})
        for (std::size_t p; (p = text.find(entity)) != std::string::npos;) text.replace(p, entity.size(), c);
    INFO(text.substr(0, 2000));
    REQUIRE(text != "pending");
    const auto seen = nlohmann::json::parse(text);
    REQUIRE_FALSE(seen.contains("error"));
    // Every image loads.
    CHECK(seen.at("images").get<int>() >= 52);
    CHECK(seen.at("broken").empty());
    // No horizontal overflow at 1280 pixels, every section open.
    CHECK(seen.at("scroll_width").get<int>() <= seen.at("client_width").get<int>());
    // Each claim's cell is drawn in its status's colour, and its status is the worst of its checks'.
    const std::map<std::string, std::string> colour = {{"reproduced", "rgb(223, 240, 216)"},
                                                       {"reproduced-within-tolerance", "rgb(252, 243, 207)"},
                                                       {"discrepant", "rgb(248, 215, 218)"}};
    const std::map<std::string, int> rank = {{"ok", 0}, {"tol", 1}, {"bad", 2}};
    const std::map<int, std::string> status_of = {{0, "reproduced"}, {1, "reproduced-within-tolerance"}, {2, "discrepant"}};
    REQUIRE(seen.at("claims").size() >= 30);
    for (const auto& c : seen.at("claims")) {
        INFO(c.dump());
        const std::string status = c.at("status");
        REQUIRE(colour.count(status));
        CHECK(c.at("colour") == colour.at(status));
        int worst = 0;
        for (const auto& row : c.at("rows")) worst = std::max(worst, rank.at(row.get<std::string>()));
        CHECK(status == status_of.at(worst));
    }
    fs::remove_all(work);
}
