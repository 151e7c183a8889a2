// Pixel size from image metadata (tbc/image/pixel_size.hpp): small files written here with a known
// scale in each field sem2mesh reads (TIFF resolution tags in cm and inch, FEI and Zeiss SEM tags,
// ImageJ, PNG pHYs, JPEG JFIF), the order between them, display defaults and non-square pixels
// refused, and sem2mesh end to end: the metadata scale when --pixel-size is absent, --pixel-size
// winning when given.
#include <gtest/gtest.h>
#include <tiffio.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "tbc/core/errors.hpp"
#include "tbc/image/pixel_size.hpp"
#include "tbc/image/synthetic_sem.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tbc_px_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct TiffTags {
  std::optional<float> xres, yres;
  std::uint16_t unit = RESUNIT_NONE;
  std::string description, fei, zeiss;  // empty: tag not written
};

/// A 64 x 64 grey TIFF (or `grey` when given) with the given tags.
void write_tiff(const fs::path& p, const TiffTags& tags, const cv::Mat& grey = {}) {
  static const TIFFFieldInfo vendor[] = {
      {34682, -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0, const_cast<char*>("FEI_HELIOS")},
      {34118, -1, -1, TIFF_ASCII, FIELD_CUSTOM, 1, 0, const_cast<char*>("CZ_SEM")},
  };
  cv::Mat img = grey.empty() ? cv::Mat(64, 64, CV_8UC1, cv::Scalar(100)) : grey;
  TIFF* t = TIFFOpen(p.c_str(), "w");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(TIFFMergeFieldInfo(t, vendor, 2), 0);
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, img.cols);
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, img.rows);
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, 8);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 1);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, img.rows);
  if (tags.xres) TIFFSetField(t, TIFFTAG_XRESOLUTION, *tags.xres);
  if (tags.yres) TIFFSetField(t, TIFFTAG_YRESOLUTION, *tags.yres);
  if (tags.xres) TIFFSetField(t, TIFFTAG_RESOLUTIONUNIT, tags.unit);
  if (!tags.description.empty()) TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, tags.description.c_str());
  if (!tags.fei.empty()) TIFFSetField(t, 34682, tags.fei.c_str());
  if (!tags.zeiss.empty()) TIFFSetField(t, 34118, tags.zeiss.c_str());
  for (int r = 0; r < img.rows; ++r) ASSERT_EQ(TIFFWriteScanline(t, img.ptr(r), r, 0), 1);
  TIFFClose(t);
}

double px(const fs::path& p) {
  const auto r = tbc::read_pixel_size(p);
  EXPECT_TRUE(r.metres.has_value()) << p << ": " << r.ignored;
  return r.metres.value_or(-1);
}

TEST(PixelSize, TiffResolutionTags) {
  const auto d = scratch("res");
  TiffTags cm;  // 50 nm pixels: 200000 per cm
  cm.xres = cm.yres = 200000.0f;
  cm.unit = RESUNIT_CENTIMETER;
  write_tiff(d / "cm.tif", cm);
  EXPECT_NEAR(px(d / "cm.tif"), 50e-9, 50e-9 * 1e-6);
  EXPECT_NE(tbc::read_pixel_size(d / "cm.tif").source.find("XResolution 200000 per cm"), std::string::npos);
  TiffTags inch;  // 0.1 um pixels: 254000 per inch
  inch.xres = inch.yres = 254000.0f;
  inch.unit = RESUNIT_INCH;
  write_tiff(d / "inch.tif", inch);
  EXPECT_NEAR(px(d / "inch.tif"), 1e-7, 1e-7 * 1e-6);
  fs::remove_all(d);
}

