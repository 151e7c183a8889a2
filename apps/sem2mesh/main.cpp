// sem2mesh: SEM (or optical) cross-section of a TBC -> layer label mask for `pack`.
//
// Description:
//   Reads an 8/16-bit grey or colour PNG, TIFF or JPEG, optionally crops and turns it so that the
//   bond coat is at the bottom, finds the TGO/TC and BC/TGO interfaces and the pores
//   (libs/image/src/sem_segment.cpp), and writes the label mask (0 pore, 1 BC, 2 TGO, 3 TC, one byte
//   per pixel), the JSON metadata beside it, the interface profiles in metres and an overlay PNG of
//   the interfaces on the image (docs/formats.md, "sem2mesh").
//   The pixel size is --pixel-size when given, else read from the image metadata
//   (libs/image/include/tbc/image/pixel_size.hpp), else an error.
//
// Usage:
//   sem2mesh IMAGE [--pixel-size P] -o labels.png [--crop X,Y,W,H] [--orientation bottom|top|left|right]
//            [--min-pore-area N] [--classes K] [--param NAME=VALUE]... [--accept-low-confidence] [-q]
//
// Sample runs:
//   sem2mesh data/sem/synthetic_tbc.png --pixel-size 5e-8 -o labels.png
//   sem2mesh cross_section.tif --pixel-size 1e-7 --crop 0,0,1024,900 --orientation top -o out/labels.png
//   sem2mesh fei_image.tif -o labels.png      # pixel size from the FEI tag (or Zeiss, ImageJ, TIFF resolution)
#include <CLI/CLI.hpp>
#include <optional>
#include <sstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/log.hpp"
#include "tbc/core/output_guard.hpp"
#include "tbc/image/pixel_size.hpp"
#include "tbc/image/sem_confidence.hpp"
#include "tbc/image/sem_accuracy.hpp"
#include "tbc/image/sem_report.hpp"
#include "tbc/image/sem_segment.hpp"

namespace {

struct Args {
  std::string image, output, crop, orientation = "bottom";
  std::optional<double> pixel_size;
  int min_pore_area = 9, classes = 4;
  std::vector<std::string> params;
  bool quiet = false, accept_low_confidence = false;
};

/// "X,Y,W,H" in pixels of the file.
cv::Rect parse_crop(const std::string& s) {
  std::istringstream in(s);
  int v[4];
  char c = 0;
  if (!(in >> v[0] >> c >> v[1] >> c >> v[2] >> c >> v[3]) || !in.eof())
    throw tbc::InputError("--crop '" + s + "': expected X,Y,WIDTH,HEIGHT in pixels");
  return {v[0], v[1], v[2], v[3]};
}

int sem2mesh_main(int argc, char** argv) {
  CLI::App app{"sem2mesh: SEM cross-section -> layer label mask (0 pore, 1 BC, 2 TGO, 3 TC) for pack (SI units)"};
  Args a;
  app.add_option("image", a.image, "SEM image (PNG, TIFF, JPEG; 8/16-bit, grey or colour)")->required();
  app.add_option("--pixel-size", a.pixel_size, "edge of one pixel [m]; default: from the image metadata (FEI/Zeiss tags, ImageJ, TIFF/PNG/JPEG resolution)");
  app.add_option("-o,--output", a.output, "label mask (.png); labels.json, labels_interfaces.csv, labels_overlay.png go beside it")
      ->required();
  app.add_option("--crop", a.crop, "X,Y,WIDTH,HEIGHT in pixels of the file");
  app.add_option("--orientation", a.orientation, "where the bond coat is in the image: bottom, top, left, right")
      ->capture_default_str();
  app.add_option("--min-pore-area", a.min_pore_area, "smallest pore kept [px]")->capture_default_str();
  app.add_option("--classes", a.classes, "multi-level Otsu classes")->capture_default_str();
  app.add_option("--param", a.params, "NAME=VALUE: override a segmentation constant (for studies; sem_eval --help lists them)");
  app.add_flag("--accept-low-confidence", a.accept_low_confidence,
               "write the mask even when a confidence criterion fails (labels.json \"confidence\"; docs/sem2mesh.md)");
  app.add_flag("-q,--quiet", a.quiet, "no progress messages");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : tbc::kExitInput;
  }
  tbc::set_log_prefix("sem2mesh");
  tbc::set_quiet(a.quiet);
  // Validate every flag before reading the image or writing anything.
  if (a.pixel_size && (!(*a.pixel_size > 0) || !std::isfinite(*a.pixel_size)))
    throw tbc::InputError("--pixel-size " + std::to_string(*a.pixel_size) + ": expected a positive length in metres");
  if (a.min_pore_area < 1) throw tbc::InputError("--min-pore-area " + std::to_string(a.min_pore_area) + ": expected at least 1 pixel");
  if (a.classes < 3 || a.classes > 8) throw tbc::InputError("--classes " + std::to_string(a.classes) + ": expected 3..8");
  tbc::SegmentOptions opt;
  for (const auto& p : a.params) tbc::set_segment_param_text(opt, p);
  const tbc::Orientation orient = tbc::parse_orientation(a.orientation);
  std::optional<cv::Rect> crop;
  if (!a.crop.empty()) crop = parse_crop(a.crop);
  const std::filesystem::path out(a.output);
  if (out.extension() != ".png") throw tbc::InputError("-o " + a.output + ": the label mask must be a .png file");
  tbc::check_output_path(out, "-o");
  // The mask and the three files derived from its name are checked against the image and each
  // other before the image is read, and published together once the JSON is written.
  const auto paths = tbc::sem_output_paths(out);
  tbc::OutputPlan plan;
  plan.input(a.image, "the image sem2mesh reads (IMAGE)");
  plan.output(paths.mask, "-o");
  plan.output(paths.json, "the metadata JSON (derived from -o)");
  plan.output(paths.interfaces, "the interface profiles (derived from -o)");
  plan.output(paths.overlay, "the overlay (derived from -o)");
  plan.check();

