// Checkpoints through run_scene (issue 9), the elastic routes (each output time one increment):
// a SIGTERM stops the run after the current increment with a checkpoint and the frames so far
// spooled; resumed, the results equal the uninterrupted run bit for bit (explicit dynamic
// relaxation carries its displacement, co-rotational Newton its start state). A resume refuses a
// changed scene, another results path or a checkpoint of another route, naming what differs.
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "tbc/core/errors.hpp"
#include "tbc/core/stop_signal.hpp"
#include "tbc/io/checkpoint_io.hpp"
#include "tbc/io/results_io.hpp"
#include "tbc/scene/run.hpp"

namespace {
namespace fs = std::filesystem;
const fs::path kInputs = TBC_SOURCE_DIR "/tests/cli/inputs";

fs::path setup(const std::string& name, const std::string& extra) {
  const fs::path dir = fs::temp_directory_path() / ("tbc_run_checkpoint_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"sim_packing.h5", "sim_calibration.json"}) fs::copy_file(kInputs / f, dir / f);
  std::ifstream in(kInputs / "sim_good.toml");
  const std::string base((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(dir / "scene.toml") << base << "[output]\ntimes = [0.25, 0.5, 0.75, 1.0]\n[time]\nfunction = \"ramp\"\n"
                                    << "[[probe]]\nname = \"P1\"\nx = 2.5e-6\ny = 2.5e-6\n" << extra;
  return dir;
}

void expect_same(const fs::path& a, const fs::path& b) {
  const tbc::ResultsFile A(a), B(b);
  ASSERT_EQ(A.frames(), B.frames());
  for (std::size_t k = 0; k < A.frames(); ++k)
    for (const auto& f : A.fields(k)) {
      const auto x = A.read_field(k, f), y = B.read_field(k, f);
      EXPECT_TRUE(x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0) << "frame " << k << " " << f;
    }
  EXPECT_EQ(A.read_probe("P1").series, B.read_probe("P1").series);
}

/// Runs to the end, then again stopped by SIGTERM after the second output, resumed; same bits.
void stop_and_resume(const std::string& name, const std::string& solver) {
  const fs::path dir = setup(name, solver);
  const tbc::Scene scene = tbc::read_scene(dir / "scene.toml");
  tbc::run_scene(scene, dir / "ref.h5");
  tbc::RunOptions run;
  run.results = dir / "run.h5";
  tbc::install_stop_signal_handlers();
  std::raise(SIGTERM);  // recorded; the run stops after its first increment
  try {
    tbc::run_scene(scene, run);
    FAIL() << "expected Interrupted";
  } catch (const tbc::Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGTERM);
    EXPECT_NE(std::string(e.what()).find("continue with: simulate --resume " + (dir / "run.checkpoint.h5").string()), std::string::npos) << e.what();
  }
  tbc::reset_stop_signal();
  EXPECT_FALSE(fs::exists(dir / "run.h5"));
  EXPECT_TRUE(fs::exists(dir / "run.h5.frames/frame_000000.h5"));
  EXPECT_EQ(tbc::ResultsFile(dir / "run.h5.frames/frame_000000.h5").frames(), 1u);  // a complete results file
  const tbc::Archive ck = tbc::read_checkpoint(dir / "run.checkpoint.h5");
  run.resume = &ck;
  const auto summary = tbc::run_scene(scene, run);
  EXPECT_EQ(summary["resumed_from"], (dir / "run.checkpoint.h5").string());
  expect_same(dir / "ref.h5", dir / "run.h5");
  EXPECT_FALSE(fs::exists(dir / "run.h5.frames"));
  EXPECT_FALSE(fs::exists(dir / "run.checkpoint.h5"));
  fs::remove_all(dir);
}

TEST(RunCheckpoint, ExplicitRunStoppedAndResumedIsBitIdentical) {
  stop_and_resume("explicit", "[solver]\ntype = \"explicit\"\ntolerance = 1e-5\n");
}

TEST(RunCheckpoint, CorotationalRunStoppedAndResumedIsBitIdentical) {
  stop_and_resume("corotational", "[solver]\ntype = \"implicit\"\nkinematics = \"corotational\"\n");
}

TEST(RunCheckpoint, ResumeRefusesAnotherSceneResultsOrRoute) {
  const fs::path dir = setup("refuse", "[checkpoint]\nevery_steps = 1\n");
  tbc::RunOptions run;
  run.results = dir / "run.h5";
  const tbc::Scene scene = tbc::read_scene(dir / "scene.toml");
  tbc::install_stop_signal_handlers();
  std::raise(SIGINT);
  EXPECT_THROW(tbc::run_scene(scene, run), tbc::Interrupted);
  tbc::reset_stop_signal();
  const tbc::Archive ck = tbc::read_checkpoint(dir / "run.checkpoint.h5");
  run.resume = &ck;
  auto message = [&](const tbc::Scene& s, const tbc::RunOptions& r) -> std::string {
    try {
      tbc::run_scene(s, r);
    } catch (const tbc::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  {  // a changed scene
    std::ofstream(dir / "scene.toml", std::ios::app) << "# changed\n";
    EXPECT_NE(message(tbc::read_scene(dir / "scene.toml"), run).find("differs from the one the checkpoint was written with"), std::string::npos);
  }
  tbc::RunOptions other = run;
  other.results = dir / "other.h5";
  EXPECT_NE(message(scene, other).find("continues the results file " + (dir / "run.h5").string()), std::string::npos);
  tbc::Archive wrong = ck;
  wrong.put_text("run/route", "effects");
  run.resume = &wrong;
  EXPECT_NE(message(scene, run).find("a checkpoint of the effects route; this scene runs the elastic route"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
