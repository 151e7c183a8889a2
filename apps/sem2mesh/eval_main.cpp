// sem_eval: oxide accuracy of sem2mesh's segmentation on annotated SEM images, a parameter grid and
// its leave-one-out cross-validation.
//
// Description:
//   Takes every IMAGE.tif in --data that has an IMAGE_annot.tif beside it (nonzero = oxide or a crack
//   in it), segments it (libs/image/src/sem_segment.cpp) and scores the oxide band against the mask
//   (libs/image/src/sem_accuracy.cpp): IoU and the signed error of the mean thickness.
//   With --grid, every combination of the listed values is run (the defaults first); --loocv then
//   picks, for each image held out, the combination that is best on the others (worst IoU, thickness
//   errors within --max-thickness-error) and reports the held-out image's scores with it.
//
// Usage:
//   sem_eval --data DIR [--param NAME=VALUE]... [--grid NAME=V1,V2,...]... [--csv scores.csv]
//            [--loocv loocv.json] [--overlays DIR [--overlay-width PX]] [--max-thickness-error 0.05]
//
// Sample runs:
//   sem_eval --data ../shared/data/sem --overlays docs/images --overlay-width 512   # sem_oxide_STEM.png
//   sem_eval --data ../shared/data/sem --grid void_split=0.1,0.2,0.3 --grid void_weight=0.25,0.5,1 --loocv loocv.json
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/output_guard.hpp"
#include "tbc/image/sem_accuracy.hpp"

namespace {
namespace fs = std::filesystem;

struct Annotated {
  std::string stem;
  cv::Mat grey, truth;
};

std::vector<Annotated> load_annotated(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw tbc::IoError(dir.string() + ": --data is not a directory");
  std::vector<Annotated> v;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const std::string tag = "_annot.tif";
    if (name.size() <= tag.size() || name.compare(name.size() - tag.size(), tag.size(), tag) != 0) continue;
    const std::string stem = name.substr(0, name.size() - tag.size());
    const fs::path image = dir / (stem + ".tif");
    if (!fs::exists(image)) continue;
    Annotated a{stem, tbc::read_sem_image(image).grey, cv::imread(e.path().string(), cv::IMREAD_UNCHANGED)};
    if (a.truth.empty() || a.truth.type() != CV_8UC1)
      throw tbc::InputError(e.path().string() + ": not an 8-bit one-channel mask");
    v.push_back(std::move(a));
  }
  if (v.empty()) throw tbc::InputError(dir.string() + ": no IMAGE.tif with IMAGE_annot.tif beside it");
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.stem < b.stem; });
  return v;
}

std::pair<std::string, std::string> split_eq(const std::string& s, const char* flag) {
  const auto eq = s.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == s.size())
    throw tbc::InputError(std::string(flag) + " '" + s + "': expected NAME=VALUE");
  return {s.substr(0, eq), s.substr(eq + 1)};
}

double parse_number(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size()) throw tbc::InputError(what + ": '" + s + "' is not a number");
  return v;
}

/// All combinations of the grid's values over `base`, `base` itself first.
std::vector<tbc::SegmentOptions> grid_candidates(const tbc::SegmentOptions& base, const std::vector<std::string>& grid,
                                                 std::vector<std::string>& names) {
  std::vector<std::vector<double>> values;
  for (const auto& g : grid) {
    const auto [name, list] = split_eq(g, "--grid");
    tbc::get_segment_param(base, name);  // unknown names fail here
    names.push_back(name);
    values.emplace_back();
    std::stringstream in(list);
    for (std::string item; std::getline(in, item, ',');) values.back().push_back(parse_number(item, "--grid " + name));
  }
  std::vector<tbc::SegmentOptions> c{base};
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::vector<tbc::SegmentOptions> next;
    for (const auto& o : c)
      for (double v : values[k]) {
        tbc::SegmentOptions n = o;
        tbc::set_segment_param(n, names[k], v);
        next.push_back(n);
      }
    c = std::move(next);
  }
  if (!names.empty()) c.insert(c.begin(), base);  // the defaults first: ties go to them
  return c;
}

std::string describe(const tbc::SegmentOptions& o, const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%s=%g", s.empty() ? "" : " ", n.c_str(), tbc::get_segment_param(o, n));
    s += buf;
  }
  return s.empty() ? "defaults" : s;
}

tbc::OxideScore run_one(const Annotated& a, const tbc::SegmentOptions& o, const fs::path& overlays, int overlay_width) {
  try {
    const auto seg = tbc::segment_sem(a.grey, o, a.stem);
    if (!overlays.empty()) {
      std::vector<std::uint8_t> buf;
      cv::Mat ov = tbc::oxide_comparison_overlay(a.grey, seg, a.truth);
      if (overlay_width > 0 && overlay_width < ov.cols)
        cv::resize(ov, ov, cv::Size(overlay_width, ov.rows * overlay_width / ov.cols), 0, 0, cv::INTER_AREA);
      cv::imencode(".png", ov, buf);
      tbc::write_text_atomic(overlays / ("sem_oxide_" + a.stem + ".png"), std::string(buf.begin(), buf.end()));
    }
    return tbc::score_oxide(seg, a.truth);
  } catch (const tbc::InputError&) {  // "no TGO found" with these constants: the worst score
    return {0, 0, 0, 1};
  }
}

