// Results file writer/reader round trip, optional fields, frame selection and the error messages
// for bad input (not a results file, a missing frame, a field or probe that does not exist).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include <hdf5.h>

#include "tbc/core/errors.hpp"
#include "tbc/io/h5.hpp"
#include "tbc/io/results_io.hpp"
#include "../test_support.hpp"

namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return tbc::test::scratch("tbc_results_io", name); }
using tbc::test::message_of;

tbc::ResultsParticles three() {
  return {{0.0, 1e-6, 2e-6}, {0.0, 0.5e-6, 1e-6}, {0.5e-6, 0.6e-6, 0.7e-6}, {1, 2, 3}};
}

std::map<std::string, std::vector<double>> fields(double s) {
  return {{"ux", {s, 2 * s, 3 * s}}, {"uy", {0, 0, s}}, {"theta", {0, 1e-3, 0}}, {"sxx", {1e6 * s, 2e6, 3e6}},
          {"syy", {0, 1, 2}}, {"sxy", {5, 6, 7}}, {"von_mises", {1, 2, 3}}};
}

TEST(ResultsIo, RoundTripWithOptionalFields) {
  const auto path = scratch("rt.h5");
  {
    tbc::ResultsWriter w(path, three(), 2e-6, {{"solver", "implicit"}});
    w.declare_fields({{"creep_eq", "1", "equivalent (von Mises) creep strain", tbc::FieldSpec::Site::kParticle, {}, false, true}});
    w.write_frame({0.0, 0.0, 25.0}, fields(1e-9));
    auto f = fields(2e-9);
    f["creep_eq"] = {1e-4, 2e-4, 3e-4};
    w.write_frame({300.0, 1.0, 1100.0}, f, {1, 2, 2}, {{"bond_axial_force", {1e-3, -2e-3}}});
    w.write_probe({"P1", 1, 1e-6, 0.5e-6, {{"time", {0, 300}}, {"sxx", {2e6, 2e6}}}});
    w.commit();
  }
  const tbc::ResultsFile r(path);
  ASSERT_EQ(r.frames(), 2u);
  EXPECT_EQ(r.particles().size(), 3u);
  EXPECT_EQ(r.particles().layer[2], 3);
  EXPECT_EQ(r.attribute("solver"), "implicit");
  EXPECT_DOUBLE_EQ(r.thickness(), 2e-6);
  EXPECT_DOUBLE_EQ(r.frame_info(1).time, 300.0);
  EXPECT_DOUBLE_EQ(*r.frame_info(1).temperature, 1100.0);
  EXPECT_TRUE(r.has_temperature());
  // Exact round trip of the values (float64 stored).
  EXPECT_EQ(r.read_field(1, "ux"), fields(2e-9)["ux"]);
  EXPECT_EQ(r.read_field(1, "creep_eq"), (std::vector<double>{1e-4, 2e-4, 3e-4}));
  EXPECT_FALSE(r.has_field(0, "creep_eq"));
  EXPECT_EQ(r.layer(0), (std::vector<std::uint8_t>{1, 2, 3}));  // initial layers
  EXPECT_EQ(r.layer(1), (std::vector<std::uint8_t>{1, 2, 2}));  // after growth
  EXPECT_EQ(r.fields(0).size(), 7u);
  EXPECT_TRUE(r.bond_fields(0).empty());
  EXPECT_EQ(r.bond_fields(1), std::vector<std::string>{"bond_axial_force"});
  EXPECT_EQ(r.read_bond_field(1, "bond_axial_force"), (std::vector<double>{1e-3, -2e-3}));
  EXPECT_EQ(r.fields(1).size(), 8u);  // the bonds subgroup is not a particle field
  EXPECT_NE(message_of([&] { r.read_bond_field(0, "bond_moment"); }).find("frame 0 has no bond field 'bond_moment'; bond fields: none"), std::string::npos);
  const tbc::Frame fr = r.read_frame(1, {"sxx"});
  EXPECT_EQ(fr.field("sxx")[1], 2e6);
  EXPECT_NE(message_of([&] { fr.field("syy"); }).find("frame 1 has no field 'syy'"), std::string::npos);
  EXPECT_EQ(r.probe_names(), std::vector<std::string>{"P1"});
  const auto p = r.read_probe("P1");
  EXPECT_EQ(p.particle, 1);
  EXPECT_EQ(p.series.at("sxx")[1], 2e6);
  // Frame selectors.
  EXPECT_EQ(r.select_frame("last"), 1u);
  EXPECT_EQ(r.select_frame("0"), 0u);
  EXPECT_EQ(r.select_frame("time=200"), 1u);
}

