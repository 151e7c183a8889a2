// sem2mesh benchmarks: segmentation of synthetic SEM images by size (issue 5 target: a
// 4096 x 4096 image in under 5 s), synthetic (intensity + edge) and a real image scaled up (edge +
// texture). Figures: seconds per image, megapixels per second.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tbc/image/sem_segment.hpp"
#include "tbc/image/synthetic_sem.hpp"

namespace {

void BM_SegmentSem(benchmark::State& state) {
  const int side = int(state.range(0));
  tbc::SyntheticSemOptions o;
  o.width = o.height = side;
  o.tgo_thickness = 32.0 * side / 512;  // the default image's proportions at every size
  o.amplitude = 16.0 * side / 512;
  o.wavelength = 256.0 * side / 512;
  o.pore_radius = 5.0 * side / 512;
  o.noise_sigma = 12;
  o.drift = 0.1;
  const auto img = tbc::make_synthetic_sem(o);
  for (auto _ : state) {
    auto seg = tbc::segment_sem(img.image);
    benchmark::DoNotOptimize(seg);
  }
  state.counters["megapixels_per_s"] =
      benchmark::Counter(double(side) * side / 1e6, benchmark::Counter::kIsIterationInvariantRate);
  // Accuracy at this size, so that speed is never bought with a worse mask unnoticed.
  state.counters["tgo_iou"] = tbc::label_iou(tbc::segment_sem(img.image).labels, img.truth, 2);
}
BENCHMARK(BM_SegmentSem)->Arg(1024)->Arg(2048)->Arg(4096)->Unit(benchmark::kSecond)->Iterations(1);


// The real-image route (oxide and bond coat share a grey level: edge + texture fit) at 4096 x 4096:
// a NASA EBC cross-section (../shared/data/sem/, see SOURCES.md there) scaled up 4x. Skipped
// without the data.
void BM_SegmentSemRealEdge(benchmark::State& state) {
  const auto path = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "shared" / "data" / "sem" /
                    "nasa_ebc_050317-3_S0440019.tif";
  cv::Mat img = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  if (img.empty()) {
    state.SkipWithError(("no " + path.string()).c_str());
    return;
  }
  const int side = int(state.range(0));
  cv::resize(img, img, cv::Size(side, side), 0, 0, cv::INTER_CUBIC);
  std::string method;
  for (auto _ : state) {
    auto seg = tbc::segment_sem(img);
    method = seg.bc_tgo_method;
    benchmark::DoNotOptimize(seg);
  }
  state.SetLabel("BC/TGO by " + method);
  state.counters["megapixels_per_s"] =
      benchmark::Counter(double(side) * side / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SegmentSemRealEdge)->Arg(1024)->Arg(4096)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