int eval_main(int argc, char** argv) {
  CLI::App app{"sem_eval: oxide IoU and thickness error of the SEM segmentation on annotated images; grid and leave-one-out"};
  std::string data, csv, loocv, overlays;
  std::vector<std::string> params, grid;
  double max_err = 0.05;
  int overlay_width = 0;
  app.add_option("--data", data, "folder with IMAGE.tif and IMAGE_annot.tif pairs")->required();
  app.add_option("--param", params, "NAME=VALUE: a segmentation constant (" + [] {
    std::string s;
    for (const auto& n : tbc::segment_param_names()) s += (s.empty() ? "" : ", ") + n;
    return s;
  }() + ")");
  app.add_option("--grid", grid, "NAME=V1,V2,...: values to try (every combination)");
  app.add_option("--csv", csv, "scores of every candidate on every image");
  app.add_option("--loocv", loocv, "leave-one-out table (JSON)");
  app.add_option("--overlays", overlays, "folder for comparison overlays (first candidate only)");
  app.add_option("--overlay-width", overlay_width, "scale the overlays down to this width [px] (0: full size)");
  app.add_option("--max-thickness-error", max_err, "thickness constraint of the leave-one-out choice")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : tbc::kExitInput;
  }
  tbc::set_log_prefix("sem_eval");
  tbc::SegmentOptions base;
  for (const auto& p : params) tbc::set_segment_param_text(base, p);
  std::vector<std::string> names;
  const auto candidates = grid_candidates(base, grid, names);
  if (!overlays.empty()) tbc::check_output_path(fs::path(overlays) / "x.png", "--overlays");
  const auto images = load_annotated(data);
  // The tables and overlays must not land on an image or annotation of --data, nor on each other.
  tbc::OutputPlan plan;
  for (const auto& e : fs::directory_iterator(data))
    if (e.is_regular_file()) plan.input(e.path(), "a file of --data");
  plan.output(csv, "--csv");
  plan.output(loocv, "--loocv");
  if (!overlays.empty())
    for (const auto& a : images) plan.output(fs::path(overlays) / ("sem_oxide_" + a.stem + ".png"), "an overlay in --overlays");
  plan.check();

  std::vector<std::vector<tbc::OxideScore>> scores(candidates.size());
  std::ostringstream table;
  table << "candidate,settings,image,iou,thickness_px,truth_thickness_px,thickness_error\n";
  for (std::size_t c = 0; c < candidates.size(); ++c)
    for (const auto& a : images) {
      scores[c].push_back(run_one(a, candidates[c], c == 0 ? fs::path(overlays) : fs::path(), overlay_width));
      const auto& s = scores[c].back();
      char buf[512];
      std::snprintf(buf, sizeof buf, "%zu,%s,%s,%.4f,%.2f,%.2f,%.4f\n", c, describe(candidates[c], names).c_str(),
                    a.stem.c_str(), s.iou, s.thickness, s.truth_thickness, s.thickness_error);
      table << buf;
      if (c == 0) std::printf("%s", buf);
    }
  if (!csv.empty()) tbc::write_text_atomic(csv, table.str());
  if (loocv.empty()) {
    plan.commit();
    return tbc::kExitOk;
  }

  nlohmann::json j;
  j["method"] = "leave-one-out over the annotated images: for each image held out, the grid candidate with the "
                "highest worst IoU on the others among those with every thickness error within the limit "
                "(none meeting it: the smallest worst thickness error); ties to the defaults";
  j["max_thickness_error"] = max_err;
  j["images"] = images.size();
  j["candidates"] = candidates.size();
  j["grid"] = grid;
  j["defaults"] = describe(candidates[0], names);
  for (const auto& r : tbc::leave_one_out(scores, max_err)) {
    const auto& s = scores[r.candidate][r.held_out];
    const auto& d = scores[0][r.held_out];
    j["folds"].push_back({{"held_out", images[r.held_out].stem},
                          {"chosen", describe(candidates[r.candidate], names)},
                          {"train_constraint_met", r.constraint_met},
                          {"train_worst_iou", r.train_worst_iou},
                          {"train_worst_thickness_error", r.train_worst_thickness_error},
                          {"held_out_iou", s.iou},
                          {"held_out_thickness_error", s.thickness_error},
                          {"defaults_iou", d.iou},
                          {"defaults_thickness_error", d.thickness_error}});
    std::printf("held out %s: chosen %s (train worst IoU %.3f, worst |thickness error| %.1f %%) -> IoU %.3f, thickness %+.1f %%\n",
                images[r.held_out].stem.c_str(), describe(candidates[r.candidate], names).c_str(), r.train_worst_iou,
                100 * r.train_worst_thickness_error, s.iou, 100 * s.thickness_error);
  }
  tbc::write_text_atomic(loocv, j.dump(2) + "\n");
  plan.commit();
  return tbc::kExitOk;
}

}  // namespace

int main(int argc, char** argv) { return tbc::run_tool("sem_eval", eval_main, argc, argv); }