// Format 2: every frame dataset carries its unit and description, core and declared fields
// alike; a field that is not declared is refused (it would have no unit), and so is a second
// declaration of a name.
TEST(ResultsIo, FieldsCarryTheirUnitAndDescription) {
  const auto path = scratch("units.h5");
  {
    tbc::ResultsWriter w(path, three(), 1.0);
    w.declare_fields({{"swell_e", "1", "swelling strain", tbc::FieldSpec::Site::kParticle, {"xx", "yy"}},
                      {"bond_heat", "W", "heat through the bond", tbc::FieldSpec::Site::kBond}});
    EXPECT_NE(message_of([&] { w.declare_fields({{"sxx", "Pa", "again"}}); }).find("field 'sxx' is declared twice (a core field of the lattice)"),
              std::string::npos);
    auto f = fields(1e-9);
    f["swell_exx"] = {1, 2, 3};
    f["swell_eyy"] = {4, 5, 6};
    w.write_frame({0.0, 0.0, 25.0}, f, {}, {{"bond_heat", {7, 8}}});
    auto g = fields(1e-9);
    g["undeclared"] = {0, 0, 0};
    EXPECT_NE(message_of([&] { w.write_frame({1.0, 0.0, 25.0}, g); }).find("field 'undeclared' is not declared"), std::string::npos);
    w.commit();
  }
  const tbc::ResultsFile r(path);
  EXPECT_EQ(r.field_spec(0, "sxx").unit, "Pa");
  EXPECT_EQ(r.field_spec(0, "von_mises").description, "von Mises stress");
  EXPECT_TRUE(r.field_spec(0, "von_mises").non_negative);
  EXPECT_EQ(r.field_spec(0, "swell_eyy").unit, "1");
  EXPECT_EQ(r.field_spec(0, "swell_eyy").description, "swelling strain (yy)");
  EXPECT_EQ(r.field_spec(0, "bond_heat", tbc::FieldSpec::Site::kBond).unit, "W");
  const tbc::h5::File h = tbc::h5::File::open_read(path);
  EXPECT_EQ(h.read_string("/frames/0/swell_exx", "unit"), "1");  // the attribute itself
  EXPECT_EQ(h.read_int("/", "format_version"), 2);
  EXPECT_NE(message_of([&] { r.field_spec(0, "nope"); }).find("frame 0 has no field 'nope'"), std::string::npos);
}

// A file of format_version 1 (no field attributes) still reads: units from the core table, and
// for the effect fields those files held, from the table of that version.
TEST(ResultsIo, VersionOneFilesTakeUnitsFromTheTables) {
  const auto path = scratch("v1.h5");
  {
    tbc::h5::File h = tbc::h5::File::create(path);
    h.write_attribute("/", "format", std::string("tbc-results"));
    h.write_attribute("/", "format_version", std::int64_t(1));
    const auto p = three();
    h.write("/particles/x", p.x);
    h.write("/particles/y", p.y);
    h.write("/particles/radius", p.radius);
    h.write("/particles/layer", p.layer);
    for (const auto& [name, v] : fields(1e-9)) h.write("/frames/0/" + name, v);
    h.write("/frames/0/creep_eq", std::vector<double>{0, 1e-4, 2e-4});
    h.write("/frames/0/mystery", std::vector<double>{0, 0, 0});
    h.write_attribute("/frames/0", "time", 0.0);
    h.write_attribute("/", "frames", std::int64_t(1));
    h.close();
  }
  const tbc::ResultsFile r(path);
  EXPECT_EQ(r.field_spec(0, "ux").unit, "m");
  EXPECT_EQ(r.field_spec(0, "creep_eq").unit, "1");
  EXPECT_TRUE(r.field_spec(0, "creep_eq").non_negative);
  EXPECT_EQ(r.field_spec(0, "mystery").unit, "");  // not recorded: no unit is guessed
}

