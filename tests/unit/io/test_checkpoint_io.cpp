// Checkpoint file (issue 9): an Archive round-trips bit for bit (signed zero, subnormals, NaN
// payloads, empty arrays, texts with newlines); a second write keeps the first as the previous
// checkpoint; a missing, non-HDF5, foreign or truncated file is an IoError naming it; and the
// spool of ResultsWriter keeps every finished frame as a complete results file, resumes after a
// given frame and gathers the frames into the target on commit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

#include "tbc/core/errors.hpp"
#include "tbc/io/checkpoint_io.hpp"
#include "tbc/io/results_io.hpp"
#include "../test_support.hpp"

namespace {
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return tbc::test::scratch("tbc_checkpoint_io", name); }
using tbc::test::message_of;

TEST(CheckpointIo, RoundTripIsBitExact) {
  tbc::Archive a;
  std::uint64_t payload = 0x7ff8000000000123ull;
  double nan_payload;
  std::memcpy(&nan_payload, &payload, sizeof payload);
  const std::vector<double> v = {-0.0, std::numeric_limits<double>::denorm_min(), 1.0 / 3.0, nan_payload, -1e300};
  a.put("loop/state", v);
  a.put("empty", std::vector<double>{});
  a.put_ints("loop/position", {3, -7, std::numeric_limits<std::int64_t>::max()});
  a.put_text("run/notes", "line one\nline two: a = b\n");
  const fs::path p = scratch("a.h5");
  tbc::write_checkpoint(p, a);
  const tbc::Archive b = tbc::read_checkpoint(p);
  ASSERT_EQ(b.reals("loop/state").size(), v.size());
  EXPECT_EQ(std::memcmp(b.reals("loop/state").data(), v.data(), v.size() * sizeof(double)), 0);
  EXPECT_TRUE(b.reals("empty").empty());
  EXPECT_EQ(b.ints("loop/position"), a.ints("loop/position"));
  EXPECT_EQ(b.text("run/notes"), a.text("run/notes"));
  EXPECT_EQ(b.source, p.string());
  EXPECT_NE(message_of([&] { (void)b.real("loop/state"); }).find(p.string() + ": checkpoint entry 'loop/state'"), std::string::npos);
  EXPECT_NE(message_of([&] { (void)b.text("nothere"); }).find("'nothere' (text) is missing"), std::string::npos);
}

TEST(CheckpointIo, SecondWriteKeepsThePreviousOne) {
  const fs::path p = scratch("gen.h5"), prev = scratch("gen.prev.h5");
  tbc::Archive a;
  a.put("t", 1.0);
  tbc::write_checkpoint(p, a, prev);
  EXPECT_FALSE(fs::exists(prev));
  a.put("t", 2.0);
  tbc::write_checkpoint(p, a, prev);
  EXPECT_EQ(tbc::read_checkpoint(p).real("t"), 2.0);
  EXPECT_EQ(tbc::read_checkpoint(prev).real("t"), 1.0);
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << "temporary file left: " << e.path();
}

TEST(CheckpointIo, BadFilesAreNamed) {
  const fs::path missing = scratch("missing.h5"), text = scratch("text.h5"), results = scratch("results.h5"), cut = scratch("cut.h5");
  EXPECT_NE(message_of([&] { tbc::read_checkpoint(missing); }).find(missing.string() + ": file does not exist"), std::string::npos);
  std::ofstream(text) << "not hdf5";
  EXPECT_NE(message_of([&] { tbc::read_checkpoint(text); }).find(text.string() + ": not an HDF5 file"), std::string::npos);
  {
    tbc::ResultsWriter w(results, {{0.0}, {0.0}, {1e-6}, {1}}, 1.0);
    w.commit();
  }
  EXPECT_NE(message_of([&] { tbc::read_checkpoint(results); }).find("not a checkpoint file"), std::string::npos);
  tbc::Archive a;
  a.put("big", std::vector<double>(20000, 1.5));
  tbc::write_checkpoint(cut, a);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  const std::string m = message_of([&] { tbc::read_checkpoint(cut); });
  EXPECT_NE(m.find(cut.string()), std::string::npos) << m;
  EXPECT_EQ(m.find("no error"), std::string::npos);
}

std::map<std::string, std::vector<double>> fields(double s) {
  return {{"ux", {s, 2 * s}}, {"uy", {0, s}}, {"theta", {0, 0}}, {"sxx", {s, 1}}, {"syy", {0, 1}}, {"sxy", {5, 6}}, {"von_mises", {1, 2}}};
}

