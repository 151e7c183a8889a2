// sem_synth: a synthetic SEM cross-section of a TBC with its ground-truth label mask.
//
// Description:
//   Draws banded BC / TGO / porous TC layers with sinusoidal or random-rough interfaces, blur,
//   brightness drift and SEM-like noise (libs/image/src/synthetic_sem.cpp), deterministic by seed.
//   Writes the grey image and, optionally, the truth mask (0 pore, 1 BC, 2 TGO, 3 TC).
//
// Usage:
//   sem_synth -o sem.png [--truth truth.png] [--width W] [--height H] [--seed S] [--noise SIGMA]
//             [--drift D] [--rough] [--tgo-thickness PX] [--amplitude PX] [--wavelength PX] [--porosity F] [--pore-radius PX]
//
// Sample runs:
//   sem_synth -o data/sem/synthetic_tbc.png --truth data/sem/synthetic_tbc_truth.png --noise 12 --drift 0.1
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/output_guard.hpp"
#include "tbc/image/synthetic_sem.hpp"

namespace {

void write_png(const std::string& path, const cv::Mat& m) {
  std::vector<std::uint8_t> buf;
  if (!cv::imencode(".png", m, buf)) throw tbc::IoError(path + ": PNG encoding failed");
  tbc::write_text_atomic(path, std::string(buf.begin(), buf.end()));
}

int synth_main(int argc, char** argv) {
  CLI::App app{"sem_synth: synthetic TBC SEM cross-section with ground truth (lengths in pixels)"};
  tbc::SyntheticSemOptions o;
  std::string output, truth;
  app.add_option("-o,--output", output, "grey image (.png)")->required();
  app.add_option("--truth", truth, "truth label mask (.png)");
  app.add_option("--width", o.width, "[px]")->capture_default_str();
  app.add_option("--height", o.height, "[px]")->capture_default_str();
  app.add_option("--seed", o.seed, "random seed")->capture_default_str();
  app.add_option("--noise", o.noise_sigma, "noise [grey levels at grey 128]")->capture_default_str();
  app.add_option("--drift", o.drift, "relative brightness change left to right")->capture_default_str();
  app.add_flag("--rough", o.rough, "random-rough interfaces instead of a sinusoid");
  app.add_option("--tgo-thickness", o.tgo_thickness, "[px]")->capture_default_str();
  app.add_option("--amplitude", o.amplitude, "[px]")->capture_default_str();
  app.add_option("--wavelength", o.wavelength, "[px]")->capture_default_str();
  app.add_option("--porosity", o.porosity, "pore share of the TC")->capture_default_str();
  app.add_option("--pore-radius", o.pore_radius, "mean pore half-height [px]")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : tbc::kExitInput;
  }
  tbc::set_log_prefix("sem_synth");
  tbc::check_output_path(output, "-o");
  if (!truth.empty()) tbc::check_output_path(truth, "--truth");
  tbc::OutputPlan plan;  // the image and its truth mask: two paths, published together
  plan.output(output, "-o");
  plan.output(truth, "--truth");
  plan.check();
  const auto s = tbc::make_synthetic_sem(o);
  write_png(output, s.image);
  if (!truth.empty()) write_png(truth, s.truth);
  plan.commit();
  tbc::log_info(std::to_string(o.width) + "x" + std::to_string(o.height) + " px, TC porosity " +
                std::to_string(s.tc_porosity) + " -> " + output);
  return tbc::kExitOk;
}

}  // namespace

int main(int argc, char** argv) { return tbc::run_tool("sem_synth", synth_main, argc, argv); }