// /effects: one group per effect in run order (index first, so 10 follows 9), the parameters as
// written; a file written without effects reads as none.
TEST(ResultsIo, EffectsKeepTheirOrderAndParameters) {
  const auto path = scratch("effects.h5");
  std::vector<tbc::ResultsEffect> fx;
  for (int k = 0; k < 11; ++k) fx.push_back({"effect" + std::to_string(10 - k), {{"b", std::to_string(k) + " Pa"}, {"a", "'x'"}}});
  {
    tbc::ResultsWriter w(path, three(), 1.0, {}, {}, fx);
    w.write_frame({0.0, 0.0, {}}, fields(1e-9));
    w.commit();
  }
  const auto back = tbc::ResultsFile(path).effects();
  ASSERT_EQ(back.size(), fx.size());
  for (std::size_t k = 0; k < fx.size(); ++k) {
    EXPECT_EQ(back[k].name, fx[k].name);
    ASSERT_EQ(back[k].parameters.size(), 2u);
    EXPECT_EQ(back[k].parameters[0], fx[k].parameters[1]);  // by key
    EXPECT_EQ(back[k].parameters[1], fx[k].parameters[0]);
  }
  const auto none = scratch("no_effects.h5");
  {
    tbc::ResultsWriter w(none, three(), 1.0);
    w.write_frame({0.0, 0.0, {}}, fields(1e-9));
    w.commit();
  }
  EXPECT_TRUE(tbc::ResultsFile(none).effects().empty());
}