TEST(CheckpointIo, SpoolKeepsFinishedFramesAndResumes) {
  const tbc::ResultsParticles two{{0.0, 1e-6}, {0.0, 0.0}, {0.5e-6, 0.5e-6}, {1, 3}};
  const fs::path target = scratch("spooled.h5"), folder = tbc::ResultsWriter::spool_folder(target);
  {  // three frames, then the writer dies without commit (a crash)
    tbc::ResultsWriter w(target, two, 1.0, {}, tbc::ResultsSpool{true});
    for (int k = 0; k < 3; ++k) w.write_frame({double(k), 1.0, 25.0}, fields(k), {}, {{"bond_axial_force", {double(k)}}});
  }
  EXPECT_FALSE(fs::exists(target));
  for (int k = 0; k < 3; ++k) {
    const tbc::ResultsFile f(folder / ("frame_00000" + std::to_string(k) + ".h5"));
    EXPECT_EQ(f.frames(), 1u);
    EXPECT_EQ(f.read_field(0, "ux")[1], 2.0 * k);
    EXPECT_EQ(f.read_bond_field(0, "bond_axial_force")[0], double(k));
  }
  std::ofstream(folder / "frame_000003.h5.tmp.123.0") << "a killed write";
  {  // resume after frame 2: frame 2 is written again, the stray temporary file goes
    tbc::ResultsWriter w(target, two, 1.0, {}, tbc::ResultsSpool{true, true, 2});
    EXPECT_FALSE(fs::exists(folder / "frame_000002.h5"));
    EXPECT_FALSE(fs::exists(folder / "frame_000003.h5.tmp.123.0"));
    w.write_frame({2.0, 1.0, 25.0}, fields(20), {}, {{"bond_axial_force", {20.0}}});
    w.write_probe({"P", 0, 0, 0, {{"time", {0, 1, 2}}, {"ux", {7, 8, 9}}}});
    w.commit();
  }
  EXPECT_FALSE(fs::exists(folder));
  const tbc::ResultsFile r(target);
  ASSERT_EQ(r.frames(), 3u);
  EXPECT_EQ(r.frame_info(1).time, 1.0);
  EXPECT_EQ(r.read_field(1, "ux")[1], 2.0);
  EXPECT_EQ(r.read_field(2, "ux")[1], 40.0);
  EXPECT_EQ(r.read_bond_field(2, "bond_axial_force")[0], 20.0);
  EXPECT_EQ(r.read_probe("P").series.at("ux"), (std::vector<double>{7, 8, 9}));
  // A resume whose frames are gone is refused, naming the frame.
  const std::string m = message_of([&] { tbc::ResultsWriter w(target, two, 1.0, {}, tbc::ResultsSpool{true, true, 2}); });
  EXPECT_NE(m.find("frame_000000.h5: frame 0 of the interrupted run is missing"), std::string::npos) << m;
  fs::remove_all(folder);
}

TEST(CheckpointIo, SpoolWithAForeignFileIsRefusedAndKept) {
  // A fresh start empties the spool only when it holds nothing but frame files (and their
  // temporaries): a file of the user's in it is named and stays.
  const tbc::ResultsParticles two{{0.0, 1e-6}, {0.0, 0.0}, {0.5e-6, 0.5e-6}, {1, 3}};
  const fs::path target = scratch("foreign.h5"), folder = tbc::ResultsWriter::spool_folder(target);
  fs::remove_all(folder);
  {  // a frame, then the writer dies without commit
    tbc::ResultsWriter w(target, two, 1.0, {}, tbc::ResultsSpool{true});
    w.write_frame({0.0, 1.0, 25.0}, fields(1), {}, {});
  }
  ASSERT_TRUE(fs::exists(folder / "frame_000000.h5"));
  std::ofstream(folder / "notes.txt") << "the user's";
  std::string m = message_of([&] { tbc::ResultsWriter w(target, two, 1.0, {}, tbc::ResultsSpool{true}); });
  EXPECT_NE(m.find("holds notes.txt, which is not a frame file of simulate"), std::string::npos) << m;
  EXPECT_TRUE(fs::exists(folder / "notes.txt"));
  EXPECT_TRUE(fs::exists(folder / "frame_000000.h5"));
  fs::remove(folder / "notes.txt");
  std::ofstream(folder / "frame_000001.h5") << "named like a frame, but not one";
  m = message_of([&] { tbc::ResultsWriter w(target, two, 1.0, {}, tbc::ResultsSpool{true}); });
  EXPECT_NE(m.find("holds frame_000001.h5, which is not a frame file of simulate"), std::string::npos) << m;
  EXPECT_TRUE(fs::exists(folder / "frame_000001.h5"));
  fs::remove(folder / "frame_000001.h5");
  {  // only frames: replaced, and the folder goes with the commit
    tbc::ResultsWriter w(target, two, 1.0, {}, tbc::ResultsSpool{true});
    EXPECT_FALSE(fs::exists(folder / "frame_000000.h5"));
    w.write_frame({0.0, 1.0, 25.0}, fields(1), {}, {});
    w.commit();
  }
  EXPECT_FALSE(fs::exists(folder));
  EXPECT_EQ(tbc::ResultsFile(target).frames(), 1u);
  fs::remove(target);
}

TEST(CheckpointIo, OnlyCheckpointFilesAreCheckpoints) {
  const fs::path ck = scratch("own.checkpoint.h5"), text = scratch("scene.toml"), other = scratch("other.h5");
  tbc::Archive a;
  a.put("x", 1.0);
  tbc::write_checkpoint(ck, a);
  std::ofstream(text) << "packing = \"p.h5\"\n";
  const tbc::ResultsParticles one{{0.0}, {0.0}, {0.5e-6}, {1}};
  {
    tbc::ResultsWriter w(other, one, 1.0);
    w.commit();
  }
  EXPECT_TRUE(tbc::is_checkpoint_file(ck));
  EXPECT_FALSE(tbc::is_checkpoint_file(text));
  EXPECT_FALSE(tbc::is_checkpoint_file(other));  // HDF5, but not a checkpoint
  EXPECT_FALSE(tbc::is_checkpoint_file(scratch("missing.h5")));
  EXPECT_FALSE(tbc::is_checkpoint_file(fs::path(ck).parent_path()));
  fs::remove(ck), fs::remove(text), fs::remove(other);
}

}  // namespace
