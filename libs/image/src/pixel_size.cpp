// Pixel size from image metadata (see pixel_size.hpp for the fields and their order). TIFF tags
// are read with libtiff (OpenCV does not expose them); PNG pHYs and JPEG JFIF are parsed here from
// the first bytes of the file.
#include "tbc/image/pixel_size.hpp"

#include <tiffio.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "tbc/core/errors.hpp"
#include "tbc/core/format.hpp"

namespace tbc {
namespace fs = std::filesystem;

namespace {

constexpr ttag_t kTagFei = 34682;    // FEI / Thermo Fisher SEM metadata (INI text)
constexpr ttag_t kTagZeiss = 34118;  // Zeiss SmartSEM metadata (text)

/// Metres per unit for a length unit as microscopes and ImageJ write it; 0 if unknown.
double unit_metres(std::string u) {
  while (!u.empty() && std::isspace(static_cast<unsigned char>(u.back()))) u.pop_back();
  std::string l;
  for (char c : u) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (l == "pm") return 1e-12;
  if (l == "nm" || l == "nanometer" || l == "nanometre") return 1e-9;
  if (l == "um" || l == "micron" || l == "microns" || l == "micrometer" || l == "micrometre" || l == "\xb5m" ||
      l == "\xc2\xb5m" || l == "\xce\xbcm" || l == "\\u00b5m")
    return 1e-6;
  if (l == "mm") return 1e-3;
  if (l == "cm") return 1e-2;
  if (l == "m" || l == "meter" || l == "metre") return 1.0;
  return 0.0;
}

/// The number after `key` (spaces and '=' skipped), and the word after it (its unit, may be empty).
std::optional<std::pair<double, std::string>> value_after(const std::string& text, const std::string& key) {
  const auto p = text.find(key);
  if (p == std::string::npos) return std::nullopt;
  const char* s = text.c_str() + p + key.size();
  while (*s == ' ' || *s == '\t' || *s == '=') ++s;
  char* end = nullptr;
  const double v = std::strtod(s, &end);
  if (end == s) return std::nullopt;
  while (*end == ' ' || *end == '\t') ++end;
  std::string unit;
  while (*end && *end != '\r' && *end != '\n' && *end != ' ' && *end != '\t') unit += *end++;
  return std::make_pair(v, unit);
}

/// One pixel size from separate x and y sizes: both positive and finite, equal within 1 %.
double square(double x, double y, const std::string& src, const std::string& what) {
  if (!(x > 0) || !(y > 0) || !std::isfinite(x) || !std::isfinite(y))
    throw InputError(src + ": " + what + " gives pixel size " + format_number(x) + " x " + format_number(y) +
                     " m; expected a positive length (or pass --pixel-size)");
  if (std::abs(x - y) > 0.01 * std::max(x, y))
    throw InputError(src + ": " + what + " gives pixels that are not square (" + format_number(x) + " m wide, " + format_number(y) +
                     " m high); sem2mesh needs square pixels: resample the image or pass --pixel-size");
  return x;
}

/// A pixel size from a resolution field, unless it is coarser than a microscope scale.
void take_resolution(PixelSizeLookup& r, double metres, const std::string& source) {
  if (metres > kMaxResolutionPixelSize) {
    r.ignored = source + " gives " + format_number(metres) + " m per pixel, taken as a display default (more than " +
                format_number(kMaxResolutionPixelSize) + " m), not a scale";
    return;
  }
  r.metres = metres;
  r.source = source;
}

/// Silences libtiff's warnings and errors (unknown vendor tags are normal) and restores them.
struct TiffQuiet {
  TIFFErrorHandler err = TIFFSetErrorHandler(nullptr), warn = TIFFSetWarningHandler(nullptr);
  ~TiffQuiet() {
    TIFFSetErrorHandler(err);
    TIFFSetWarningHandler(warn);
  }
};

/// Text of a TIFF tag (ASCII or byte data; vendor tags libtiff does not know are read as anonymous
/// fields), cut at the first NUL.
std::optional<std::string> tiff_text(TIFF* t, ttag_t tag) {
  const TIFFField* f = TIFFFindField(t, tag, TIFF_ANY);
  if (!f) return std::nullopt;
  const TIFFDataType type = TIFFFieldDataType(f);
  if (type != TIFF_ASCII && type != TIFF_BYTE && type != TIFF_UNDEFINED && type != TIFF_SBYTE) return std::nullopt;
  std::string s;
  if (TIFFFieldPassCount(f)) {
    void* data = nullptr;
    if (TIFFFieldReadCount(f) == TIFF_VARIABLE2) {
      std::uint32_t n = 0;
      if (!TIFFGetField(t, tag, &n, &data) || !data) return std::nullopt;
      s.assign(static_cast<const char*>(data), n);
    } else {
      std::uint16_t n = 0;
      if (!TIFFGetField(t, tag, &n, &data) || !data) return std::nullopt;
      s.assign(static_cast<const char*>(data), n);
    }
  } else {
    char* data = nullptr;
    if (!TIFFGetField(t, tag, &data) || !data) return std::nullopt;
    s = data;
  }
  if (const auto z = s.find('\0'); z != std::string::npos) s.resize(z);
  return s;
}

PixelSizeLookup from_tiff(const fs::path& path, const std::string& src) {
  PixelSizeLookup r;
  TiffQuiet quiet;
  TIFF* t = TIFFOpen(path.c_str(), "r");
  if (!t) return r;  // not readable as TIFF: the image reader reports it
  struct Closer {
    TIFF* t;
    ~Closer() { TIFFClose(t); }
  } closer{t};

  if (const auto fei = tiff_text(t, kTagFei)) {
    // [Scan] comes before the other sections that repeat the keys, so the first hit is the scan's.
    const auto w = value_after(*fei, "PixelWidth="), h = value_after(*fei, "PixelHeight=");
    if (w) {
      r.metres = square(w->first, h ? h->first : w->first, src, "FEI tag 34682 PixelWidth/PixelHeight");
      r.source = "FEI tag 34682 PixelWidth";
      return r;
    }
  }
  if (const auto zeiss = tiff_text(t, kTagZeiss)) {
    if (const auto v = value_after(*zeiss, "Image Pixel Size")) {
      const double u = unit_metres(v->second);
      if (u == 0)
        throw InputError(src + ": Zeiss tag 34118 'Image Pixel Size = " + format_number(v->first) + " " + v->second +
                         "': unknown unit; expected pm, nm, um, mm (or pass --pixel-size)");
      r.metres = square(v->first * u, v->first * u, src, "Zeiss tag 34118 Image Pixel Size");
      r.source = "Zeiss tag 34118 Image Pixel Size " + format_number(v->first) + " " + v->second;
      return r;
    }
  }
  float xr = 0, yr = 0;
  std::uint16_t unit = RESUNIT_INCH;
  const bool has_x = TIFFGetField(t, TIFFTAG_XRESOLUTION, &xr) == 1;
  if (!TIFFGetField(t, TIFFTAG_YRESOLUTION, &yr)) yr = xr;
  TIFFGetFieldDefaulted(t, TIFFTAG_RESOLUTIONUNIT, &unit);
  const auto desc = tiff_text(t, TIFFTAG_IMAGEDESCRIPTION);
  if (has_x && desc && desc->rfind("ImageJ=", 0) == 0) {
    if (const auto p = desc->find("\nunit="); p != std::string::npos) {
      std::string u = desc->substr(p + 6, desc->find('\n', p + 6) - (p + 6));
      const double m = unit_metres(u);
      if (m > 0) {  // ImageJ writes pixels per unit, ResolutionUnit none
        r.metres = square(m / xr, m / yr, src, "ImageJ unit=" + u + " with XResolution/YResolution");
        r.source = "ImageJ ImageDescription unit=" + u + ", XResolution " + format_number(xr) + " per " + u;
        return r;
      }
    }
  }
  if (has_x && (unit == RESUNIT_INCH || unit == RESUNIT_CENTIMETER)) {
    const double per = unit == RESUNIT_INCH ? 0.0254 : 0.01;
    const std::string name = unit == RESUNIT_INCH ? "inch" : "cm";
    const double m = square(per / xr, per / yr, src, "TIFF XResolution/YResolution");
    take_resolution(r, m, "TIFF XResolution " + format_number(xr) + " per " + name);
  }
  return r;
}

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

PixelSizeLookup from_png(std::ifstream& in, const std::string& src) {
  PixelSizeLookup r;
  in.seekg(8);
  unsigned char h[8];
  while (in.read(reinterpret_cast<char*>(h), 8)) {
    const std::uint32_t len = be32(h);
    const std::string type(reinterpret_cast<char*>(h + 4), 4);
    if (type == "IDAT" || type == "IEND") break;  // pHYs must come before the image data
    if (type == "pHYs" && len == 9) {
      unsigned char d[9];
      if (!in.read(reinterpret_cast<char*>(d), 9)) break;
      const std::uint32_t px = be32(d), py = be32(d + 4);
      if (d[8] == 1 && px > 0 && py > 0)  // unit 1: pixels per metre (0: aspect ratio only)
        take_resolution(r, square(1.0 / px, 1.0 / py, src, "PNG pHYs"), "PNG pHYs " + std::to_string(px) + " per m");
      break;
    }
    in.seekg(std::streamoff(len) + 4, std::ios::cur);  // data and CRC
  }
  return r;
}

PixelSizeLookup from_jpeg(std::ifstream& in, const std::string& src) {
  PixelSizeLookup r;
  in.seekg(2);
  unsigned char m[4];
  while (in.read(reinterpret_cast<char*>(m), 4) && m[0] == 0xFF) {
    const int len = (m[2] << 8) | m[3];
    if (m[1] == 0xDA || len < 2) break;  // start of scan: no more headers
    std::vector<unsigned char> d(len - 2);
    if (!in.read(reinterpret_cast<char*>(d.data()), len - 2)) break;
    if (m[1] == 0xE0 && d.size() >= 12 && std::string(d.begin(), d.begin() + 5) == std::string("JFIF\0", 5)) {
      const int units = d[7], xd = (d[8] << 8) | d[9], yd = (d[10] << 8) | d[11];
      if ((units == 1 || units == 2) && xd > 0 && yd > 0) {
        const double per = units == 1 ? 0.0254 : 0.01;
        take_resolution(r, square(per / xd, per / yd, src, "JPEG JFIF density"),
                        "JPEG JFIF density " + std::to_string(xd) + (units == 1 ? " per inch" : " per cm"));
      }
      break;
    }
  }
  return r;
}

}  // namespace

PixelSizeLookup read_pixel_size(const fs::path& path) {
  const std::string src = path.string();
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[8] = {0};
  if (!in || !in.read(reinterpret_cast<char*>(magic), 8)) return {};
  if ((magic[0] == 'I' && magic[1] == 'I' && (magic[2] == 42 || magic[2] == 43) && magic[3] == 0) ||
      (magic[0] == 'M' && magic[1] == 'M' && magic[2] == 0 && (magic[3] == 42 || magic[3] == 43))) {
    in.close();
    return from_tiff(path, src);
  }
  if (magic[0] == 0x89 && magic[1] == 'P' && magic[2] == 'N' && magic[3] == 'G') return from_png(in, src);
  if (magic[0] == 0xFF && magic[1] == 0xD8) return from_jpeg(in, src);
  return {};
}

}  // namespace tbc