TEST(PixelSize, VendorTagsWinOverResolution) {
  const auto d = scratch("vendor");
  TiffTags fei;  // FEI's INI text; the 72 dpi resolution beside it is ignored
  fei.xres = fei.yres = 72.0f;
  fei.unit = RESUNIT_INCH;
  fei.fei = "[User]\r\nDate=12/13/2026\r\n[Scan]\r\nInternalScan=1\r\nPixelWidth=2.5e-09\r\nPixelHeight=2.5e-09\r\n"
            "[EScan]\r\nPixelWidth=9e-09\r\n";
  write_tiff(d / "fei.tif", fei);
  EXPECT_DOUBLE_EQ(px(d / "fei.tif"), 2.5e-9);
  EXPECT_NE(tbc::read_pixel_size(d / "fei.tif").source.find("FEI"), std::string::npos);

  TiffTags zeiss;
  zeiss.zeiss = "0\r\nAP_PIXEL_SIZE\r\nImage Pixel Size = 4.565 nm\r\nAP_WD\r\nWD = 8.5 mm\r\n";
  write_tiff(d / "zeiss.tif", zeiss);
  EXPECT_NEAR(px(d / "zeiss.tif"), 4.565e-9, 1e-15);
  zeiss.zeiss = "AP_PIXEL_SIZE\r\nImage Pixel Size = 0.25 \xb5m\r\n";  // latin-1 micro sign
  write_tiff(d / "zeiss_um.tif", zeiss);
  EXPECT_NEAR(px(d / "zeiss_um.tif"), 0.25e-6, 1e-15);

  TiffTags ij;  // ImageJ: pixels per unit, ResolutionUnit none
  ij.xres = ij.yres = 10.0f;
  ij.unit = RESUNIT_NONE;
  ij.description = "ImageJ=1.53t\nunit=micron\n";
  write_tiff(d / "imagej.tif", ij);
  EXPECT_NEAR(px(d / "imagej.tif"), 1e-7, 1e-13);
  fs::remove_all(d);
}

TEST(PixelSize, NoneDisplayDefaultAndNonSquare) {
  const auto d = scratch("none");
  TiffTags none;  // what the NASA EBC images carry: resolution 1 with unit none
  none.xres = none.yres = 1.0f;
  none.unit = RESUNIT_NONE;
  none.description = "{\"shape\": [64, 64]}";
  write_tiff(d / "none.tif", none);
  EXPECT_FALSE(tbc::read_pixel_size(d / "none.tif").metres);
  TiffTags dpi;
  dpi.xres = dpi.yres = 72.0f;
  dpi.unit = RESUNIT_INCH;
  write_tiff(d / "dpi.tif", dpi);
  const auto r = tbc::read_pixel_size(d / "dpi.tif");
  EXPECT_FALSE(r.metres);
  EXPECT_NE(r.ignored.find("display default"), std::string::npos) << r.ignored;
  TiffTags skew;
  skew.xres = 200000.0f;
  skew.yres = 100000.0f;
  skew.unit = RESUNIT_CENTIMETER;
  write_tiff(d / "skew.tif", skew);
  try {
    tbc::read_pixel_size(d / "skew.tif");
    ADD_FAILURE() << "non-square pixels accepted";
  } catch (const tbc::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("skew.tif: TIFF XResolution/YResolution gives pixels that are not square"),
              std::string::npos)
        << e.what();
  }
  // Not an image, no metadata: nothing (the image reader reports the file).
  std::ofstream(d / "text.tif") << "not a tiff";
  EXPECT_FALSE(tbc::read_pixel_size(d / "text.tif").metres);
  EXPECT_FALSE(tbc::read_pixel_size(d / "missing.png").metres);
  fs::remove_all(d);
}

std::uint32_t crc32(const unsigned char* p, std::size_t n) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

void put32(std::vector<unsigned char>& v, std::uint32_t x) {
  for (int s = 24; s >= 0; s -= 8) v.push_back(static_cast<unsigned char>(x >> s));
}

