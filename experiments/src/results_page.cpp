// The results page: index.html over a folder of experiment outputs, generic over kinds.
#include "orbifold/experiments/results_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>
#include <vector>

#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

namespace {

json read_json_or_null(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return nullptr;
  }
}

// Walks a dotted key path; a key that itself contains dots ("amg.strength") is matched by trying
// the longest run of parts first.
json walk(const json& j, const std::vector<std::string>& parts, size_t i) {
  if (i == parts.size()) return j;
  if (j.is_array()) {
    const std::string& p = parts[i];
    if (p.empty() || p.find_first_not_of("0123456789") != std::string::npos) return nullptr;
    const size_t idx = std::stoul(p);
    return idx < j.size() ? walk(j[idx], parts, i + 1) : json(nullptr);
  }
  if (!j.is_object()) return nullptr;
  for (size_t k = parts.size(); k > i; --k) {
    std::string key = parts[i];
    for (size_t m = i + 1; m < k; ++m) key += "." + parts[m];
    if (j.contains(key)) {
      json r = walk(j.at(key), parts, k);
      if (!r.is_null()) return r;
    }
  }
  return nullptr;
}

std::string esc(const std::string& s) {
  std::string o;
  o.reserve(s.size());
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

// A relative path as a URL (each part percent-encoded where needed).
std::string url(const std::string& rel) {
  std::string o;
  for (unsigned char c : rel) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
      o += static_cast<char>(c);
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", c);
      o += buf;
    }
  }
  return o;
}

std::string fmt(const json& v) {
  if (v.is_null()) return "&mdash;";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) {
    const double d = v.get<double>();
    char buf[32];
    if (d == 0 || (std::abs(d) >= 1e-3 && std::abs(d) < 1e6))
      std::snprintf(buf, sizeof buf, "%.4g", d);
    else
      std::snprintf(buf, sizeof buf, "%.3e", d);
    return buf;
  }
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return esc(v.get<std::string>());
  return esc(v.dump());
}

int image_rank(const std::string& name) {
  static const char* order[] = {"render.png", "transfer.png", "quads.png", "render_uv.png", "tile.png", "tiling.png"};
  for (int i = 0; i < 6; ++i)
    if (name == order[i]) return i;
  return 10;
}

struct RunFiles {
  std::string rel;                  // folder relative to the page ("" for the experiment root)
  std::vector<std::string> images;  // relative to the page
  std::vector<std::string> files;   // relative to the page
};

// Files directly in `abs` (relative names under `rel`), images sorted for display.
RunFiles list_files(const fs::path& abs, const std::string& rel) {
  RunFiles r;
  r.rel = rel;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(abs, ec)) {
    if (!fs::is_regular_file(e.path(), ec)) continue;
    const std::string name = e.path().filename().string();
    if (name == kManifestName || name.size() >= 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) continue;
    r.files.push_back(rel + name);
    if (e.path().extension() == ".png") r.images.push_back(rel + name);
  }
  std::sort(r.files.begin(), r.files.end());
  std::sort(r.images.begin(), r.images.end(), [](const std::string& a, const std::string& b) {
    const std::string na = fs::path(a).filename().string(), nb = fs::path(b).filename().string();
    const int ra = image_rank(na), rb = image_rank(nb);
    return ra != rb ? ra < rb : a < b;
  });
  return r;
}

// Headline numbers of a summary.json: the embedding's when present, else its top-level scalars.
std::vector<std::pair<std::string, json>> headline(const json& s) {
  std::vector<std::pair<std::string, json>> out;
  if (!s.is_object()) return out;
  static const char* keys[] = {"faces",
                               "distortion.area_weighted_mean",
                               "distortion.max",
                               "flipped_faces",
                               "harmonic_residual",
                               "timings_s.solve",
                               "timings_s.total"};
  for (const char* k : keys) {
    std::vector<std::string> parts;
    std::stringstream ss(k);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    const json v = walk(s, parts, 0);
    if (!v.is_null() && !v.is_structured()) out.push_back({k, v});
  }
  if (!out.empty()) return out;
  for (auto it = s.begin(); it != s.end() && out.size() < 10; ++it) {
    if (it.key() == "status" || it.key() == "git_revision" || it.key() == "message" || it.key() == "mesh") continue;
    const json& v = it.value();
    if (v.is_number() || v.is_boolean() || (v.is_string() && v.get<std::string>().size() <= 40)) out.push_back({it.key(), v});
  }
  return out;
}

