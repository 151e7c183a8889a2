// OutputPlan: an output that is an input or another output, under any spelling or link, is
// refused before anything is written; the outputs of a run are published together or not at all.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tbc/core/atomic_file.hpp"
#include "tbc/core/errors.hpp"
#include "tbc/core/output_guard.hpp"
#include "../test_support.hpp"

namespace fs = std::filesystem;
using tbc::test::message_of;

namespace {
/// Runs each test in a fresh folder /tmp/guard_<pid>/<test>/work (a sibling "other" for "../").
class OutputGuard : public ::testing::Test {
 protected:
  void SetUp() override {
    old_ = fs::current_path();
    root_ = tbc::test::scratch("guard", ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_ / "work");
    fs::create_directories(root_ / "other");
    fs::current_path(root_ / "work");
  }
  void TearDown() override {
    fs::current_path(old_);
    fs::remove_all(root_);
  }
  static void touch(const fs::path& p, const std::string& text = "x") { std::ofstream(p) << text; }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  /// Every file of the folder (temporaries included).
  static std::vector<std::string> listing(const fs::path& dir = ".") {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path old_, root_;
};
}  // namespace

TEST_F(OutputGuard, SameFileUnderEverySpelling) {
  touch("a.h5");
  EXPECT_TRUE(tbc::same_file("a.h5", "./a.h5"));
  EXPECT_TRUE(tbc::same_file("a.h5", "../work/a.h5"));
  EXPECT_TRUE(tbc::same_file("a.h5", fs::absolute("a.h5")));
  EXPECT_TRUE(tbc::same_file("new.h5", "./sub/../new.h5"));  // neither exists
  EXPECT_FALSE(tbc::same_file("a.h5", "../other/a.h5"));
  fs::create_hard_link("a.h5", "hard.h5");
  EXPECT_TRUE(tbc::same_file("a.h5", "hard.h5"));
  fs::create_symlink("a.h5", "soft.h5");
  EXPECT_TRUE(tbc::same_file("soft.h5", "./a.h5"));
  fs::create_symlink("../other/later.h5", "dangling.h5");  // writing it would create ../other/later.h5
  EXPECT_TRUE(tbc::same_file("dangling.h5", "../other/later.h5"));
  fs::create_directory_symlink("../other", "link_dir");
  EXPECT_TRUE(tbc::same_file("link_dir/x.h5", "../other/x.h5"));
}

TEST_F(OutputGuard, OutputThatIsAnInputIsRefusedNamingBoth) {
  touch("packing.h5", "packing");
  for (const std::string alias : {"packing.h5", "./packing.h5", "../work/packing.h5"}) {
    tbc::OutputPlan plan;
    plan.input("packing.h5", "the packing the scene reads (sim.toml: packing)");
    plan.output(alias, "-o");
    const std::string m = message_of([&] { plan.check(); });
    EXPECT_NE(m.find("-o " + alias + ": is the packing the scene reads (sim.toml: packing)"), std::string::npos) << m;
  }
  fs::create_hard_link("packing.h5", "hard.h5");
  fs::create_symlink("packing.h5", "soft.h5");
  for (const std::string alias : {"hard.h5", "soft.h5"}) {
    tbc::OutputPlan plan;
    plan.input("packing.h5", "the packing");
    plan.output(alias, "--summary");
    EXPECT_THROW(plan.check(), tbc::InputError) << alias;
  }
  EXPECT_EQ(read("packing.h5"), "packing");
}

TEST_F(OutputGuard, TwoOutputsOnOnePathAreRefused) {
  tbc::OutputPlan plan;
  plan.output("x.h5", "-o");
  plan.output("./x.h5", "--vtp");
  const std::string m = message_of([&] { plan.check(); });
  EXPECT_NE(m.find("--vtp ./x.h5: is also -o (x.h5)"), std::string::npos) << m;
  EXPECT_EQ(listing(), std::vector<std::string>{});
}

TEST_F(OutputGuard, DifferentPathsPass) {
  touch("in.h5");
  tbc::OutputPlan plan;
  plan.input("in.h5", "the input");
  plan.output("out.h5", "-o");
  plan.output("../other/out.h5", "--summary");
  plan.output("", "--vtp");  // not given
  EXPECT_NO_THROW(plan.check());
  plan.commit();
}

TEST_F(OutputGuard, InputInsideAnOutputFolderIsRefused) {
  fs::create_directory("r.h5.frames");
  touch("r.h5.frames/packing.h5");
  tbc::OutputPlan plan;
  plan.input("r.h5.frames/packing.h5", "the packing");
  plan.output_folder("r.h5.frames", "the frame spool folder");
  const std::string m = message_of([&] { plan.check(); });
  EXPECT_NE(m.find("the packing r.h5.frames/packing.h5: lies in the frame spool folder r.h5.frames"), std::string::npos) << m;
}

TEST_F(OutputGuard, UnwritableOrMissingFolderIsRefusedAtOnce) {
  {
    tbc::OutputPlan plan;
    plan.output("/proc/x.json", "--summary");
    const std::string m = message_of([&] { plan.check(); });
    EXPECT_NE(m.find("--summary /proc/x.json: cannot write in the folder '/proc'"), std::string::npos) << m;
  }
  {
    tbc::OutputPlan plan;
    plan.output("no_such_dir/x.h5", "-o");
    const std::string m = message_of([&] { plan.check(); });
    EXPECT_NE(m.find("-o no_such_dir/x.h5: output directory 'no_such_dir' does not exist"), std::string::npos) << m;
  }
  {
    fs::create_directory("a_dir");
    tbc::OutputPlan plan;
    plan.output("a_dir", "-o");
    const std::string m = message_of([&] { plan.check(); });
    EXPECT_NE(m.find("-o a_dir: is a folder"), std::string::npos) << m;
  }
}

TEST_F(OutputGuard, FifoInputIsRefused) {
  ASSERT_EQ(::mkfifo("scene.toml", 0600), 0);
  const std::string m = message_of([] { tbc::require_regular_file("scene.toml", "the scene"); });
  EXPECT_NE(m.find("the scene scene.toml: is a FIFO; expected a regular file"), std::string::npos) << m;
  fs::create_directory("d.toml");
  EXPECT_NE(message_of([] { tbc::require_regular_file("d.toml", "the scene"); }).find("is a folder"), std::string::npos);
  EXPECT_NO_THROW(tbc::require_regular_file("missing.toml", "the scene"));  // left to the reader
}

TEST_F(OutputGuard, OutputsArePublishedTogetherAtCommit) {
  touch("b.json", "old");
  int cleaned = 0;
  {
    tbc::OutputPlan plan;
    plan.output("a.h5", "-o");
    plan.output("b.json", "--summary");
    plan.check();
    tbc::write_text_atomic("a.h5", "A");
    tbc::write_text_atomic("./b.json", "B");
    tbc::write_text_atomic("side.txt", "S");  // not an output of the plan: written at once
    tbc::OutputPlan::after_commit([&] { ++cleaned; });
    EXPECT_FALSE(fs::exists("a.h5"));
    EXPECT_EQ(read("b.json"), "old");
    EXPECT_EQ(read("side.txt"), "S");
    EXPECT_EQ(cleaned, 0);
    plan.commit();
  }
  EXPECT_EQ(read("a.h5"), "A");
  EXPECT_EQ(read("b.json"), "B");
  EXPECT_EQ(cleaned, 1);
  EXPECT_EQ(listing(), (std::vector<std::string>{"a.h5", "b.json", "side.txt"}));  // no temporaries
}

TEST_F(OutputGuard, AFailedRunLeavesNoneOfItsOutputs) {
  int cleaned = 0;
  try {
    tbc::OutputPlan plan;
    plan.output("a.h5", "-o");
    plan.output("b.json", "--summary");
    plan.check();
    tbc::write_text_atomic("a.h5", "A");
    tbc::OutputPlan::after_commit([&] { ++cleaned; });
    throw tbc::IoError("b.json: the summary failed");
  } catch (const tbc::IoError&) {
  }
  EXPECT_EQ(listing(), std::vector<std::string>{});
  EXPECT_EQ(cleaned, 0);  // the clean-up of a published run does not run
  tbc::OutputPlan::after_commit([&] { ++cleaned; });  // no plan active: at once
  EXPECT_EQ(cleaned, 1);
}

TEST_F(OutputGuard, AReturnWithoutCommitStillPublishes) {
  {
    tbc::OutputPlan plan;
    plan.output("a.h5", "-o");
    plan.check();
    tbc::write_text_atomic("a.h5", "A");
  }  // no exception: the finished output is not dropped
  EXPECT_EQ(read("a.h5"), "A");
}