TEST(PixelSize, PngPhysAndJpegJfif) {
  const auto d = scratch("png");
  cv::Mat img(32, 32, CV_8UC1, cv::Scalar(90));
  std::vector<unsigned char> png;
  ASSERT_TRUE(cv::imencode(".png", img, png));
  // pHYs (2e7 per metre = 50 nm pixels) inserted after IHDR (8 signature + 25 IHDR bytes), with its CRC.
  std::vector<unsigned char> chunk = {'p', 'H', 'Y', 's'};
  put32(chunk, 20000000);
  put32(chunk, 20000000);
  chunk.push_back(1);
  std::vector<unsigned char> phys;
  put32(phys, 9);
  phys.insert(phys.end(), chunk.begin(), chunk.end());
  put32(phys, crc32(chunk.data(), chunk.size()));
  png.insert(png.begin() + 33, phys.begin(), phys.end());
  std::ofstream(d / "phys.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  ASSERT_FALSE(cv::imread((d / "phys.png").string(), cv::IMREAD_GRAYSCALE).empty());  // still a valid PNG
  EXPECT_NEAR(px(d / "phys.png"), 50e-9, 1e-18);
  cv::imwrite((d / "plain.png").string(), img);  // OpenCV writes no pHYs
  EXPECT_FALSE(tbc::read_pixel_size(d / "plain.png").metres);

  std::vector<unsigned char> jpg;
  ASSERT_TRUE(cv::imencode(".jpg", img, jpg));
  // JFIF APP0 right after SOI: FF D8 FF E0 len(2) "JFIF\0" version(2) units(1) X(2) Y(2).
  ASSERT_EQ(std::string(jpg.begin() + 6, jpg.begin() + 10), "JFIF");
  jpg[13] = 2;  // dots per cm; 50000 per cm = 0.2 um pixels
  jpg[14] = jpg[16] = 50000 >> 8;
  jpg[15] = jpg[17] = 50000 & 0xFF;
  std::ofstream(d / "jfif.jpg", std::ios::binary).write(reinterpret_cast<const char*>(jpg.data()), std::streamsize(jpg.size()));
  EXPECT_NEAR(px(d / "jfif.jpg"), 0.2e-6, 1e-15);
  fs::remove_all(d);
}

nlohmann::json run_sem2mesh(const fs::path& dir, const std::string& args) {
  const fs::path tool = fs::path(TBC_BIN_DIR) / "sem2mesh";
  if (!fs::exists(tool)) {
    ADD_FAILURE() << tool << " not built (build the sem2mesh target)";
    return {};
  }
  const std::string cmd = "cd '" + dir.string() + "' && '" + tool.string() + "' " + args + " -q > log.txt 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(dir / "labels.json");
  return in ? nlohmann::json::parse(in) : nlohmann::json{};
}

TEST(PixelSize, Sem2meshTakesTheMetadataUnlessGiven) {
  const auto d = scratch("cli");
  tbc::SyntheticSemOptions o;
  o.width = o.height = 256;
  o.tgo_thickness = 20;
  o.amplitude = 8;
  o.wavelength = 128;
  TiffTags cm;
  cm.xres = cm.yres = 200000.0f;  // 50 nm
  cm.unit = RESUNIT_CENTIMETER;
  write_tiff(d / "img.tif", cm, tbc::make_synthetic_sem(o).image);
  auto j = run_sem2mesh(d, "img.tif -o labels.png");
  EXPECT_NEAR(j.value("pixel_size", 0.0), 50e-9, 1e-15);
  EXPECT_NE(j.value("pixel_size_source", std::string()).find("TIFF XResolution"), std::string::npos);
  const double thick_meta = j.value("tgo_thickness_mean", 0.0);
  j = run_sem2mesh(d, "img.tif --pixel-size 1e-7 -o labels.png");
  EXPECT_DOUBLE_EQ(j.value("pixel_size", 0.0), 1e-7);
  EXPECT_EQ(j.value("pixel_size_source", std::string()), "--pixel-size");
  EXPECT_NEAR(j.value("tgo_thickness_mean", 0.0), 2 * thick_meta, 1e-12);  // same pixels, twice the size
  fs::remove_all(d);
}

}  // namespace