struct ExperimentPage {
  std::string name;  // subfolder
  json meta, config, paper;
  std::string figure;
};

std::string first_sentence(const std::string& s) {
  const auto p = s.find(". ");
  return p == std::string::npos ? s : s.substr(0, p + 1);
}

std::string anchor(const std::string& figure) {
  std::string a = "sec-";
  for (unsigned char c : figure) a += std::isalnum(c) ? static_cast<char>(std::tolower(c)) : '-';
  return a;
}

const char* kStyle = R"(body{font-family:sans-serif;margin:1.5em auto;max-width:1400px;padding:0 1em;color:#222}
h1{font-size:1.6em}h2{margin-top:2em;border-bottom:2px solid #345;padding-bottom:.2em}h3{margin-bottom:.3em}
table{border-collapse:collapse;margin:.6em 0}td,th{border:1px solid #bbb;padding:.25em .6em;text-align:left;vertical-align:top}
th{background:#eef1f5}.ok{color:#176b2c;font-weight:bold}.bad{color:#b00020;font-weight:bold}
.figs{display:flex;flex-wrap:wrap;gap:.8em}.figs figure{margin:0;border:1px solid #ccc;padding:.3em;background:#fafafa}
.figs img{width:380px;height:auto;display:block}.figs figcaption{font-size:.85em;color:#555}
.files{font-size:.85em;color:#555}.note{color:#555;font-size:.9em}.desc{max-width:70em})";

// Checks, once loaded, that every image decoded; the result goes on <body data-images-ok> for
// the headless browser check (scripts/check_results_page.sh). The page reads fine without it.
const char* kScript = R"(<script>
window.addEventListener('load',function(){var im=document.images,ok=0,bad=[];
for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0)ok++;else bad.push(im[i].getAttribute('src'));}
document.body.setAttribute('data-images-ok',ok+'/'+im.length);
document.body.setAttribute('data-images-missing',bad.join(' '));});
</script>)";

}  // namespace

json lookup_output_value(const std::string& experiment_dir, const std::string& ref) {
  const auto colon = ref.find(':');
  if (colon == std::string::npos) return nullptr;
  const std::string file = ref.substr(0, colon), key = ref.substr(colon + 1);
  if (file.empty() || file[0] == '/' || file.find("..") != std::string::npos) return nullptr;
  const json j = read_json_or_null(fs::path(experiment_dir) / file);
  if (j.is_null()) return nullptr;
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  return walk(j, parts, 0);
}

int write_results_page(const std::string& dir, const std::string& title) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw IOError(dir + ": not a folder");
  std::vector<ExperimentPage> exps;
  std::vector<std::string> subs;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (fs::is_directory(e.path(), ec) && fs::is_regular_file(e.path() / "meta.json", ec))
      subs.push_back(e.path().filename().string());
  std::sort(subs.begin(), subs.end());
  for (const auto& s : subs) {
    ExperimentPage p;
    p.name = s;
    p.meta = read_json_or_null(fs::path(dir) / s / "meta.json");
    p.config = read_json_or_null(fs::path(dir) / s / "config.resolved.json");
    if (p.meta.is_object() && p.meta.contains("paper")) p.paper = p.meta["paper"];
    p.figure = p.paper.is_object() && p.paper.contains("figure") ? p.paper["figure"].get<std::string>() : s;
    exps.push_back(std::move(p));
  }
  // Sections in order of first appearance of their figure.
  std::vector<std::string> figures;
  std::map<std::string, std::vector<const ExperimentPage*>> by_figure;
  for (const auto& p : exps) {
    if (!by_figure.count(p.figure)) figures.push_back(p.figure);
    by_figure[p.figure].push_back(&p);
  }

  std::ostringstream h;
  int images = 0;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << esc(title) << "</title>\n<style>"
    << kStyle << "</style></head>\n<body>\n<h1>" << esc(title) << "</h1>\n";
  h << "<p class=\"note\">" << exps.size() << " experiments, written by orbifold " << esc(version_string()) << " ("
    << esc(git_revision()) << "). Every picture links to its full-size file; every run lists its raw outputs.</p>\n";

  auto desc_of = [](const ExperimentPage& p) {
    if (p.paper.is_object() && p.paper.contains("title")) return p.paper["title"].get<std::string>();
    if (p.config.is_object() && p.config.contains("description") && p.config["description"].is_string())
      return first_sentence(p.config["description"].get<std::string>());
    return std::string();
  };
  auto exp_dir = [&](const ExperimentPage& p) { return (fs::path(dir) / p.name).string(); };

  // Gallery.
  h << "<h2 id=\"gallery\">Gallery</h2>\n<table><tr><th>figure</th><th>config</th><th>what it shows</th>"
       "<th>paper</th><th>ours</th></tr>\n";
  for (const auto& p : exps) {
    std::string paper_num = "&mdash;", ours = "&mdash;";
    if (p.paper.is_object() && p.paper.contains("numbers") && !p.paper["numbers"].empty()) {
      const json& n = p.paper["numbers"][0];
      paper_num = esc(n["what"].get<std::string>()) + ": " + (n.contains("paper") ? fmt(n["paper"]) : "&mdash;");
      if (n.contains("ours")) ours = fmt(lookup_output_value(exp_dir(p), n["ours"].get<std::string>()));
    }
    h << "<tr><td><a href=\"#" << anchor(p.figure) << "\">" << esc(p.figure) << "</a></td><td><a href=\""
      << url(p.name + "/config.resolved.json") << "\">" << esc(p.name) << "</a></td><td>" << esc(desc_of(p))
      << "</td><td>" << paper_num << "</td><td>" << ours << "</td></tr>\n";
  }
  h << "</table>\n";

  for (const auto& fig : figures) {
    h << "<h2 id=\"" << anchor(fig) << "\">" << esc(fig) << "</h2>\n";
    for (const ExperimentPage* pp : by_figure[fig]) {
      const ExperimentPage& p = *pp;
      h << "<h3>" << esc(p.name);
      if (p.meta.is_object() && p.meta.contains("kind")) h << " <span class=\"note\">(kind " << fmt(p.meta["kind"]) << ")</span>";
      h << "</h3>\n";
      if (p.config.is_object() && p.config.contains("description") && p.config["description"].is_string())
        h << "<p class=\"desc\">" << esc(p.config["description"].get<std::string>()) << "</p>\n";
      if (p.paper.is_object() && p.paper.contains("mesh"))
        h << "<p><b>Mesh:</b> " << esc(p.paper["mesh"].get<std::string>()) << "</p>\n";
      if (p.meta.is_object() && p.meta.contains("error"))
        h << "<p class=\"bad\">The experiment did not run: " << fmt(p.meta["error"]) << "</p>\n";
      if (p.paper.is_object() && p.paper.contains("numbers") && !p.paper["numbers"].empty()) {
        h << "<table><tr><th>number</th><th>paper</th><th>ours</th><th>note</th></tr>\n";
        for (const json& n : p.paper["numbers"]) {
          h << "<tr><td>" << esc(n["what"].get<std::string>()) << "</td><td>"
            << (n.contains("paper") ? fmt(n["paper"]) : "&mdash;") << "</td><td>";
          if (n.contains("ours")) {
            const std::string ref = n["ours"].get<std::string>();
            const json v = lookup_output_value(exp_dir(p), ref);
            h << fmt(v);
            if (v.is_null()) h << " <span class=\"bad\">(missing: " << esc(ref) << ")</span>";
          } else {
            h << "&mdash;";
          }
          h << "</td><td class=\"note\">" << (n.contains("note") ? esc(n["note"].get<std::string>()) : "") << "</td></tr>\n";
        }
        h << "</table>\n";
      }
      if (p.meta.is_object() && p.meta.contains("total_s"))
        h << "<p class=\"note\">wall time " << fmt(p.meta["total_s"]) << " s; <a href=\"" << url(p.name + "/meta.json")
          << "\">meta.json</a>, <a href=\"" << url(p.name + "/config.resolved.json") << "\">config.resolved.json</a></p>\n";

      // Runs: meta.json's order, then any other subfolder; then files at the experiment's root.
      std::vector<std::string> runs;
      if (p.meta.is_object() && p.meta.contains("runs") && p.meta["runs"].is_array())
        for (const json& r : p.meta["runs"])
          if (r.contains("name") && r["name"].is_string()) runs.push_back(r["name"].get<std::string>());
      std::vector<std::string> others;
      for (const auto& e : fs::directory_iterator(fs::path(dir) / p.name, ec))
        if (fs::is_directory(e.path(), ec)) others.push_back(e.path().filename().string());
      std::sort(others.begin(), others.end());
      for (const auto& o : others)
        if (std::find(runs.begin(), runs.end(), o) == runs.end()) runs.push_back(o);
      auto show = [&](const RunFiles& rf, const std::string& heading, const json& summary) {
        if (rf.files.empty() && heading.empty()) return;
        if (!heading.empty()) {
          h << "<h4>" << esc(heading);
          if (summary.is_object() && summary.contains("status")) {
            const std::string st = summary["status"].is_string() ? summary["status"].get<std::string>() : summary["status"].dump();
            h << ": <span class=\"" << (st == "ok" ? "ok" : "bad") << "\">" << esc(st) << "</span>";
          }
          h << "</h4>\n";
          if (summary.is_object() && summary.contains("message") && summary["message"].is_string() &&
              !summary["message"].get<std::string>().empty())
            h << "<p class=\"note\">" << esc(summary["message"].get<std::string>()) << "</p>\n";
          const auto nums = headline(summary);
          if (!nums.empty()) {
            h << "<table><tr>";
            for (const auto& kv : nums) h << "<th>" << esc(kv.first) << "</th>";
            h << "</tr><tr>";
            for (const auto& kv : nums) h << "<td>" << fmt(kv.second) << "</td>";
            h << "</tr></table>\n";
          }
        }
        if (!rf.images.empty()) {
          h << "<div class=\"figs\">\n";
          for (const auto& img : rf.images) {
            h << "<figure><a href=\"" << url(img) << "\"><img src=\"" << url(img) << "\" alt=\"" << esc(img)
              << "\"></a><figcaption>" << esc(fs::path(img).filename().string()) << "</figcaption></figure>\n";
            ++images;
          }
          h << "</div>\n";
        }
        if (!rf.files.empty()) {
          h << "<p class=\"files\">files:";
          for (const auto& f : rf.files) h << " <a href=\"" << url(f) << "\">" << esc(fs::path(f).filename().string()) << "</a>";
          h << "</p>\n";
        }
      };
      for (const auto& r : runs) {
        const fs::path rd = fs::path(dir) / p.name / r;
        if (!fs::is_directory(rd, ec)) continue;
        show(list_files(rd, p.name + "/" + r + "/"), r, read_json_or_null(rd / "summary.json"));
        // One more level (kinds that nest their outputs).
        std::vector<std::string> nested;
        for (const auto& e : fs::directory_iterator(rd, ec))
          if (fs::is_directory(e.path(), ec)) nested.push_back(e.path().filename().string());
        std::sort(nested.begin(), nested.end());
        for (const auto& n : nested)
          show(list_files(rd / n, p.name + "/" + r + "/" + n + "/"), r + "/" + n, read_json_or_null(rd / n / "summary.json"));
      }
      RunFiles root = list_files(fs::path(dir) / p.name, p.name + "/");
      // meta.json and config.resolved.json are linked above; show the root's other files.
      root.files.erase(std::remove_if(root.files.begin(), root.files.end(),
                                      [&](const std::string& f) {
                                        return f == p.name + "/meta.json" || f == p.name + "/config.resolved.json";
                                      }),
                       root.files.end());
      if (!root.files.empty()) show(root, "", nullptr);
    }
  }
  h << kScript << "\n</body></html>\n";
  write_text_file_atomic((fs::path(dir) / "index.html").string(), h.str());
  return images;
}

}  // namespace orb