TEST(ResultsIo, ErrorsNameFileFrameAndField) {
  const auto path = scratch("err.h5");
  {
    tbc::ResultsWriter w(path, three(), 1.0);
    w.write_frame({0.0, 0.0, {}}, fields(1e-9));
    w.commit();
  }
  const tbc::ResultsFile r(path);
  const std::string missing = message_of([&] { r.read_field(0, "creep_eq"); });
  EXPECT_NE(missing.find(path.string() + ": frame 0 has no field 'creep_eq'"), std::string::npos) << missing;
  EXPECT_NE(missing.find("fields: sxx, sxy, syy, theta, ux, uy, von_mises"), std::string::npos) << missing;
  EXPECT_NE(message_of([&] { r.read_field(3, "sxx"); }).find("no frame 3 (frames 0..0)"), std::string::npos);
  EXPECT_NE(message_of([&] { r.select_frame("7"); }).find("no frame 7"), std::string::npos);
  EXPECT_NE(message_of([&] { r.select_frame("lats"); }).find("expected last, first"), std::string::npos);
  EXPECT_NE(message_of([&] { r.read_probe("P9"); }).find("no probe 'P9' (probes: none)"), std::string::npos);
  EXPECT_FALSE(r.has_temperature());
  // A writer missing a required field, or with the wrong length, refuses and leaves no file.
  const auto bad = scratch("bad.h5");
  EXPECT_NE(message_of([&] {
              tbc::ResultsWriter w(bad, three(), 1.0);
              auto f = fields(1.0);
              f.erase("sxy");
              w.write_frame({0, 0, {}}, f);
            }).find("missing required field 'sxy'"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(bad));
}

TEST(ResultsIo, NotAResultsFile) {
  const auto text = scratch("text.h5");
  { std::ofstream(text) << "hello"; }
  EXPECT_NE(message_of([&] { tbc::ResultsFile r(text); }).find("not a results file (not HDF5"), std::string::npos);
  const auto packing = scratch("packing.h5");
  {
    auto h = tbc::h5::File::create(packing);
    h.write_attribute("/", "format", std::string("tbc-packing"));
    h.close();
  }
  EXPECT_NE(message_of([&] { tbc::ResultsFile r(packing); }).find("not a results file (root attribute format = 'tbc-packing', a packing file"),
            std::string::npos);
  EXPECT_NE(message_of([&] { tbc::ResultsFile r(scratch("absent.h5")); }).find("file does not exist"), std::string::npos);
  // A file that says 2 frames but holds one: a missing frame, named.
  const auto torn = scratch("torn.h5");
  {
    auto h = tbc::h5::File::create(torn);
    h.write_attribute("/", "tool", std::string("simulate"));
    h.write_attribute("/", "frames", std::int64_t(2));
    for (const char* d : {"/particles/x", "/particles/y", "/particles/radius"}) h.write(d, std::vector<double>{0.0});
    h.write("/particles/layer", std::vector<std::uint8_t>{1});
    h.write("/frames/0/sxx", std::vector<double>{0.0});
    h.write_attribute("/frames/0", "time", 0.0);
    h.close();
  }
  EXPECT_NE(message_of([&] { tbc::ResultsFile r(torn); }).find("missing frame 1 (/frames/1"), std::string::npos);
  // frames = 1e12 in a damaged file: the groups are counted before anything is sized by it (it
  // was std::bad_alloc, reported as an internal error).
  const auto huge = scratch("huge_count.h5");
  {
    auto h = tbc::h5::File::create(huge);
    h.write_attribute("/", "tool", std::string("simulate"));
    h.write_attribute("/", "frames", std::int64_t(1'000'000'000'000));
    for (const char* d : {"/particles/x", "/particles/y", "/particles/radius"}) h.write(d, std::vector<double>{0.0});
    h.write("/particles/layer", std::vector<std::uint8_t>{1});
    h.write("/frames/0/sxx", std::vector<double>{0.0});
    h.write_attribute("/frames/0", "time", 0.0);
    h.close();
  }
  EXPECT_NE(message_of([&] { tbc::ResultsFile r(huge); }).find("missing frame 1 (/frames/1; the file says frames = 1000000000000, and holds 1 frame group(s))"),
            std::string::npos)
      << message_of([&] { tbc::ResultsFile r(huge); });
  // A field name that is empty, a path or a group is "no field", with the list (it was
  // "/frames/0/ is not a dataset").
  const auto one = scratch("one_frame.h5");
  {
    auto h = tbc::h5::File::create(one);
    h.write_attribute("/", "tool", std::string("simulate"));
    h.write_attribute("/", "frames", std::int64_t(1));
    for (const char* d : {"/particles/x", "/particles/y", "/particles/radius"}) h.write(d, std::vector<double>{0.0});
    h.write("/particles/layer", std::vector<std::uint8_t>{1});
    h.write("/frames/0/sxx", std::vector<double>{0.0});
    h.write("/frames/0/bonds/bond_moment", std::vector<double>{0.0});
    h.write_attribute("/frames/0", "time", 0.0);
    h.close();
  }
  const tbc::ResultsFile r1(one);
  for (const std::string name : {"", "bonds", "bonds/bond_moment", "/sxx"}) {
    EXPECT_FALSE(r1.has_field(0, name)) << name;
    EXPECT_NE(message_of([&] { r1.read_field(0, name); }).find("frame 0 has no field '" + name + "'; fields: sxx"), std::string::npos)
        << message_of([&] { r1.read_field(0, name); });
  }
  EXPECT_TRUE(r1.has_field(0, "sxx"));
}

}  // namespace

// An attribute of the schema stored as an array (here a frame's time as three values, or as none):
// refused naming the attribute, not read into a single value's buffer (a stack overflow inside
// H5Aread before; found by tests/fuzz/fuzz_results_content).
TEST(ResultsIo, AttributesMustHoldOneValue) {
  for (const hsize_t count : {hsize_t(3), hsize_t(0)}) {
    const auto path = scratch("array_attribute_" + std::to_string(count) + ".h5");
    {
      tbc::ResultsWriter w(path, three(), 2e-6);
      w.write_frame({0.0, 0.0, std::nullopt}, fields(1e-9));
      w.commit();
    }
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    ASSERT_GE(H5Adelete_by_name(file, "/frames/0", "time", H5P_DEFAULT), 0);
    const hid_t space = H5Screate_simple(1, &count, nullptr);
    const hid_t attr = H5Acreate_by_name(file, "/frames/0", "time", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const double values[3] = {1.0, 2.0, 3.0};
    if (count > 0) H5Awrite(attr, H5T_NATIVE_DOUBLE, values);
    H5Aclose(attr);
    H5Sclose(space);
    H5Fclose(file);
    EXPECT_NE(message_of([&] { tbc::ResultsFile r(path); }).find("attribute /frames/0@time must hold a single value"), std::string::npos)
        << message_of([&] { tbc::ResultsFile r(path); });
  }
}