  tbc::Stopwatch clock;
  const tbc::SemImage img = tbc::read_sem_image(a.image, crop, orient);
  // --pixel-size wins; otherwise the file's metadata (tbc/image/pixel_size.hpp), else an error.
  std::string pixel_source = "--pixel-size";
  if (!a.pixel_size) {
    const tbc::PixelSizeLookup found = tbc::read_pixel_size(a.image);
    if (!found.metres)
      throw tbc::InputError(a.image + ": no pixel size given (--pixel-size) and none found in the image metadata" +
                            (found.ignored.empty() ? std::string() : " (" + found.ignored + ")") +
                            "; looked for FEI and Zeiss SEM tags, ImageJ and TIFF resolution tags, PNG pHYs, JPEG "
                            "JFIF density; pass --pixel-size P in metres");
    a.pixel_size = found.metres;
    pixel_source = found.source;
    tbc::log_info("pixel size " + std::to_string(*a.pixel_size) + " m from the image metadata: " + found.source);
  }
  opt.min_pore_area = a.min_pore_area;
  opt.classes = a.classes;
  const tbc::Segmentation seg = tbc::segment_sem(img.grey, opt, a.image);
  const tbc::SemMetrics m = tbc::measure_segmentation(seg, *a.pixel_size);
  nlohmann::json meta = tbc::sem_metadata(img, seg, m, *a.pixel_size, paths);
  // Refuse what does not look like a TBC cross-section (noise, a ramp, the wrong way up) before
  // writing anything, unless told to accept it; the figures go into labels.json either way.
  const tbc::SemConfidence conf = tbc::assess_segmentation(img.grey, seg);
  if (!conf.pass()) {
    if (!a.accept_low_confidence) throw tbc::InputError(tbc::confidence_failure(conf, a.image) +
                             " (nothing written; --accept-low-confidence writes the mask anyway)");
    tbc::log_warning(tbc::confidence_failure(conf, a.image) + " (written: --accept-low-confidence)");
  }
  meta["confidence"] = tbc::confidence_json(conf);
  meta["confidence"]["accepted_low"] = !conf.pass();
  meta["pixel_size_source"] = pixel_source;
  meta["seconds"] = clock.seconds();
  tbc::write_sem_outputs(paths, img, seg, meta);
  plan.commit();

  std::ostringstream msg;
  msg << img.grey.cols << "x" << img.grey.rows << " px, Otsu levels";
  for (int t : seg.otsu.thresholds) msg << ' ' << t;
  msg << "; BC " << m.fraction[1] << ", TGO " << m.fraction[2] << ", TC " << m.fraction[3] << ", pores " << m.fraction[0]
      << "; TC porosity " << m.tc_porosity << "; TGO " << m.tgo_thickness_mean << " +- " << m.tgo_thickness_std
      << " m (BC/TGO by " << seg.bc_tgo_method << "); Ra " << m.bc_tgo.ra << " m, wavelength " << m.bc_tgo.wavelength
      << " m (" << clock.seconds() << " s) -> " << a.output;
  tbc::log_info(msg.str());
  return tbc::kExitOk;
}

}  // namespace

int main(int argc, char** argv) { return tbc::run_tool("sem2mesh", sem2mesh_main, argc, argv); }
